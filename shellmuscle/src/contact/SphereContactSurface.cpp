#include <shellmuscle/Error.h>
#include <shellmuscle/contact/SphereContactSurface.h>

#include <cmath>

namespace shellmuscle {

SphereContactSurface::SphereContactSurface(double radius_m, const Eigen::Vector3d& p_BC)
    : m_radius_m(radius_m), m_p_BC(p_BC) {
    if (!(radius_m > 0) || !std::isfinite(radius_m))
        throw Error("SphereContactSurface: radius " + std::to_string(radius_m) +
                    " m must be positive and finite");
    if (!p_BC.allFinite())
        throw Error("SphereContactSurface: the centre is not finite");
}

ContactQuery SphereContactSurface::findSignedDistance(const Eigen::Vector3d& p_BQ) const {
    ContactQuery q;
    const Eigen::Vector3d v = p_BQ - m_p_BC;
    const double rho = v.norm();
    q.n_B = rho > 0 ? Eigen::Vector3d(v / rho) : Eigen::Vector3d::UnitZ();
    q.distance_m = rho - m_radius_m;
    q.p_BClosest = m_p_BC + m_radius_m * q.n_B;
    return q;
}

Eigen::Matrix3d SphereContactSurface::calcDistanceHessian(const Eigen::Vector3d& p_BQ,
                                                          const ContactQuery& query) const {
    const double rho = (p_BQ - m_p_BC).norm();
    if (!(rho > 0))
        return Eigen::Matrix3d::Zero();
    return (Eigen::Matrix3d::Identity() - query.n_B * query.n_B.transpose()) / rho;
}

}  // namespace shellmuscle
