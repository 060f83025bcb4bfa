#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/EllipsoidContactSurface.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace shellmuscle {

namespace {

// Root of F(s) = sum_i (r_i z_i / (s + r_i))^2 - 1 (Eberly 2013) with r_i = (e_i / e_min)^2 >= 1,
// z_i = y_i / e_i, all y_i > 0; g = sum_i z_i^2 - 1 is < 0 inside, > 0 outside. F is convex and
// decreasing on the bracket, so Newton's method started left of the root climbs to it
// monotonically; bisection guards it. The root is needed to an absolute accuracy far below 1 (the
// closest point is r_i y_i / (s + r_i) with s + r_i >= 1 near it).
template <int N>
double findRoot(const std::array<double, N>& r, const std::array<double, N>& z, double g) {
    double lo = z[N - 1] - 1;  // F(lo) >= 0 (the last axis is the smallest, r = 1)
    double hi = 0;             // F(0) = g <= 0 unless the point is outside
    if (g >= 0) {
        double sum = 0;
        for (int i = 0; i < N; ++i)
            sum += (r[i] * z[i]) * (r[i] * z[i]);
        hi = std::sqrt(sum) - 1;  // F(hi) <= 0
    }
    double s = lo;
    for (int iteration = 0; iteration < 200; ++iteration) {
        double f = -1, df = 0;
        for (int i = 0; i < N; ++i) {
            const double ratio = r[i] * z[i] / (s + r[i]);
            f += ratio * ratio;
            df -= 2 * ratio * ratio / (s + r[i]);
        }
        if (f == 0)
            return s;
        if (f > 0)
            lo = s;
        else
            hi = s;
        double next = (df < 0 && std::isfinite(f)) ? s - f / df : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (std::abs(next - s) <= 1e-16 * std::max(1.0, std::abs(s)) || next == lo || next == hi)
            return next;
        s = next;
    }
    return s;
}

// Closest point x on the ellipse with semi-axes e0 >= e1 to y (y0, y1 >= 0).
void closestOnEllipse(double e0, double e1, double y0, double y1, double& x0, double& x1) {
    if (y1 > 0) {
        if (y0 > 0) {
            const std::array<double, 2> z = {y0 / e0, y1 / e1};
            const double g = z[0] * z[0] + z[1] * z[1] - 1;
            if (g != 0) {
                const std::array<double, 2> r = {(e0 / e1) * (e0 / e1), 1.0};
                const double s = findRoot<2>(r, z, g);
                x0 = r[0] * y0 / (s + r[0]);
                x1 = y1 / (s + 1);
            } else {
                x0 = y0;
                x1 = y1;
            }
        } else {
            x0 = 0;
            x1 = e1;
        }
    } else {
        const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
        if (numer0 < denom0) {
            const double xde0 = numer0 / denom0;
            x0 = e0 * xde0;
            x1 = e1 * std::sqrt(std::max(0.0, 1 - xde0 * xde0));
        } else {
            x0 = e0;
            x1 = 0;
        }
    }
}

// Closest point on the ellipsoid e0 >= e1 >= e2 to y in the first octant (Eberly 2013).
void closestOnEllipsoid(const std::array<double, 3>& e, const std::array<double, 3>& y,
                        std::array<double, 3>& x) {
    if (y[2] > 0) {
        if (y[1] > 0) {
            if (y[0] > 0) {
                const std::array<double, 3> z = {y[0] / e[0], y[1] / e[1], y[2] / e[2]};
                const double g = z[0] * z[0] + z[1] * z[1] + z[2] * z[2] - 1;
                if (g != 0) {
                    const std::array<double, 3> r = {(e[0] / e[2]) * (e[0] / e[2]),
                                                     (e[1] / e[2]) * (e[1] / e[2]), 1.0};
                    const double s = findRoot<3>(r, z, g);
                    for (int i = 0; i < 3; ++i)
                        x[i] = r[i] * y[i] / (s + r[i]);
                } else {
                    x = y;
                }
            } else {
                x[0] = 0;
                closestOnEllipse(e[1], e[2], y[1], y[2], x[1], x[2]);
            }
        } else {
            x[1] = 0;
            if (y[0] > 0) {
                closestOnEllipse(e[0], e[2], y[0], y[2], x[0], x[2]);
            } else {
                x[0] = 0;
                x[2] = e[2];
            }
        }
    } else {
        const double denom0 = e[0] * e[0] - e[2] * e[2];
        const double denom1 = e[1] * e[1] - e[2] * e[2];
        const double numer0 = e[0] * y[0], numer1 = e[1] * y[1];
        bool computed = false;
        if (numer0 < denom0 && numer1 < denom1) {
            const double xde0 = numer0 / denom0, xde1 = numer1 / denom1;
            const double discr = 1 - xde0 * xde0 - xde1 * xde1;
            if (discr > 0) {
                x[0] = e[0] * xde0;
                x[1] = e[1] * xde1;
                x[2] = e[2] * std::sqrt(discr);
                computed = true;
            }
        }
        if (!computed) {
            x[2] = 0;
            closestOnEllipse(e[0], e[1], y[0], y[1], x[0], x[1]);
        }
    }
}

// Beyond this many largest radii from the centre a query is answered by the support point (see
// findFar): it is the closest point to double precision there, while the root finding would
// overflow (it squares the coordinates).
constexpr double kFarRatio = 1e8;

}  // namespace

ContactQuery EllipsoidContactSurface::findFar(const Eigen::Vector3d& p_EQ, double largest) const {
    // The point of the surface farthest along u = Q / |Q|, r^2 u / |r u| (the one whose normal
    // is u), is the closest to within r^2 / (2 (|Q| - r)) (as for any convex body).
    const Eigen::Vector3d u = (p_EQ / largest).normalized();
    const Eigen::Vector3d p_EClosest =
        m_radii_m.cwiseProduct(m_radii_m).cwiseProduct(u) / m_radii_m.cwiseProduct(u).norm();
    const Eigen::Vector3d diff = p_EQ - p_EClosest;
    const double scale = diff.cwiseAbs().maxCoeff();
    ContactQuery query;
    query.distance_m = scale * (diff / scale).norm();
    query.n_B = m_X_BE.linear() * (diff / scale).normalized();
    query.p_BClosest = m_X_BE * p_EClosest;
    return query;
}

EllipsoidContactSurface::EllipsoidContactSurface(const Eigen::Vector3d& radii_m,
                                                 const Eigen::Isometry3d& X_BE)
    : m_radii_m(radii_m), m_X_BE(X_BE) {
    for (int i = 0; i < 3; ++i)
        if (!(radii_m[i] > 0) || !std::isfinite(radii_m[i]))
            throw Error("EllipsoidContactSurface: radius " + std::to_string(i) + " is " +
                        std::to_string(radii_m[i]) + " m, must be finite and > 0");
}

ContactQuery EllipsoidContactSurface::findSignedDistance(const Eigen::Vector3d& p_BQ) const {
    if (!p_BQ.allFinite()) {
        std::ostringstream msg;
        msg << "EllipsoidContactSurface: the query point (" << p_BQ[0] << ", " << p_BQ[1] << ", "
            << p_BQ[2] << ") m is not finite";
        throw Error(msg.str());
    }
    const Eigen::Vector3d p_EQ = m_X_BE.inverse() * p_BQ;
    const double largest = p_EQ.cwiseAbs().maxCoeff();
    if (largest > kFarRatio * m_radii_m.maxCoeff())
        return findFar(p_EQ, largest);
    // Sort the axes by decreasing radius and fold the point into the first octant.
    std::array<int, 3> order = {0, 1, 2};
    std::sort(order.begin(), order.end(),
              [this](int a, int b) { return m_radii_m[a] > m_radii_m[b]; });
    std::array<double, 3> e, y, x;
    for (int k = 0; k < 3; ++k) {
        e[k] = m_radii_m[order[k]];
        y[k] = std::abs(p_EQ[order[k]]);
    }
    closestOnEllipsoid(e, y, x);

    Eigen::Vector3d p_EClosest, n_E;
    for (int k = 0; k < 3; ++k) {
        const int i = order[k];
        p_EClosest[i] = std::copysign(x[k], p_EQ[i]);
        n_E[i] = p_EClosest[i] / (m_radii_m[i] * m_radii_m[i]);  // gradient of the implicit form
    }
    n_E.normalize();
    double level = 0;
    for (int i = 0; i < 3; ++i)
        level += (p_EQ[i] / m_radii_m[i]) * (p_EQ[i] / m_radii_m[i]);
    const double unsignedDistance = (p_EQ - p_EClosest).norm();

    ContactQuery query;
    query.distance_m = level < 1 ? -unsignedDistance : unsignedDistance;
    query.n_B = m_X_BE.linear() * n_E;
    query.p_BClosest = m_X_BE * p_EClosest;
    return query;
}

}  // namespace shellmuscle
