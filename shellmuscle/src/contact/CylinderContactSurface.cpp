#include <shellmuscle/Error.h>
#include <shellmuscle/contact/CylinderContactSurface.h>

#include <Eigen/Geometry>

#include <cmath>

namespace shellmuscle {

CylinderContactSurface::CylinderContactSurface(double radius_m, const Eigen::Vector3d& p_BA,
                                               const Eigen::Vector3d& a_B, double halfLength_m)
    : m_radius_m(radius_m), m_p_BA(p_BA), m_a_B(a_B), m_halfLength_m(halfLength_m) {
    if (!(radius_m > 0) || !std::isfinite(radius_m))
        throw Error("CylinderContactSurface: radius " + std::to_string(radius_m) +
                    " m must be positive and finite");
    if (!(halfLength_m > 0) || std::isnan(halfLength_m))
        throw Error("CylinderContactSurface: half length " + std::to_string(halfLength_m) +
                    " m must be positive (infinity for an infinite cylinder)");
    if (!p_BA.allFinite() || !a_B.allFinite() || !(a_B.norm() > 0))
        throw Error(
            "CylinderContactSurface: the axis point must be finite and the axis finite "
            "and non-zero");
    m_a_B.normalize();
    const Eigen::Vector3d trial =
        std::abs(m_a_B.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    m_e1_B = (trial - trial.dot(m_a_B) * m_a_B).normalized();
}

ContactQuery CylinderContactSurface::findSignedDistance(const Eigen::Vector3d& p_BQ) const {
    const Eigen::Vector3d v = p_BQ - m_p_BA;
    const double z = v.dot(m_a_B);
    const Eigen::Vector3d radial = v - z * m_a_B;
    const double rho = radial.norm();
    const Eigen::Vector3d eRho = rho > 0 ? Eigen::Vector3d(radial / rho) : m_e1_B;
    const double side = rho - m_radius_m;             // > 0 outside the side surface
    const double cap = std::abs(z) - m_halfLength_m;  // > 0 beyond a cap
    const Eigen::Vector3d eZ = z >= 0 ? m_a_B : Eigen::Vector3d(-m_a_B);
    ContactQuery q;
    if (side > 0 && cap > 0) {
        // Nearest is the rim circle.
        const double d = std::hypot(side, cap);
        q.distance_m = d;
        q.n_B = (side / d) * eRho + (cap / d) * eZ;
        q.p_BClosest =
            m_p_BA + (z >= 0 ? m_halfLength_m : -m_halfLength_m) * m_a_B + m_radius_m * eRho;
    } else if (side >= cap) {
        q.distance_m = side;
        q.n_B = eRho;
        q.p_BClosest = m_p_BA + z * m_a_B + m_radius_m * eRho;
    } else {
        q.distance_m = cap;
        q.n_B = eZ;
        q.p_BClosest = p_BQ - cap * eZ;
    }
    return q;
}

Eigen::Matrix3d CylinderContactSurface::calcDistanceHessian(const Eigen::Vector3d& p_BQ,
                                                            const ContactQuery& query) const {
    const Eigen::Vector3d v = p_BQ - m_p_BA;
    const double z = v.dot(m_a_B);
    const Eigen::Vector3d radial = v - z * m_a_B;
    const double rho = radial.norm();
    if (!(rho > 0))
        return Eigen::Matrix3d::Zero();
    const Eigen::Vector3d eRho = radial / rho;
    const Eigen::Vector3d ePhi = m_a_B.cross(eRho);
    const double side = rho - m_radius_m;
    const double cap = std::abs(z) - m_halfLength_m;
    if (side > 0 && cap > 0) {
        // Distance to the rim: in the meridian plane that of a point, (P - n n^T) / d; along the
        // azimuth the radial slope over rho.
        const double d = query.distance_m;
        const Eigen::Matrix3d P = eRho * eRho.transpose() + m_a_B * m_a_B.transpose();
        return (P - query.n_B * query.n_B.transpose()) / d +
               (side / (d * rho)) * ePhi * ePhi.transpose();
    }
    if (side >= cap)
        return ePhi * ePhi.transpose() / rho;
    return Eigen::Matrix3d::Zero();
}

}  // namespace shellmuscle
