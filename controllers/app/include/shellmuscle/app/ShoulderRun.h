#pragma once
/// @file
/// One inverse-controlled simulation of the shoulder, as `shellmuscle run` and the Python module
/// do it: the model, the targets of an activity or a trial, the controller, the per-step record
/// with the glenohumeral force, the frames, and the figures of the summary.

#include <shellmuscle/bodies/scenario/Scenario.h>
#include <shellmuscle/controllers/inverse/InverseController.h>

#include <Eigen/Core>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace shellmuscle::app {

/// What to run.
struct RunOptions {
    /// A built-in activity (getBuiltInActivities()), a `.trc` marker trial or a `.mot`
    /// coordinate file of an OpenSim model.
    std::string input = "abduction";
    /// "default": the embedded default model as ReducedShoulderModel (girdle welded, the
    /// humerus on a ball at the glenohumeral centre, seven surface muscles).
    std::string model = "default";
    /// The OpenSim model whose coordinates a `.mot` holds (its forward kinematics gives the
    /// targets); empty: --model when that is an `.osim` file.
    std::string motionModel;
    /// A clinical scenario applied to the model before it is built (applyScenario: paralysed
    /// regions, torn muscles removed, the reverse arthroplasty's moved joint with its muscles
    /// regenerated, transfers); healthy by default.
    Scenario scenario;
    double handLoad_kg = 0;  ///< mass held in the hand (kg, >= 0): a weight m g at the hand
    /// Simulated time (s): an activity's duration (0 = its default) or the length of a trial's
    /// window from trialStart_s (0 = to the trial's end).
    double duration_s = 0;
    double amplitude = 1;     ///< scales an activity's angles, in (0, 1.5]
    double trialStart_s = 0;  ///< start of a trial's window (s)
    int threads = 1;          ///< threads of the muscles' per-step work (>= 1)
    /// Inverse-control rate (Hz, in [10, 1000]; InverseController::Options::rate_Hz). The
    /// activation follows the controller's command one control step late, so a trial whose
    /// coordinates change abruptly between frames (an IK solution's jumps) is tracked closer at
    /// a higher rate, at proportionally more wall time.
    double controlRate_Hz = 100;
    /// Each muscle's strength from its PCSA at 0.35 MPa (SurfaceMuscleOptions::
    /// physiologicalStrength, kPhysiologicalSigmaMax_Pa) instead of the uniform 1 MPa sheets.
    bool physiologicalStrength = false;
    /// Muscles to keep, by name (empty = all of the model).
    std::vector<std::string> muscles;
    /// Output folder; empty: write nothing (the Python module's in-memory runs).
    std::string out = "results";
    int vtpFrames = 10;  ///< .vtp frames after t = 0, evenly spaced (>= 0)
    int pictures = 3;    ///< pictures of the shoulder (frames evenly spaced, >= 0)
    bool plots = true;   ///< PNG and SVG plots
    /// The full shoulder instead of the reduced one: free clavicle and scapula, the seven
    /// surface muscles and the girdle's line stand-ins at sigma_max 1 MPa, tracking a `.trc`
    /// trial on the default model from its markers registered on the thorax
    /// (runFullShoulderTrial; the scapula's landmarks tracked too). No pictures.
    bool freeGirdle = false;
    /// A test of the run's numerical guard (s; < 0 = off): every target is NaN after this time,
    /// so the run stops at the first control step after it and is written as a partial run.
    double nanTargetAfter_s = -1;
};

/// Figures of a run (summary.json).
struct RunSummary {
    std::string input, model, scenario;
    std::vector<std::string> landmarks;
    std::vector<double> rmse_mm, maxError_mm;  ///< per landmark
    int steps = 0, saturatedSteps = 0, failedSteps = 0;
    bool completed = false;
    std::string stopReason;
    std::vector<std::string> muscles;
    std::vector<double> peakActivation;  ///< per muscle
    double peakGhForce_N = 0, meanGhForce_N = 0;
    double simulated_s = 0, wall_s = 0, buildWall_s = 0;
    double realTimeFactor = 0;  ///< simulated over wall time of the controlled run
    /// RK-Merson's internal steps over the run and the most in one control interval
    long long integratorSteps = 0;
    int maxIntegratorStepsPerInterval = 0;
    std::vector<std::string> notes;
    std::vector<std::string> files;  ///< written, relative to the output folder
};

/// The outcome of runShoulder.
struct RunOutcome {
    ControlRunResult control;
    RunSummary summary;
};

/// Hooks of a run: progress (simulated time, saturated steps so far) and messages.
struct RunCallbacks {
    std::function<void(double total_s)> start;
    std::function<void(double t_s, int saturated)> progress;
    std::function<void(double t_s, int saturated, bool completed)> finish;
    std::function<void(const std::string&)> message;
};

/// The per-step columns beyond the tracking log's (TrackingLog::setExtraColumnNames): the
/// glenohumeral force on the humerus in glenoid axes (gh_force_N, gh_compression_N,
/// gh_shear_superior_N, gh_shear_anterior_N, gh_angle_deg, gh_rim_ratio, gh_outside_rim),
/// humerothoracic and scapulothoracic ISB angles (deg), and each muscle's insertion force
/// (force_<muscle>_N).
std::vector<std::string> makeRunColumnNames(const std::vector<std::string>& muscles);

/// Builds the model, the targets and the inverse controller and runs it, writing (when
/// options.out is set) run.csv, run.sto, run.pvd with its .vtp frames, summary.json, the plots
/// and the pictures. A run that stops early is written as far as it went, its per-step record
/// as run_partial.csv and run_partial.sto (no run.csv), and flagged in summary.json
/// (completed false, stop_reason naming the value and the time).
/// @throws shellmuscle::Error for bad input: an unknown activity or model, a file that cannot
///         be read or is malformed (the .trc or .mot and its model are read before the model is
///         built), a marker the model lacks, bad option values
RunOutcome runShoulder(const RunOptions& options, const RunCallbacks& callbacks = {});

/// RMS of the `<landmark>_error` column of a run.csv (m), for checks of the summary.
/// @throws shellmuscle::Error for a missing file or column
double calcCsvRmsError_m(const std::string& csvPath, const std::string& landmark);

}  // namespace shellmuscle::app
