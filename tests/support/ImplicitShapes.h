#pragma once
/// @file
/// Signed-distance-like primitives and smooth Boolean operators used to describe the generated
/// bones as implicit solids (negative inside, zero on the surface, about the Euclidean distance
/// near the surface, in metres). Private to the bodies library.
///
/// The smooth minimum is the polynomial one (C1), so that unions of primitives have continuous
/// gradients: the mesher projects vertices onto the zero level set along the gradient.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace shellmuscle {
namespace implicit {

/// Smooth minimum with blend width k (m); k <= 0 gives the plain minimum.
inline double smoothMin(double a, double b, double k) {
    if (k <= 0)
        return std::min(a, b);
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - 0.25 * h * h * k;
}

/// Smooth maximum (smooth intersection) with blend width k (m).
inline double smoothMax(double a, double b, double k) {
    return -smoothMin(-a, -b, k);
}

/// Hermite smoothstep from 0 at e0 to 1 at e1.
inline double smoothStep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

inline double sphere(const Eigen::Vector3d& p, const Eigen::Vector3d& centre, double radius) {
    return (p - centre).norm() - radius;
}

/// Parameter in [0,1] of the point of segment a-b closest to p.
inline double segmentParameter(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b) {
    const Eigen::Vector3d ab = b - a;
    const double len2 = ab.squaredNorm();
    return len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
}

/// Capsule around segment a-b with a radius varying linearly from ra to rb. Exact for ra == rb;
/// for moderate tapers it is a good distance estimate near the surface.
inline double taperedCapsule(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, double ra, double rb) {
    const double t = segmentParameter(p, a, b);
    return (p - (a + t * (b - a))).norm() - (ra + t * (rb - ra));
}

inline double capsule(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      double radius) {
    return taperedCapsule(p, a, b, radius, radius);
}

/// Ellipsoid centred at the origin of the frame its point q is given in, with semi-axes r (m)
/// along that frame's axes. Distance estimate k0 (k0 - 1) / k1 (first order exact at the
/// surface).
inline double ellipsoid(const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
    const double k0 = q.cwiseQuotient(r).norm();
    const double k1 = q.cwiseQuotient(r.cwiseProduct(r)).norm();
    if (k1 < 1e-12)
        return -r.minCoeff();
    return k0 * (k0 - 1.0) / k1;
}

/// Axis-aligned ellipsoid centred at c.
inline double ellipsoid(const Eigen::Vector3d& p, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& r) {
    return ellipsoid(Eigen::Vector3d(p - c), r);
}

/// Box centred at the origin of the frame q is given in, half extents b along its axes, edges
/// rounded with radius rounding (the surface lies at b + rounding).
inline double roundedBox(const Eigen::Vector3d& q, const Eigen::Vector3d& b, double rounding) {
    const Eigen::Vector3d d = q.cwiseAbs() - b;
    return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0) - rounding;
}

/// Signed distance (m) in a plane to a simple closed polygon with n vertices given as columns
/// (2 x n, counter-clockwise or clockwise); negative inside.
template <class Matrix2X>
double polygon2d(const Eigen::Vector2d& p, const Matrix2X& v) {
    const int n = static_cast<int>(v.cols());
    double d2 = (p - v.col(0)).squaredNorm();
    bool inside = false;
    for (int i = 0, j = n - 1; i < n; j = i, ++i) {
        const Eigen::Vector2d e = v.col(j) - v.col(i);
        const Eigen::Vector2d w = p - v.col(i);
        const double t = std::clamp(w.dot(e) / e.squaredNorm(), 0.0, 1.0);
        d2 = std::min(d2, (w - t * e).squaredNorm());
        // crossing test of the horizontal ray from p
        const bool c1 = p.y() >= v(1, i), c2 = p.y() < v(1, j);
        const bool c3 = e.x() * w.y() > e.y() * w.x();
        if ((c1 && c2 && c3) || (!c1 && !c2 && !c3))
            inside = !inside;
    }
    return (inside ? -1.0 : 1.0) * std::sqrt(d2);
}

}  // namespace implicit
}  // namespace shellmuscle
