#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/ConvexProximity.h>

#include <ccd/ccd.h>

#include <cmath>

namespace shellmuscle {

namespace {

// What libccd's callbacks see of a posed hull: the hull, its pose and an optional sphere radius
// added to the support mapping (Minkowski sum with a ball).
struct PosedHull {
    const ConvexHull* hull;
    Eigen::Matrix3d R_GB;
    Eigen::Vector3d p_GB;
    double inflation_m;
};

void support(const void* object, const ccd_vec3_t* direction, ccd_vec3_t* out) {
    const auto& h = *static_cast<const PosedHull*>(object);
    const Eigen::Vector3d d_G(direction->v[0], direction->v[1], direction->v[2]);
    const Eigen::Vector3d d_B = h.R_GB.transpose() * d_G;
    Eigen::Vector3d s_G = h.R_GB * h.hull->findSupportPoint_B(d_B) + h.p_GB;
    if (h.inflation_m > 0) {
        const double norm = d_G.norm();
        if (norm > 0)
            s_G += (h.inflation_m / norm) * d_G;
    }
    for (int i = 0; i < 3; ++i)
        out->v[i] = s_G[i];
}

void centre(const void* object, ccd_vec3_t* out) {
    const auto& h = *static_cast<const PosedHull*>(object);
    const Eigen::Vector3d c_G = h.R_GB * h.hull->getInteriorPoint_B() + h.p_GB;
    for (int i = 0; i < 3; ++i)
        out->v[i] = c_G[i];
}

PosedHull pose(const ConvexHull& hull, const Eigen::Isometry3d& X_GB, double inflation_m = 0) {
    return {&hull, X_GB.linear(), X_GB.translation(), inflation_m};
}

ccd_t makeCcd(const ConvexProximityOptions& options) {
    ccd_t ccd;
    CCD_INIT(&ccd);
    ccd.support1 = support;
    ccd.support2 = support;
    ccd.center1 = centre;
    ccd.center2 = centre;
    ccd.max_iterations = options.maxIterations;
    // libccd's EPA stops when a new support point lies within sqrt(epa_tolerance) of the
    // nearest face (it compares squared distances), so pass the square to get tolerance_m.
    ccd.epa_tolerance = options.tolerance_m * options.tolerance_m;
    ccd.mpr_tolerance = options.tolerance_m;
    ccd.dist_tolerance = options.tolerance_m;
    return ccd;
}

Eigen::Vector3d findSupport_G(const PosedHull& h, const Eigen::Vector3d& d_G) {
    return h.R_GB * h.hull->findSupportPoint_B(h.R_GB.transpose() * d_G) + h.p_GB;
}

// libccd's contact position averages polytope vertices and can lie outside the overlap; use
// instead the midpoint of the two deepest points along the separation direction n: A's
// support along n and B's support along -n.
ConvexPenetration toPenetration(int status, double depth, const ccd_vec3_t& dir, const PosedHull& a,
                                const PosedHull& b) {
    ConvexPenetration result;
    if (status != 0)
        return result;
    result.intersecting = true;
    result.depth_m = depth;
    result.direction_G = Eigen::Vector3d(dir.v[0], dir.v[1], dir.v[2]);
    const double norm = result.direction_G.norm();
    if (norm > 0)
        result.direction_G /= norm;
    result.p_GContact =
        0.5 * (findSupport_G(a, result.direction_G) + findSupport_G(b, -result.direction_G));
    return result;
}

}  // namespace

ConvexProximity::ConvexProximity(const ConvexProximityOptions& options) : m_options(options) {
    if (!(options.tolerance_m > 0))
        throw Error("ConvexProximity: tolerance must be positive");
}

bool ConvexProximity::calcIntersects(const ConvexHull& a, const Eigen::Isometry3d& X_GA,
                                     const ConvexHull& b, const Eigen::Isometry3d& X_GB) const {
    const ccd_t ccd = makeCcd(m_options);
    const PosedHull pa = pose(a, X_GA), pb = pose(b, X_GB);
    return ccdGJKIntersect(&pa, &pb, &ccd) != 0;
}

ConvexPenetration ConvexProximity::calcPenetrationMpr(const ConvexHull& a,
                                                      const Eigen::Isometry3d& X_GA,
                                                      const ConvexHull& b,
                                                      const Eigen::Isometry3d& X_GB) const {
    const ccd_t ccd = makeCcd(m_options);
    const PosedHull pa = pose(a, X_GA), pb = pose(b, X_GB);
    ccd_real_t depth = 0;
    ccd_vec3_t dir, pos;
    const int status = ccdMPRPenetration(&pa, &pb, &ccd, &depth, &dir, &pos);
    return toPenetration(status, depth, dir, pa, pb);
}

ConvexPenetration ConvexProximity::calcPenetration(const ConvexHull& a,
                                                   const Eigen::Isometry3d& X_GA,
                                                   const ConvexHull& b,
                                                   const Eigen::Isometry3d& X_GB) const {
    const ccd_t ccd = makeCcd(m_options);
    const PosedHull pa = pose(a, X_GA), pb = pose(b, X_GB);
    ccd_real_t depth = 0;
    ccd_vec3_t dir, pos;
    const int status = ccdGJKPenetration(&pa, &pb, &ccd, &depth, &dir, &pos);
    if (status == -2)
        throw Error("ConvexProximity: libccd ran out of memory in EPA");
    return toPenetration(status, depth, dir, pa, pb);
}

double ConvexProximity::calcSignedDistance(const ConvexHull& a, const Eigen::Isometry3d& X_GA,
                                           const ConvexHull& b, const Eigen::Isometry3d& X_GB,
                                           Eigen::Vector3d* direction_G) const {
    const ConvexPenetration overlap = calcPenetration(a, X_GA, b, X_GB);
    if (overlap.intersecting) {
        if (direction_G)
            *direction_G = overlap.direction_G;
        return -overlap.depth_m;
    }
    // Disjoint: the distance between interior points bounds the separation from above, so A
    // grown by that radius (plus a margin) overlaps B by radius - separation.
    const Eigen::Vector3d cA = X_GA * a.getInteriorPoint_B(), cB = X_GB * b.getInteriorPoint_B();
    const double radius = (cB - cA).norm() * 1.01 + 10 * m_options.tolerance_m;
    const ccd_t ccd = makeCcd(m_options);
    const PosedHull pa = pose(a, X_GA, radius), pb = pose(b, X_GB);
    ccd_real_t depth = 0;
    ccd_vec3_t dir, pos;
    const int status = ccdGJKPenetration(&pa, &pb, &ccd, &depth, &dir, &pos);
    if (status != 0) {
        throw Error("ConvexProximity: EPA on the grown hull failed (status " +
                    std::to_string(status) + ")");
    }
    if (direction_G) {
        *direction_G = Eigen::Vector3d(dir.v[0], dir.v[1], dir.v[2]);
        if (direction_G->norm() > 0)
            direction_G->normalize();
    }
    return radius - depth;
}

}  // namespace shellmuscle
