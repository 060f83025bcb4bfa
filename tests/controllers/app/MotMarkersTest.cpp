// `.mot` input: the markers of the thoracoscapular model (Seth et al. 2019) moved by the inverse
// kinematics of the ABD01 abduction (ik/ABD01.mot) through the model's forward kinematics, and a
// run of the reduced shoulder that follows the humerus of that IK.

#include <shellmuscle/app/MotMarkers.h>
#include <shellmuscle/app/ShoulderRun.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>
#include <shellmuscle/controllers/motion/MotFile.h>
#include <shellmuscle/controllers/motion/TrcFile.h>

#include <support/SharedData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace shellmuscle;

namespace {

const std::string kTsm = "thoracoscapular-seth2019/TSM_subject_noWeight.osim";
const std::string kAbd01Mot = "thoracoscapular-seth2019/ik/ABD01.mot";
const std::string kAbd01Trc = "thoracoscapular-seth2019/markers/ABD01.trc";
// A jump of the IK's axial rotation between two frames (deg), and how far from it the filtered
// target's acceleration reaches (s): the 6 Hz zero-lag filter spreads a step over about 0.1 s on
// either side.
constexpr double kAxialJump_deg = 1;
constexpr double kJumpReach_s = 0.12;

}  // namespace

TEST(MotMarkers, TranslationalCoordinatesOfTheThoracoscapularModel) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(test::getSharedDataPath(kTsm));
    const OpenSimModel model = readOpenSimModel(test::getSharedDataPath(kTsm).string());
    const std::set<std::string> t = app::findTranslationalCoordinates(model);
    for (const char* c : {"ground_thorax_tx", "ground_thorax_ty", "ground_thorax_tz"})
        EXPECT_TRUE(t.count(c)) << c;
    for (const char* c : {"ground_thorax_rot_x", "shoulder_elv", "plane_elv", "axial_rot",
                          "scapula_abduction", "clav_elev", "elbow_flexion"})
        EXPECT_FALSE(t.count(c)) << c;
}

// The IK's model markers follow the measured ones within the IK's residual: a check that the
// coordinates are read with their units (degrees to radians for rotations only) and that the
// forward kinematics places every body. The humerus markers (gu, EpL, centelbow) are the ones a
// run follows.
TEST(MotMarkers, Abd01ModelMarkersFollowTheMeasuredMarkers) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(test::getSharedDataPath(kAbd01Mot));
    const OpenSimModel model = readOpenSimModel(test::getSharedDataPath(kTsm).string());
    const MotTable mot = readMotFile(test::getSharedDataPath(kAbd01Mot).string());
    std::vector<std::string> notes;
    const MarkerTrajectories fk = app::calcMotMarkerTrajectories(model, mot, &notes);
    const MarkerTrajectories trc = readTrcFile(test::getSharedDataPath(kAbd01Trc).string());
    ASSERT_EQ(fk.getNumFrames(), trc.getNumFrames());
    for (const char* name : {"gu", "EpL", "centelbow", "ij", "aa"}) {
        const Eigen::Matrix3Xd& a = fk.getPositions_m(fk.getMarkerIndex(name));
        const Eigen::Matrix3Xd& b = trc.getPositions_m(trc.getMarkerIndex(name));
        double sum = 0, worst = 0;
        int n = 0;
        for (int k = 0; k < fk.getNumFrames(); k += 10) {
            if (!b.col(k).allFinite())
                continue;
            const double e = (a.col(k) - b.col(k)).norm();
            sum += e * e;
            worst = std::max(worst, e);
            ++n;
        }
        const double rms = std::sqrt(sum / n);
        RecordProperty(std::string("rms_mm_") + name, std::to_string(1e3 * rms));
        std::cout << name << ": IK residual RMS " << 1e3 * rms << " mm, max " << 1e3 * worst
                  << " mm over " << n << " frames\n";
        EXPECT_LT(rms, 0.015) << name;
    }
}

// `shellmuscle run ABD01.mot --control-rate 200`: the reduced shoulder (girdle welded) follows the
// humerus of the IK from 3 s to 5 s of the trial, where the arm rises from rest at about 15 deg to
// 96 deg of elevation. At the sampled frames (every tenth frame of the .mot, 0.1 s apart) the
// simulated humerus' elevation is the IK's: the angle of the IK model's elbow centre from its GH
// centre (centelbow - gu) against the thorax' downward axis (centpxt8 - centijc7) of the same
// frame, computed here from the markers alone, and the simulated epicondyles are within 1 mm of
// their targets, tracked or saturated. The saturated steps (the posterior deltoid at its
// excitation bound, e.g. around the lift-off at 0.25 to 0.33 s) lie within 0.12 s of a jump of the
// IK's axial_rot (> 1 deg between frames; it holds for some frames and then jumps, 9.25 deg
// between two frames at 3.23 s where the median change is 0.014 deg, with smaller jumps of
// plane_elv and shoulder_elv in the same frames), which the 6 Hz filter turns into an angular
// acceleration that the default model's posterior deltoid (about 194 N at activation 1, the
// subject model's 1324 N) cannot give the arm. The rate is 200 Hz: the activation follows the
// command one control step late, and at the default 100 Hz the frame at 0.3 s is 1.08 mm off
// (docs/results.md); the test does not edit the data.
TEST(MotMarkers, Abd01RunReproducesTheIkHumerusLandmarks) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(test::getSharedDataPath(kAbd01Mot));
    app::RunOptions options;
    options.input = test::getSharedDataPath(kAbd01Mot).string();
    options.motionModel = test::getSharedDataPath(kTsm).string();
    options.trialStart_s = 3;
    options.duration_s = 2;
    options.controlRate_Hz = 200;
    options.out = "";
    const app::RunOutcome outcome = app::runShoulder(options);
    ASSERT_TRUE(outcome.summary.completed) << outcome.summary.stopReason;
    const TrackingLog& log = outcome.control.log;
    const auto& extra = log.getExtraColumnNames();
    const auto column = std::find(extra.begin(), extra.end(), "humerus_elevation_deg");
    ASSERT_NE(column, extra.end());
    const Eigen::Index elevationColumn = column - extra.begin();

    const OpenSimModel model = readOpenSimModel(test::getSharedDataPath(kTsm).string());
    const MarkerTrajectories fk = app::calcMotMarkerTrajectories(
        model, readMotFile(test::getSharedDataPath(kAbd01Mot).string()));
    auto marker = [&fk](const char* name) -> const Eigen::Matrix3Xd& {
        return fk.getPositions_m(fk.getMarkerIndex(name));
    };
    const Eigen::VectorXd& times = fk.getTimes_s();
    int sampled = 0, tracked = 0;
    double worstTracked_m = 0, worstSaturated_m = 0, worstElevation_deg = 0;
    const size_t stepsPerFrame = 20;  // 0.1 s at 200 Hz
    for (size_t k = 0; k < log.getSteps().size(); k += stepsPerFrame) {
        const TrackingStep& step = log.getSteps()[k];
        const double error_m = std::max(log.calcError_m(k, 0), log.calcError_m(k, 1));
        if (step.status == StepStatus::Tracked) {
            worstTracked_m = std::max(worstTracked_m, error_m);
            ++tracked;
        } else {
            worstSaturated_m = std::max(worstSaturated_m, error_m);
        }
        // the .mot frame at the step's trial time
        int f = 0;
        while (f + 1 < fk.getNumFrames() && times[f] < options.trialStart_s + step.time_s - 1e-9)
            ++f;
        ASSERT_NEAR(times[f], options.trialStart_s + step.time_s, 1e-6);
        const Eigen::Vector3d arm = marker("centelbow").col(f) - marker("gu").col(f);
        const Eigen::Vector3d down = marker("centpxt8").col(f) - marker("centijc7").col(f);
        const double ik_deg = std::acos(arm.normalized().dot(down.normalized())) * 180 / M_PI;
        const double sim_deg = step.extraValues[elevationColumn];
        worstElevation_deg = std::max(worstElevation_deg, std::abs(sim_deg - ik_deg));
        std::cout << "t " << step.time_s << " (" << toString(step.status) << "): IK elevation "
                  << ik_deg << " deg, simulated " << sim_deg << " deg; epicondyle error "
                  << 1e3 * error_m << " mm\n";
        ++sampled;
    }
    // the IK's jumps of axial rotation (> 1 deg between two frames) in the window
    const MotTable mot = readMotFile(test::getSharedDataPath(kAbd01Mot).string());
    const int axial = mot.findColumn("axial_rot");
    ASSERT_GE(axial, 0);
    std::vector<double> jumps_s;
    for (Eigen::Index r = 0; r + 1 < mot.times_s.size(); ++r) {
        const double t = mot.times_s[r + 1] - options.trialStart_s;
        if (t >= 0 && t <= options.duration_s &&
            std::abs(mot.values(r + 1, axial) - mot.values(r, axial)) > kAxialJump_deg)
            jumps_s.push_back(t);
    }
    int saturated = 0;
    for (const TrackingStep& step : log.getSteps()) {
        if (step.status == StepStatus::Tracked)
            continue;
        ++saturated;
        double nearest = 1e300;
        for (double j : jumps_s)
            nearest = std::min(nearest, std::abs(step.time_s - j));
        EXPECT_LE(nearest, kJumpReach_s) << "saturated step at " << step.time_s << " s";
    }
    std::cout << saturated << " saturated steps, " << jumps_s.size()
              << " jumps of the IK's axial rotation\n";
    EXPECT_EQ(sampled, 20);
    EXPECT_GE(tracked, 15);  // three quarters of the sampled frames at least
    EXPECT_LT(worstTracked_m, 1e-3);
    EXPECT_LT(worstSaturated_m, 1e-3);
    EXPECT_LT(worstElevation_deg, 1.5);
}
