#pragma once
// Attachment curves on a sphere centred at the origin, as the generator tests lay them out.

#include <Eigen/Core>

#include <cmath>

namespace shellmuscle::testsupport {

/// `count` points of the arc at longitude alpha (rad) around z on the sphere of radius
/// `radius_m`, latitudes evenly in [-beta, beta] (rad).
inline Eigen::Matrix3Xd makeSphereArc(double radius_m, double alpha, double beta, int count) {
    Eigen::Matrix3Xd p(3, count);
    for (int k = 0; k < count; ++k) {
        const double b = -beta + 2 * beta * k / (count - 1);
        p.col(k) = radius_m * Eigen::Vector3d(std::cos(alpha) * std::cos(b),
                                              std::sin(alpha) * std::cos(b), std::sin(b));
    }
    return p;
}

}  // namespace shellmuscle::testsupport
