// Motion-capture trials of Seth et al. 2019 tracked by the default full shoulder in one call
// (runFullShoulderTrial): the free clavicle and scapula follow the subject's markers registered
// on the thorax. Needs ../shared/data.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/activities/FullShoulderTrialRun.h>

#include "support/SharedData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace shellmuscle {
namespace {

std::string trialPath(const std::string& name) {
    return test::getSharedDataPath("thoracoscapular-seth2019/markers/" + name + ".trc").string();
}

Eigen::Index columnIndex(const TrackingLog& log, const std::string& name) {
    const std::vector<std::string>& names = log.getExtraColumnNames();
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return it - names.begin();
}

// The trial's bounds of the full-shoulder issue: RMSE of EM and EL <= 2 mm, of AA, TS and AI
// <= 4 mm; no failed step; the joint compressed at every step; returns the largest
// humerothoracic elevation.
double expectTracked(const FullShoulderTrialRun& run) {
    const ControlRunResult& r = run.result;
    EXPECT_TRUE(r.completed) << r.stopReason;
    EXPECT_EQ(r.solverFailedSteps, 0);
    const TrackingLog& log = r.log;
    EXPECT_EQ(log.getLandmarkNames().size(), 5u);
    for (int l = 0; l < 5; ++l) {
        std::printf("%s RMSE %.3f mm\n", log.getLandmarkNames()[l].c_str(),
                    1e3 * log.calcRmsError_m(l));
        EXPECT_LE(log.calcRmsError_m(l), l < 2 ? 2e-3 : 4e-3) << log.getLandmarkNames()[l];
    }
    const Eigen::Index compression = columnIndex(log, "gh_compression_N");
    const Eigen::Index elevation = columnIndex(log, "humerus_elevation_deg");
    double least = INFINITY, highest = -INFINITY;
    for (const TrackingStep& step : log.getSteps()) {
        EXPECT_TRUE(step.extraValues.allFinite()) << "t = " << step.time_s;
        least = std::min(least, step.extraValues[compression]);
        highest = std::max(highest, step.extraValues[elevation]);
    }
    std::printf(
        "%d of %d steps saturated; GH compression at least %.1f N; elevation up to %.1f "
        "deg\n",
        r.saturatedSteps, r.steps, least, highest);
    EXPECT_GT(least, 0);
    return highest;
}

// SHRUG01, the whole trial: the scapula and clavicle rise by about 4 cm and come back.
TEST(FullShoulderTrialRun, Shrug01TracksTheFreeGirdle) {
    const std::filesystem::path out =
        std::filesystem::temp_directory_path() / "shellmuscle-trial-run-test";
    std::filesystem::remove_all(out);
    FullShoulderTrialRunOptions options;
    options.trcPath = trialPath("SHRUG01");
    options.outDirectory = out.string();
    options.vtpFrames = 2;
    const FullShoulderTrialRun run = runFullShoulderTrial(options);
    expectTracked(run);
    EXPECT_NEAR(run.trial.duration_s, 4.6, 0.02);
    for (const char* file : {"run.csv", "run.sto", "run.pvd", "run_scapula_00002.vtp"})
        EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
    std::filesystem::remove_all(out);
}

// ABD01's raise from the hanging arm to about 117 deg (3.0-5.2 s of the trial), the scapula
// turning upward with it.
TEST(FullShoulderTrialRun, Abd01RaiseTracksTheFreeGirdle) {
    FullShoulderTrialRunOptions options;
    options.trcPath = trialPath("ABD01");
    options.targets.start_s = 3.0;
    options.targets.end_s = 5.2;
    const FullShoulderTrialRun run = runFullShoulderTrial(options);
    EXPECT_GT(expectTracked(run), 110);
}

TEST(FullShoulderTrialRun, AMissingTrialIsAnErrorBeforeTheModelIsBuilt) {
    FullShoulderTrialRunOptions options;
    options.trcPath = "/no/such/trial.trc";
    try {
        runFullShoulderTrial(options);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/no/such/trial.trc"), std::string::npos) << e.what();
    }
    options.trcPath = trialPath("SHRUG01");
    options.sigmaMax_Pa = -1;
    EXPECT_THROW(runFullShoulderTrial(options), Error);
}

}  // namespace
}  // namespace shellmuscle
