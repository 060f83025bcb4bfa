// The full default shoulder raising the epicondyles by 60 deg in the scapular plane in 3 s
// (after a 0.3 s hold) under the inverse controller.
// - Girdle locked at the rest posture, the seven surface muscles alone: on a rigid
//   glenohumeral ball it tracks like the reduced shoulder; on the default soft joint it tracks
//   as well, its error the head's translation on the joint's spring (which turning the arm
//   cannot take out along the humerus).
// - Free girdle (clavicle and scapula on their capsules, ligaments and thorax contact), the
//   eight line stand-ins of the scapulothoracic muscles, physiological muscle strength, the
//   scapula gliding on the thorax by a third of the elevation: the humerus and the scapula
//   follow their targets within the full-shoulder issue's trial bounds.

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/bodies/skeleton/SurfaceMuscles.h>
#include <shellmuscle/controllers/activities/FullShoulderOutputs.h>
#include <shellmuscle/controllers/actuators/CompositeActuatorModel.h>
#include <shellmuscle/controllers/actuators/GirdleStandIns.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/forward/ForwardController.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/FullShoulderElevation.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <gtest/gtest.h>

#include <algorithm>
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

// The configuration of `examples/shoulder --settle-passive 1 --hold 0.3 --end 4.6 --angle 60
// --duration 3 --scapula-glide --scapula-weight 0.3 --physiological` (docs/results.md, "Full
// shoulder"): every damping of the passive stabilisers ten times its default (the example's
// --damping-scale, for the girdle's fast modes), a passive settling of 1 s, then 60 deg in 3 s
// and a 1.3 s hold at the top (`angle_deg` instead of 60 for the example's --angle).
// `standInsAsSheets`: girdle stand-ins replaced by their surface sheets
// (getDefaultGirdleSheetsReplacing()). `worstScapula_m`: the largest error of a scapula landmark
// at any step (the humerus' is 2 mm).
void checkFreeGirdleTracks(double angle_deg, const std::vector<std::string>& standInsAsSheets,
                           double worstScapula_m) {
    FullShoulderOptions options;
    options.physiologicalStrength = true;
    options.sigmaMax_Pa = kPhysiologicalSigmaMax_Pa;
    options.skeleton.passive = options.skeleton.passive.withDampingScaledBy(10);
    if (!standInsAsSheets.empty()) {
        options.muscleNames = getDefaultCuffAndDeltoidMuscleNames();
        const std::vector<std::string> sheets = getDefaultGirdleSheetsFor(standInsAsSheets);
        options.muscleNames.insert(options.muscleNames.end(), sheets.begin(), sheets.end());
    }
    auto model = FullShoulderModel::makeDefault(options);
    LineMuscleActuatorModel lines(model->getMatterSubsystem(),
                                  model->updSkeleton().updForceSubsystem());
    addDefaultGirdleStandIns(*model, lines, 1, 1, standInsAsSheets);
    SimTK::State state = model->initializeState();
    {
        // passive settling: every excitation 0 for 1 s
        const ShellMuscleActuatorModel shells(model->getMuscles(),
                                              ShellMuscleActuatorModel::Options());
        const CompositeActuatorModel actuators({&shells, &lines});
        std::vector<std::string> names;
        for (int i = 0; i < actuators.getNumActuators(); ++i)
            names.push_back(actuators.getActuatorName(i));
        const ExcitationTable table(names, Eigen::VectorXd::Zero(1),
                                    Eigen::MatrixXd::Zero(static_cast<int>(names.size()), 1));
        ForwardController settle(model->getSystem(), actuators, table, {}, 100, 1e-4);
        ASSERT_TRUE(settle.run(state, 1.0).completed);
    }
    model->getSystem().realize(state, SimTK::Stage::Velocity);
    FullShoulderElevationOptions eo;
    eo.angle_rad = angle_deg * M_PI / 180;
    eo.duration_s = 3;
    eo.start_s = state.getTime() + 0.3;
    eo.scapulaWeight = 0.3;
    const FullShoulderElevation elevation = makeFullShoulderElevation(*model, state, eo);

    ShellMuscleActuatorModel::Options shellOptions;
    shellOptions.activationStep = 2e-3;
    const ShellMuscleActuatorModel shells(model->getMuscles(), shellOptions);
    const CompositeActuatorModel actuators({&shells, &lines});
    const FullShoulderOutputs outputs(*model);
    InverseController::Options co;
    co.integratorAccuracy = 1e-4;
    co.prediction = InverseController::Prediction::ImplicitStep;
    co.warn = [](const std::string&) {};
    co.bodyNames = model->getBodyNames();
    co.extraColumnNames = outputs.getColumnNames();
    co.observeStep = [&outputs](const SimTK::State& s, TrackingStep& step) {
        step.extraValues = outputs.calc(s);
    };
    InverseController controller(model->getSystem(), actuators, elevation.targets, co);
    controller.initializeActivations(state);
    const ControlRunResult r = controller.run(state, state.getTime() + 4.6);
    ASSERT_TRUE(r.completed) << r.stopReason;
    for (const ControlEvent& e : r.events)
        if (e.status == StepStatus::SolverFailed)
            std::printf("t = %.3f s: %s\n", e.time_s, e.message.c_str());
    EXPECT_EQ(r.solverFailedSteps, 0);
    const TrackingLog& log = r.log;
    ASSERT_EQ(log.getLandmarkNames().size(), 5u);
    double worstHumerus = 0, worstScapula = 0;
    std::vector<double> rms(5);
    for (int l = 0; l < 5; ++l) {
        rms[l] = log.calcRmsError_m(l);
        double worstOfLandmark = 0;
        for (size_t k = 0; k < log.getSteps().size(); ++k)
            worstOfLandmark = std::max(worstOfLandmark, log.calcError_m(k, l));
        double& worst = l < 2 ? worstHumerus : worstScapula;
        worst = std::max(worst, worstOfLandmark);
        std::printf("%s: RMSE %.4g mm, max %.4g mm\n", log.getLandmarkNames()[l].c_str(),
                    1e3 * rms[l], 1e3 * worstOfLandmark);
    }
    std::printf("%d of %d steps above the residual threshold\n", r.saturatedSteps, r.steps);
    // the full-shoulder issue's trial bounds: humerus 2 mm, scapula 4 mm RMSE
    EXPECT_LE(rms[0], 2e-3);  // EM
    EXPECT_LE(rms[1], 2e-3);  // EL
    for (int l = 2; l < 5; ++l)
        EXPECT_LE(rms[l], 4e-3) << log.getLandmarkNames()[l];
    // no landmark is ever lost, and the humerus reaches the top and stays there
    EXPECT_LE(worstHumerus, 2e-3);
    EXPECT_LE(worstScapula, worstScapula_m);
    const size_t last = log.getSteps().size() - 1;
    EXPECT_LE(std::max(log.calcError_m(last, 0), log.calcError_m(last, 1)), 1e-3);

    // the per-step outputs: the humerus rises by the angle (within 5 %), the scapula turns
    // upward by about the third the targets give it, the joint is compressed throughout
    const std::vector<std::string>& names = log.getExtraColumnNames();
    auto column = [&](const char* name) {
        const auto it = std::find(names.begin(), names.end(), name);
        EXPECT_NE(it, names.end()) << name;
        return static_cast<Eigen::Index>(it - names.begin());
    };
    const Eigen::Index elevation_c = column("humerus_elevation_deg");
    const Eigen::Index upward_c = column("scapula_lateral_rotation_deg");
    const Eigen::Index compression_c = column("gh_compression_N");
    const Eigen::Index clavicle_c = column("clavicle_elevation_deg");
    const TrackingStep& first = log.getSteps().front();
    const TrackingStep& end = log.getSteps().back();
    const double rise_deg = end.extraValues[elevation_c] - first.extraValues[elevation_c];
    const double upward_deg = std::abs(end.extraValues[upward_c] - first.extraValues[upward_c]);
    std::printf(
        "humerothoracic elevation +%.2f deg, scapular upward rotation %.2f deg, clavicle "
        "elevation %+.2f deg\n",
        rise_deg, upward_deg, end.extraValues[clavicle_c] - first.extraValues[clavicle_c]);
    EXPECT_NEAR(rise_deg, angle_deg, 0.05 * angle_deg);
    EXPECT_NEAR(upward_deg, angle_deg / 3, 4);
    double leastCompression_N = 1e300;
    for (const TrackingStep& step : log.getSteps()) {
        ASSERT_EQ(step.extraValues.size(), static_cast<Eigen::Index>(names.size()));
        ASSERT_TRUE(step.extraValues.allFinite()) << "t = " << step.time_s;
        leastCompression_N = std::min(leastCompression_N, step.extraValues[compression_c]);
    }
    EXPECT_GT(leastCompression_N, 0);
}

TEST(FullShoulderJoint, FreeGirdleWithPhysiologicalMusclesTracksSixtyDegrees) {
    checkFreeGirdleTracks(60, {}, 2e-3);
}

// 90 deg in the same 3 s, the girdle's upward rotators (stand-ins), the middle deltoid and the
// supraspinatus at their bounds through much of the rise; the scapula landmarks within the
// trials' RMSE bound of 4 mm at every step.
TEST(FullShoulderJoint, FreeGirdleWithPhysiologicalMusclesTracksNinetyDegrees) {
    checkFreeGirdleTracks(90, {}, 4e-3);
}

// The same with the lower upward rotators as surface sheets instead of their line stand-ins: the
// serratus anterior's inferior part on the ribcage (under the blade, to the inferior angle) and
// the trapezius' ascending part (from the thoracic spine to the root of the scapular spine).
TEST(FullShoulderJoint, FreeGirdleWithSerratusAndTrapeziusSheetsTracksSixtyDegrees) {
    checkFreeGirdleTracks(60, {"serratus_anterior_lower", "trapezius_ascending"}, 2e-3);
}

// The clavicle's ISB angles of FullShoulderOutputs take their documented signs: lifting the
// lateral end about the SC joint raises clavicle_elevation_deg, moving it forward raises
// clavicle_protraction_deg.
TEST(FullShoulderOutputs, ClavicleAnglesTakeTheirSigns) {
    FullShoulderOptions options;
    options.surfaceMuscles = false;
    auto model = FullShoulderModel::makeDefault(options);
    SimTK::State state = model->initializeState();
    model->getSystem().realize(state, SimTK::Stage::Dynamics);
    const FullShoulderOutputs outputs(*model);
    const std::vector<std::string>& names = outputs.getColumnNames();
    const auto index = [&](const char* name) {
        return std::find(names.begin(), names.end(), name) - names.begin();
    };
    const Eigen::VectorXd rest = outputs.calc(state);
    const SimTK::MobilizedBody& clavicle =
        model->getMatterSubsystem().getMobilizedBody(model->getBodyIndex("clavicle"));
    const SimTK::Rotation R_GC0 = clavicle.getBodyRotation(state);
    // the SC ball's parent frame is the thorax (ground at rest): turn the clavicle in ground
    const SimTK::Rotation R_GF = clavicle.getInboardFrame(state).R();
    const SimTK::Rotation R_CM = clavicle.getOutboardFrame(state).R();
    const auto turned = [&](const SimTK::Rotation& R_G) {
        SimTK::State s = state;
        clavicle.setQToFitRotation(s, ~R_GF * (R_G * R_GC0) * R_CM);
        model->getSystem().realize(s, SimTK::Stage::Dynamics);
        return Eigen::VectorXd(outputs.calc(s));
    };
    // the lateral end (the clavicle's z) up: about the thorax' x for a right shoulder
    const Eigen::Vector3d z_G = toEigen(R_GC0.z());
    const double sideSign = z_G.z() > 0 ? 1 : -1;
    const SimTK::Rotation up(-sideSign * 0.1, SimTK::XAxis);
    const SimTK::Rotation forward(sideSign * 0.1, SimTK::YAxis);
    const Eigen::VectorXd lifted = turned(up);
    const Eigen::VectorXd protracted = turned(forward);
    std::printf("clavicle: elevation %.3f -> %.3f deg, protraction %.3f -> %.3f deg\n",
                rest[index("clavicle_elevation_deg")], lifted[index("clavicle_elevation_deg")],
                rest[index("clavicle_protraction_deg")],
                protracted[index("clavicle_protraction_deg")]);
    EXPECT_GT(lifted[index("clavicle_elevation_deg")], rest[index("clavicle_elevation_deg")] + 4);
    EXPECT_GT(protracted[index("clavicle_protraction_deg")],
              rest[index("clavicle_protraction_deg")] + 4);
}

}  // namespace
}  // namespace shellmuscle
