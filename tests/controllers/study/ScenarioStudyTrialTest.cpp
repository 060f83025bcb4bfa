// A study case on a motion-capture trial runs to its end with sane joint forces: the FLX01 window
// with the pectoralis major in the default model, healthy and after a subscapularis tear. With the
// stepper's exact tangent both cases lost the arm within one control interval at about 1.15 s
// into the window (the humerus at hundreds of rad/s, docs/results.md "Runaway runs and
// compressed sheets").

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/controllers/study/ScenarioStudy.h>

#include "support/SharedData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace shellmuscle {
namespace {

StudySettings makeFlx01Settings() {
    StudySettings s;
    s.activities = {"FLX01"};
    s.trialDirectory = test::getSharedDataPath("thoracoscapular-seth2019/markers").string();
    s.trialStart_s = 0.8;
    s.trialEnd_s = 3.2;
    s.muscles.muscleNames = getDefaultCuffAndDeltoidMuscleNames();
    for (const char* n :
         {"pectoralis_major_clavicular", "pectoralis_major_sternal", "pectoralis_major_costal"})
        s.muscles.muscleNames.push_back(n);
    s.out = (std::filesystem::temp_directory_path() / "shellmuscle_flx01_study_test").string();
    return s;
}

void checkCaseRunsTheWindow(const std::string& scenario) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(test::getSharedDataPath("thoracoscapular-seth2019/markers"));
    const StudySettings settings = makeFlx01Settings();
    const StudyCase studyCase{scenario, "FLX01", "default"};
    const StudyCaseResult r = runStudyCase(studyCase, settings);
    ASSERT_TRUE(r.completed) << r.stopReason;
    EXPECT_EQ(r.steps, 240);  // 2.4 s at 100 Hz
    const std::vector<double> force_N = readStudyCaseColumn(studyCase, settings, "gh_magnitude_N");
    ASSERT_EQ(force_N.size(), 241u);
    double largest_N = 0;
    for (const double f : force_N) {
        ASSERT_TRUE(std::isfinite(f));
        largest_N = std::max(largest_N, f);
    }
    std::printf("%s: range of motion %.1f deg, %d of %d steps saturated, largest GH force %.0f N\n",
                scenario.c_str(), r.rangeOfMotion_deg, r.saturatedSteps, r.steps, largest_N);
    // 2 kN: about the 238 %BW peak of instrumented implants in strenuous tasks (Bergmann et al.
    // 2011) for an 85 kg adult, far below the kilonewtons of a lost arm
    EXPECT_LT(largest_N, 2000);
    EXPECT_GT(r.rangeOfMotion_deg, 60);
}

TEST(ScenarioStudyTrial, Flx01WindowWithThePectoralisMajorRunsHealthy) {
    checkCaseRunsTheWindow("healthy");
}

TEST(ScenarioStudyTrial, Flx01WindowWithThePectoralisMajorRunsAfterASubscapularisTear) {
    checkCaseRunsTheWindow("tear_ssc");
}

}  // namespace
}  // namespace shellmuscle
