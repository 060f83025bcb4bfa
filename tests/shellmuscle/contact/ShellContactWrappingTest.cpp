// Shell-bone contact in equilibrium: a belt over a pulley and a strip over a sphere (the
// scenarios of shellmuscle-verify's "wrapping" suite, on coarser sweeps).

#include "support/WrappingScenarios.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/contact/CylinderContactSurface.h>
#include <shellmuscle/contact/SphereContactSurface.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace shellmuscle {
namespace {

using wrapping::StripSetup;
using wrapping::WrappedStrip;

TEST(ShellContactWrapping, BeltOverPulleyHasMomentArmRPlusHalfThickness) {
    StripSetup setup;
    WrappedStrip belt(setup, std::make_shared<CylinderContactSurface>(setup.bodyRadius_m));
    const double R = setup.bodyRadius_m;
    for (int deg = 0; deg <= 90; deg += 5) {
        SCOPED_TRACE(deg);
        const ShellNewtonReport report = belt.solve(deg * M_PI / 180);
        ASSERT_TRUE(report.converged);
        const ShellContactTerm& contact = belt.getContact();
        const Eigen::Vector3d onBody = contact.getBodyResult(0).force_G_N;
        const Eigen::Vector3d onEnds = belt.calcEndForce(false) + belt.calcEndForce(true);
        double straightness = 0;
        const double arm = belt.calcSpanLineDistance(&straightness);
        std::printf(
            "theta %3d deg: iterations %2d, penetration %.3e m, |F| %.6e N, momentum "
            "%.2e, arm %.6f m (R + t/2 = %.6f), end arm %.6f\n",
            deg, report.iterations, contact.getMaxPenetration_m(), onBody.norm(),
            (onBody + onEnds).norm() / std::max(onBody.norm(), 1e-300), arm,
            belt.getEffectiveRadius_m(),
            std::abs(belt.calcEndMomentZ(true)) / belt.calcEndForce(true).norm());
        EXPECT_LE(contact.getMaxPenetration_m(), 0.01 * R);
        EXPECT_NEAR(arm, belt.getEffectiveRadius_m(), 0.02 * belt.getEffectiveRadius_m());
        if (deg > 0) {
            EXPECT_GT(contact.getNumActivePoints(), 0);
            EXPECT_LE((onBody + onEnds).norm(), 1e-9 * onBody.norm());
        }
    }
}

}  // namespace
}  // namespace shellmuscle

namespace shellmuscle {
namespace {

TEST(ShellContactWrapping, StripOverSphereStaysOnItsSide) {
    StripSetup setup;
    setup.bodyRadius_m = 0.03;
    setup.length_m = 0.2;
    WrappedStrip strip(setup, std::make_shared<SphereContactSurface>(setup.bodyRadius_m));
    const double R = setup.bodyRadius_m;
    for (int deg = 0; deg <= 120; deg += 5) {
        SCOPED_TRACE(deg);
        const ShellNewtonReport report = strip.solve(deg * M_PI / 180);
        ASSERT_TRUE(report.converged);
        const ShellContactTerm& contact = strip.getContact();
        const Eigen::Vector3d mid = strip.getSolver()
                                        .getModel()
                                        .getReferenceSurface()
                                        .calcDerivatives(0.5, 0.5, strip.getSolver().getPositions())
                                        .x;
        std::printf(
            "theta %3d deg: iterations %2d, penetration %.3e m, active %d, middle (%.5f, "
            "%.5f, %.5f) |.| %.5f\n",
            deg, report.iterations, contact.getMaxPenetration_m(), contact.getNumActivePoints(),
            mid.x(), mid.y(), mid.z(), mid.norm());
        EXPECT_LE(contact.getMaxPenetration_m(), 0.01 * R);
        EXPECT_GT(mid.y(), 0.0);
        EXPECT_NEAR(mid.norm(), strip.getEffectiveRadius_m(), 0.01 * R);
    }
}

}  // namespace
}  // namespace shellmuscle

namespace shellmuscle {
namespace {

// A bone moving into the muscle: the body pose changes between solves, the warm re-solve with
// an energy line search converges in a few iterations and the results follow the new state; a
// solve that fails leaves the results of the state it started from.
TEST(ShellContactWrapping, WarmResolveAfterBodyMotion) {
    StripSetup setup;
    setup.smoothingWidth_m = 1e-5;
    setup.residualTolerance = 1e-8;
    WrappedStrip belt(setup, std::make_shared<CylinderContactSurface>(setup.bodyRadius_m));
    belt.getSolver().updOptions().lineSearch = ShellLineSearch::Backtracking;
    for (int deg = 10; deg <= 30; deg += 10)
        belt.solve(deg * M_PI / 180);
    const Eigen::Vector3d before = belt.getContact().getBodyResult(0).force_G_N;
    belt.getContact().setBodyPose(0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 1e-4, 0));
    const ShellNewtonReport report = belt.getSolver().solve(1.0);
    std::printf("warm re-solve after 0.1 mm body motion: %d iterations\n", report.iterations);
    EXPECT_LE(report.iterations, 8);
    const Eigen::Vector3d after = belt.getContact().getBodyResult(0).force_G_N;
    // Pushing the pulley into the belt raises the tension and so the contact force.
    EXPECT_GT(after.norm(), before.norm());
    EXPECT_LE(belt.getContact().getMaxPenetration_m(), 0.01 * setup.bodyRadius_m);

    // A solve that cannot converge (one iteration allowed after a 5 mm jump) throws and keeps
    // positions and results.
    const Eigen::Matrix3Xd x = belt.getSolver().getPositions();
    belt.getSolver().updOptions().maxIterations = 1;
    belt.getSolver().updOptions().maxStepHalvings = 0;
    belt.getContact().setBodyPose(0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 5e-3, 0));
    EXPECT_THROW(belt.getSolver().solve(1.0), ConvergenceError);
    EXPECT_EQ((belt.getSolver().getPositions() - x).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(belt.getContact().getBodyResult(0).force_G_N, after);
}

}  // namespace
}  // namespace shellmuscle
