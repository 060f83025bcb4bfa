#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>

#include <shellmuscle/simbody/SimbodyEigen.h>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

namespace {

std::string describe(const ShoulderModelDescription& d) {
    return "reduced shoulder of model '" + d.name + "'";
}

// Mass properties about the body origin (Simbody's convention) from the COM inertia.
SimTK::MassProperties makeMassProperties(const ShoulderModelDescription& d,
                                         const BoneDescription& b) {
    if (!(b.mass_kg > 0) || !std::isfinite(b.mass_kg))
        throw Error(describe(d) + ": bone '" + b.name + "' has mass " + std::to_string(b.mass_kg) +
                    " kg, must be > 0");
    const Eigen::Matrix3d I = 0.5 * (b.I_BCom_kgm2 + b.I_BCom_kgm2.transpose());
    if (!I.allFinite())
        throw Error(describe(d) + ": bone '" + b.name + "' has a non-finite inertia");
    const SimTK::Vec3 p_BCom = toVec3(b.p_BCom_m);
    try {
        const SimTK::Inertia I_BCom(toMat33(I));
        return SimTK::MassProperties(b.mass_kg, p_BCom,
                                     I_BCom.shiftFromMassCenter(p_BCom, b.mass_kg));
    } catch (const std::exception& e) {
        throw Error(describe(d) + ": bone '" + b.name + "' has an invalid inertia: " + e.what());
    }
}

}  // namespace

ReducedShoulderModel::ReducedShoulderModel(ShoulderModelDescription description,
                                           const std::vector<GeneratedMuscle>& muscles,
                                           const std::vector<MuscleSegmentDefinition>& definitions,
                                           const ReducedShoulderOptions& options)
    : m_description(std::move(description)),
      m_options(options),
      m_matter(m_system),
      m_forces(m_system),
      m_muscles(m_system) {
    const ShoulderModelDescription& d = m_description;
    if (!(options.jointDamping_Nms_per_rad >= 0) ||
        !std::isfinite(options.jointDamping_Nms_per_rad))
        throw Error(describe(d) + ": joint damping must be finite and >= 0");

    // girdle welded to ground at the rest posture (G = thorax frame T at rest)
    for (const char* name : {bone::kThorax, bone::kClavicle, bone::kScapula}) {
        const BoneDescription& b = d.getBone(name);
        SimTK::MobilizedBody::Weld weld(m_matter.Ground(), toTransform(b.X_TB),
                                        SimTK::Body::Rigid(makeMassProperties(d, b)),
                                        SimTK::Transform());
        m_bodyIndex[name] = weld.getMobilizedBodyIndex();
    }
    // humerus on a ball about the head centre; F carries the rest orientation so q = 0 is rest
    const BoneDescription& scapula = d.getBone(bone::kScapula);
    const BoneDescription& humerus = d.getBone(bone::kHumerus);
    const Eigen::Vector3d p_HCentre = d.humeralHead.p_HCentre_m;
    m_centre_G_m = humerus.X_TB * p_HCentre;
    const Eigen::Isometry3d X_ScH = scapula.X_TB.inverse() * humerus.X_TB;
    const SimTK::Transform X_ScF(toRotation(X_ScH.linear()),
                                 toVec3(scapula.X_TB.inverse() * m_centre_G_m));
    SimTK::MobilizedBody::Ball ball(m_matter.updMobilizedBody(m_bodyIndex.at(bone::kScapula)),
                                    X_ScF, SimTK::Body::Rigid(makeMassProperties(d, humerus)),
                                    SimTK::Transform(toVec3(p_HCentre)));
    m_bodyIndex[bone::kHumerus] = ball.getMobilizedBodyIndex();
    if (options.jointDamping_Nms_per_rad > 0)
        for (int i = 0; i < 3; ++i)
            SimTK::Force::MobilityLinearDamper(m_forces, ball, SimTK::MobilizerUIndex(i),
                                               options.jointDamping_Nms_per_rad);
    // forearm + hand welded at the rest elbow
    const BoneDescription& forearm = d.getBone(bone::kForearm);
    SimTK::MobilizedBody::Weld elbow(ball, toTransform(humerus.X_TB.inverse() * forearm.X_TB),
                                     SimTK::Body::Rigid(makeMassProperties(d, forearm)),
                                     SimTK::Transform());
    m_bodyIndex[bone::kForearm] = elbow.getMobilizedBodyIndex();

    const Eigen::Vector3d g_G = d.getBone(bone::kThorax).X_TB.linear() * d.gravity_T_mps2;
    if (options.gravity && g_G.norm() > 0)
        SimTK::Force::Gravity(m_forces, m_matter, SimTK::UnitVec3(toVec3(g_G)), g_G.norm());

    for (const auto& [name, surface] : options.contactSurfaces) {
        if (!surface)
            throw Error(describe(d) + ": the contact surface given for bone '" + name +
                        "' is null");
        m_surfaces[name] = surface;
    }
    if (options.surfaceMuscles)
        m_notes = addSurfaceMuscles(m_muscles, d, muscles, definitions, options.muscleNames,
                                    options, m_bodyIndex, m_surfaces);
    else
        for (const std::string& name : options.muscleNames)
            if (std::none_of(muscles.begin(), muscles.end(),
                             [&](const GeneratedMuscle& m) { return m.name == name; }))
                throw Error(describe(d) + ": no generated muscle named '" + name + "'");
}

std::unique_ptr<ReducedShoulderModel> ReducedShoulderModel::makeDefault(
    const ReducedShoulderOptions& options, const DefaultMuscleOptions& muscles) {
    ShoulderModelDescription d = loadDefaultShoulderModel();
    // the model's muscles only: the others of muscles.json are not generated
    const std::vector<GeneratedMuscle> generated =
        loadDefaultMuscles(d, withDefaultMuscleNames(muscles, options.muscleNames));
    const std::vector<MuscleSegmentDefinition> definitions =
        MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), d);
    return std::make_unique<ReducedShoulderModel>(std::move(d), generated, definitions, options);
}

SimTK::State ReducedShoulderModel::initializeState() {
    SimTK::State state = m_system.realizeTopology();
    m_system.realize(state, SimTK::Stage::Position);
    return state;
}

std::map<SimTK::MobilizedBodyIndex, std::string> ReducedShoulderModel::getBodyNames() const {
    std::map<SimTK::MobilizedBodyIndex, std::string> names;
    for (const auto& [name, index] : m_bodyIndex)
        names[index] = name;
    return names;
}

SimTK::MobilizedBodyIndex ReducedShoulderModel::getBodyIndex(const std::string& bone) const {
    const auto it = m_bodyIndex.find(bone);
    if (it == m_bodyIndex.end())
        throw Error(describe(m_description) + ": unknown bone '" + bone + "'");
    return it->second;
}

SimTK::Vec3 ReducedShoulderModel::getLandmarkStation(const std::string& bone,
                                                     const std::string& name) const {
    getBodyIndex(bone);
    const BoneDescription& b = m_description.getBone(bone);
    const auto it = b.landmarks_B_m.find(name);
    if (it == b.landmarks_B_m.end())
        throw Error(describe(m_description) + ": bone '" + bone + "' has no landmark '" + name +
                    "'");
    return toVec3(it->second);
}

Eigen::Vector3d ReducedShoulderModel::findLandmarkLocationInGround(const SimTK::State& state,
                                                                   const std::string& bone,
                                                                   const std::string& name) const {
    const SimTK::Vec3 station = getLandmarkStation(bone, name);
    return toEigen(
        m_matter.getMobilizedBody(getBodyIndex(bone)).findStationLocationInGround(state, station));
}

std::shared_ptr<const ContactSurface> ReducedShoulderModel::findContactSurface(
    const std::string& bone) const {
    const auto it = m_surfaces.find(bone);
    return it == m_surfaces.end() ? nullptr : it->second;
}

Eigen::Vector3d ReducedShoulderModel::getGravity_G_mps2() const {
    if (!m_options.gravity)
        return Eigen::Vector3d::Zero();
    return m_description.getBone(bone::kThorax).X_TB.linear() * m_description.gravity_T_mps2;
}

}  // namespace shellmuscle
