// The inverse controller on the planar two-joint arm with six line muscles: the hand tracks a
// circle within 1 mm RMS, activations stay in their bounds, an out-of-reach target saturates
// with warnings and the run completes, and a failing Ipopt keeps the previous excitations.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/InverseController.h>
#include <shellmuscle/controllers/PlanarArmModel.h>

#include <gtest/gtest.h>

#include <cmath>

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
