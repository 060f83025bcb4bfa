// The full default shoulder with its girdle locked at the rest posture and the seven surface
// muscles, raising the epicondyles by 60 deg about the scapular-plane normal through the
// humeral head centre in 3 s (after a 0.3 s hold) under the inverse controller: on a rigid
// glenohumeral ball it tracks like the reduced shoulder; on the default soft joint (the head on
// its translational spring) it does not. The second half records the open problem of the full
// shoulder (docs/results.md, "Full shoulder"): it fails when that stops being true, so that the
// reason is re-examined and the assertion changed.

#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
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
    const Eigen::Vector3d c = toEigen(humerus.findStationLocationInGround(
        state, toVec3(model->getDescription().humeralHead.p_HCentre_m)));
    const Eigen::Vector3d AA = model->findLandmarkLocationInGround(state, "scapula", "AA");
    const Eigen::Vector3d TS = model->findLandmarkLocationInGround(state, "scapula", "TS");
    const Eigen::Vector3d AI = model->findLandmarkLocationInGround(state, "scapula", "AI");
    Eigen::Vector3d axis = (TS - AA).cross(AI - AA).normalized();
    const Eigen::Vector3d EM = model->findLandmarkLocationInGround(state, "humerus", "EM");
    const Eigen::Vector3d EL = model->findLandmarkLocationInGround(state, "humerus", "EL");
    if (axis.cross(0.5 * (EM + EL) - c).z() < 0)  // right side: the elbow rises laterally
        axis = -axis;
    MinimumJerkAngle angle;
    angle.amplitude_rad = 60 * M_PI / 180;
    angle.duration_s = 3;
    angle.start_s = 0.3;
    std::vector<LandmarkTarget> targets;
    for (const char* name : {"EM", "EL"})
        targets.push_back(
            {Landmark{name, humerus.getMobilizedBodyIndex(),
                      model->getLandmarkStation("humerus", name)},
             std::make_shared<RotatedPointTarget>(
                 c, axis, model->findLandmarkLocationInGround(state, "humerus", name), angle),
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
    return out;
}

TEST(FullShoulderJoint, LockedGirdleOnABallTracksSixtyDegreesAndTheSoftJointDoesNot) {
    const ElevationRun ball = raiseWithLockedGirdle(GlenohumeralJointType::Ball);
    const ElevationRun soft = raiseWithLockedGirdle(GlenohumeralJointType::Soft);
    std::printf(
        "locked girdle, 60 deg in 3 s: Ball %d of %d steps saturated, RMSE %.4g mm, max "
        "%.4g mm; soft joint %d saturated, RMSE %.4g mm, max %.4g mm\n",
        ball.saturated, ball.steps, 1e3 * ball.rmsError_m, 1e3 * ball.maxError_m, soft.saturated,
        1e3 * soft.rmsError_m, 1e3 * soft.maxError_m);
    ASSERT_TRUE(ball.completed);
    EXPECT_EQ(ball.saturated, 0);
    EXPECT_LT(ball.maxError_m, 0.2e-3);
    // the open problem: the soft joint loses the arm in the same motion
    ASSERT_TRUE(soft.completed);
    EXPECT_GT(soft.maxError_m, 10 * ball.maxError_m);
    EXPECT_GT(soft.maxError_m, 1e-3);
}

}  // namespace
}  // namespace shellmuscle
