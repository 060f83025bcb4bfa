// The Python module `shellmuscle`: models, activities and runs of the shoulder, with the per-step
// results as NumPy arrays and the summary as a dict.

#include <shellmuscle/Error.h>
#include <shellmuscle/app/ModelInfo.h>
#include <shellmuscle/app/ScenarioRun.h>
#include <shellmuscle/app/ShoulderRun.h>
#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/opensim/ImportedSurfaceMuscles.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>
#include <shellmuscle/controllers/activities/ShoulderActivity.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace py = pybind11;
using namespace shellmuscle;

namespace {

ShoulderModelDescription loadDescription(const std::string& model) {
    if (model == "default")
        return loadDefaultShoulderModel();
    if (!std::filesystem::exists(model))
        throw Error(model + ": no such file (use 'default' or an OpenSim .osim file)");
    return OpenSimShoulderImporter().importFile(model);
}

py::dict describeModel(const std::string& model) {
    const ShoulderModelDescription d = loadDescription(model);
    py::dict out;
    out["name"] = d.name;
    std::vector<std::string> bones;
    py::dict landmarks;
    for (const BoneDescription& b : d.bones) {
        bones.push_back(b.name);
        std::vector<std::string> names;
        for (const auto& l : b.landmarks_B_m)
            names.push_back(l.first);
        landmarks[py::str(b.name)] = names;
    }
    out["bones"] = bones;
    out["landmarks"] = landmarks;
    std::vector<std::string> muscles;
    if (model == "default") {
        for (const MuscleSegmentDefinition& m :
             MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), d))
            muscles.push_back(m.name);
    } else {
        for (const MusclePathDescription& p : d.musclePaths)
            muscles.push_back(p.name);
    }
    out["muscles"] = muscles;
    // the surface muscles a run builds: the default set, or the imported cuff and deltoid paths
    std::vector<std::string> run;
    if (model == "default")
        run = getDefaultCuffAndDeltoidMuscleNames();
    else
        for (const std::string& p : getThoracoscapularCuffAndDeltoidPaths())
            if (std::find(muscles.begin(), muscles.end(), p) != muscles.end())
                run.push_back(p);
    out["run_muscles"] = run;
    return out;
}

py::list listActivities() {
    py::list out;
    for (const ShoulderActivityDefinition& d : getBuiltInActivities()) {
        py::dict a;
        a["name"] = d.name;
        a["title"] = d.title;
        a["description"] = d.description;
        a["reference"] = d.reference;
        a["default_duration_s"] = d.defaultDuration_s;
        py::dict ranges;
        const auto r = d.calcRanges();
        for (int k = 0; k < kNumActivityDofs; ++k)
            ranges[toString(static_cast<ActivityDof>(k))] =
                py::make_tuple(r[k].min_deg, r[k].max_deg);
        a["ranges_deg"] = ranges;
        out.append(a);
    }
    return out;
}

// the run's per-step table: time, then the CSV's numeric columns (status as its code)
py::dict runToPython(const app::RunOutcome& outcome) {
    const TrackingLog& log = outcome.control.log;
    std::vector<std::string> columns = {"time"};
    for (const std::string& l : log.getLandmarkNames()) {
        for (const char* a : {"_x", "_y", "_z"})
            columns.push_back(l + a);
        for (const char* a : {"_x", "_y", "_z"})
            columns.push_back(l + "_target" + a);
        columns.push_back(l + "_error");
    }
    for (const std::string& n : log.getActuatorNames())
        columns.push_back("excitation_" + n);
    for (const std::string& n : log.getActuatorNames())
        columns.push_back("activation_" + n);
    columns.insert(columns.end(), log.getExtraColumnNames().begin(),
                   log.getExtraColumnNames().end());
    columns.push_back("status");
    const size_t steps = log.getSteps().size();
    py::array_t<double> data({steps, columns.size()});
    auto d = data.mutable_unchecked<2>();
    for (size_t k = 0; k < steps; ++k) {
        const TrackingStep& s = log.getSteps()[k];
        size_t c = 0;
        d(k, c++) = s.time_s;
        for (size_t l = 0; l < log.getLandmarkNames().size(); ++l) {
            for (int i = 0; i < 3; ++i)
                d(k, c++) = s.landmarks_G_m[3 * l + i];
            for (int i = 0; i < 3; ++i)
                d(k, c++) = s.targets_G_m[3 * l + i];
            d(k, c++) = log.calcError_m(k, static_cast<int>(l));
        }
        for (Eigen::Index i = 0; i < s.excitations.size(); ++i)
            d(k, c++) = s.excitations[i];
        for (Eigen::Index i = 0; i < s.activations.size(); ++i)
            d(k, c++) = s.activations[i];
        for (size_t i = 0; i < log.getExtraColumnNames().size(); ++i)
            d(k, c++) = static_cast<Eigen::Index>(i) < s.extraValues.size()
                            ? s.extraValues[static_cast<Eigen::Index>(i)]
                            : std::nan("");
        d(k, c++) = static_cast<double>(static_cast<int>(s.status));
    }
    const app::RunSummary& s = outcome.summary;
    py::dict summary;
    summary["input"] = s.input;
    summary["model"] = s.model;
    summary["completed"] = s.completed;
    summary["stop_reason"] = s.stopReason;
    summary["steps"] = s.steps;
    summary["saturated_steps"] = s.saturatedSteps;
    summary["failed_steps"] = s.failedSteps;
    py::dict rmse, maxError, peak;
    for (size_t l = 0; l < s.landmarks.size(); ++l) {
        rmse[py::str(s.landmarks[l])] = s.rmse_mm[l];
        maxError[py::str(s.landmarks[l])] = s.maxError_mm[l];
    }
    for (size_t m = 0; m < s.muscles.size(); ++m)
        peak[py::str(s.muscles[m])] = s.peakActivation[m];
    summary["rmse_mm"] = rmse;
    summary["max_error_mm"] = maxError;
    summary["peak_activation"] = peak;
    summary["gh_force_peak_N"] = s.peakGhForce_N;
    summary["gh_force_mean_N"] = s.meanGhForce_N;
    summary["simulated_s"] = s.simulated_s;
    summary["wall_s"] = s.wall_s;
    summary["real_time_factor"] = s.realTimeFactor;
    summary["integrator_steps"] = s.integratorSteps;
    summary["max_integrator_steps_per_interval"] = s.maxIntegratorStepsPerInterval;
    summary["notes"] = s.notes;
    summary["files"] = s.files;
    py::dict result;
    result["columns"] = columns;
    result["data"] = data;
    result["summary"] = summary;
    return result;
}

py::dict run(const std::string& input, const std::string& model, const std::string& motionModel,
             double duration_s, double amplitude, double handLoad_kg, double trialStart_s,
             int threads, const std::vector<std::string>& muscles, const std::string& out,
             int vtpFrames, int pictures, bool plots, double controlRate_Hz) {
    app::RunOptions o;
    o.input = input;
    o.model = model;
    o.motionModel = motionModel;
    o.duration_s = duration_s;
    o.amplitude = amplitude;
    o.handLoad_kg = handLoad_kg;
    o.trialStart_s = trialStart_s;
    o.threads = threads;
    o.muscles = muscles;
    o.out = out;
    o.vtpFrames = vtpFrames;
    o.pictures = pictures;
    o.plots = plots;
    o.controlRate_Hz = controlRate_Hz;
    app::RunOutcome outcome;
    {
        py::gil_scoped_release release;
        outcome = app::runShoulder(o);
    }
    return runToPython(outcome);
}

py::dict runScenario(const std::string& scenario, const std::vector<std::string>& muscles,
                     double activationScale, const std::string& activity, double duration_s,
                     double amplitude, double handLoad_kg, int threads, double romTolerance_m,
                     const std::string& out, int vtpFrames, int pictures, bool plots) {
    app::ScenarioRunOptions o;
    o.run.scenario = app::makeCommandScenario(scenario, muscles, activationScale);
    o.run.input = activity;
    o.run.duration_s = duration_s;
    o.run.amplitude = amplitude;
    o.run.handLoad_kg = handLoad_kg;
    o.run.threads = threads;
    o.run.out = out;
    o.run.vtpFrames = vtpFrames;
    o.run.pictures = pictures;
    o.run.plots = plots;
    o.romTolerance_m = romTolerance_m;
    app::ScenarioComparison c;
    {
        py::gil_scoped_release release;
        c = app::runScenarioComparison(o);
    }
    py::dict result;
    result["intact"] = runToPython(c.intactRun);
    result["scenario"] = runToPython(c.scenarioRun);
    result["comparison"] =
        py::module_::import("json").attr("loads")(app::formatScenarioComparisonJson(c));
    return result;
}

}  // namespace

PYBIND11_MODULE(shellmuscle, m) {
    m.doc() =
        "shellmuscle: the human shoulder with muscles as thin B-spline shells. run() simulates "
        "an activity or a trial with the inverse controller and returns the per-step table "
        "('columns', 'data' as a NumPy array) and the 'summary' dict.";
    py::register_exception<Error>(m, "Error", PyExc_ValueError);
    m.def("activities", &listActivities,
          "The built-in activities: name, title, description, reference, default duration, "
          "joint ranges (deg).");
    m.def("describe_model", &describeModel, py::arg("model") = "default",
          "Bones, landmarks per bone and muscles of 'default' or an .osim file (run_muscles: "
          "those a run builds as surface muscles).");
    m.def(
        "model_info",
        [](const std::string& model) {
            std::ostringstream out;
            app::printModelInfo(model, out);
            return out.str();
        },
        py::arg("model") = "default", "The text of `shellmuscle info`.");
    m.def("run", &run, py::arg("input") = "abduction", py::arg("model") = "default",
          py::arg("motion_model") = "", py::arg("duration_s") = 0.0, py::arg("amplitude") = 1.0,
          py::arg("hand_load_kg") = 0.0, py::arg("trial_start_s") = 0.0, py::arg("threads") = 1,
          py::arg("muscles") = std::vector<std::string>{}, py::arg("out") = "",
          py::arg("vtp_frames") = 10, py::arg("pictures") = 3, py::arg("plots") = true,
          py::arg("control_rate_hz") = 100.0,
          "Runs an activity, a .trc or a .mot (as `shellmuscle run`); out='' writes no files. "
          "Returns {'columns': [...], 'data': ndarray (steps x columns), 'summary': {...}}.");
    m.def("run_scenario", &runScenario, py::arg("scenario"),
          py::arg("muscles") = std::vector<std::string>{}, py::arg("activation_scale") = 0.0,
          py::arg("activity") = "abduction", py::arg("duration_s") = 0.0,
          py::arg("amplitude") = 1.0, py::arg("hand_load_kg") = 0.0, py::arg("threads") = 1,
          py::arg("rom_tolerance_m") = 5e-3, py::arg("out") = "", py::arg("vtp_frames") = 5,
          py::arg("pictures") = 2, py::arg("plots") = true,
          "A clinical scenario against the intact shoulder (as `shellmuscle scenario`): "
          "'paralysis', 'tear', 'rsa', 'transfer' with muscles, or a predefined name. Returns "
          "{'intact': run, 'scenario': run, 'comparison': {...}} with each run as run() "
          "returns it and the comparison as the command's summary.json.");
}
