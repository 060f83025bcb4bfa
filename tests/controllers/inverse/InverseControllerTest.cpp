// The inverse controller on the planar two-joint arm with six line muscles: the hand tracks a
// circle within 1 mm RMS, activations stay in their bounds, an out-of-reach target saturates
// with warnings and the run completes, and a failing Ipopt keeps the previous excitations.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include "support/PlanarArmModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace shellmuscle {
namespace {

constexpr double kMaxRmse_m = 1e-3;
constexpr double kRadius_m = 0.08;
constexpr double kPeriod_s = 2.0;
const Eigen::Vector3d kCentre_m(0.30, 0.20, 0.0);

std::shared_ptr<const TargetTrajectory> circle(const Eigen::Vector3d& centre, double radius) {
    return std::make_shared<FunctionTargetTrajectory>(
        [centre, radius](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
            const double w = 2 * M_PI / kPeriod_s;
            p = centre + radius * Eigen::Vector3d(std::cos(w * t), std::sin(w * t), 0);
            v = radius * w * Eigen::Vector3d(-std::sin(w * t), std::cos(w * t), 0);
            a = -w * w * (p - centre);
        });
}

TEST(InverseController, ArmTracksCircleWithinOneMillimetre) {
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    LandmarkTarget target{arm.getHandLandmark(), circle(kCentre_m, kRadius_m), 1.0};
    Eigen::Vector3d p, v, a;
    target.target->calcTarget(0, p, v, a);
    arm.setHandState(state, p, v);
    InverseController controller(arm.getSystem(), arm.getActuators(), {target});
    controller.initializeActivations(state);
    const ControlRunResult result = controller.run(state, kPeriod_s);
    EXPECT_TRUE(result.completed);
    EXPECT_EQ(result.steps, 200);
    const double rmse = result.log.calcRmsError_m(0);
    std::printf("circle RMSE %.4g mm, saturated %d, failed %d, activations [%g, %g]\n", 1e3 * rmse,
                result.saturatedSteps, result.solverFailedSteps, result.minActivation,
                result.maxActivation);
    EXPECT_LE(rmse, kMaxRmse_m);
    EXPECT_EQ(result.solverFailedSteps, 0);
    EXPECT_GE(result.minActivation, 0.0);
    EXPECT_LE(result.maxActivation, 1.0);
}

}  // namespace
}  // namespace shellmuscle

namespace shellmuscle {
namespace {

TEST(InverseController, OutOfReachTargetSaturatesWarnsAndCompletes) {
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    arm.setHandState(state, Eigen::Vector3d(0.3, 0.2, 0), Eigen::Vector3d::Zero());
    // 1 m from the shoulder, the arm reaches 0.6 m
    const Eigen::Vector3d far(0.8, 0.6, 0);
    auto fixed = std::make_shared<FunctionTargetTrajectory>(
        [far](double, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
            p = far;
            v.setZero();
            a.setZero();
        });
    InverseController::Options options;
    int warnings = 0;
    options.warn = [&warnings](const std::string&) { ++warnings; };
    InverseController controller(arm.getSystem(), arm.getActuators(),
                                 {LandmarkTarget{arm.getHandLandmark(), fixed, 1.0}}, options);
    const ControlRunResult result = controller.run(state, 1.0);
    EXPECT_TRUE(result.completed);
    EXPECT_EQ(result.steps, 100);
    EXPECT_GT(result.saturatedSteps, 0);
    // one per affected step up to maxWarnings, then the run's summary
    EXPECT_EQ(warnings,
              std::min(result.saturatedSteps + result.solverFailedSteps, options.maxWarnings) + 1);
    EXPECT_EQ(result.events.size(),
              static_cast<size_t>(result.saturatedSteps + result.solverFailedSteps));
    EXPECT_GE(result.minActivation, 0.0);
    EXPECT_LE(result.maxActivation, 1.0);
    // the hand gets as close as the arm allows (0.4 m) at some point
    double closest = 1e9;
    for (size_t k = 0; k < result.log.getSteps().size(); ++k) {
        closest = std::min(closest, result.log.calcError_m(k, 0));
    }
    EXPECT_LT(closest, 0.42);
    std::printf(
        "out of reach: %d saturated steps of %d, activations [%g, %g], closest %.4f m, "
        "wall %.3f s (Ipopt %.3f s)\n",
        result.saturatedSteps, result.steps, result.minActivation, result.maxActivation, closest,
        result.wallTime_s, result.solveWallTime_s);
}

TEST(InverseController, TooFastCircleSaturatesActivations) {
    // 4 Hz around a 8 cm circle asks for 50 m/s^2, more than the muscles can give
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    const double period = 0.25;
    auto fast = std::make_shared<FunctionTargetTrajectory>(
        [period](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
            const double w = 2 * M_PI / period;
            p = kCentre_m + kRadius_m * Eigen::Vector3d(std::cos(w * t), std::sin(w * t), 0);
            v = kRadius_m * w * Eigen::Vector3d(-std::sin(w * t), std::cos(w * t), 0);
            a = -w * w * (p - kCentre_m);
        });
    Eigen::Vector3d p, v, a;
    fast->calcTarget(0, p, v, a);
    arm.setHandState(state, p, Eigen::Vector3d::Zero());
    InverseController::Options options;
    int warnings = 0;
    options.warn = [&warnings](const std::string&) { ++warnings; };
    InverseController controller(arm.getSystem(), arm.getActuators(),
                                 {LandmarkTarget{arm.getHandLandmark(), fast, 1.0}}, options);
    const ControlRunResult result = controller.run(state, 0.5);
    std::printf("too fast: %d saturated of %d, activations [%g, %g]\n", result.saturatedSteps,
                result.steps, result.minActivation, result.maxActivation);
    EXPECT_TRUE(result.completed);
    EXPECT_GT(result.saturatedSteps, 0);
    EXPECT_GT(warnings, 0);
    EXPECT_NEAR(result.maxActivation, 1.0, 1e-3);  // full activation reached
    EXPECT_LE(result.maxActivation, 1.0);
    EXPECT_GE(result.minActivation, 0.0);
}

TEST(InverseController, FailedSolveKeepsPreviousExcitations) {
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    LandmarkTarget target{arm.getHandLandmark(), circle(kCentre_m, kRadius_m), 1.0};
    Eigen::Vector3d p, v, a;
    target.target->calcTarget(0, p, v, a);
    arm.setHandState(state, p, v);
    InverseController::Options options;
    options.solver.maxIterations = 1;  // Ipopt cannot converge in one iteration
    options.warn = [](const std::string&) {};
    InverseController controller(arm.getSystem(), arm.getActuators(), {target}, options);
    Eigen::VectorXd before(6);
    before << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
    arm.getActuators().setExcitations(state, before);
    const TrackingStep step = controller.calcAndSetExcitations(state);
    EXPECT_EQ(step.status, StepStatus::SolverFailed);
    Eigen::VectorXd after;
    arm.getActuators().getExcitations(state, after);
    EXPECT_EQ(after, before);
    const ControlRunResult result = controller.run(state, 0.1);
    EXPECT_TRUE(result.completed);
    EXPECT_EQ(result.solverFailedSteps, 10);
}

TEST(InverseController, AccelerationModelIsExactForChangedActivations) {
    // acc(a) = acc_now + J M^-1 T (a - a_now): set other activations and compare with Simbody
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    arm.setHandState(state, Eigen::Vector3d(0.3, 0.25, 0), Eigen::Vector3d(0.1, -0.2, 0));
    const auto& muscles = arm.getActuators();
    const auto& matter = arm.getSystem().getMatterSubsystem();
    const Landmark hand = arm.getHandLandmark();
    Eigen::VectorXd a0 = Eigen::VectorXd::Constant(6, 0.1), a1(6);
    a1 << 0.5, 0.05, 0.3, 0.7, 0.2, 0.9;
    muscles.setActivations(state, a0);
    arm.getSystem().realize(state, SimTK::Stage::Acceleration);
    const SimTK::Vec3 acc0 =
        matter.getMobilizedBody(hand.body).findStationAccelerationInGround(state, hand.p_BL_m);
    Eigen::MatrixXd T;
    muscles.calcGeneralizedForcesPerUnitActivation(state, T);
    SimTK::Vector tau(2), udot;
    const Eigen::VectorXd dTau = T * (a1 - a0);
    tau[0] = dTau[0];
    tau[1] = dTau[1];
    matter.multiplyByMInv(state, tau, udot);
    SimTK::Matrix JS;
    matter.calcStationJacobian(state, hand.body, hand.p_BL_m, JS);
    const SimTK::Vector dAcc = JS * udot;
    muscles.setActivations(state, a1);
    arm.getSystem().realize(state, SimTK::Stage::Acceleration);
    const SimTK::Vec3 acc1 =
        matter.getMobilizedBody(hand.body).findStationAccelerationInGround(state, hand.p_BL_m);
    for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(acc1[r], acc0[r] + dAcc[r], 1e-9 * (1 + std::abs(acc1[r])));
    }
}

TEST(InverseController, WritesCsvAndSto) {
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    LandmarkTarget target{arm.getHandLandmark(), circle(kCentre_m, kRadius_m), 1.0};
    Eigen::Vector3d p, v, a;
    target.target->calcTarget(0, p, v, a);
    arm.setHandState(state, p, v);
    InverseController controller(arm.getSystem(), arm.getActuators(), {target});
    const ControlRunResult result = controller.run(state, 0.05);
    const std::string csv = ::testing::TempDir() + "shellmuscle_tracking.csv";
    const std::string sto = ::testing::TempDir() + "shellmuscle_tracking.sto";
    result.log.writeCsv(csv);
    result.log.writeSto(sto);
    std::ifstream in(csv);
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("time,HAND_x,HAND_y,HAND_z,HAND_target_x", 0), 0u) << header;
    EXPECT_NE(header.find("excitation_shoulder_flexor"), std::string::npos);
    EXPECT_NE(header.find("activation_biarticular_extensor"), std::string::npos);
    int rows = 0;
    while (std::getline(in, line)) {
        ++rows;
    }
    EXPECT_EQ(rows, 5);
    std::ifstream stoIn(sto);
    std::getline(stoIn, line);
    EXPECT_EQ(line, "tracking");
    std::getline(stoIn, line);
    EXPECT_EQ(line, "version=1");
    std::getline(stoIn, line);
    EXPECT_EQ(line, "nRows=5");
}

TEST(InverseController, BadSetupIsAnError) {
    PlanarArmModel arm;
    EXPECT_THROW(InverseController(arm.getSystem(), arm.getActuators(), {}), Error);
    InverseController::Options options;
    options.rate_Hz = 0;
    LandmarkTarget target{arm.getHandLandmark(), circle(kCentre_m, kRadius_m), 1.0};
    EXPECT_THROW(InverseController(arm.getSystem(), arm.getActuators(), {target}, options), Error);
}

// Settings out of range are an Error naming the setting and the value, before any work.
void expectOptionError(const InverseController::Options& options, const std::string& fragment) {
    PlanarArmModel arm;
    LandmarkTarget target{arm.getHandLandmark(), circle(kCentre_m, kRadius_m), 1.0};
    try {
        InverseController(arm.getSystem(), arm.getActuators(), {target}, options);
        ADD_FAILURE() << "no error for " << fragment;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(InverseController, OptionsOutOfRangeAreAnError) {
    const double nan = std::nan("");
    for (const double accuracy : {0.0, 1.0, 10.0, -1e-4, nan, HUGE_VAL}) {
        InverseController::Options options;
        options.integratorAccuracy = accuracy;  // SimTK asserted (and aborted) for these
        expectOptionError(options, "integrator accuracy must lie in (0, 1)");
    }
    for (const double rate : {0.0, -100.0, nan, HUGE_VAL}) {
        InverseController::Options options;
        options.rate_Hz = rate;
        expectOptionError(options, "control rate");
    }
    InverseController::Options options;
    options.naturalFrequency_radps = nan;
    expectOptionError(options, "naturalFrequency_radps");
    options = InverseController::Options();
    options.smoothness = HUGE_VAL;
    expectOptionError(options, "smoothness");
    options = InverseController::Options();
    options.maxPositionError_m = 0;
    expectOptionError(options, "maxPositionError_m");
    options = InverseController::Options();
    options.maxIntegratorStepsPerInterval = 0;
    expectOptionError(options, "maxIntegratorStepsPerInterval");
    options = InverseController::Options();
    options.maxBodyAngularSpeed_radps = 0;
    expectOptionError(options, "maxBodyAngularSpeed_radps");
}

// A run in which a body turns faster than the limit stops at the start of that interval, with
// the body and its speed in the reason, and keeps the steps before it: here a limit below the
// speeds the arm reaches following the circle from rest stands in for a model that has blown
// up.
TEST(InverseController, BodyTurningFasterThanTheLimitStopsTheRun) {
    PlanarArmModel arm;
    LandmarkTarget target{arm.getHandLandmark(), circle(kCentre_m, kRadius_m), 1.0};
    Eigen::Vector3d p, v, a;
    target.target->calcTarget(0, p, v, a);
    InverseController::Options options;
    options.warn = [](const std::string&) {};
    double fastest_radps = 0;
    options.observeStep = [&](const SimTK::State& s, TrackingStep&) {
        fastest_radps = std::max(fastest_radps, arm.calcLargestAngularSpeed_radps(s));
    };
    SimTK::State state = arm.makeState();
    arm.setHandState(state, p, Eigen::Vector3d::Zero());
    {
        InverseController controller(arm.getSystem(), arm.getActuators(), {target}, options);
        controller.initializeActivations(state);
        const ControlRunResult free = controller.run(state, 0.5);
        ASSERT_TRUE(free.completed) << free.stopReason;
    }
    ASSERT_LT(fastest_radps, kDefaultMaxBodyAngularSpeed_radps);  // the default lets it run
    state = arm.makeState();
    arm.setHandState(state, p, Eigen::Vector3d::Zero());
    // a limit between the start's speeds and the fastest later on
    const double start_radps = arm.calcLargestAngularSpeed_radps(state);
    ASSERT_GT(fastest_radps, 1.1 * start_radps);
    options.maxBodyAngularSpeed_radps = 0.5 * (start_radps + fastest_radps);
    InverseController controller(arm.getSystem(), arm.getActuators(), {target}, options);
    controller.initializeActivations(state);
    const ControlRunResult limited = controller.run(state, 0.5);
    EXPECT_FALSE(limited.completed);
    EXPECT_NE(limited.stopReason.find("the model ran away"), std::string::npos)
        << limited.stopReason;
    EXPECT_NE(limited.stopReason.find("turns at"), std::string::npos) << limited.stopReason;
    EXPECT_GE(limited.steps, 1);
    EXPECT_LT(limited.steps, 50);
    // the state is the last accepted one, within the limit, and every accepted step is logged
    EXPECT_NEAR(state.getTime(), 0.01 * limited.steps, 1e-12);
    EXPECT_EQ(static_cast<int>(limited.log.getSteps().size()), limited.steps + 1);
    arm.getSystem().realize(state, SimTK::Stage::Velocity);
    EXPECT_EQ(findRunawayBody(arm.getSystem(), state, options.maxBodyAngularSpeed_radps), "");
}

// The integrator's step count per interval is recorded, and a run whose intervals need more
// internal steps than the limit stops at the interval's start with the reason instead of
// grinding on: here a limit below what the arm needs at a tight accuracy stands in for a model
// that has diverged.
TEST(InverseController, IntervalNeedingMoreIntegratorStepsThanTheLimitStopsTheRun) {
    PlanarArmModel arm;
    LandmarkTarget target{arm.getHandLandmark(), circle(kCentre_m, kRadius_m), 1.0};
    Eigen::Vector3d p, v, a;
    target.target->calcTarget(0, p, v, a);
    InverseController::Options options;
    options.integratorAccuracy = 1e-8;
    options.warn = [](const std::string&) {};
    SimTK::State state = arm.makeState();
    arm.setHandState(state, p, v);
    int needed = 0;
    {
        InverseController controller(arm.getSystem(), arm.getActuators(), {target}, options);
        controller.initializeActivations(state);
        const ControlRunResult free = controller.run(state, 0.2);
        ASSERT_TRUE(free.completed) << free.stopReason;
        needed = free.maxIntegratorStepsPerInterval;
        EXPECT_GE(free.integratorSteps, free.steps);
        EXPECT_LE(free.integratorSteps, static_cast<long long>(free.steps) * needed);
        std::printf("%lld RK-Merson steps in %d intervals, at most %d in one\n",
                    free.integratorSteps, free.steps, needed);
    }
    ASSERT_GE(needed, 2) << "the arm needs a single step per interval: no limit to go below";
    options.maxIntegratorStepsPerInterval = needed - 1;
    state = arm.makeState();
    arm.setHandState(state, p, v);
    InverseController controller(arm.getSystem(), arm.getActuators(), {target}, options);
    controller.initializeActivations(state);
    const ControlRunResult limited = controller.run(state, 0.2);
    EXPECT_FALSE(limited.completed);
    EXPECT_NE(limited.stopReason.find("maxIntegratorStepsPerInterval"), std::string::npos)
        << limited.stopReason;
    EXPECT_NE(limited.stopReason.find("diverged"), std::string::npos) << limited.stopReason;
    EXPECT_LT(limited.steps, 20);
    // the state is the last valid one: the start of the interval that needed too many steps
    EXPECT_NEAR(state.getTime(), 0.01 * limited.steps, 1e-12);
    EXPECT_LE(limited.maxIntegratorStepsPerInterval, needed - 1);
}

TEST(InverseController, EndTimeMustBeFiniteLaterAndWithinTheStepLimit) {
    // an end time that used to give 0 steps (int overflow, NaN or the past) and a "completed"
    // run with an empty log
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    LandmarkTarget target{arm.getHandLandmark(), circle(kCentre_m, kRadius_m), 1.0};
    InverseController controller(arm.getSystem(), arm.getActuators(), {target});
    for (const double end : {0.0, -1.0, std::nan(""), HUGE_VAL, 1e9}) {
        try {
            controller.run(state, end);
            ADD_FAILURE() << "no error for an end time of " << end;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(end == 1e9 ? "control steps" : "end time"),
                      std::string::npos)
                << e.what();
        }
        EXPECT_EQ(state.getTime(), 0.0);
    }
}

}  // namespace
}  // namespace shellmuscle

namespace shellmuscle {
namespace {

// sum over steps and muscles of |a_k - a_(k-1)|
double activationVariation(const TrackingLog& log) {
    double v = 0;
    for (size_t k = 1; k < log.getSteps().size(); ++k) {
        v += (log.getSteps()[k].activations - log.getSteps()[k - 1].activations).lpNorm<1>();
    }
    return v;
}

TEST(InverseController, SmoothnessWeightReducesActivationChanges) {
    double variation[2], rmse[2];
    const double weights[2] = {0.0, 100.0};
    for (int run = 0; run < 2; ++run) {
        PlanarArmModel arm;
        SimTK::State state = arm.makeState();
        LandmarkTarget target{arm.getHandLandmark(), circle(kCentre_m, kRadius_m), 1.0};
        Eigen::Vector3d p, v, a;
        target.target->calcTarget(0, p, v, a);
        arm.setHandState(state, p, v);
        InverseController::Options options;
        options.smoothness = weights[run];
        InverseController controller(arm.getSystem(), arm.getActuators(), {target}, options);
        controller.initializeActivations(state);
        const ControlRunResult result = controller.run(state, 1.0);
        variation[run] = activationVariation(result.log);
        rmse[run] = result.log.calcRmsError_m(0);
    }
    std::printf("activation variation %.4f (s = 0) vs %.4f (s = 100); RMSE %.4f vs %.4f mm\n",
                variation[0], variation[1], 1e3 * rmse[0], 1e3 * rmse[1]);
    EXPECT_LT(variation[1], variation[0]);
    EXPECT_LE(rmse[1], kMaxRmse_m);
}

}  // namespace
}  // namespace shellmuscle
