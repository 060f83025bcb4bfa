#pragma once
/// @file
/// Exact signed distance to a half-space, an analytic ContactSurface for tests (a floor, a flat
/// bone face).

#include <shellmuscle/contact/ContactSurface.h>

#include <Eigen/Core>

namespace shellmuscle {

/// The solid half-space (p_B - p_BP) . n_B <= 0: d = (p_B - p_BP) . n_B, normal n_B, Hessian 0.
class PlaneContactSurface : public ContactSurface {
public:
    /// @param p_BP  a point on the plane (m, in B)
    /// @param n_B   outward normal (normalised here, non-zero)
    /// @throws shellmuscle::Error for a zero normal or non-finite input
    explicit PlaneContactSurface(const Eigen::Vector3d& p_BP = Eigen::Vector3d::Zero(),
                                 const Eigen::Vector3d& n_B = Eigen::Vector3d::UnitZ());
    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const override;
    Eigen::Matrix3d calcDistanceHessian(const Eigen::Vector3d& p_BQ,
                                        const ContactQuery& query) const override;
    const Eigen::Vector3d& getPoint() const { return m_p_BP; }
    const Eigen::Vector3d& getNormal() const { return m_n_B; }

private:
    Eigen::Vector3d m_p_BP;
    Eigen::Vector3d m_n_B;
};

}  // namespace shellmuscle
