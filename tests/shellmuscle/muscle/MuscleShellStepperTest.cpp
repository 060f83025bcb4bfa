#include <shellmuscle/Error.h>
#include <shellmuscle/muscle/MuscleShellStepper.h>

#include "support/StripStepperRig.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

using stepping::makeMovedPoses;
using stepping::moveBone;
using stepping::StripRig;
using stepping::StripSetup;

// A strip pulled by its two bones over a cylinder on a third bone: every coupling path (both
// attachments, contact, geometric terms) is active. With the exact tangent, whose element the
// finite-difference checks compare against: over the cylinder the strip is compressed across
// its width, where the default tension-only tangent leaves out the compressive part.
StripSetup makeWrappedSetup() {
    StripSetup setup;
    setup.step.tensionOnlyGeometricStiffness = false;
    setup.cylinderRadius_m = 0.02;
    setup.contactStiffness_Pa_per_m = 1e6;
    setup.contactSmoothing_m = 1e-4;
    return setup;
}

// At rest in static equilibrium at poses X: the step there is zero, so the element is the exact
// linearisation of the step (away from equilibrium the element leaves out terms of the order of
// the step times the change of the tangent).
MuscleShellState makeEquilibriumState(StripRig& rig, const BonePoses& X, double a) {
    MuscleShellState state = rig.makeRestState();
    state.x_G = rig.solveStatic(X, state.x_G, a);
    return state;
}

// Expects the element prepared at `predicted` to give the wrench change of steps prepared at
// poses moved from there by each twist component of each bone, within
// relTol |fd| + absTol.
void expectElementMatchesSteps(StripRig& rig, const MuscleShellState& state, const BonePoses& start,
                               const BonePoses& predicted, double a, double h,
                               const MuscleBoneElement& element, double relTol, double absTol) {
    const double eps = 1e-6;
    for (int bone = 0; bone < rig.getNumBones(); ++bone)
        for (int c = 0; c < 6; ++c) {
            Eigen::VectorXd W[2], L[2];
            for (int side = 0; side < 2; ++side) {
                Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
                twist[c] = side == 0 ? eps : -eps;
                BonePoses X = predicted;
                X[bone] = moveBone(predicted[bone], twist.head<3>(), twist.tail<3>());
                MuscleBoneElement moved;
                rig.updStepper().prepare(state, start, X, a, h, 0.0, moved);
                W[side] = moved.wrench;
                element.calcWrenches(X, a, L[side]);
            }
            const Eigen::VectorXd fd = (W[0] - W[1]) / (2 * eps);
            const Eigen::VectorXd linear = (L[0] - L[1]) / (2 * eps);
            EXPECT_LE((fd - linear).norm(), relTol * fd.norm() + absTol)
                << "bone " << bone << " twist component " << c << "\nfd     " << fd.transpose()
                << "\nlinear " << linear.transpose();
        }
}

// Checks the element against steps prepared at perturbed poses, for the cylinder on a bone of its
// own (3 bones) or on the end bone (2 bones: attachment and contact coupled on one bone).
void checkBoneMotionLinearisation(bool cylinderOnBone1) {
    StripSetup setup = makeWrappedSetup();
    setup.cylinderOnBone1 = cylinderOnBone1;
    StripRig rig(setup);
    const BonePoses rest = rig.makeRestPoses();
    const BonePoses predicted = makeMovedPoses(rest);
    const MuscleShellState state = makeEquilibriumState(rig, predicted, 0.3);
    const double a = 0.3, h = 0.01;
    MuscleBoneElement element;
    rig.updStepper().prepare(state, rest, predicted, a, h, 0.0, element);
    const int numBones = rig.getNumBones();
    rig.getContact()->calcResults(rig.updSolver().getModel(), state.x_G);
    EXPECT_GT(rig.getContact()->getNumActivePoints(), 10);
    ASSERT_TRUE(element.isValid());
    ASSERT_EQ(element.wrench.size(), 6 * numBones);
    EXPECT_GT(element.wrench.segment<3>(9).norm(), 1.0);  // the end bone carries the tension
    if (!cylinderOnBone1)
        EXPECT_GT(element.wrench.segment<3>(15).norm(), 0.1);  // the cylinder is pressed
    expectElementMatchesSteps(rig, state, rest, predicted, a, h, element, 1e-5, 1e-5);
}

TEST(MuscleShellStepper, ElementIsTheLinearisationOfTheStepInTheBoneMotion) {
    checkBoneMotionLinearisation(false);
}

TEST(MuscleShellStepper, ElementIsTheLinearisationWithContactOnAnAttachmentBone) {
    checkBoneMotionLinearisation(true);
}

TEST(MuscleShellStepper, ElementIsTheLinearisationOfTheStepInTheActivation) {
    StripRig rig(makeWrappedSetup());
    const BonePoses rest = rig.makeRestPoses();
    const BonePoses predicted = makeMovedPoses(rest);
    const MuscleShellState state = makeEquilibriumState(rig, predicted, 0.3);
    const double a = 0.3, h = 0.01, da = 1e-5;
    MuscleBoneElement element, up, down;
    rig.updStepper().prepare(state, rest, predicted, a, h, 0.0, element);
    rig.updStepper().prepare(state, rest, predicted, a + da, h, 0.0, up);
    rig.updStepper().prepare(state, rest, predicted, a - da, h, 0.0, down);
    const Eigen::VectorXd fd = (up.wrench - down.wrench) / (2 * da);
    EXPECT_GT(fd.norm(), 1.0);
    EXPECT_LE((fd - element.wrenchPerActivation).norm(), 1e-6 * fd.norm());
}

// A stretched strip turning rigidly with its bones at 3 rad/s: the step is linearised at the
// inertial prediction, where the rows next to the attachments keep their strain, so its element
// is the step's linearisation in the bones' motion (as at rest) and a rigid turn of both bones
// meets the positive stiffness of the strip's inertia, below its tension times its length
// (linearised at the start shape instead, the attached rows carry the whole step's turn).
TEST(MuscleShellStepper, ElementOfATurningStripIsTheLinearisationOfItsStep) {
    StripSetup setup;
    StripRig rig(setup);
    const double a = 0.3, h = 0.01;
    const BonePoses rest = rig.makeRestPoses();
    BonePoses stretched = rest;
    stretched[1] = moveBone(rest[1], Eigen::Vector3d::Zero(), Eigen::Vector3d(0.01, 0, 0));
    MuscleShellState state = makeEquilibriumState(rig, stretched, a);
    const Eigen::Vector3d centre(0.05, 0, 0), omega(0, 0, 3.0);
    for (int k = 0; k < state.v_G.cols(); ++k)
        state.v_G.col(k) = omega.cross(Eigen::Vector3d(state.x_G.col(k)) - centre);
    const auto turned = [&](const BonePoses& X, const Eigen::Vector3d& rotation) {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation() = centre;
        Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
        R.linear() = Eigen::AngleAxisd(rotation.norm(), rotation.normalized()).matrix();
        BonePoses out = X;
        for (Eigen::Isometry3d& pose : out)
            pose = T * R * T.inverse() * pose;
        return out;
    };
    const BonePoses predicted = turned(stretched, h * omega);
    MuscleBoneElement element;
    rig.updStepper().prepare(state, stretched, predicted, a, h, 0.0, element);
    ASSERT_TRUE(element.isValid());
    const double tension_N = element.wrench.segment<3>(9).norm();
    EXPECT_GT(tension_N, 5.0);

    // the element leaves out the step times the change of the tangent
    expectElementMatchesSteps(rig, state, stretched, predicted, a, h, element, 0.03, 1e-3);
    // both bones turned together about each axis through the strip's middle
    const double length_m = setup.length_m;
    for (int c = 0; c < 3; ++c) {
        Eigen::VectorXd twist(12);
        for (int b = 0; b < 2; ++b) {
            twist.segment<3>(6 * b) = Eigen::Vector3d::Unit(c);
            twist.segment<3>(6 * b + 3) = Eigen::Vector3d::Unit(c).cross(
                Eigen::Vector3d(element.X_GB[b].translation()) - centre);
        }
        const double stiffness_Nm = twist.dot(element.stiffness * twist);
        EXPECT_GE(stiffness_Nm, -1e-3 * tension_N * length_m) << "axis " << c;
        EXPECT_LE(stiffness_Nm, tension_N * length_m) << "axis " << c;
    }
}

TEST(MuscleShellStepper, FinishAtOtherPosesIsTheLinearisedStep) {
    // The shape after finish() at poses X from an element made at the predicted poses changes
    // with X as a step prepared at X does (to first order).
    StripRig rig(makeWrappedSetup());
    const BonePoses rest = rig.makeRestPoses();
    const BonePoses predicted = makeMovedPoses(rest);
    const MuscleShellState state = makeEquilibriumState(rig, predicted, 0.3);
    const double a = 0.3, h = 0.01, eps = 1e-6;
    MuscleBoneElement element;
    for (int bone = 0; bone < 3; ++bone) {
        Eigen::Matrix3Xd fromElement[2], fromPrepared[2];
        for (int side = 0; side < 2; ++side) {
            const double s = side == 0 ? eps : -eps;
            BonePoses X = predicted;
            X[bone] = moveBone(predicted[bone], Eigen::Vector3d(s, -s, 0.5 * s),
                               Eigen::Vector3d(-s, 0, s));
            MuscleStepReport report;
            MuscleShellState next;
            rig.updStepper().prepare(state, rest, predicted, a, h, 0.0, element);
            rig.updStepper().finish(X, a, next, report);
            fromElement[side] = next.x_G;
            rig.updStepper().prepare(state, rest, X, a, h, 0.0, element);
            rig.updStepper().finish(X, a, next, report);
            fromPrepared[side] = next.x_G;
        }
        const Eigen::Matrix3Xd a1 = (fromElement[0] - fromElement[1]) / (2 * eps);
        const Eigen::Matrix3Xd a2 = (fromPrepared[0] - fromPrepared[1]) / (2 * eps);
        EXPECT_GT(a2.norm(), 0.1) << "bone " << bone;
        EXPECT_LE((a1 - a2).norm(), 1e-5 * a2.norm()) << "bone " << bone;
    }
}

// A strip whose end bone moves 10 mm towards the other in one step is compressed along its
// length: with the exact tangent its step matrix is indefinite and needs the shift, with the
// tension-only geometric stiffness (the default) it factorises as it is, and both steps end in
// a valid state with the same residual tolerance.
TEST(MuscleShellStepper, CompressedStripNeedsNoShiftWithTheTensionOnlyTangent) {
    int shifted[2] = {-1, -1};
    for (const bool tensionOnly : {false, true}) {
        StripSetup setup;
        setup.step.tensionOnlyGeometricStiffness = tensionOnly;
        StripRig rig(setup);
        const MuscleShellState state = rig.makeRestState();
        const BonePoses rest = rig.makeRestPoses();
        BonePoses X = rest;
        X[1].translation().x() -= 0.01;
        MuscleBoneElement element;
        MuscleStepReport report;
        MuscleShellState next;
        rig.updStepper().prepare(state, rest, X, 0.0, 0.01, 0.0, element);
        rig.updStepper().finish(X, 0.0, next, report);
        EXPECT_TRUE(element.isValid());
        EXPECT_TRUE(next.x_G.allFinite());
        EXPECT_LE(report.residualNorm_N, setup.step.residualTolerance * report.forceScale_N)
            << (tensionOnly ? "tension-only" : "exact");
        shifted[tensionOnly ? 1 : 0] = report.shiftedFactorizations;
    }
    EXPECT_GT(shifted[0], 0);
    EXPECT_EQ(shifted[1], 0);
}

TEST(MuscleShellStepper, ConvergedStepBalancesForcesAndMoments) {
    // With Newton iterated to convergence, the forces and moments the shell applies to its bones
    // (attachments and contact) plus its inertial force and weight sum to zero.
    const stepping::StepBalance balance = stepping::calcConvergedStepBalance();
    EXPECT_GT(balance.report.factorizations, 1);
    EXPECT_LE(balance.report.residualNorm_N, 1e-12 * balance.report.forceScale_N);
    EXPECT_GT(balance.contactForce_N, 0.1);
    EXPECT_LE(balance.force_N.norm(), 1e-9 * balance.forceScale_N);
    EXPECT_LE(balance.moment_Nm.norm(), 1e-9 * balance.forceScale_N * balance.length_m);
}

TEST(MuscleShellStepper, SlowMotionApproachesStaticEquilibrium) {
    // The end bone turns 0.2 rad about z in 2 s: the stepped shell stays within 0.5 % of the
    // static solution's end force.
    StripRig rig(makeWrappedSetup());
    MuscleShellState state = rig.makeRestState();
    const double a = 0.3, h = 0.01;
    BonePoses X = rig.makeRestPoses();
    X[2] = moveBone(X[2], Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2e-3));
    state.x_G = rig.solveStatic(X, state.x_G, a);
    MuscleBoneElement element;
    MuscleStepReport report;
    for (int step = 1; step <= 200; ++step) {
        BonePoses next = X;
        next[1] = moveBone(X[1], Eigen::Vector3d(0, 0, 0.001 * step), Eigen::Vector3d::Zero());
        BonePoses now = X;
        now[1] = moveBone(X[1], Eigen::Vector3d(0, 0, 0.001 * (step - 1)), Eigen::Vector3d::Zero());
        rig.updStepper().prepare(state, now, next, a, h, (step - 1) * h, element);
        rig.updStepper().finish(next, a, state, report);
        if (step == 200) {
            const Eigen::Vector3d stepped =
                rig.calcAttachmentForce(1, rig.updStepper().getEndGradient());
            rig.solveStatic(next, state.x_G, a);
            rig.updSolver().assemble(false);
            const Eigen::Vector3d reference =
                rig.calcAttachmentForce(1, rig.updSolver().getFullGradient());
            EXPECT_GT(reference.norm(), 1.0);
            EXPECT_LE((stepped - reference).norm(), 5e-3 * reference.norm())
                << "stepped " << stepped.transpose() << ", static " << reference.transpose();
        }
    }
}

TEST(MuscleShellStepper, HangingStripSwingsWithTheConvergedPeriod) {
    // A strip released 0.3 rad off the vertical, over one and a quarter periods (a period is about
    // 0.54 s): at 5 ms steps the period is within 2 % of the converged one (0.1 ms steps), and the
    // error of the swing (largest deviation of the centre of mass from the converged one, sampled
    // every 10 ms, relative to the amplitude) falls at least linearly with the step.
    const double duration = 0.75;
    const stepping::HangingStripRun reference = stepping::runHangingStrip(1e-4, 0.3, duration);
    ASSERT_GT(reference.period_s, 0);
    const double amplitude = reference.centreZ_m.front();
    double previousError = 0;
    for (double h : {0.01, 0.005, 0.0025, 0.00125}) {
        const stepping::HangingStripRun run = stepping::runHangingStrip(h, 0.3, duration);
        ASSERT_EQ(run.centreZ_m.size(), reference.centreZ_m.size());
        double error = 0;
        for (size_t i = 0; i < run.centreZ_m.size(); ++i)
            error = std::max(error, std::abs(run.centreZ_m[i] - reference.centreZ_m[i]));
        error /= amplitude;
        const double periodError = std::abs(run.period_s - reference.period_s) / reference.period_s;
        if (h == 0.005)
            EXPECT_LE(periodError, 0.02);
        if (previousError > 0)
            EXPECT_LE(error, 0.6 * previousError) << "h " << h << " s";
        std::cout << "h " << h << " s: period " << run.period_s << " s (converged "
                  << reference.period_s << " s, error " << periodError << "), swing error " << error
                  << "\n";
        previousError = error;
    }
}

TEST(MuscleShellStepper, RejectsBadInputWithTheMusclesName) {
    StripRig rig(StripSetup{});
    const MuscleShellState state = rig.makeRestState();
    const BonePoses rest = rig.makeRestPoses();
    MuscleBoneElement element;
    try {
        rig.updStepper().prepare(state, rest, rest, 0.1, -1.0, 0.5, element);
        FAIL() << "a negative step was accepted";
    } catch (const ConvergenceError& e) {
        EXPECT_NE(std::string(e.what()).find("'strip'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("t = 0.5"), std::string::npos) << e.what();
    }
    EXPECT_THROW(rig.updStepper().prepare(state, BonePoses(1), rest, 0.1, 0.01, 0, element),
                 ConvergenceError);
    MuscleStepReport report;
    MuscleShellState next;
    EXPECT_THROW(rig.updStepper().finish(rest, 0.1, next, report), ConvergenceError);
}

}  // namespace
}  // namespace shellmuscle
