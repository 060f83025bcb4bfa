#include <shellmuscle/Error.h>
#include <shellmuscle/MuscleCurves.h>

#include <cmath>

namespace shellmuscle {

ActiveForceLength::ActiveForceLength(ForceLengthShape shape, double gaussianWidth)
    : m_shape(shape), m_width(gaussianWidth) {
    if (!(gaussianWidth > 0))
        throw Error("ActiveForceLength: the Gaussian width must be positive");
}

CurveValue ActiveForceLength::evaluate(double l) const {
    if (m_shape == ForceLengthShape::ThelenGaussian) {
        const double f = std::exp(-(l - 1) * (l - 1) / m_width);
        return {f, -2 * (l - 1) / m_width * f};
    }
    if (l <= 0.4 || l >= 1.6)
        return {0, 0};
    if (l < 0.6)
        return {9 * (l - 0.4) * (l - 0.4), 18 * (l - 0.4)};
    if (l <= 1.4)
        return {1 - 4 * (1 - l) * (1 - l), 8 * (1 - l)};
    return {9 * (l - 1.6) * (l - 1.6), 18 * (l - 1.6)};
}

PassiveFiberForce::PassiveFiberForce(PassiveFiberShape shape) : m_shape(shape) {}

CurveValue PassiveFiberForce::evaluate(double l) const {
    if (l <= 1)
        return {0, 0};
    if (m_shape == PassiveFiberShape::ThelenExponential) {
        constexpr double k = 5.0, e0 = 0.6;
        const double scale = 1.0 / (std::exp(k) - 1.0);
        const double e = std::exp(k * (l - 1) / e0);
        return {(e - 1) * scale, k / e0 * e * scale};
    }
    constexpr double p1 = 0.05, p2 = 6.6, lambdaStar = 1.4;
    if (l < lambdaStar) {
        const double e = std::exp(p2 * (l - 1));
        return {p1 * (e - 1), p1 * p2 * e};
    }
    const double eStar = std::exp(p2 * (lambdaStar - 1));
    const double slope = p1 * p2 * eStar;
    return {p1 * (eStar - 1) + slope * (l - lambdaStar), slope};
}

ForceVelocity::ForceVelocity(double maxContractionVelocity, double curvature,
                             double eccentricPlateau)
    : m_vmax(maxContractionVelocity), m_k(curvature), m_fEcc(eccentricPlateau) {
    if (!(m_vmax > 0) || !(m_k > 0) || !(m_fEcc > 1))
        throw Error("ForceVelocity: need vmax > 0, curvature > 0 and eccentric plateau > 1");
}

CurveValue ForceVelocity::evaluate(double v) const {
    const double w = v / m_vmax;
    if (w <= -1)
        return {0, 0};
    if (w <= 0) {
        const double den = 1 - w / m_k;
        const double f = (1 + w) / den;
        const double dfdw = (den + (1 + w) / m_k) / (den * den);
        return {f, dfdw / m_vmax};
    }
    const double c = (m_fEcc - 1) * m_k / (1 + m_k);
    const double f = 1 + (m_fEcc - 1) * w / (w + c);
    const double dfdw = (m_fEcc - 1) * c / ((w + c) * (w + c));
    return {f, dfdw / m_vmax};
}

}  // namespace shellmuscle
