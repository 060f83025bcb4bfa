#pragma once
/// @file
/// Least-squares ellipsoid through a point cloud, e.g. a stand-in contact surface for a thorax
/// whose mesh is open or self-intersecting (imported OpenSim models).

#include <Eigen/Core>

#include <string>

namespace shellmuscle {

/// An ellipsoid with axes along the frame's axes: ((x - c_x)/r_x)^2 + ... = 1 (m, in the frame
/// of the fitted points), with the quality of the fit.
struct EllipsoidFit {
    Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d radii_m = Eigen::Vector3d::Ones();
    /// Root mean square and largest |signed distance| of the fitted points from the ellipsoid
    /// (m), measured with the exact distance (EllipsoidContactSurface), not the algebraic one.
    double rmsDistance_m = 0;
    double maxDistance_m = 0;
    int numPoints = 0;

    /// Fits the axis-aligned ellipsoid A x^2 + B y^2 + C z^2 + D x + E y + F z = 1 by linear
    /// least squares on the algebraic residual (the classic "direct" fit, e.g. Li & Griffiths
    /// 2004, restricted to axis-aligned quadrics), then converts it to centre and radii.
    /// `what` names the cloud in messages.
    /// @throws shellmuscle::Error for fewer than 6 points, non-finite points, or a cloud whose
    /// best quadric is not an ellipsoid (a coefficient A, B or C <= 0)
    static EllipsoidFit calcAxisAligned(const Eigen::Matrix3Xd& points_m, const std::string& what);

    /// The ellipsoidal radius rho(p) = sqrt(sum_i ((p_i - c_i) / r_i)^2) of a point (m, same
    /// frame): < 1 inside, 1 on the surface, > 1 outside; scaling the radii by rho(p) about the
    /// centre puts p on the surface.
    double calcEllipsoidalRadius(const Eigen::Vector3d& p_m) const;

    /// The same ellipsoid with its radii multiplied by `factor` (> 0) about the centre; the
    /// fit statistics are kept (they describe the original fit).
    EllipsoidFit calcScaled(double factor) const;
};

}  // namespace shellmuscle
