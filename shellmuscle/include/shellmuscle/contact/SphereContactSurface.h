#pragma once
/// @file
/// Exact signed distance to a sphere, an analytic ContactSurface for tests and verification.

#include <shellmuscle/contact/ContactSurface.h>

#include <Eigen/Core>

namespace shellmuscle {

/// The solid sphere |p_B - c_B| <= r: d = |p_B - c_B| - r, n = (p_B - c_B) / |p_B - c_B|,
/// Hessian (I - n n^T) / |p_B - c_B|. At the centre itself the normal is +z and the Hessian 0.
class SphereContactSurface : public ContactSurface {
public:
    /// @param radius_m  r (m, > 0)
    /// @param p_BC      centre (m, in B)
    /// @throws shellmuscle::Error for a non-positive or non-finite radius or centre
    explicit SphereContactSurface(double radius_m,
                                  const Eigen::Vector3d& p_BC = Eigen::Vector3d::Zero());
    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const override;
    Eigen::Matrix3d calcDistanceHessian(const Eigen::Vector3d& p_BQ,
                                        const ContactQuery& query) const override;
    double getRadius_m() const { return m_radius_m; }
    const Eigen::Vector3d& getCentre() const { return m_p_BC; }

private:
    double m_radius_m;
    Eigen::Vector3d m_p_BC;
};

}  // namespace shellmuscle
