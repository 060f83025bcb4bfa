#pragma once
/// @file
/// Clinical-scenario studies: independent cases (scenario x activity x model) run with the same
/// controller settings, each writing the outputs of a normal run, and a merge step that gathers
/// them into comparison tables shaped like the dissertation's Tables 4.1, 4.2 and 5.3-5.10. The
/// cases run as local processes, or as a Slurm job array / GNU parallel job list.

#include <shellmuscle/bodies/model/DefaultMuscles.h>

#include <string>
#include <vector>

namespace shellmuscle {

/// One case of a study.
struct StudyCase {
    std::string scenario;  ///< a Scenario::makePredefined name
    /// "flexion" (anterior flexion about the thorax's mediolateral axis through the COR),
    /// "abduction" (scapular plane), a trial of the thoracoscapular data set by name ("FLX01")
    /// or a .trc file.
    std::string activity;
    std::string model = "default";
    /// "<scenario>__<activity>__<model>" with path separators and dots of a file name replaced.
    std::string getId() const;
};

/// Settings shared by every case of a study (the same controller settings for all).
struct StudySettings {
    std::vector<std::string> scenarios = {"healthy"};
    std::vector<std::string> activities = {"flexion"};
    /// "default" (the embedded model; the only one ReducedShoulderModel runs on today).
    std::string model = "default";
    /// Output folder: cases/<id>/ per case, tables/ after the merge, jobs.txt, study.sbatch.
    std::string out = "scenario_study";
    /// The reference case of the comparisons.
    std::string reference = "healthy";
    /// Synthetic activities: angle (deg), duration (s) of the minimum-jerk rotation.
    double angle_deg = 90, duration_s = 3;
    /// Simulated time (s); <= 0: the activity's duration (a trial: its window).
    double end_s = -1;
    /// Trials: window (s) and the folder of the named trials.
    double trialStart_s = 0, trialEnd_s = 1e300;
    std::string trialDirectory;
    /// Trials: targets = the model's own EM and EL rotated by the subject's humerus rotation
    /// (MarkerAbductionOptions::modelLandmarks), reachable by the rigid humerus of every scenario
    /// (the RSA's lowered one too); false: the registered markers themselves.
    bool trialModelLandmarks = true;
    /// Controller and model settings (see examples/abduction).
    double integratorAccuracy = 1e-4;
    double sigmaMax_Pa = 1e6;
    int threads = 1;
    /// Range of motion: the highest elevation reached at a control step where EM and EL are
    /// both within this distance (m) of their targets.
    double romTolerance_m = 5e-3;
    /// Activation threshold of "active" (co-activation tables).
    double activeThreshold = 0.01;
    /// A scenario role the muscle set lacks is a note instead of an error.
    bool allowMissingMuscles = false;
    /// The default model's muscles (muscleNames; empty: the rotator cuff and deltoid, see
    /// makeDefaultScenarioInputs) and their cache.
    DefaultMuscleOptions muscles;
};

/// What one case did (also written to cases/<id>/summary.csv).
struct StudyCaseResult {
    StudyCase studyCase;
    bool completed = false;
    std::string stopReason;
    int steps = 0, saturatedSteps = 0;
    /// Highest thoracohumeral elevation (deg, of the COR -> epicondyle midpoint from the
    /// thorax's -y axis) reached while tracked (StudySettings::romTolerance_m), and the highest
    /// elevation of the targets.
    double rangeOfMotion_deg = 0, targetMaxElevation_deg = 0;
    double wallTime_s = 0;
    std::vector<std::string> notes;
};

/// Every scenario x activity of `settings`, in that order.
std::vector<StudyCase> makeStudyCases(const StudySettings& settings);

/// Runs one case: applies the scenario to the model (regenerating muscles as applyScenario
/// does), builds the ReducedShoulderModel, tracks the activity with the InverseController, and
/// writes into <out>/cases/<id>/: tracking.csv / .sto (TrackingLog), samples.csv (per control
/// step: time, status, elevation, EM and EL, activations, glenohumeral force in glenoid axes from
/// the ball's reaction) and summary.csv. A case that cannot be built or stops early is written
/// with completed = 0 and the reason, not thrown.
StudyCaseResult runStudyCase(const StudyCase& studyCase, const StudySettings& settings);

/// A column of cases/<id>/samples.csv of a case that ran (e.g. "gh_compression_N",
/// "activation_supraspinatus"); empty if the case has no such column.
/// @throws shellmuscle::Error when the file cannot be read
std::vector<double> readStudyCaseColumn(const StudyCase& studyCase, const StudySettings& settings,
                                        const std::string& column);

/// Writes <out>/jobs.txt (one shell command line per case: `commandPrefix --case <scenario>
/// --case-activity <activity> --case-model <model>`, its output to cases/<id>/log.txt),
/// <out>/study.sbatch (a Slurm job array over jobs.txt), <out>/run_parallel.sh (GNU parallel over
/// jobs.txt, then the merge) and <out>/merge.sh (`commandPrefix --merge`). `commandPrefix` is the
/// program and the shared flags. Returns the path of jobs.txt.
std::string writeStudyJobs(const std::vector<StudyCase>& cases, const StudySettings& settings,
                           const std::string& commandPrefix);

/// Runs the lines of a job file as shell commands, at most `jobs` at a time (>= 1); returns the
/// number of lines that failed.
int runStudyJobs(const std::string& jobsPath, int jobs);

/// Gathers <out>/cases/*/ into <out>/tables/: range_of_motion.csv (Table 4.1),
/// gh_force.csv (over every control step and over those tracked within romTolerance_m) and
/// gh_force_difference.csv (Tables 4.2, 5.10), gh_outside_rim.csv,
/// landmark_distance.csv (5.3), activation_difference.csv (5.5, 5.6; against the reference and,
/// when the study has it, the SSC tear), spearman_muscles.csv, spearman_vs_reference.csv (5.8,
/// 5.9), coactivation.csv (5.7). Returns the number of cases merged.
/// @throws shellmuscle::Error when a case's files cannot be read
int mergeStudy(const StudySettings& settings);

/// The study end to end as the example program and the command line run it: writes the job
/// files (writeStudyJobs with `executable` and `sharedFlags`, the flags every case shares), runs
/// every case in at most `jobs` local processes, then the merge. Returns 0 when every case
/// completed, 2 otherwise.
int runScenarioStudy(const StudySettings& settings, const std::string& executable,
                     const std::string& sharedFlags, int jobs);

}  // namespace shellmuscle
