#pragma once
/// @file
/// The query a rigid obstacle (a bone) answers so that shells can be in contact with it. Bones of
/// bodies/ implement it from their meshes; tests implement it analytically (sphere, cylinder).

#include <Eigen/Core>

namespace shellmuscle {

/// Result of a signed-distance query at a point Q, everything in the surface's own frame B.
struct ContactQuery {
    /// Signed distance from Q to the surface (m): > 0 outside the solid, < 0 inside.
    double distance_m = 0;
    /// Unit outward normal at the closest point (the gradient of the distance at Q).
    Eigen::Vector3d n_B = Eigen::Vector3d::UnitZ();
    /// |grad d| at Q (dimensionless): 1 for an exact distance field. An interpolated field
    /// (SignedDistanceGrid) reports the norm of its gradient here, so that grad d = gradientNorm
    /// n_B and contact forces built from it are the exact gradient of the contact energy.
    double gradientNorm = 1.0;
    /// Closest point on the surface, measured from B's origin (m).
    Eigen::Vector3d p_BClosest = Eigen::Vector3d::Zero();
};

/// A closed rigid surface that answers signed-distance queries in its frame B. Implementations
/// must be thread-safe for concurrent const queries (muscles are solved in parallel).
class ContactSurface {
public:
    virtual ~ContactSurface() = default;
    /// Signed distance, normal and closest point at p_BQ (m, in frame B).
    virtual ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const = 0;
    /// Queries farther than this from the surface (m) may return a distance that is only a lower
    /// bound, with an approximate normal: contact code uses it as a broad phase.
    virtual double getExactBand_m() const { return 1e300; }
    /// Hessian d2 d / dp_B^2 of the signed distance at p_BQ (1/m, symmetric, in B), the
    /// derivative of the normal: the curvature part of a contact tangent. `query` is
    /// findSignedDistance(p_BQ). Analytic surfaces override it exactly; the default differentiates
    /// grad d = gradientNorm n_B by central differences with step getHessianStep_m() (6 queries)
    /// and symmetrises: on an interpolated field (C1 grid) this is the Hessian of the interpolant
    /// up to O(step^2) inside a cell (it jumps across cell faces); on an exact mesh distance it is
    /// exact within each face / edge / vertex region (0 over a face, the curvature of the distance
    /// to a line or a point elsewhere) and smeared over one step across region boundaries.
    virtual Eigen::Matrix3d calcDistanceHessian(const Eigen::Vector3d& p_BQ,
                                                const ContactQuery& query) const;
    /// Step (m) of the default calcDistanceHessian(); 1e-6 m unless overridden.
    virtual double getHessianStep_m() const { return 1e-6; }
};

}  // namespace shellmuscle
