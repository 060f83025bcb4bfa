// The reduced shoulder (without muscles, so no generation) and the abduction targets: rest pose,
// ball about the GH centre, target derivatives, the abduction axis' sign, the .trc targets.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>

#include "support/SharedData.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace shellmuscle {
namespace {

std::unique_ptr<ReducedShoulderModel> makeBareModel() {
    return std::make_unique<ReducedShoulderModel>(loadDefaultShoulderModel(),
                                                  std::vector<GeneratedMuscle>{},
                                                  std::vector<MuscleSegmentDefinition>{});
}

TEST(ReducedShoulderModel, RestPoseMatchesTheDescriptionAndTheBallTurnsAboutGh) {
    auto model = makeBareModel();
    SimTK::State state = model->initializeState();
    const ShoulderModelDescription& d = model->getDescription();
    for (const char* bone : {bone::kScapula, bone::kHumerus, bone::kForearm}) {
        for (const auto& [name, p_B] : d.getBone(bone).landmarks_B_m) {
            const Eigen::Vector3d expected = d.getBone(bone).X_TB * p_B;
            EXPECT_LT((model->findLandmarkLocationInGround(state, bone, name) - expected).norm(),
                      1e-12)
                << bone << "/" << name;
        }
    }
    // 4 quaternion q, 3 u: only the ball moves
    EXPECT_EQ(state.getNU(), 3);
    const Eigen::Vector3d c = model->getGlenohumeralCentre_G_m();
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d em0 = model->findLandmarkLocationInGround(state, bone::kHumerus, "EM");
    const Eigen::Vector3d hc0 = model->findLandmarkLocationInGround(state, bone::kForearm, "HC");
    setHumerusRotation(*model, state, R);
    model->getSystem().realize(state, SimTK::Stage::Position);
    EXPECT_LT(
        (model->findLandmarkLocationInGround(state, bone::kHumerus, "EM") - (c + R * (em0 - c)))
            .norm(),
        1e-12);
    EXPECT_LT(
        (model->findLandmarkLocationInGround(state, bone::kForearm, "HC") - (c + R * (hc0 - c)))
            .norm(),
        1e-12);
    EXPECT_LT((model->findLandmarkLocationInGround(state, bone::kHumerus, "GH") - c).norm(), 1e-12);
    EXPECT_THROW(model->getBodyIndex("pelvis"), Error);
    EXPECT_THROW(model->getLandmarkStation(bone::kHumerus, "XX"), Error);
}

TEST(ReducedShoulderModel, RejectsUnknownMuscleNames) {
    ReducedShoulderOptions options;
    options.muscleNames = {"deltoid_middle"};
    EXPECT_THROW(ReducedShoulderModel(loadDefaultShoulderModel(), {}, {}, options), Error);
}

TEST(ReducedShoulderModel, RejectsOptimalFibreStretchOfUnknownMuscle) {
    ReducedShoulderOptions options;
    options.optimalFibreStretch["deltoid_middle"] = 0.9;
    try {
        ReducedShoulderModel(loadDefaultShoulderModel(), {}, {}, options);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("optimal fibre stretch for 'deltoid_middle'"),
                  std::string::npos)
            << e.what();
    }
}

TEST(ShoulderAbduction, MinimumJerkEndsAtRestAndDerivativesMatch) {
    const MinimumJerkAngle m{M_PI / 2, 0.5, 3.0};
    double th, w, al;
    m.calc(0.2, th, w, al);
    EXPECT_EQ(th, 0);
    m.calc(3.5, th, w, al);
    EXPECT_NEAR(th, M_PI / 2, 1e-15);
    EXPECT_EQ(w, 0);
    m.calc(2.0, th, w, al);
    EXPECT_NEAR(th, M_PI / 4, 1e-12);  // symmetric about the midpoint
    const double h = 1e-5;
    for (double t : {0.9, 1.7, 3.1}) {
        double thp, wp, alp, thm, wm, alm;
        m.calc(t + h, thp, wp, alp);
        m.calc(t - h, thm, wm, alm);
        m.calc(t, th, w, al);
        EXPECT_NEAR(w, (thp - thm) / (2 * h), 1e-8);
        EXPECT_NEAR(al, (wp - wm) / (2 * h), 1e-7);
    }
}

TEST(ShoulderAbduction, RotatedPointTargetDerivativesAndScapularPlaneAxis) {
    auto model = makeBareModel();
    const ScapularPlaneAbduction task = makeScapularPlaneAbduction(*model, M_PI / 2, 3.0);
    ASSERT_EQ(task.targets.size(), 2u);
    EXPECT_NEAR(task.axis_G.norm(), 1, 1e-12);
    // the scapular plane of the default model lies anterior of the frontal plane
    EXPECT_GT(task.planeAngleFromFrontal_deg, 15);
    EXPECT_LT(task.planeAngleFromFrontal_deg, 50);
    const double h = 1e-5;
    Eigen::Vector3d p, v, a, pp, vp, ap, pm, vm, am;
    for (double t : {0.7, 1.5, 2.6}) {
        task.targets[0].target->calcTarget(t, p, v, a);
        task.targets[0].target->calcTarget(t + h, pp, vp, ap);
        task.targets[0].target->calcTarget(t - h, pm, vm, am);
        EXPECT_LT((v - (pp - pm) / (2 * h)).norm(), 1e-8);
        EXPECT_LT((a - (vp - vm) / (2 * h)).norm(), 1e-7);
        EXPECT_NEAR((p - task.centre_G_m).norm(),
                    (model->getDescription().getBone(bone::kHumerus).landmarks_B_m.at("EM") -
                     model->getDescription().humeralHead.p_HCentre_m)
                        .norm(),
                    1e-12);
    }
    // at 90 deg the elbow is lateral of GH (right shoulder: +z) and about level with it
    Eigen::Vector3d em, el;
    task.targets[0].target->calcTarget(3.0, em, v, a);
    task.targets[1].target->calcTarget(3.0, el, v, a);
    const Eigen::Vector3d arm = 0.5 * (em + el) - task.centre_G_m;
    EXPECT_GT(arm.z(), 0.5 * arm.norm());
    EXPECT_LT(std::abs(arm.y()), 0.35 * arm.norm());
}

TEST(ShoulderAbduction, MarkerTrialTargets) {
    const std::string path =
        shellmuscle::test::getSharedDataPath("thoracoscapular-seth2019/markers/ABD01.trc").string();
    SHELLMUSCLE_REQUIRE_SHARED_DATA(path);
    auto model = makeBareModel();
    MarkerAbductionOptions options;
    options.start_s = 3.0;
    options.end_s = 4.6;
    const MarkerAbduction trial = makeMarkerAbduction(*model, path, options);
    EXPECT_NEAR(trial.duration_s, 1.6, 1e-9);
    EXPECT_GT(trial.scale, 0.8);
    EXPECT_LT(trial.scale, 1.5);
    EXPECT_LT(trial.registration.rmsResidual_m, 0.03);
    // EM - EL at the model's scale is the scaled measured width; the initial rotation fits both
    EXPECT_LT(trial.initialFitResidual_m, 0.02);
    EXPECT_GT(trial.maxElevation_deg, trial.startElevation_deg + 40);
    Eigen::Vector3d p, v, a;
    trial.targets[0].target->calcTarget(0.5, p, v, a);
    EXPECT_TRUE(p.allFinite() && v.allFinite() && a.allFinite());
    // on the model's own landmarks the first targets are reachable exactly
    MarkerAbductionOptions onModel = options;
    onModel.modelLandmarks = true;
    const MarkerAbduction fitted = makeMarkerAbduction(*model, path, onModel);
    EXPECT_LT(fitted.initialFitResidual_m, 1e-9);
    EXPECT_NEAR(fitted.maxElevation_deg, trial.maxElevation_deg, 2.0);
    options.end_s = 2.0;  // window before the start
    EXPECT_THROW(makeMarkerAbduction(*model, path, options), Error);
    EXPECT_THROW(makeMarkerAbduction(*model, "/no/such/file.trc", {}), Error);
}

}  // namespace
}  // namespace shellmuscle
