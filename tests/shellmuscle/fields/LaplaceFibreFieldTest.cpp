#include <shellmuscle/Error.h>
#include <shellmuscle/fields/LaplaceFibreField.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace shellmuscle;

namespace {

constexpr double kTolerance = 1e-10;

double angleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180 / M_PI;
}

// A rectangle whose interior control points are moved in the plane: same shape, skewed
// parametrisation.
BSplineSurface makeDistortedRectangle() {
    BSplineSurface s = makeRectangle(0.12, 0.03, 2, 2).refine(6, 3);
    Eigen::Matrix3Xd P = s.getControlPoints();
    for (int j = 1; j + 1 < s.getNumV(); ++j)
        for (int i = 1; i + 1 < s.getNumU(); ++i)
            P.col(s.index(i, j)) +=
                Eigen::Vector3d(0.006 * std::sin(1.7 * i + j), 0.003 * std::cos(2.3 * j + i), 0);
    s.setControlPoints(P);
    return s;
}

}  // namespace

TEST(LaplaceFibreFieldTest, LinearPotentialOnADistortedRectangle) {
    // The exact potential 2x/L - 1 lies in the isoparametric space, so it is reproduced however
    // the parametrisation is skewed, while the parametric direction is not along the axis.
    const BSplineSurface s = makeDistortedRectangle();
    const LaplaceFibreField field(s, ShellEdge::UMin, ShellEdge::UMax);
    double maxParametricAngle = 0;
    for (double u : {0.05, 0.3, 0.55, 0.9}) {
        for (double v : {0.1, 0.5, 0.8}) {
            const Eigen::Vector3d x = s.calcPoint(u, v);
            EXPECT_NEAR(field.calcPotential(u, v), 2 * x[0] / 0.12 - 1, kTolerance);
            const Eigen::Vector3d f = field.calcDirection_G(u, v);
            EXPECT_NEAR(f.norm(), 1.0, kTolerance);
            EXPECT_NEAR(f[0], 1.0, kTolerance);  // points from origin to insertion
            maxParametricAngle =
                std::max(maxParametricAngle,
                         angleDegrees(s.calcDerivatives(u, v).xu, Eigen::Vector3d::UnitX()));
        }
    }
    EXPECT_GT(maxParametricAngle, 5.0);  // the test would be trivial otherwise
}

TEST(LaplaceFibreFieldTest, SphereBandConvergesToTheLogTanProfile) {
    // On a sphere between two parallels the harmonic function depends on the polar angle only:
    // phi = -1 + 2 (g(theta) - g(theta0)) / (g(theta1) - g(theta0)), g = ln tan(theta / 2).
    const double theta0 = 20 * M_PI / 180, theta1 = 110 * M_PI / 180;
    auto g = [](double theta) { return std::log(std::tan(0.5 * theta)); };
    double previousError = 1e300;
    for (int elements : {2, 4, 8, 16}) {
        const BSplineSurface band =
            makeSpherePatch(0.05, theta0, theta1, 0.0, 40 * M_PI / 180).refine(elements, 1);
        const LaplaceFibreField field(band, ShellEdge::UMin, ShellEdge::UMax);
        double error = 0;
        for (int i = 1; i < 20; ++i) {
            const double u = i / 20.0;
            const Eigen::Vector3d x = band.calcPoint(u, 0.4);
            const double theta = std::acos(x[2] / x.norm());
            const double exact = -1 + 2 * (g(theta) - g(theta0)) / (g(theta1) - g(theta0));
            error = std::max(error, std::abs(field.calcPotential(u, 0.4) - exact));
            // tangent, and along the meridian x_u
            const SurfaceDerivatives d = band.calcDerivatives(u, 0.4);
            const Eigen::Vector3d f = field.calcDirection_G(u, 0.4);
            EXPECT_NEAR(f.dot(d.xu.cross(d.xv).normalized()), 0.0, kTolerance);
            EXPECT_LT(angleDegrees(f, d.xu), 1e-6);
        }
        EXPECT_LT(error, 0.5 * previousError) << elements << " elements";
        previousError = error;
    }
    // third order in the element size
    EXPECT_LT(previousError, 5e-4);
}

TEST(LaplaceFibreFieldTest, AdjacentEdgesGiveAFanAndTheCornerIsZero) {
    const BSplineSurface s = makeRectangle(0.05, 0.05, 2, 2).refine(4, 4);
    const LaplaceFibreField field(s, ShellEdge::UMin, ShellEdge::VMin);
    EXPECT_NEAR(field.getCoefficients()[s.index(0, 0)], 0.0, kTolerance);
    EXPECT_NEAR(field.getCoefficients()[s.index(0, 3)], -1.0, kTolerance);
    EXPECT_NEAR(field.getCoefficients()[s.index(3, 0)], 1.0, kTolerance);
    // symmetric about the diagonal: at (u, v) = (0.7, 0.7) the gradient points along (1, -1)
    const Eigen::Vector3d f = field.calcDirection_G(0.7, 0.7);
    EXPECT_LT(angleDegrees(f, Eigen::Vector3d(1, -1, 0)), 1e-6);
}

TEST(LaplaceFibreFieldTest, RejectsBadSetups) {
    const BSplineSurface s = makeRectangle(0.05, 0.02, 2, 2).refine(2, 2);
    EXPECT_THROW(LaplaceFibreField(s, ShellEdge::UMin, ShellEdge::UMin), Error);
    // unclamped knot vector across the origin edge
    const BSplineSurface unclamped(KnotVector::uniform(2, 5), KnotVector::openUniform(2, 1),
                                   Eigen::Matrix3Xd::Random(3, 15));
    try {
        LaplaceFibreField(unclamped, ShellEdge::UMin, ShellEdge::UMax);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not open"), std::string::npos) << e.what();
    }
}
