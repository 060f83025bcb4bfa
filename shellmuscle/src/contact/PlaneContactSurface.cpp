#include <shellmuscle/Error.h>
#include <shellmuscle/contact/PlaneContactSurface.h>

namespace shellmuscle {

PlaneContactSurface::PlaneContactSurface(const Eigen::Vector3d& p_BP, const Eigen::Vector3d& n_B)
    : m_p_BP(p_BP), m_n_B(n_B) {
    if (!p_BP.allFinite() || !n_B.allFinite() || !(n_B.norm() > 0))
        throw Error(
            "PlaneContactSurface: the point must be finite and the normal finite and "
            "non-zero");
    m_n_B.normalize();
}

ContactQuery PlaneContactSurface::findSignedDistance(const Eigen::Vector3d& p_BQ) const {
    ContactQuery q;
    q.distance_m = (p_BQ - m_p_BP).dot(m_n_B);
    q.n_B = m_n_B;
    q.p_BClosest = p_BQ - q.distance_m * m_n_B;
    return q;
}

Eigen::Matrix3d PlaneContactSurface::calcDistanceHessian(const Eigen::Vector3d&,
                                                         const ContactQuery&) const {
    return Eigen::Matrix3d::Zero();
}

}  // namespace shellmuscle
