// OpenSim functions: exact reproduction of polynomials by the splines, the end conditions,
// extrapolation, derivatives against finite differences, and errors.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimFunction.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace shellmuscle {
namespace {

using Type = OpenSimFunction::Type;

OpenSimFunction sample(Type type, const std::vector<double>& x,
                       const std::function<double(double)>& f) {
    std::vector<double> y;
    for (double v : x)
        y.push_back(f(v));
    return OpenSimFunction::makeKnotted(type, x, y, "test");
}

// Central differences of the value and of the first derivative.
void expectDerivativesMatchFiniteDifferences(const OpenSimFunction& f, double x) {
    constexpr double h = 1e-6;
    const double d1 = (f.calcValue(x + h) - f.calcValue(x - h)) / (2 * h);
    const double d2 = (f.calcDerivative(x + h, 1) - f.calcDerivative(x - h, 1)) / (2 * h);
    EXPECT_NEAR(f.calcDerivative(x, 1), d1, 1e-6 * (1 + std::abs(d1)))
        << f.getTypeName() << " at " << x;
    EXPECT_NEAR(f.calcDerivative(x, 2), d2, 1e-5 * (1 + std::abs(d2)))
        << f.getTypeName() << " at " << x;
}

TEST(OpenSimFunction, SimmSplineReproducesCubicsParabolasAndLines) {
    const auto cubic = [](double x) { return 0.3 - 1.2 * x + 0.7 * x * x - 0.25 * x * x * x; };
    // Uneven knots: the FMM end conditions make the spline exact for any cubic.
    const OpenSimFunction s = sample(Type::SimmSpline, {-2.0, -1.3, -0.2, 0.4, 1.5, 2.2}, cubic);
    for (double x = -2.0; x <= 2.2; x += 0.037) {
        EXPECT_NEAR(s.calcValue(x), cubic(x), 1e-12) << x;
        EXPECT_NEAR(s.calcDerivative(x, 1), -1.2 + 1.4 * x - 0.75 * x * x, 1e-11) << x;
        EXPECT_NEAR(s.calcDerivative(x, 2), 1.4 - 1.5 * x, 1e-10) << x;
    }
    const auto parabola = [](double x) { return 1 + 2 * x - 3 * x * x; };
    const OpenSimFunction p = sample(Type::SimmSpline, {-1.0, 0.5, 2.0}, parabola);
    for (double x = -1.0; x <= 2.0; x += 0.1)
        EXPECT_NEAR(p.calcValue(x), parabola(x), 1e-12) << x;
    const OpenSimFunction l =
        sample(Type::SimmSpline, {0.0, 3.14159}, [](double x) { return -0.12 - 0.004 * x; });
    EXPECT_NEAR(l.calcValue(1.0), -0.124, 1e-15);
    EXPECT_NEAR(l.calcDerivative(1.0, 1), -0.004, 1e-15);
    EXPECT_EQ(l.calcDerivative(1.0, 2), 0.0);
}

TEST(OpenSimFunction, SplinesExtrapolateLinearlyWithTheirEndSlopes) {
    const auto cubic = [](double x) { return x * x * x; };
    const OpenSimFunction s = sample(Type::SimmSpline, {-1.0, -0.3, 0.2, 1.0}, cubic);
    // End slopes of the cubic: 3 at both ends.
    EXPECT_NEAR(s.calcValue(1.5), 1.0 + 0.5 * 3.0, 1e-12);
    EXPECT_NEAR(s.calcValue(-2.0), -1.0 - 1.0 * 3.0, 1e-12);
    EXPECT_NEAR(s.calcDerivative(3.0, 1), 3.0, 1e-12);
    EXPECT_EQ(s.calcDerivative(3.0, 2), 0.0);
    const OpenSimFunction pl =
        OpenSimFunction::makeKnotted(Type::PiecewiseLinear, {0, 1, 3}, {0, 2, 1});
    EXPECT_DOUBLE_EQ(pl.calcValue(0.5), 1.0);
    EXPECT_DOUBLE_EQ(pl.calcValue(2.0), 1.5);
    EXPECT_DOUBLE_EQ(pl.calcValue(-1.0), -2.0);
    EXPECT_DOUBLE_EQ(pl.calcValue(5.0), 0.0);
}

TEST(OpenSimFunction, NaturalSplineHasZeroEndCurvatureAndInterpolates) {
    const std::vector<double> x = {0, 0.5, 1.2, 2.0, 3.1};
    const std::vector<double> y = {1, -0.5, 0.3, 2.0, 1.1};
    const OpenSimFunction n = OpenSimFunction::makeKnotted(Type::NaturalCubicSpline, x, y);
    for (std::size_t i = 0; i < x.size(); ++i)
        EXPECT_NEAR(n.calcValue(x[i]), y[i], 1e-14);
    EXPECT_NEAR(n.calcDerivative(0.0, 2), 0.0, 1e-12);
    EXPECT_NEAR(n.calcDerivative(3.1, 2), 0.0, 1e-12);
    // C2 at an interior knot.
    EXPECT_NEAR(n.calcDerivative(1.2 - 1e-9, 2), n.calcDerivative(1.2 + 1e-9, 2), 1e-6);
    EXPECT_NEAR(n.calcDerivative(1.2 - 1e-9, 1), n.calcDerivative(1.2 + 1e-9, 1), 1e-7);
}

TEST(OpenSimFunction, PiecewiseConstantTakesTheLeftKnotValue) {
    const OpenSimFunction c =
        OpenSimFunction::makeKnotted(Type::PiecewiseConstant, {0, 1, 2}, {5, 6, 7});
    EXPECT_EQ(c.calcValue(-1), 5);
    EXPECT_EQ(c.calcValue(0.5), 5);
    EXPECT_EQ(c.calcValue(1.5), 6);
    EXPECT_EQ(c.calcValue(2.0), 7);
    EXPECT_EQ(c.calcValue(9.0), 7);
    EXPECT_EQ(c.calcDerivative(0.5, 1), 0);
}

TEST(OpenSimFunction, ClosedFormFunctionsAndTheirDerivatives) {
    const OpenSimFunction constant = OpenSimFunction::makeConstant(0.25);
    EXPECT_EQ(constant.calcValue(7.0), 0.25);
    EXPECT_TRUE(constant.isConstant());
    const OpenSimFunction linear = OpenSimFunction::makeLinear(2.0, -1.0);
    EXPECT_EQ(linear.calcValue(3.0), 5.0);
    EXPECT_FALSE(linear.isConstant());
    const OpenSimFunction poly =
        OpenSimFunction::makePolynomial({2.0, 0.0, -3.0, 1.0});  // 2x^3 - 3x + 1
    EXPECT_DOUBLE_EQ(poly.calcValue(2.0), 11.0);
    EXPECT_DOUBLE_EQ(poly.calcDerivative(2.0, 1), 21.0);
    EXPECT_DOUBLE_EQ(poly.calcDerivative(2.0, 2), 24.0);
    const OpenSimFunction multiplied = OpenSimFunction::makeMultiplier(1.5, poly);
    EXPECT_DOUBLE_EQ(multiplied.calcValue(2.0), 16.5);
    const OpenSimFunction sine = OpenSimFunction::makeSine(2.0, 3.0, 0.5, 1.0);
    EXPECT_DOUBLE_EQ(sine.calcValue(0.2), 2.0 * std::sin(0.6 + 0.5) + 1.0);
    const OpenSimFunction spline =
        sample(Type::SimmSpline, {0, 0.7, 1.1, 2.5, 3.0}, [](double x) { return std::sin(x); });
    for (const auto* f : {&linear, &poly, &multiplied, &sine, &spline})
        for (double x : {0.13, 0.9, 1.7, 2.8})
            expectDerivativesMatchFiniteDifferences(*f, x);
}

TEST(OpenSimFunction, ErrorsNameTheProblem) {
    EXPECT_THROW(OpenSimFunction::makeKnotted(Type::SimmSpline, {0, 1}, {0}), Error);
    EXPECT_THROW(OpenSimFunction::makeKnotted(Type::SimmSpline, {0}, {0}), Error);
    try {
        OpenSimFunction::makeKnotted(Type::SimmSpline, {0, 1, 1}, {0, 1, 2}, "m.osim:12");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("m.osim:12"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("increase strictly"), std::string::npos);
    }
    const OpenSimFunction gcv = OpenSimFunction::makeUnsupported("GCVSpline", "m.osim:40");
    EXPECT_FALSE(gcv.isSupported());
    EXPECT_FALSE(OpenSimFunction::makeMultiplier(2.0, gcv).isSupported());
    try {
        gcv.calcValue(0.0);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("m.osim:40"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("GCVSpline"), std::string::npos);
    }
    EXPECT_THROW(OpenSimFunction::makeLinear(1, 0).calcDerivative(0.0, 3), Error);
}

}  // namespace
}  // namespace shellmuscle
