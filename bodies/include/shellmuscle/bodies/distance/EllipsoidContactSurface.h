#pragma once
/// @file
/// Exact signed distance to an ellipsoid, an analytic ContactSurface for primitive models and
/// tests (e.g. a thorax as an ellipsoid).

#include <shellmuscle/contact/ContactSurface.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace shellmuscle {

/// The ellipsoid (x/r_x)^2 + (y/r_y)^2 + (z/r_z)^2 = 1 in its own frame E, placed in the body
/// frame B by X_BE. The closest point is found by the bisection of Eberly ("Distance from a point
/// to an ellipse, an ellipsoid, or a hyperellipsoid", Geometric Tools, 2013) to full double
/// precision, so the returned normal is the exact gradient of the returned distance.
class EllipsoidContactSurface : public ContactSurface {
public:
    /// @param radii_m semi-axes (m) along x, y, z of E, each > 0.
    /// @throws shellmuscle::Error for a non-positive or non-finite radius.
    explicit EllipsoidContactSurface(const Eigen::Vector3d& radii_m,
                                     const Eigen::Isometry3d& X_BE = Eigen::Isometry3d::Identity());

    /// Any finite point (beyond 1e8 largest radii from the centre, the support point is the
    /// closest to double precision and answers).
    /// @throws shellmuscle::Error for a non-finite point.
    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const override;

    const Eigen::Vector3d& getRadii_m() const { return m_radii_m; }
    const Eigen::Isometry3d& getPose() const { return m_X_BE; }

private:
    ContactQuery findFar(const Eigen::Vector3d& p_EQ, double largestCoordinate_m) const;
    Eigen::Vector3d m_radii_m;
    Eigen::Isometry3d m_X_BE;
};

}  // namespace shellmuscle
