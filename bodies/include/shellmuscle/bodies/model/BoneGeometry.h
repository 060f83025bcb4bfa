#pragma once
/// @file
/// One bone's surface with everything derived from it: mesh check, mass properties, exact and
/// gridded signed distance, convex hull.

#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/mesh/ConvexHull.h>
#include <shellmuscle/bodies/mesh/MassProperties.h>
#include <shellmuscle/bodies/mesh/MeshCheck.h>
#include <shellmuscle/bodies/mesh/TriangleMesh.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>

#include <memory>
#include <mutex>
#include <string>

namespace shellmuscle {

/// The geometry of one bone (frame B): its mesh, checked once on construction, and the query
/// structures built from it on first use (thread-safe lazy construction; a build that throws is
/// retried on the next call). Not copyable; hold it by pointer if it must move.
class BoneGeometry {
public:
    /// Uses bone.name and bone.mesh (copied).
    explicit BoneGeometry(const BoneDescription& bone,
                          const SignedDistanceGridOptions& gridOptions = {});
    BoneGeometry(std::string name, TriangleMesh mesh,
                 const SignedDistanceGridOptions& gridOptions = {});
    BoneGeometry(const BoneGeometry&) = delete;
    BoneGeometry& operator=(const BoneGeometry&) = delete;

    const std::string& getName() const { return m_name; }
    const TriangleMesh& getMesh() const { return m_mesh; }
    const MeshCheck& getMeshCheck() const { return m_check; }
    /// Whether the mesh is closed and outward-oriented, as mass properties and distance
    /// queries need.
    bool hasClosedSurface() const { return m_check.isClosedOutwardSurface(); }
    /// @throws shellmuscle::Error naming the bone if the mesh is not closed and outward
    void requireClosedSurface(const std::string& purpose) const;

    /// Mass properties for a uniform density (kg/m^3). @throws shellmuscle::Error naming the bone
    MassProperties calcMassPropertiesFromDensity(double density_kgpm3) const;
    /// Mass properties for a total mass (kg). @throws shellmuscle::Error naming the bone
    MassProperties calcMassPropertiesFromMass(double mass_kg) const;
    /// Writes mass, centre of mass and inertia of `props` into `bone`.
    static void applyMassProperties(const MassProperties& props, BoneDescription& bone);

    /// Exact signed distance (built on first call). @throws shellmuscle::Error naming the bone
    const MeshSignedDistance& getSignedDistance() const;
    std::shared_ptr<const MeshSignedDistance> getSignedDistancePointer() const;
    /// Gridded signed distance with the options given on construction (built on first call).
    /// @throws shellmuscle::Error naming the bone
    const SignedDistanceGrid& getSignedDistanceGrid() const;
    /// Convex hull of the vertices (built on first call). @throws shellmuscle::Error naming
    /// the bone
    const ConvexHull& getConvexHull() const;

private:
    std::string m_name;
    TriangleMesh m_mesh;
    MeshCheck m_check;
    SignedDistanceGridOptions m_gridOptions;

    mutable std::mutex m_mutex;  // guards the lazily built members below
    mutable std::shared_ptr<const MeshSignedDistance> m_distance;
    mutable std::unique_ptr<const SignedDistanceGrid> m_grid;
    mutable std::unique_ptr<const ConvexHull> m_hull;
};

}  // namespace shellmuscle
