#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/IntersectionContactSurface.h>

#include <algorithm>

namespace shellmuscle {

IntersectionContactSurface::IntersectionContactSurface(std::shared_ptr<const ContactSurface> a,
                                                       std::shared_ptr<const ContactSurface> b)
    : m_a(std::move(a)), m_b(std::move(b)) {
    if (!m_a || !m_b)
        throw Error("IntersectionContactSurface: both surfaces are needed (one is null)");
}

ContactQuery IntersectionContactSurface::findSignedDistance(const Eigen::Vector3d& p_BQ) const {
    ContactQuery qa = m_a->findSignedDistance(p_BQ);
    ContactQuery qb = m_b->findSignedDistance(p_BQ);
    return qb.distance_m > qa.distance_m ? qb : qa;
}

double IntersectionContactSurface::getExactBand_m() const {
    return std::min(m_a->getExactBand_m(), m_b->getExactBand_m());
}

Eigen::Matrix3d IntersectionContactSurface::calcDistanceHessian(const Eigen::Vector3d& p_BQ,
                                                                const ContactQuery&) const {
    const ContactQuery qa = m_a->findSignedDistance(p_BQ);
    const ContactQuery qb = m_b->findSignedDistance(p_BQ);
    return qb.distance_m > qa.distance_m ? m_b->calcDistanceHessian(p_BQ, qb)
                                         : m_a->calcDistanceHessian(p_BQ, qa);
}

}  // namespace shellmuscle
