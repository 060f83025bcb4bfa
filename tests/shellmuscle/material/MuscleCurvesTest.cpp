#include <shellmuscle/Error.h>
#include <shellmuscle/material/MuscleCurves.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace shellmuscle;

namespace {

constexpr double kFdStep = 1e-6;
constexpr double kFdTolerance = 1e-6;

void expectDerivativeMatches(const std::function<CurveValue(double)>& curve, double x) {
    const double fd = (curve(x + kFdStep).value - curve(x - kFdStep).value) / (2 * kFdStep);
    EXPECT_NEAR(curve(x).derivative, fd, kFdTolerance * (1 + std::abs(fd))) << "at " << x;
}

}  // namespace

TEST(ActiveForceLengthTest, PeaksAtOptimalLength) {
    for (auto shape : {ForceLengthShape::ThelenGaussian, ForceLengthShape::Blemker2005}) {
        ActiveForceLength fl(shape);
        EXPECT_DOUBLE_EQ(fl.calcValue(1.0).value, 1.0);
        EXPECT_DOUBLE_EQ(fl.calcValue(1.0).derivative, 0.0);
        EXPECT_LT(fl.calcValue(0.8).value, 1.0);
        EXPECT_LT(fl.calcValue(1.2).value, 1.0);
    }
}

TEST(ActiveForceLengthTest, ThelenGaussianValues) {
    ActiveForceLength fl(ForceLengthShape::ThelenGaussian);
    EXPECT_NEAR(fl.calcValue(1.3).value, std::exp(-0.09 / 0.45), 1e-15);
    EXPECT_NEAR(fl.calcValue(0.5).value, std::exp(-0.25 / 0.45), 1e-15);
}

TEST(ActiveForceLengthTest, BlemkerPiecesAreContinuous) {
    ActiveForceLength fl(ForceLengthShape::Blemker2005);
    for (double knot : {0.4, 0.6, 1.4, 1.6})
        EXPECT_NEAR(fl.calcValue(knot - 1e-12).value, fl.calcValue(knot + 1e-12).value, 1e-10);
    // The published curve is smooth where it meets zero but has a slope kink (3.6 vs 3.2) at
    // 0.6 and 1.4: a solver using it must tolerate that.
    for (double knot : {0.4, 1.6})
        EXPECT_NEAR(fl.calcValue(knot - 1e-9).derivative, fl.calcValue(knot + 1e-9).derivative,
                    1e-6);
    EXPECT_NEAR(fl.calcValue(0.6 - 1e-9).derivative, 3.6, 1e-6);
    EXPECT_NEAR(fl.calcValue(0.6 + 1e-9).derivative, 3.2, 1e-6);
    EXPECT_DOUBLE_EQ(fl.calcValue(0.3).value, 0.0);
    EXPECT_DOUBLE_EQ(fl.calcValue(1.7).value, 0.0);
    EXPECT_NEAR(fl.calcValue(0.6).value, 0.36, 1e-14);
}

TEST(ActiveForceLengthTest, DerivativesMatchFiniteDifferences) {
    for (auto shape : {ForceLengthShape::ThelenGaussian, ForceLengthShape::Blemker2005}) {
        ActiveForceLength fl(shape);
        for (double l : {0.45, 0.55, 0.7, 0.95, 1.05, 1.3, 1.45, 1.55})
            expectDerivativeMatches([&](double x) { return fl.calcValue(x); }, l);
    }
}

TEST(PassiveFiberForceTest, ZeroWhenNotStretched) {
    for (auto shape : {PassiveFiberShape::ThelenExponential, PassiveFiberShape::Blemker2005}) {
        PassiveFiberForce fp(shape);
        EXPECT_EQ(fp.calcValue(0.9).value, 0.0);
        EXPECT_EQ(fp.calcValue(1.0).value, 0.0);
        EXPECT_GT(fp.calcValue(1.1).value, 0.0);
    }
}

TEST(PassiveFiberForceTest, ThelenReachesOneAtStrainE0) {
    PassiveFiberForce fp(PassiveFiberShape::ThelenExponential);
    EXPECT_NEAR(fp.calcValue(1.6).value, 1.0, 1e-14);
}

TEST(PassiveFiberForceTest, BlemkerLinearBeyondLambdaStarIsC1) {
    PassiveFiberForce fp(PassiveFiberShape::Blemker2005);
    EXPECT_NEAR(fp.calcValue(1.4 - 1e-12).value, fp.calcValue(1.4 + 1e-12).value, 1e-10);
    EXPECT_NEAR(fp.calcValue(1.4 - 1e-10).derivative, fp.calcValue(1.4 + 1e-10).derivative, 1e-6);
    EXPECT_DOUBLE_EQ(fp.calcValue(1.6).derivative, fp.calcValue(1.8).derivative);
    for (double l : {1.05, 1.2, 1.39, 1.5})
        expectDerivativeMatches([&](double x) { return fp.calcValue(x); }, l);
}

TEST(ForceVelocityTest, IsometricShorteningAndPlateau) {
    ForceVelocity fv(10.0, 0.25, 1.8);
    EXPECT_DOUBLE_EQ(fv.calcValue(0.0).value, 1.0);
    EXPECT_NEAR(fv.calcValue(-10.0).value, 0.0, 1e-15);
    EXPECT_EQ(fv.calcValue(-20.0).value, 0.0);
    EXPECT_LT(fv.calcValue(-2.0).value, 1.0);
    EXPECT_GT(fv.calcValue(2.0).value, 1.0);
    EXPECT_LT(fv.calcValue(1e4).value, 1.8);
    EXPECT_GT(fv.calcValue(1e4).value, 1.79);
}

TEST(ForceVelocityTest, ContinuouslyDifferentiableAtZero) {
    ForceVelocity fv;
    EXPECT_NEAR(fv.calcValue(-1e-9).derivative, fv.calcValue(1e-9).derivative, 1e-6);
    for (double v : {-8.0, -3.0, -0.5, 0.5, 3.0, 20.0})
        expectDerivativeMatches([&](double x) { return fv.calcValue(x); }, v);
}

TEST(ForceVelocityTest, RejectsBadParameters) {
    EXPECT_THROW(ForceVelocity(0.0), Error);
    EXPECT_THROW(ForceVelocity(10.0, -1.0), Error);
    EXPECT_THROW(ForceVelocity(10.0, 0.25, 0.9), Error);
}

TEST(MuscleCurveIntegralTest, IntegralsDifferentiateToTheCurves) {
    for (auto shape : {ForceLengthShape::ThelenGaussian, ForceLengthShape::Blemker2005}) {
        ActiveForceLength fl(shape);
        EXPECT_EQ(fl.calcIntegral(0.0), 0.0);
        for (double l : {0.3, 0.45, 0.55, 0.7, 0.95, 1.05, 1.3, 1.45, 1.55, 1.7}) {
            const double fd =
                (fl.calcIntegral(l + kFdStep) - fl.calcIntegral(l - kFdStep)) / (2 * kFdStep);
            EXPECT_NEAR(fd, fl.calcValue(l).value, kFdTolerance) << "at " << l;
        }
    }
    for (auto shape : {PassiveFiberShape::ThelenExponential, PassiveFiberShape::Blemker2005}) {
        PassiveFiberForce fp(shape);
        EXPECT_EQ(fp.calcIntegral(0.9), 0.0);
        for (double l : {1.05, 1.2, 1.39, 1.41, 1.6}) {
            const double fd =
                (fp.calcIntegral(l + kFdStep) - fp.calcIntegral(l - kFdStep)) / (2 * kFdStep);
            EXPECT_NEAR(fd, fp.calcValue(l).value, kFdTolerance * (1 + fd)) << "at " << l;
        }
    }
}

TEST(MuscleCurveIntegralTest, AreasUnderTheActiveCurves) {
    // Blemker 2005: 2 * 0.024 (rising and falling cubic pieces) + 0.8 - 8/3 * 0.064 on the plateau.
    ActiveForceLength blemker(ForceLengthShape::Blemker2005);
    EXPECT_NEAR(blemker.calcIntegral(2.0), 2 * 0.024 + 0.8 - 8.0 / 3.0 * 0.064, 1e-14);
    // The Gaussian over the whole line is sqrt(pi w); from 0 to 2 it misses two tails.
    ActiveForceLength gaussian(ForceLengthShape::ThelenGaussian);
    EXPECT_NEAR(gaussian.calcIntegral(2.0), std::sqrt(M_PI * 0.45) * std::erf(1 / std::sqrt(0.45)),
                1e-14);
}
