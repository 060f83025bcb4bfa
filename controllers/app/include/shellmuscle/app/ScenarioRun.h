#pragma once
/// @file
/// A clinical scenario against the intact shoulder, as `shellmuscle scenario` and the Python
/// module do it: the same activity run on both (runShoulder), then the differences of the
/// activations, the glenohumeral force and the range of motion.

#include <shellmuscle/app/ShoulderRun.h>
#include <shellmuscle/bodies/scenario/Scenario.h>

#include <string>
#include <vector>

namespace shellmuscle::app {

/// The scenario kinds of the command, each applied to the muscles named (`muscles`):
/// "paralysis" (each muscle's activation scaled by `activationScale` over the whole muscle;
/// default muscle infraspinatus), "tear" (the tendon of each muscle's role torn, the muscle
/// removed; default supraspinatus), "rsa" (reverse arthroplasty, with a tear of the muscles'
/// roles if any are named), "transfer" (pectoralis major transfer onto the subscapularis
/// footprint with the subscapularis tear: the parts are those named, default the clavicular).
/// Every predefined name (Scenario::getPredefinedNames: "tear_ssp", "rsa_tear_massive", ...) is
/// also accepted, without muscles.
std::vector<std::string> getScenarioKinds();

/// The scenario `name` (a kind of getScenarioKinds or a predefined name) on `muscles`.
/// @throws shellmuscle::Error naming the scenario for an unknown one (listing the known ones),
///         naming the muscle for one without a role of that kind, or for muscles given to a
///         predefined scenario; activationScale outside [0, 1]
Scenario makeCommandScenario(const std::string& name, const std::vector<std::string>& muscles,
                             double activationScale = 0);

/// What to compare.
struct ScenarioRunOptions {
    /// The activity and the settings of both runs; run.scenario is the scenario, run.out the
    /// comparison's folder (the runs write into its intact/ and <scenario>/ subfolders).
    RunOptions run;
    /// Range of motion: the highest humerothoracic elevation at a step where every landmark is
    /// within this distance of its target (m, > 0).
    double romTolerance_m = 5e-3;
};

/// The figures of one run that the comparison uses.
struct ScenarioRunFigures {
    RunSummary summary;
    double rangeOfMotion_deg = 0;        ///< see ScenarioRunOptions::romTolerance_m
    std::vector<double> meanActivation;  ///< per muscle of summary.muscles
};

/// One muscle's activations in both runs (NaN where the scenario removed the muscle).
struct MuscleComparison {
    std::string muscle;
    double intactPeak = 0, scenarioPeak = 0, intactMean = 0, scenarioMean = 0;
    /// Spearman's rho of the two activation series over the steps both runs have (NaN when
    /// either is constant or the muscle is removed).
    double spearman = 0;
};

/// The comparison (summary.json of the comparison folder).
struct ScenarioComparison {
    std::string scenario, scenarioDescription, activity;
    std::string scenarioFolder;         ///< getScenarioRunFolderName of the scenario
    RunOutcome intactRun, scenarioRun;  ///< the two runs with their per-step logs
    ScenarioRunFigures intact, changed;
    std::vector<MuscleComparison> muscles;
    /// Mean glenohumeral force magnitude over the steps both runs tracked (N), and their count.
    double intactTrackedMeanGhForce_N = 0, scenarioTrackedMeanGhForce_N = 0;
    int commonTrackedSteps = 0;
    bool completed = false;          ///< both runs completed
    std::vector<std::string> files;  ///< written, relative to the comparison folder
};

/// The comparison as summary.json holds it: the scenario, each run's figures ("intact",
/// "with_scenario": completed, steps, saturated steps, range of motion, GH force peak and mean,
/// RMSE, muscles, notes) and "difference" (scenario minus intact: range of motion, GH force
/// peak, mean and mean over the steps both tracked, and per muscle the peak and mean activations
/// with Spearman's rho; null where a muscle was removed).
std::string formatScenarioComparisonJson(const ScenarioComparison& comparison);

/// The folder name of a run of the comparison: "intact", or the scenario's name with path
/// separators replaced.
std::string getScenarioRunFolderName(const Scenario& scenario);

/// Runs options.run on the intact shoulder and with options.run.scenario applied, writes each
/// run's outputs (runShoulder) into <out>/intact/ and <out>/<scenario>/, and the comparison into
/// <out>/summary.json and <out>/plots/ (compare_gh_force, compare_activations (the
/// difference per muscle),
/// compare_elevation, each .png and .svg). The scenario is checked against the model (its
/// muscles and roles) before either run.
/// @throws shellmuscle::Error for bad input (runShoulder's, an unknown muscle of the scenario,
///         romTolerance_m not > 0)
ScenarioComparison runScenarioComparison(const ScenarioRunOptions& options,
                                         const RunCallbacks& callbacks = {});

}  // namespace shellmuscle::app
