#pragma once
/// @file
/// A function of one variable as OpenSim stores it in a model file (joint transform axes,
/// moving path points, coordinate couplers).

#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// One OpenSim function of one variable. Supported types and their evaluation:
/// - `Constant` (value), `LinearFunction` (slope x + intercept), `PolynomialFunction`
///   (coefficients from the highest order down), `MultiplierFunction` (scale times an inner
///   function), `Sine` (amplitude sin(omega x + phase) + offset);
/// - `PiecewiseLinearFunction` and `PiecewiseConstantFunction` (knots x, y);
/// - `SimmSpline`: the cubic spline of Forsythe, Malcolm & Moler (Computer Methods for
///   Mathematical Computations, 1977) that SIMM and OpenSim use: 2 knots give a line, 3 a
///   parabola, 4 or more a cubic spline whose end third derivatives match those of the cubics
///   through the first and last four knots (so any cubic is reproduced exactly);
/// - `NaturalCubicSpline`: zero second derivative at both ends.
/// Outside the knots every spline and piecewise function extrapolates linearly with its end
/// slope, as OpenSim does. Other types (GCVSpline, MultivariatePolynomialFunction, ...) are kept
/// with their type name and throw when evaluated.
class OpenSimFunction {
public:
    enum class Type {
        Constant,
        Linear,
        Polynomial,
        Multiplier,
        Sine,
        PiecewiseLinear,
        PiecewiseConstant,
        SimmSpline,
        NaturalCubicSpline,
        Unsupported
    };

    /// The zero function (a Constant of value 0).
    OpenSimFunction() = default;

    static OpenSimFunction makeConstant(double value);
    static OpenSimFunction makeLinear(double slope, double intercept);
    /// @param coefficients from the highest power down to the constant term
    static OpenSimFunction makePolynomial(std::vector<double> coefficients);
    static OpenSimFunction makeMultiplier(double scale, OpenSimFunction inner);
    static OpenSimFunction makeSine(double amplitude, double omega, double phase, double offset);
    /// @throws shellmuscle::Error if x and y differ in length, have fewer than 2 knots (1 for
    ///         PiecewiseConstant) or x is not strictly increasing; `where` names the source
    static OpenSimFunction makeKnotted(Type type, std::vector<double> x, std::vector<double> y,
                                       const std::string& where = "");
    /// A placeholder for a function type this class cannot evaluate.
    static OpenSimFunction makeUnsupported(std::string typeName, std::string where);

    Type getType() const { return m_type; }
    /// The OpenSim element name of the type, e.g. "SimmSpline".
    std::string getTypeName() const;
    bool isSupported() const;
    /// True if the value does not depend on the argument.
    bool isConstant() const;

    /// f(x). @throws shellmuscle::Error for an unsupported type (naming it and where it was).
    double calcValue(double x) const;
    /// d^order f / dx^order for order 1 or 2. @throws shellmuscle::Error as calcValue().
    double calcDerivative(double x, int order) const;

    const std::vector<double>& getX() const { return m_x; }
    const std::vector<double>& getY() const { return m_y; }
    const std::vector<double>& getCoefficients() const { return m_coefficients; }
    double getScale() const { return m_scale; }
    /// The inner function of a Multiplier (null otherwise).
    const OpenSimFunction* getInner() const { return m_inner.get(); }

private:
    void calcSplineCoefficients();
    std::size_t findInterval(double x) const;

    Type m_type = Type::Constant;
    std::vector<double> m_coefficients{0.0};
    std::vector<double> m_x, m_y;
    // Cubic pieces y_k + b_k dx + c_k dx^2 + d_k dx^3 on [x_k, x_k+1], dx = x - x_k.
    std::vector<double> m_b, m_c, m_d;
    double m_scale = 1.0;
    std::shared_ptr<const OpenSimFunction> m_inner;
    std::string m_unsupportedType, m_where;
};

}  // namespace shellmuscle
