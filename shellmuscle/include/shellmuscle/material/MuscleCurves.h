#pragma once
/// @file
/// Dimensionless muscle fibre curves: active force–length, passive fibre force–stretch and
/// force–velocity, each with its derivative (for consistent tangents). Stretches are normalised
/// by the optimal fibre stretch (1 = optimal length).

namespace shellmuscle {

/// A curve value and its derivative with respect to the argument.
struct CurveValue {
    double value = 0;
    double derivative = 0;
};

enum class ForceLengthShape {
    /// exp(-(l - 1)^2 / width), width = 0.45 (Thelen 2003, J Biomech Eng 125:70).
    ThelenGaussian,
    /// Piecewise quadratic of Blemker et al. 2005 (Ann Biomed Eng 33:661): 9(l - 0.4)^2 on
    /// [0.4, 0.6], 1 - 4(1 - l)^2 on [0.6, 1.4], 9(l - 1.6)^2 on [1.4, 1.6], 0 outside.
    Blemker2005,
};

/// Active force–length relation f_L(l) in [0, 1], peak 1 at l = 1.
class ActiveForceLength {
public:
    explicit ActiveForceLength(ForceLengthShape shape = ForceLengthShape::ThelenGaussian,
                               double gaussianWidth = 0.45);
    CurveValue calcValue(double normalizedStretch) const;
    /// Antiderivative int_0^l f_L(s) ds (dimensionless), the active fibre energy for a fixed
    /// activation: closed form (erf for the Gaussian, cubic pieces for Blemker 2005).
    double calcIntegral(double normalizedStretch) const;
    ForceLengthShape getShape() const { return m_shape; }
    double getGaussianWidth() const { return m_width; }

private:
    ForceLengthShape m_shape;
    double m_width;
};

enum class PassiveFiberShape {
    /// (exp(k (l - 1) / e0) - 1) / (exp(k) - 1) for l > 1, k = 5, e0 = 0.6 (Thelen 2003).
    ThelenExponential,
    /// P1 (exp(P2 (l - 1)) - 1) for 1 < l < lambdaStar, continued linearly (C1) beyond;
    /// P1 = 0.05, P2 = 6.6, lambdaStar = 1.4 (Blemker et al. 2005).
    Blemker2005,
};

/// Passive fibre force–stretch relation, normalised by the maximum isometric stress; zero when
/// the fibre is not stretched beyond its optimal length.
class PassiveFiberForce {
public:
    explicit PassiveFiberForce(PassiveFiberShape shape = PassiveFiberShape::Blemker2005);
    CurveValue calcValue(double normalizedStretch) const;
    /// Antiderivative int_0^l f_P(s) ds (dimensionless; zero for l <= 1), the passive fibre
    /// energy: closed form.
    double calcIntegral(double normalizedStretch) const;
    PassiveFiberShape getShape() const { return m_shape; }

private:
    PassiveFiberShape m_shape;
};

/// Hill-type force–velocity relation f_V(v) with v the fibre stretch rate in optimal lengths per
/// second (> 0 lengthening). Shortening: (1 + v/vmax) / (1 - v/(k vmax)), zero at v = -vmax;
/// lengthening: 1 + (fEcc - 1) w / (w + c) with w = v/vmax and c = (fEcc - 1) k / (1 + k), which
/// makes the curve C1 at v = 0 and levels off at the eccentric plateau fEcc.
class ForceVelocity {
public:
    /// @param maxContractionVelocity  vmax in optimal lengths per second (default 10)
    /// @param curvature               Hill's k = a/F0 (default 0.25)
    /// @param eccentricPlateau        fEcc, force ratio for fast lengthening (default 1.8)
    explicit ForceVelocity(double maxContractionVelocity = 10.0, double curvature = 0.25,
                           double eccentricPlateau = 1.8);
    CurveValue calcValue(double stretchRate_perSecond) const;
    double getMaxContractionVelocity() const { return m_vmax; }

private:
    double m_vmax, m_k, m_fEcc;
};

}  // namespace shellmuscle
