#pragma once
/// @file
/// Exact signed distance to a solid circular cylinder, infinite or capped by two flat ends: an
/// analytic ContactSurface for tests and verification (a pulley, a humeral shaft stand-in).

#include <shellmuscle/contact/ContactSurface.h>

#include <Eigen/Core>

#include <limits>

namespace shellmuscle {

/// The solid cylinder of radius r around the axis through p_BA along the unit vector a_B,
/// |(p - p_BA) . a_B| <= h (h = infinity: infinite cylinder). Outside, the distance is C1 and its
/// Hessian exact: on the side (I - a a^T - e_rho e_rho^T) / rho, beyond a cap 0, beyond the rim
/// the Hessian of the distance to the rim circle. Inside, the distance is to the nearest face
/// (not differentiable where two faces are equally near). On the axis inside an infinite
/// cylinder the normal is an arbitrary radial direction.
class CylinderContactSurface : public ContactSurface {
public:
    /// @param radius_m      r (m, > 0)
    /// @param p_BA          a point on the axis, the centre of the cylinder (m, in B)
    /// @param a_B           axis direction (normalised here, non-zero)
    /// @param halfLength_m  h (m, > 0; infinity for an infinite cylinder)
    /// @throws shellmuscle::Error for a non-positive radius or half length, a zero axis or
    ///         non-finite input
    CylinderContactSurface(double radius_m, const Eigen::Vector3d& p_BA = Eigen::Vector3d::Zero(),
                           const Eigen::Vector3d& a_B = Eigen::Vector3d::UnitZ(),
                           double halfLength_m = std::numeric_limits<double>::infinity());
    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const override;
    Eigen::Matrix3d calcDistanceHessian(const Eigen::Vector3d& p_BQ,
                                        const ContactQuery& query) const override;
    double getRadius_m() const { return m_radius_m; }
    double getHalfLength_m() const { return m_halfLength_m; }
    const Eigen::Vector3d& getAxisPoint() const { return m_p_BA; }
    const Eigen::Vector3d& getAxis() const { return m_a_B; }

private:
    double m_radius_m;
    Eigen::Vector3d m_p_BA;
    Eigen::Vector3d m_a_B;
    double m_halfLength_m;
    Eigen::Vector3d m_e1_B;  // a unit vector perpendicular to the axis (fallback radial direction)
};

}  // namespace shellmuscle
