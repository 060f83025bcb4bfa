#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/EllipsoidContactSurface.h>
#include <shellmuscle/bodies/mesh/EllipsoidFit.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

EllipsoidFit EllipsoidFit::calcAxisAligned(const Eigen::Matrix3Xd& points_m,
                                           const std::string& what) {
    const Eigen::Index n = points_m.cols();
    if (n < 6)
        throw Error("EllipsoidFit: " + what + ": " + std::to_string(n) +
                    " points, at least 6 needed");
    if (!points_m.allFinite())
        throw Error("EllipsoidFit: " + what + ": non-finite point");
    // centre and scale the cloud first so that the normal equations are well conditioned
    const Eigen::Vector3d mean = points_m.rowwise().mean();
    const double scale = std::max((points_m.colwise() - mean).cwiseAbs().maxCoeff(), 1e-12);
    Eigen::MatrixXd A(n, 6);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Vector3d p = (points_m.col(i) - mean) / scale;
        A.row(i) << p.x() * p.x(), p.y() * p.y(), p.z() * p.z(), p.x(), p.y(), p.z();
    }
    const Eigen::VectorXd k = A.colPivHouseholderQr().solve(Eigen::VectorXd::Ones(n));
    if (!(k[0] > 0 && k[1] > 0 && k[2] > 0))
        throw Error("EllipsoidFit: " + what + ": the best axis-aligned quadric is not an " +
                    "ellipsoid (quadratic coefficients " + std::to_string(k[0]) + ", " +
                    std::to_string(k[1]) + ", " + std::to_string(k[2]) + ")");
    // A (x - c)^2 + ... = 1 + A c_x^2 + B c_y^2 + C c_z^2 with c = -D / (2 A), ...
    const Eigen::Vector3d quad = k.head<3>(), lin = k.tail<3>();
    const Eigen::Vector3d c = -lin.cwiseQuotient(2 * quad);
    const double rhs = 1 + quad.dot(c.cwiseProduct(c));
    EllipsoidFit fit;
    fit.centre_m = mean + scale * c;
    fit.radii_m = scale * (rhs * quad.cwiseInverse()).cwiseSqrt();
    fit.numPoints = static_cast<int>(n);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = fit.centre_m;
    const EllipsoidContactSurface surface(fit.radii_m, X);
    double sum = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const double d = surface.findSignedDistance(points_m.col(i)).distance_m;
        sum += d * d;
        fit.maxDistance_m = std::max(fit.maxDistance_m, std::abs(d));
    }
    fit.rmsDistance_m = std::sqrt(sum / static_cast<double>(n));
    return fit;
}

double EllipsoidFit::calcEllipsoidalRadius(const Eigen::Vector3d& p_m) const {
    return (p_m - centre_m).cwiseQuotient(radii_m).norm();
}

EllipsoidFit EllipsoidFit::calcScaled(double factor) const {
    if (!(factor > 0) || !std::isfinite(factor))
        throw Error("EllipsoidFit::calcScaled: factor " + std::to_string(factor) +
                    " must be positive and finite");
    EllipsoidFit scaled = *this;
    scaled.radii_m *= factor;
    return scaled;
}

}  // namespace shellmuscle
