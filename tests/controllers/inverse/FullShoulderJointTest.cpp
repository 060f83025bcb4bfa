// The full default shoulder raising the epicondyles by 60 deg in the scapular plane in 3 s
// (after a 0.3 s hold) under the inverse controller.
// - Girdle locked at the rest posture, the seven surface muscles alone: on a rigid
//   glenohumeral ball it tracks like the reduced shoulder; on the default soft joint it tracks
//   as well, its error the head's translation on the joint's spring (which turning the arm
//   cannot take out along the humerus).

#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/FullShoulderElevation.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {
namespace {

struct ElevationRun {
    bool completed = false;
    int steps = 0, saturated = 0;
    double rmsError_m = 0, maxError_m = 0;
    double finalError_m = 0;        ///< the larger of EM's and EL's at the end
    double finalTranslation_m = 0;  ///< of the head from its socket at the end
};

ElevationRun raiseWithLockedGirdle(GlenohumeralJointType joint) {
    FullShoulderOptions options;
    options.skeleton.glenohumeralJoint = joint;
    auto model = FullShoulderModel::makeDefault(options);
    SimTK::State state = model->initializeState();
    for (const char* bone : {"clavicle", "scapula"})
        model->getMatterSubsystem().getMobilizedBody(model->getBodyIndex(bone)).lock(state);
    model->getSystem().realize(state, SimTK::Stage::Position);

    const SimTK::MobilizedBody& humerus =
        model->getMatterSubsystem().getMobilizedBody(model->getBodyIndex("humerus"));
    const FullShoulderScapularPlane plane = calcFullShoulderScapularPlane(*model, state);
    MinimumJerkAngle angle;
    angle.amplitude_rad = 60 * M_PI / 180;
    angle.duration_s = 3;
    angle.start_s = 0.3;
    std::vector<LandmarkTarget> targets;
    for (const char* name : {"EM", "EL"})
        targets.push_back({Landmark{name, humerus.getMobilizedBodyIndex(),
                                    model->getLandmarkStation("humerus", name)},
                           std::make_shared<RotatedPointTarget>(
                               plane.centre_G_m, plane.axis_G,
                               model->findLandmarkLocationInGround(state, "humerus", name), angle),
                           1.0});
    ShellMuscleActuatorModel::Options shellOptions;
    shellOptions.activationStep = 2e-3;
    const ShellMuscleActuatorModel actuators(model->getMuscles(), shellOptions);
    InverseController::Options co;
    co.integratorAccuracy = 1e-4;
    co.prediction = InverseController::Prediction::ImplicitStep;
    co.warn = [](const std::string&) {};
    co.bodyNames = model->getBodyNames();
    InverseController controller(model->getSystem(), actuators, targets, co);
    controller.initializeActivations(state);
    const ControlRunResult r = controller.run(state, 3.6);
    ElevationRun out;
    out.completed = r.completed;
    out.steps = static_cast<int>(r.log.getSteps().size());
    out.saturated = r.saturatedSteps;
    out.rmsError_m = std::max(r.log.calcRmsError_m(0), r.log.calcRmsError_m(1));
    for (size_t k = 0; k < r.log.getSteps().size(); ++k)
        for (int l = 0; l < 2; ++l)
            out.maxError_m = std::max(out.maxError_m, r.log.calcError_m(k, l));
    const size_t last = r.log.getSteps().size() - 1;
    out.finalError_m = std::max(r.log.calcError_m(last, 0), r.log.calcError_m(last, 1));
    model->getSystem().realize(state, SimTK::Stage::Acceleration);
    out.finalTranslation_m = model->calcGlenohumeralForce(state).displacement_m.norm();
    return out;
}

TEST(FullShoulderJoint, LockedGirdleTracksSixtyDegreesOnTheBallAndOnTheSoftJoint) {
    const ElevationRun ball = raiseWithLockedGirdle(GlenohumeralJointType::Ball);
    const ElevationRun soft = raiseWithLockedGirdle(GlenohumeralJointType::Soft);
    std::printf(
        "locked girdle, 60 deg in 3 s: Ball %d of %d steps saturated, RMSE %.4g mm, max "
        "%.4g mm; soft joint %d saturated, RMSE %.4g mm, max %.4g mm, at the end %.4g mm with "
        "the head %.4g mm from its socket\n",
        ball.saturated, ball.steps, 1e3 * ball.rmsError_m, 1e3 * ball.maxError_m, soft.saturated,
        1e3 * soft.rmsError_m, 1e3 * soft.maxError_m, 1e3 * soft.finalError_m,
        1e3 * soft.finalTranslation_m);
    ASSERT_TRUE(ball.completed);
    EXPECT_EQ(ball.saturated, 0);
    EXPECT_LT(ball.maxError_m, 0.2e-3);
    ASSERT_TRUE(soft.completed);
    EXPECT_LT(soft.maxError_m, 1e-3);
    // what is left is the head's translation, not a lost arm
    EXPECT_LE(soft.finalError_m, soft.finalTranslation_m + ball.maxError_m);
}

}  // namespace
}  // namespace shellmuscle
