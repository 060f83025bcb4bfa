#include "support/MuscleSubsystemRigs.h"
#include "support/SurfaceArm.h"

#include <shellmuscle/Error.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

namespace shellmuscle {
namespace {

using rigs::PinStripRig;
using rigs::WrapRig;

constexpr double kMomentumTolerance = 1e-9;

TEST(ShellMuscleSubsystem, ForcesOnAllBodiesSumToZero) {
    PinStripRig rig(8, 2);
    SimTK::State state = rig.makeState(0.4, 0.5);
    const ShellMuscleSolution& s = rig.muscles.getSolution(state, 0);
    SimTK::Vec3 force(0), moment(0);
    double scale = 0;
    for (const ShellMuscleBodyLoad& load : s.attachmentLoads) {
        const SimTK::Vec3 p = rig.matter.getMobilizedBody(load.body).getBodyOriginLocation(state);
        force += load.force_G_N;
        moment += load.moment_G_Nm + p % load.force_G_N;
        scale = std::max(scale, load.force_G_N.norm());
    }
    ASSERT_GT(scale, 0.1);  // the strip pulls
    EXPECT_LE(force.norm(), kMomentumTolerance * scale);
    EXPECT_LE(moment.norm(), kMomentumTolerance * scale * PinStripRig::kLength_m);
}

TEST(ShellMuscleSubsystem, AppliesItsLoadsToTheBodies) {
    PinStripRig rig(8, 2);
    SimTK::State state = rig.makeState(0.3, 0.5);
    const SimTK::Vector_<SimTK::SpatialVec>& F =
        rig.system.getRigidBodyForces(state, SimTK::Stage::Dynamics);
    const ShellMuscleBodyLoad& insertion = rig.muscles.getInsertionLoad(state, 0);
    EXPECT_NEAR((F[rig.arm][1] - insertion.force_G_N).norm(), 0, 1e-12);
    EXPECT_NEAR((F[rig.arm][0] - insertion.moment_G_Nm).norm(), 0, 1e-12);
    // the pull points from the insertion towards the origin (-x at small angles)
    EXPECT_LT(insertion.force_G_N[0], 0);
}

TEST(ShellMuscleSubsystem, GeneralizedForceIsMinusEnergyDerivative) {
    PinStripRig rig(8, 2);
    // passive: stretched (q < 0 moves the insertion away); active: shortened
    for (const auto& [q, a] : {std::pair{-0.35, 0.0}, std::pair{0.35, 0.6}}) {
        const double h = 1e-5;
        SimTK::State state = rig.makeState(q, a);
        const double tau = rig.muscles.calcGeneralizedForces(state, 0)[0];
        const SimTK::State plus = rig.makeState(q + h, a), minus = rig.makeState(q - h, a);
        const double dE =
            (rig.muscles.calcStrainEnergy(plus, 0) + rig.muscles.calcContactEnergy(plus, 0) -
             rig.muscles.calcStrainEnergy(minus, 0) - rig.muscles.calcContactEnergy(minus, 0)) /
            (2 * h);
        ASSERT_GT(std::abs(tau), 1e-6) << "activation " << a;
        EXPECT_NEAR(tau, -dE, 1e-5 * std::abs(tau)) << "activation " << a;
        std::cout << "a = " << a << ": tau = " << tau << " N m, -dE/dq = " << -dE << " N m\n";
    }
}

TEST(ShellMuscleSubsystem, StraightStripMomentArmEqualsLineMuscle) {
    PinStripRig rig(12, 1);
    for (double q : {-0.3, 0.0, 0.4}) {
        SimTK::State state = rig.makeState(q, 0.5);
        // line through the mid-points of the attached edges
        const SimTK::Vec3 pO(-0.5 * PinStripRig::kLength_m, rig.offset_m, 0);
        const SimTK::Vec3 pI = rig.matter.getMobilizedBody(rig.arm).findStationLocationInGround(
            state, SimTK::Vec3(0.5 * PinStripRig::kLength_m, rig.offset_m, 0));
        const SimTK::Vec3 u = (pO - pI).normalize();
        const double lineArm = (pI % u)[2];
        const double arm = rig.muscles.calcMomentArms(state, 0)[0];
        const double excursion = rig.muscles.calcExcursionMomentArms(state, 0)[0];
        EXPECT_NEAR(arm, lineArm, 0.01 * std::abs(lineArm)) << "q = " << q;
        EXPECT_NEAR(excursion, lineArm, 0.01 * std::abs(lineArm)) << "q = " << q;
        std::cout << "q = " << q << ": line " << lineArm << " m, virtual work " << arm
                  << " m, excursion " << excursion << " m\n";
    }
}

TEST(ShellMuscleSubsystem, GeneralizedForcePerUnitActivationMatchesActivationChange) {
    PinStripRig rig(8, 2);
    const double q = 0.2, a = 0.4, da = 0.05;
    SimTK::State state = rig.makeState(q, a);
    const double slope = rig.muscles.calcGeneralizedForcePerUnitActivation(state, 0)[0];
    const double tauPlus = rig.muscles.calcGeneralizedForces(rig.makeState(q, a + da), 0)[0];
    const double tauMinus = rig.muscles.calcGeneralizedForces(rig.makeState(q, a - da), 0)[0];
    ASSERT_GT(std::abs(slope), 1e-3);
    // tau is nearly linear in a at fixed poses: the secant over +-da agrees closely
    EXPECT_NEAR(slope, (tauPlus - tauMinus) / (2 * da), 1e-3 * std::abs(slope));
}

TEST(ShellMuscleSubsystem, ActivationFollowsTheFirstOrderResponse) {
    PinStripRig rig(4, 1);
    SimTK::State state = rig.makeState(0.0, 0.01);
    rig.muscles.setExcitation(state, 0, 1.0);
    SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
    integrator.setAccuracy(1e-8);
    SimTK::TimeStepper stepper(rig.system, integrator);
    stepper.initialize(state);
    const ActivationDynamics& dynamics = rig.muscles.getMuscle(0).getActivationDynamics();
    for (double t : {0.005, 0.01, 0.03}) {
        stepper.stepTo(t);
        EXPECT_NEAR(rig.muscles.getActivation(integrator.getState(), 0),
                    dynamics.calcActivationAfter(0.01, 1.0, t), 1e-6)
            << "rise, t = " << t;
    }
    // switch off: falls with the deactivation time constant towards the minimum activation
    const double a0 = rig.muscles.getActivation(integrator.getState(), 0);
    SimTK::State& s = integrator.updAdvancedState();
    rig.muscles.setExcitation(s, 0, 0.0);
    stepper.initialize(s);
    for (double dt : {0.01, 0.05}) {
        stepper.stepTo(0.03 + dt);
        EXPECT_NEAR(rig.muscles.getActivation(integrator.getState(), 0),
                    dynamics.calcActivationAfter(a0, 0.0, dt), 1e-6)
            << "fall, dt = " << dt;
    }
}

TEST(ShellMuscleSubsystem, LargePoseJumpUsesContinuation) {
    PinStripRig rig(8, 2);
    SimTK::State state = rig.makeState(1.0, 0.3);
    const ShellMuscleSolution& s = rig.muscles.getSolution(state, 0);
    EXPECT_GT(s.continuationSteps, 1);
    // the same pose reached in small accepted steps gives the same solution
    SimTK::State walk = rig.makeState(0.0, 0.3);
    for (int i = 1; i <= 10; ++i) {
        rig.matter.getMobilizedBody(rig.arm).setOneQ(walk, 0, 0.1 * i);
        rig.muscles.acceptSolution(walk);
    }
    rig.system.realize(walk, SimTK::Stage::Dynamics);
    EXPECT_LT((rig.muscles.getSolution(walk, 0).x_G - s.x_G).cwiseAbs().maxCoeff(), 1e-9);
}

// The follow-the-bones predictor (ShellMuscle::setFollowBonesPredictor) changes where each solve
// starts, not where it ends: arm steps of 0.1 rad accepted one after the other give the same
// strip with the predictor as without (its fallback is tested on MuscleShell).
TEST(ShellMuscleSubsystem, FollowBonesPredictorKeepsTheSolutions) {
    PinStripRig with(8, 2);
    PinStripRig without(8, 2, 0.02, 1, ShellMuscle::makeDefaultNewtonOptions(), false);
    SimTK::State sa = with.makeState(0.0, 0.3), sb = without.makeState(0.0, 0.3);
    const long long a0 = with.muscles.getNumNewtonIterations();
    const long long b0 = without.muscles.getNumNewtonIterations();
    double worst = 0;
    for (int i = 1; i <= 10; ++i) {
        with.matter.getMobilizedBody(with.arm).setOneQ(sa, 0, 0.1 * i);
        without.matter.getMobilizedBody(without.arm).setOneQ(sb, 0, 0.1 * i);
        with.system.realize(sa, SimTK::Stage::Dynamics);
        without.system.realize(sb, SimTK::Stage::Dynamics);
        worst = std::max(
            worst, (with.muscles.getSolution(sa, 0).x_G - without.muscles.getSolution(sb, 0).x_G)
                       .cwiseAbs()
                       .maxCoeff());
        with.muscles.acceptSolution(sa);
        without.muscles.acceptSolution(sb);
    }
    EXPECT_LT(worst, 1e-9);
    EXPECT_EQ(without.muscles.getNumPredictorFallbacks(), 0);
    std::printf(
        "10 arm steps of 0.1 rad: %lld Newton iterations with the predictor (%lld "
        "fallbacks), %lld without\n",
        with.muscles.getNumNewtonIterations() - a0, with.muscles.getNumPredictorFallbacks(),
        without.muscles.getNumNewtonIterations() - b0);
}

TEST(ShellMuscleSubsystem, SolveIsDeterministicGivenTheState) {
    PinStripRig rig(8, 2);
    SimTK::State a = rig.makeState(0.2, 0.5);
    SimTK::State b = rig.makeState(0.5, 0.5);  // another solve in between
    SimTK::State c = rig.makeState(0.2, 0.5);
    (void)b;
    EXPECT_EQ(rig.muscles.getSolution(a, 0).x_G, rig.muscles.getSolution(c, 0).x_G);
}

TEST(ShellMuscleSubsystem, OutputsHaveTheRightSizeAndSense) {
    PinStripRig rig(8, 2);
    SimTK::State rest = rig.makeState(0.0, 0.5);
    SimTK::State stretched = rig.makeState(-0.4, 0.5);  // insertion moves away (offset > 0)
    const double L0 = rig.muscles.calcLineLength(rest, 0);
    EXPECT_NEAR(L0, PinStripRig::kLength_m, 1e-6);
    EXPECT_GT(rig.muscles.calcLineLength(stretched, 0), L0);
    const std::vector<double> stretch = rig.muscles.calcFibreStretches(stretched, 0);
    const std::vector<double> stress = rig.muscles.calcFibreStresses(stretched, 0);
    ASSERT_EQ(static_cast<int>(stretch.size()),
              rig.muscles.getShellModel(0).getNumQuadraturePoints());
    ASSERT_EQ(stress.size(), stretch.size());
    for (size_t q = 0; q < stretch.size(); ++q) {
        EXPECT_GT(stretch[q], 1.0);
        EXPECT_GT(stress[q], 0.0);
    }
    EXPECT_GT(rig.muscles.calcStrainEnergy(stretched, 0), 0.0);
}

TEST(ShellMuscleSubsystem, ReportsAFailedSolveAndAppliesNoForce) {
    // a solver allowed one Newton iteration and no step halving cannot reach the tolerance
    ShellNewtonOptions newton = ShellMuscle::makeDefaultNewtonOptions();
    newton.maxIterations = 1;
    newton.maxStepHalvings = 0;
    PinStripRig rig(8, 2, 0.02, 1, newton);
    SimTK::State state = rig.system.realizeTopology();
    rig.matter.getMobilizedBody(rig.arm).setOneQ(state, 0, -0.3);
    rig.muscles.setActivation(state, 0, 0.5);
    state.updTime() = 0.25;
    try {
        rig.system.realize(state, SimTK::Stage::Dynamics);
        FAIL() << "the slack strip was solved";
    } catch (const ConvergenceError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("'strip'"), std::string::npos) << message;
        EXPECT_NE(message.find("t = 0.25 s"), std::string::npos) << message;
        EXPECT_NE(message.find("residual"), std::string::npos) << message;
        EXPECT_EQ(rig.muscles.getLastSolveFailure(), message);
    }
    EXPECT_LT(state.getSystemStage(), SimTK::Stage::Dynamics);
}

TEST(ShellMuscleSubsystem, RejectsBadInput) {
    PinStripRig rig(4, 1);
    SimTK::State state = rig.makeState(0.0, 0.5);
    EXPECT_THROW(rig.muscles.setExcitation(state, 3, 0.5), Error);
    EXPECT_THROW(rig.muscles.setExcitation(state, 0, std::nan("")), Error);
    EXPECT_THROW(rig.muscles.getMuscleIndex("nope"), Error);
    const ShellMuscle& m = rig.muscles.getMuscle(0);
    EXPECT_THROW(rig.muscles.addMuscle(m), Error);  // name taken
    EXPECT_THROW(ActivationDynamics({-1.0, 0.04, 0.01}), Error);
}

// Sweeps the arm from 0 to `end` (rad) in `steps` accepted steps at activation a; prints the moment
// arm (virtual work) and penetration, returns them.
struct Sweep {
    std::vector<double> q, arm, penetration;
};
Sweep sweep(WrapRig& rig, double end, int steps, double a) {
    Sweep out;
    SimTK::State state = rig.system.realizeTopology();
    rig.muscles.setActivation(state, 0, a);
    for (int i = 0; i <= steps; ++i) {
        const double q = end * i / steps;
        rig.matter.getMobilizedBody(rig.arm).setOneQ(state, 0, q);
        rig.muscles.acceptSolution(state);
        out.q.push_back(q);
        out.arm.push_back(rig.muscles.calcMomentArms(state, 0)[0]);
        out.penetration.push_back(rig.muscles.getSolution(state, 0).maxPenetration_m);
        std::cout << "q = " << q << " arm " << out.arm.back() << " penetration "
                  << out.penetration.back() << " iterations "
                  << rig.muscles.getSolution(state, 0).iterations << "\n";
    }
    return out;
}

TEST(ShellMuscleSubsystem, StripOverCylinderHasMomentArmOfTheWrap) {
    WrapRig rig(false, 0.02, 0.01, 32, 2);
    const Sweep s = sweep(rig, -M_PI / 2, 18, 0.5);
    const double expected = rig.getEffectiveRadius_m();
    for (size_t i = 1; i < s.q.size(); ++i) {
        EXPECT_NEAR(std::abs(s.arm[i]), expected, 0.02 * expected) << "q = " << s.q[i];
        EXPECT_LE(s.penetration[i], 0.01 * rig.radius_m);
    }
}

TEST(ShellMuscleSubsystem, StripOverSphereStaysOnTop) {
    WrapRig rig(true, 0.02, 0.006, 32, 2);
    const Sweep s = sweep(rig, -2 * M_PI / 3, 24, 0.5);
    for (size_t i = 1; i < s.q.size(); ++i) {
        EXPECT_GT(s.arm[i] * s.arm[1], 0) << "q = " << s.q[i];  // no snap to the other side
        EXPECT_LE(s.penetration[i], 0.01 * rig.radius_m);
    }
}

}  // namespace
// The stepped scheme on the four-muscle arm (two strips wrap a cylinder): 0.2 s of steps of 5 ms
// with the skeleton integrated between them give bit-identical shells and elbow angles on one
// and on two threads, and the arm moves.
TEST(ShellMuscleSubsystemStepping, ResultsDoNotDependOnTheNumberOfThreads) {
    std::vector<Eigen::Matrix3Xd> shapes[2];
    double angle[2];
    for (int run = 0; run < 2; ++run) {
        surface_arm::ArmSettings settings;
        settings.elementsU = 8;
        settings.elementsV = 1;
        settings.scheme = ShellMuscleScheme::LinearizedImplicit;
        surface_arm::SurfaceArm arm(settings);
        arm.updMuscles().setNumThreads(run + 1);
        SimTK::State state = arm.updSystem().realizeTopology();
        SimTK::RungeKuttaMersonIntegrator integrator(arm.getSystem());
        integrator.setAccuracy(1e-6);
        const double h = 0.005;
        for (int k = 0; k < 40; ++k) {
            surface_arm::applyExcitations(arm, state);
            arm.getMuscles().prepareStep(state, h);
            integrator.initialize(state);
            const double tEnd = (k + 1) * h;
            while (integrator.getTime() < tEnd - 1e-12)
                integrator.stepTo(tEnd, tEnd);
            state = integrator.getState();
            arm.getMuscles().finishStep(state);
        }
        for (int m = 0; m < arm.getMuscles().getNumMuscles(); ++m)
            shapes[run].push_back(arm.getMuscles().getSolution(state, m).x_G);
        angle[run] = arm.getElbowAngle(state);
        EXPECT_EQ(arm.getMuscles().getStepStatistics().steps, 40);
    }
    EXPECT_GT(std::abs(angle[0]), 1e-3);
    EXPECT_EQ(angle[0], angle[1]);
    ASSERT_EQ(shapes[0].size(), 4u);
    for (size_t m = 0; m < shapes[0].size(); ++m)
        EXPECT_EQ(shapes[0][m], shapes[1][m]) << "muscle " << m;
}

}  // namespace shellmuscle
