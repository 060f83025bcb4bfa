#include <shellmuscle/Error.h>
#include <shellmuscle/material/MuscleCurves.h>

#include <cmath>

namespace shellmuscle {

ActiveForceLength::ActiveForceLength(ForceLengthShape shape, double gaussianWidth)
    : m_shape(shape), m_width(gaussianWidth) {
    if (!(gaussianWidth > 0))
        throw Error("ActiveForceLength: the Gaussian width must be positive");
}

CurveValue ActiveForceLength::calcValue(double l) const {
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

double ActiveForceLength::calcIntegral(double l) const {
    if (m_shape == ForceLengthShape::ThelenGaussian) {
        // int exp(-(s-1)^2/w) ds = sqrt(pi w)/2 erf((s-1)/sqrt(w)), taken from s = 0.
        const double root = std::sqrt(m_width);
        return 0.5 * std::sqrt(M_PI) * root * (std::erf((l - 1) / root) + std::erf(1 / root));
    }
    // Cubic antiderivatives of the quadratic pieces, each continued from the end of the last.
    auto rise = [](double x) { return 3 * (x - 0.4) * (x - 0.4) * (x - 0.4); };
    auto plateau = [](double x) {
        return (x - 0.6) - 4.0 / 3.0 * ((x - 1) * (x - 1) * (x - 1) + 0.4 * 0.4 * 0.4);
    };
    auto fall = [](double x) { return 3 * ((x - 1.6) * (x - 1.6) * (x - 1.6) + 0.2 * 0.2 * 0.2); };
    if (l <= 0.4)
        return 0;
    if (l < 0.6)
        return rise(l);
    const double at06 = rise(0.6);
    if (l <= 1.4)
        return at06 + plateau(l);
    const double at14 = at06 + plateau(1.4);
    if (l < 1.6)
        return at14 + fall(l);
    return at14 + fall(1.6);
}

PassiveFiberForce::PassiveFiberForce(PassiveFiberShape shape) : m_shape(shape) {}

CurveValue PassiveFiberForce::calcValue(double l) const {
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

double PassiveFiberForce::calcIntegral(double l) const {
    if (l <= 1)
        return 0;
    if (m_shape == PassiveFiberShape::ThelenExponential) {
        constexpr double k = 5.0, e0 = 0.6;
        const double e = std::exp(k * (l - 1) / e0);
        return (e0 / k * (e - 1) - (l - 1)) / (std::exp(k) - 1.0);
    }
    constexpr double p1 = 0.05, p2 = 6.6, lambdaStar = 1.4;
    auto exponential = [&](double x) { return p1 * ((std::exp(p2 * (x - 1)) - 1) / p2 - (x - 1)); };
    if (l < lambdaStar)
        return exponential(l);
    const double eStar = std::exp(p2 * (lambdaStar - 1));
    const double slope = p1 * p2 * eStar;
    const double d = l - lambdaStar;
    return exponential(lambdaStar) + p1 * (eStar - 1) * d + 0.5 * slope * d * d;
}

ForceVelocity::ForceVelocity(double maxContractionVelocity, double curvature,
                             double eccentricPlateau)
    : m_vmax(maxContractionVelocity), m_k(curvature), m_fEcc(eccentricPlateau) {
    if (!(m_vmax > 0) || !(m_k > 0) || !(m_fEcc > 1))
        throw Error("ForceVelocity: need vmax > 0, curvature > 0 and eccentric plateau > 1");
}

CurveValue ForceVelocity::calcValue(double v) const {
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
