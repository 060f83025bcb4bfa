#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/BoneGeometry.h>

namespace shellmuscle {

namespace {

// Runs `build`, prefixing the bone's name to any error it reports.
template <class Build>
auto withBoneName(const std::string& name, const Build& build) -> decltype(build()) {
    try {
        return build();
    } catch (const Error& e) {
        throw Error("Bone '" + name + "': " + e.what());
    }
}

}  // namespace

BoneGeometry::BoneGeometry(const BoneDescription& bone,
                           const SignedDistanceGridOptions& gridOptions)
    : BoneGeometry(bone.name, bone.mesh, gridOptions) {}

BoneGeometry::BoneGeometry(std::string name, TriangleMesh mesh,
                           const SignedDistanceGridOptions& gridOptions)
    : m_name(std::move(name)), m_mesh(std::move(mesh)), m_gridOptions(gridOptions) {
    if (m_mesh.source.empty())
        m_mesh.source = "mesh of bone " + m_name;
    m_check = MeshCheck::calc(m_mesh);
}

void BoneGeometry::requireClosedSurface(const std::string& purpose) const {
    withBoneName(m_name, [&] { m_check.requireClosedOutwardSurface(purpose); });
}

MassProperties BoneGeometry::calcMassPropertiesFromDensity(double density_kgpm3) const {
    return withBoneName(m_name,
                        [&] { return MassProperties::calcFromDensity(m_mesh, density_kgpm3); });
}

MassProperties BoneGeometry::calcMassPropertiesFromMass(double mass_kg) const {
    return withBoneName(m_name, [&] { return MassProperties::calcFromMass(m_mesh, mass_kg); });
}

void BoneGeometry::applyMassProperties(const MassProperties& props, BoneDescription& bone) {
    bone.mass_kg = props.getMass_kg();
    bone.p_BCom_m = props.getCentroid_B_m();
    bone.I_BCom_kgm2 = props.getInertiaAboutCentroid_B_kgm2();
}

std::shared_ptr<const MeshSignedDistance> BoneGeometry::getSignedDistancePointer() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_distance) {
        m_distance = withBoneName(
            m_name, [&] { return std::make_shared<const MeshSignedDistance>(m_mesh); });
    }
    return m_distance;
}

const MeshSignedDistance& BoneGeometry::getSignedDistance() const {
    return *getSignedDistancePointer();
}

const SignedDistanceGrid& BoneGeometry::getSignedDistanceGrid() const {
    std::shared_ptr<const MeshSignedDistance> exact = getSignedDistancePointer();
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_grid) {
        m_grid = withBoneName(m_name, [&] {
            return std::make_unique<const SignedDistanceGrid>(exact, m_gridOptions);
        });
    }
    return *m_grid;
}

const ConvexHull& BoneGeometry::getConvexHull() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_hull)
        m_hull = withBoneName(m_name, [&] { return std::make_unique<const ConvexHull>(m_mesh); });
    return *m_hull;
}

}  // namespace shellmuscle
