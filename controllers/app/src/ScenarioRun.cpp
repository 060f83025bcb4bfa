#include <shellmuscle/Error.h>
#include <shellmuscle/app/RunPlots.h>
#include <shellmuscle/app/ScenarioRun.h>
#include <shellmuscle/bodies/scenario/ScenarioModel.h>
#include <shellmuscle/controllers/study/StudyStatistics.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace shellmuscle::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<MuscleRole>& getTearRoles() {
    static const std::vector<MuscleRole> roles = {MuscleRole::Supraspinatus,
                                                  MuscleRole::Infraspinatus,
                                                  MuscleRole::TeresMinor,
                                                  MuscleRole::Subscapularis,
                                                  MuscleRole::Deltoid,
                                                  MuscleRole::SerratusAnterior,
                                                  MuscleRole::PectoralisMajorClavicular,
                                                  MuscleRole::PectoralisMajorSternal};
    return roles;
}

// the role a muscle of any model belongs to, by its name
MuscleRole findRoleOfMuscle(const std::string& scenario, const std::string& muscle) {
    for (MuscleRole role : getTearRoles())
        if (!findMusclesOfRole(role, {muscle}).empty())
            return role;
    std::string known;
    for (MuscleRole role : getTearRoles())
        known += std::string(known.empty() ? "" : ", ") + getMuscleRoleAbbreviation(role);
    throw Error("scenario " + scenario + ": --muscle " + muscle +
                " is not a muscle a tear or transfer knows (roles " + known +
                ", found by name: supraspinatus, infraspinatus, teres_minor, subscapularis, "
                "deltoid..., serratus..., pectoralis major...)");
}

std::string joinNames(const std::vector<std::string>& names, const std::string& separator = ", ") {
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : separator) + n;
    return out;
}

// index of a per-step extra column (makeRunColumnNames)
Eigen::Index findExtraColumn(const TrackingLog& log, const std::string& name) {
    const std::vector<std::string>& names = log.getExtraColumnNames();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
        throw Error("runScenarioComparison: the run's log has no column " + name);
    return static_cast<Eigen::Index>(it - names.begin());
}

bool isWithin(const TrackingLog& log, size_t k, double tolerance_m) {
    for (size_t l = 0; l < log.getLandmarkNames().size(); ++l) {
        const double e = log.calcError_m(k, static_cast<int>(l));
        if (!(e <= tolerance_m))
            return false;
    }
    return true;
}

ScenarioRunFigures calcFigures(const RunOutcome& outcome, double romTolerance_m) {
    ScenarioRunFigures f;
    f.summary = outcome.summary;
    const TrackingLog& log = outcome.control.log;
    const Eigen::Index elevation = findExtraColumn(log, "humerus_elevation_deg");
    const std::vector<TrackingStep>& steps = log.getSteps();
    f.rangeOfMotion_deg = kNaN;
    for (size_t k = 0; k < steps.size(); ++k)
        if (steps[k].extraValues.size() > elevation && isWithin(log, k, romTolerance_m) &&
            !(steps[k].extraValues[elevation] <= f.rangeOfMotion_deg))
            f.rangeOfMotion_deg = steps[k].extraValues[elevation];
    f.meanActivation.assign(f.summary.muscles.size(), 0.0);
    for (const TrackingStep& s : steps)
        for (Eigen::Index m = 0; m < s.activations.size(); ++m)
            f.meanActivation[m] += s.activations[m] / steps.size();
    return f;
}

// one muscle's activation series (empty when the log lacks the muscle)
std::vector<double> getActivations(const RunOutcome& outcome, const std::string& muscle,
                                   size_t steps) {
    const std::vector<std::string>& names = outcome.summary.muscles;
    const auto it = std::find(names.begin(), names.end(), muscle);
    std::vector<double> out;
    if (it == names.end())
        return out;
    const Eigen::Index m = it - names.begin();
    for (size_t k = 0; k < steps; ++k)
        out.push_back(outcome.control.log.getSteps()[k].activations[m]);
    return out;
}

nlohmann::json toJson(double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
}

nlohmann::json toJson(const ScenarioRunFigures& f, const std::string& folder) {
    nlohmann::json j;
    j["folder"] = folder;
    j["completed"] = f.summary.completed;
    j["stop_reason"] = f.summary.stopReason;
    j["steps"] = f.summary.steps;
    j["saturated_steps"] = f.summary.saturatedSteps;
    j["range_of_motion_deg"] = toJson(f.rangeOfMotion_deg);
    j["gh_force_peak_N"] = f.summary.peakGhForce_N;
    j["gh_force_mean_N"] = f.summary.meanGhForce_N;
    for (size_t l = 0; l < f.summary.landmarks.size(); ++l)
        j["rmse_mm"][f.summary.landmarks[l]] = f.summary.rmse_mm[l];
    j["muscles"] = f.summary.muscles;
    j["wall_s"] = f.summary.wall_s;
    j["notes"] = f.summary.notes;
    return j;
}

}  // namespace

std::string formatScenarioComparisonJson(const ScenarioComparison& c) {
    const std::string scenarioFolder = c.scenarioFolder;
    nlohmann::json j;
    j["scenario"] = c.scenario;
    j["scenario_description"] = c.scenarioDescription;
    j["activity"] = c.activity;
    j["completed"] = c.completed;
    j["intact"] = toJson(c.intact, "intact");
    j["with_scenario"] = toJson(c.changed, scenarioFolder);
    nlohmann::json& d = j["difference"];  // scenario minus intact
    d["range_of_motion_deg"] = toJson(c.changed.rangeOfMotion_deg - c.intact.rangeOfMotion_deg);
    d["gh_force_peak_N"] = c.changed.summary.peakGhForce_N - c.intact.summary.peakGhForce_N;
    d["gh_force_mean_N"] = c.changed.summary.meanGhForce_N - c.intact.summary.meanGhForce_N;
    d["gh_force_mean_common_tracked_N"] =
        toJson(c.scenarioTrackedMeanGhForce_N - c.intactTrackedMeanGhForce_N);
    d["common_tracked_steps"] = c.commonTrackedSteps;
    for (const MuscleComparison& m : c.muscles) {
        nlohmann::json& a = d["activation"][m.muscle];
        a["intact_peak"] = m.intactPeak;
        a["scenario_peak"] = toJson(m.scenarioPeak);
        a["peak_difference"] = toJson(m.scenarioPeak - m.intactPeak);
        a["intact_mean"] = m.intactMean;
        a["scenario_mean"] = toJson(m.scenarioMean);
        a["mean_difference"] = toJson(m.scenarioMean - m.intactMean);
        a["spearman"] = toJson(m.spearman);
    }
    j["files"] = c.files;
    return j.dump(2);
}

namespace {

// the two runs' curves of one column over the steps both have
std::vector<std::string> writeComparisonPlots(const RunOutcome& intact, const RunOutcome& changed,
                                              const std::string& scenario,
                                              const std::vector<MuscleComparison>& muscles,
                                              const std::string& directory) {
    std::filesystem::create_directories(directory);
    const std::vector<TrackingStep>& a = intact.control.log.getSteps();
    const std::vector<TrackingStep>& b = changed.control.log.getSteps();
    const size_t n = std::min(a.size(), b.size());
    if (n == 0)
        return {};
    std::vector<double> t;
    for (size_t k = 0; k < n; ++k)
        t.push_back(a[k].time_s);
    auto column = [n](const RunOutcome& o, const std::string& name) {
        const Eigen::Index c = findExtraColumn(o.control.log, name);
        std::vector<double> y;
        for (size_t k = 0; k < n; ++k) {
            const Eigen::VectorXd& v = o.control.log.getSteps()[k].extraValues;
            y.push_back(v.size() > c ? v[c] : kNaN);
        }
        return y;
    };
    std::vector<std::string> files;
    auto plot = [&](const std::string& stem, const std::string& title, const std::string& yLabel,
                    const std::vector<PlotSeries>& series) {
        writeLinePlot(directory + "/" + stem, title, "time (s)", yLabel, t, series);
        files.push_back(stem + ".png");
        files.push_back(stem + ".svg");
    };
    plot("compare_gh_force", "Glenohumeral force: intact and " + scenario, "force (N)",
         {{"intact", column(intact, "gh_force_N")}, {scenario, column(changed, "gh_force_N")}});
    plot("compare_elevation", "Humerothoracic elevation: intact and " + scenario, "elevation (deg)",
         {{"intact", column(intact, "humerus_elevation_deg")},
          {scenario, column(changed, "humerus_elevation_deg")}});
    // one curve per muscle: scenario minus intact (a removed muscle's whole activation lost)
    std::vector<PlotSeries> differences;
    for (const MuscleComparison& m : muscles) {
        const std::vector<double> a = getActivations(intact, m.muscle, n);
        std::vector<double> b = getActivations(changed, m.muscle, n);
        if (b.empty())
            b.assign(n, 0.0);
        PlotSeries d{m.muscle, {}};
        for (size_t k = 0; k < n; ++k)
            d.y.push_back(b[k] - a[k]);
        differences.push_back(d);
    }
    plot("compare_activations", "Activation, " + scenario + " minus intact",
         "activation difference", differences);
    return files;
}

}  // namespace

std::vector<std::string> getScenarioKinds() {
    return {"paralysis", "tear", "rsa", "transfer"};
}

Scenario makeCommandScenario(const std::string& name, const std::vector<std::string>& muscles,
                             double activationScale) {
    if (!(activationScale >= 0 && activationScale <= 1))
        throw Error("--activation-scale must be in [0, 1] (got " + std::to_string(activationScale) +
                    ")");
    if (name == "paralysis") {
        const std::vector<std::string> paralysed =
            muscles.empty() ? std::vector<std::string>{"infraspinatus"} : muscles;
        Scenario s("paralysis_" + joinNames(paralysed, "_"));
        for (const std::string& m : paralysed) {
            MuscleParalysis p;
            p.muscle = m;
            p.activationScale = activationScale;
            s.add(p);
        }
        return s;
    }
    if (name == "tear" || name == "rsa") {
        const std::vector<std::string> torn =
            name == "tear" && muscles.empty() ? std::vector<std::string>{"supraspinatus"} : muscles;
        TendonTear tear;
        for (const std::string& m : torn)
            tear.roles.push_back(findRoleOfMuscle(name, m));
        Scenario s(name == "rsa" ? (torn.empty() ? "rsa" : "rsa_tear_" + joinNames(torn, "_"))
                                 : "tear_" + joinNames(torn, "_"));
        if (name == "rsa")
            s.add(ReverseArthroplasty{});
        if (!tear.roles.empty())
            s.add(tear);
        return s;
    }
    if (name == "transfer") {
        bool clavicular = muscles.empty(), sternal = false;
        for (const std::string& m : muscles) {
            const MuscleRole role = findRoleOfMuscle(name, m);
            if (role == MuscleRole::PectoralisMajorClavicular)
                clavicular = true;
            else if (role == MuscleRole::PectoralisMajorSternal)
                sternal = true;
            else
                throw Error("scenario transfer: --muscle " + m +
                            " is not a part of the pectoralis major (its clavicular or sternal "
                            "part is transferred)");
        }
        PectoralisMajorTransfer t;
        t.part = clavicular && sternal ? PectoralisMajorTransfer::Part::Both
                 : sternal             ? PectoralisMajorTransfer::Part::Sternal
                                       : PectoralisMajorTransfer::Part::Clavicular;
        Scenario s(t.part == PectoralisMajorTransfer::Part::Both      ? "transfer_pm"
                   : t.part == PectoralisMajorTransfer::Part::Sternal ? "transfer_pms"
                                                                      : "transfer_pmc");
        s.add(TendonTear{{MuscleRole::Subscapularis}});
        s.add(t);
        return s;
    }
    const std::vector<std::string> predefined = Scenario::getPredefinedNames();
    if (std::find(predefined.begin(), predefined.end(), name) == predefined.end())
        throw Error("unknown scenario '" + name + "' (kinds: " + joinNames(getScenarioKinds()) +
                    "; predefined: " + joinNames(predefined) + ")");
    if (!muscles.empty())
        throw Error("scenario " + name + " is predefined and takes no --muscle (use a kind: " +
                    joinNames(getScenarioKinds()) + ")");
    return Scenario::makePredefined(name);
}

std::string getScenarioRunFolderName(const Scenario& scenario) {
    if (scenario.isHealthy())
        return "intact";
    std::string out;
    for (char c : scenario.getName())
        out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
    return out;
}

ScenarioComparison runScenarioComparison(const ScenarioRunOptions& options,
                                         const RunCallbacks& callbacks) {
    if (!(options.romTolerance_m > 0 && std::isfinite(options.romTolerance_m)))
        throw Error("--rom-tolerance must be > 0 m");
    const Scenario& scenario = options.run.scenario;
    if (scenario.isHealthy())
        throw Error(
            "scenario: the healthy shoulder is the comparison's reference; name a "
            "scenario");
    // the scenario's muscles and roles are checked on the model before the runs
    {
        ScenarioOptions quick;
        quick.regenerate = false;
        DefaultMuscleOptions selected;
        selected.muscleNames = options.run.muscles;
        applyScenario(scenario, makeDefaultScenarioInputs(selected), quick);
    }
    auto say = [&callbacks](const std::string& m) {
        if (callbacks.message)
            callbacks.message(m);
    };
    const std::string out = options.run.out;
    const std::string folder = getScenarioRunFolderName(scenario);
    RunOptions intactOptions = options.run;
    intactOptions.scenario = Scenario();
    intactOptions.out = out.empty() ? "" : out + "/intact";
    RunOptions changedOptions = options.run;
    changedOptions.out = out.empty() ? "" : out + "/" + folder;

    say("the intact shoulder");
    RunOutcome intact = runShoulder(intactOptions, callbacks);
    say("with the scenario " + scenario.getName());
    RunOutcome changed = runShoulder(changedOptions, callbacks);

    ScenarioComparison c;
    c.scenario = scenario.getName();
    c.scenarioFolder = folder;
    c.scenarioDescription = scenario.describe();
    c.activity = options.run.input;
    c.intact = calcFigures(intact, options.romTolerance_m);
    c.changed = calcFigures(changed, options.romTolerance_m);
    c.completed = intact.summary.completed && changed.summary.completed;
    c.intactRun = intact;
    c.scenarioRun = changed;

    const std::vector<TrackingStep>& a = intact.control.log.getSteps();
    const std::vector<TrackingStep>& b = changed.control.log.getSteps();
    const size_t n = std::min(a.size(), b.size());
    const Eigen::Index ghA = findExtraColumn(intact.control.log, "gh_force_N");
    const Eigen::Index ghB = findExtraColumn(changed.control.log, "gh_force_N");
    double sumA = 0, sumB = 0;
    for (size_t k = 0; k < n; ++k)
        if (a[k].status == StepStatus::Tracked && b[k].status == StepStatus::Tracked &&
            a[k].extraValues.size() > ghA && b[k].extraValues.size() > ghB) {
            sumA += a[k].extraValues[ghA];
            sumB += b[k].extraValues[ghB];
            ++c.commonTrackedSteps;
        }
    c.intactTrackedMeanGhForce_N = c.commonTrackedSteps ? sumA / c.commonTrackedSteps : kNaN;
    c.scenarioTrackedMeanGhForce_N = c.commonTrackedSteps ? sumB / c.commonTrackedSteps : kNaN;

    const std::vector<std::string>& changedNames = changed.summary.muscles;
    for (size_t m = 0; m < intact.summary.muscles.size(); ++m) {
        MuscleComparison mc;
        mc.muscle = intact.summary.muscles[m];
        mc.intactPeak = c.intact.summary.peakActivation[m];
        mc.intactMean = c.intact.meanActivation[m];
        const auto it = std::find(changedNames.begin(), changedNames.end(), mc.muscle);
        if (it == changedNames.end()) {
            mc.scenarioPeak = mc.scenarioMean = mc.spearman = kNaN;
        } else {
            const size_t s = static_cast<size_t>(it - changedNames.begin());
            mc.scenarioPeak = c.changed.summary.peakActivation[s];
            mc.scenarioMean = c.changed.meanActivation[s];
            mc.spearman = n >= 2 ? calcSpearmanCorrelation(getActivations(intact, mc.muscle, n),
                                                           getActivations(changed, mc.muscle, n))
                                 : kNaN;
        }
        c.muscles.push_back(mc);
    }

    if (!out.empty()) {
        std::filesystem::create_directories(out);
        for (const std::string& f : intact.summary.files)
            c.files.push_back("intact/" + f);
        for (const std::string& f : changed.summary.files)
            c.files.push_back(folder + "/" + f);
        if (options.run.plots)
            for (const std::string& f :
                 writeComparisonPlots(intact, changed, c.scenario, c.muscles, out + "/plots"))
                c.files.push_back("plots/" + f);
        c.files.push_back("summary.json");
        std::ofstream summary(out + "/summary.json");
        summary << formatScenarioComparisonJson(c) << "\n";
        if (!summary)
            throw Error(out + "/summary.json: cannot write the comparison");
    }
    return c;
}

}  // namespace shellmuscle::app
