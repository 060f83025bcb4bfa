#include <shellmuscle/contact/ContactSurface.h>

namespace shellmuscle {

Eigen::Matrix3d ContactSurface::calcDistanceHessian(const Eigen::Vector3d& p_BQ,
                                                    const ContactQuery& /*query*/) const {
    const double h = getHessianStep_m();
    Eigen::Matrix3d H;
    for (int j = 0; j < 3; ++j) {
        Eigen::Vector3d plus = p_BQ, minus = p_BQ;
        plus[j] += h;
        minus[j] -= h;
        const ContactQuery a = findSignedDistance(plus), b = findSignedDistance(minus);
        H.col(j) = (a.gradientNorm * a.n_B - b.gradientNorm * b.n_B) / (2 * h);
    }
    return 0.5 * (H + H.transpose());
}

}  // namespace shellmuscle
