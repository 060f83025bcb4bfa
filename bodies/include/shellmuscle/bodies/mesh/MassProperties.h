#pragma once
/// @file
/// Volume, centroid and inertia of a homogeneous solid bounded by a closed triangle mesh.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <Eigen/Core>

namespace shellmuscle {

/// Mass properties of the homogeneous solid enclosed by a closed, outward-oriented triangle mesh,
/// in the mesh's frame B. Computed by the divergence theorem as a sum of signed tetrahedra (one
/// per triangle, apex at a common reference point), which is exact for polyhedra (the same
/// integrals as Mirtich 1996 and Eberly's "Polyhedral Mass Properties"; the per-tetrahedron
/// second moment is (V/20) (sum_i v_i v_i^T + s s^T), s = sum of its four vertices).
class MassProperties {
public:
    /// Mass properties for a uniform density (kg/m^3, > 0; bone is about 1.8e3 cortical,
    /// 1.1e3 whole-bone average).
    /// @throws shellmuscle::Error naming the mesh source if it is not a closed, outward-oriented
    /// surface (see MeshCheck) or the density is not positive
    static MassProperties calcFromDensity(const TriangleMesh& mesh, double density_kgpm3);
    /// Mass properties of a homogeneous solid of the given total mass (kg, > 0).
    /// @throws as calcFromDensity
    static MassProperties calcFromMass(const TriangleMesh& mesh, double mass_kg);

    /// Enclosed volume (m^3, > 0).
    double getVolume_m3() const { return m_volume_m3; }
    /// Density (kg/m^3).
    double getDensity_kgpm3() const { return m_density_kgpm3; }
    /// Mass (kg).
    double getMass_kg() const { return m_mass_kg; }
    /// Centroid (centre of mass) from B's origin, in B (m).
    const Eigen::Vector3d& getCentroid_B_m() const { return m_p_BCentroid_m; }
    /// Inertia tensor about the centroid, expressed in B (kg m^2), symmetric positive definite.
    const Eigen::Matrix3d& getInertiaAboutCentroid_B_kgm2() const { return m_I_BCentroid_kgm2; }
    /// Inertia about B's origin, in B (kg m^2) (parallel-axis theorem).
    Eigen::Matrix3d calcInertiaAboutOrigin_B_kgm2() const;
    /// Principal moments (kg m^2, ascending) and the rotation whose columns are the principal axes
    /// expressed in B.
    void calcPrincipalInertia(Eigen::Vector3d& moments_kgm2, Eigen::Matrix3d& R_BP) const;

private:
    MassProperties() = default;
    static MassProperties calcUnitDensity(const TriangleMesh& mesh);

    double m_volume_m3 = 0;
    double m_density_kgpm3 = 0;
    double m_mass_kg = 0;
    Eigen::Vector3d m_p_BCentroid_m = Eigen::Vector3d::Zero();
    Eigen::Matrix3d m_I_BCentroid_kgm2 = Eigen::Matrix3d::Zero();
};

}  // namespace shellmuscle
