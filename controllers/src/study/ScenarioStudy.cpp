#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/GlenohumeralForce.h>
#include <shellmuscle/bodies/scenario/ScenarioModel.h>
#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/controllers/study/ScenarioStudy.h>
#include <shellmuscle/controllers/study/StudyStatistics.h>

#include <shellmuscle/simbody/SimbodyEigen.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace shellmuscle {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / M_PI;

// Columns of samples.csv after time_s and status.
struct Sample {
    double time_s = 0;
    std::string status = "tracked";
    double elevation_deg = 0;
    Eigen::Vector3d em = Eigen::Vector3d::Zero(), el = Eigen::Vector3d::Zero();
    /// Distance of EM and EL from their targets (m).
    double emError_m = 0, elError_m = 0;
    std::vector<double> activations;
    GlenohumeralForce gh;
};

std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s)
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string sanitise(const std::string& s) {
    std::string out;
    for (char c : s)
        out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '-';
    return out;
}

std::string formatNumber(double x) {
    if (std::isnan(x))
        return "nan";
    if (std::isinf(x))
        return x > 0 ? "inf" : "-inf";
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.6g", x);
    return buffer;
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos)
        return s;
    std::string out = "\"";
    for (char c : s)
        out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    return out + "\"";
}

std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> out;
    std::string field;
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            out.push_back(field);
            field.clear();
        } else {
            field += c;
        }
    }
    out.push_back(field);
    return out;
}

// A CSV file as header + rows of fields.
struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    int findColumn(const std::string& name) const {
        const auto it = std::find(header.begin(), header.end(), name);
        return it == header.end() ? -1 : static_cast<int>(it - header.begin());
    }
    std::vector<double> getColumn(const std::string& name) const {
        const int c = findColumn(name);
        std::vector<double> out;
        if (c < 0)
            return out;
        for (const auto& r : rows)
            out.push_back(c < static_cast<int>(r.size()) ? std::strtod(r[c].c_str(), nullptr)
                                                         : kNaN);
        return out;
    }
};

CsvTable readCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw Error("cannot read '" + path + "'");
    CsvTable t;
    std::string line;
    if (std::getline(in, line))
        t.header = splitCsvLine(line);
    while (std::getline(in, line))
        if (!line.empty())
            t.rows.push_back(splitCsvLine(line));
    return t;
}

// A CSV table being written, its columns fixed by the header.
class CsvWriter {
public:
    CsvWriter(const std::string& path, const std::vector<std::string>& header) : m_out(path) {
        if (!m_out)
            throw Error("cannot write '" + path + "'");
        for (size_t i = 0; i < header.size(); ++i)
            m_out << (i ? "," : "") << header[i];
        m_out << "\n";
    }
    void row(const std::vector<std::string>& fields) {
        for (size_t i = 0; i < fields.size(); ++i)
            m_out << (i ? "," : "") << csvField(fields[i]);
        m_out << "\n";
    }

private:
    std::ofstream m_out;
};

fs::path getCaseDirectory(const StudySettings& s, const StudyCase& c) {
    return fs::path(s.out) / "cases" / c.getId();
}

// Thoracohumeral elevation (deg): the angle of COR -> epicondyle midpoint from the thorax's -y.
double calcElevation_deg(const Eigen::Vector3d& em, const Eigen::Vector3d& el,
                         const Eigen::Vector3d& centre) {
    const Eigen::Vector3d d = 0.5 * (em + el) - centre;
    return std::acos(std::clamp(-d.y() / d.norm(), -1.0, 1.0)) * kDeg;
}

std::string findTrialPath(const StudySettings& s, const std::string& activity) {
    if (fs::path(activity).extension() == ".trc")
        return activity;
    return (fs::path(s.trialDirectory) / (activity + ".trc")).string();
}

// The activity's EM and EL targets on `model`, and its duration (s).
std::vector<LandmarkTarget> makeActivityTargets(const ReducedShoulderModel& model,
                                                SimTK::State& state, const StudySettings& s,
                                                const std::string& activity, double& duration_s) {
    const double angle = s.angle_deg / kDeg;
    if (activity == "abduction") {
        duration_s = s.duration_s;
        return makeScapularPlaneAbduction(model, angle, s.duration_s).targets;
    }
    if (activity == "flexion") {
        // about the mediolateral axis through the COR, the elbow moving anteriorly
        duration_s = s.duration_s;
        const std::vector<Landmark> landmarks = makeEpicondyleLandmarks(model);
        const Eigen::Vector3d c = model.getGlenohumeralCentre_G_m();
        const Eigen::Vector3d em = model.findLandmarkLocationInGround(state, "humerus", "EM");
        const Eigen::Vector3d el = model.findLandmarkLocationInGround(state, "humerus", "EL");
        const Eigen::Vector3d axis = (0.5 * (em + el) - c).cross(Eigen::Vector3d::UnitX());
        MinimumJerkAngle a;
        a.amplitude_rad = angle;
        a.duration_s = s.duration_s;
        std::vector<LandmarkTarget> targets;
        targets.push_back(
            {landmarks[0], std::make_shared<RotatedPointTarget>(c, axis.normalized(), em, a), 1});
        targets.push_back(
            {landmarks[1], std::make_shared<RotatedPointTarget>(c, axis.normalized(), el, a), 1});
        return targets;
    }
    MarkerAbductionOptions mo;
    mo.start_s = s.trialStart_s;
    mo.end_s = s.trialEnd_s;
    mo.modelLandmarks = s.trialModelLandmarks;
    const MarkerAbduction trial = makeMarkerAbduction(model, findTrialPath(s, activity), mo);
    setHumerusRotation(model, state, trial.R_initial);
    model.getSystem().realize(state, SimTK::Stage::Position);
    duration_s = trial.duration_s;
    return trial.targets;
}

Sample takeSample(const ReducedShoulderModel& model, SimTK::State& state,
                  const std::vector<LandmarkTarget>& targets, const std::string& status) {
    model.getSystem().realize(state, SimTK::Stage::Acceleration);
    Sample out;
    out.time_s = state.getTime();
    out.status = status;
    out.em = model.findLandmarkLocationInGround(state, "humerus", "EM");
    out.el = model.findLandmarkLocationInGround(state, "humerus", "EL");
    out.elevation_deg = calcElevation_deg(out.em, out.el, model.getGlenohumeralCentre_G_m());
    for (const LandmarkTarget& t : targets) {
        Eigen::Vector3d p, v, a;
        t.target->calcTarget(out.time_s, p, v, a);
        if (t.landmark.name == "EM")
            out.emError_m = (p - out.em).norm();
        if (t.landmark.name == "EL")
            out.elError_m = (p - out.el).norm();
    }
    const ShellMuscleSubsystem& muscles = model.getMuscles();
    for (int m = 0; m < muscles.getNumMuscles(); ++m)
        out.activations.push_back(muscles.getActivation(state, m));
    SimTK::Vector_<SimTK::SpatialVec> reactions;
    model.getMatterSubsystem().calcMobilizerReactionForces(state, reactions);
    const SimTK::Vec3 f_G = reactions[model.getHumerusIndex()][1];
    const SimTK::MobilizedBody& scapula =
        model.getMatterSubsystem().getMobilizedBody(model.getBodyIndex("scapula"));
    const SimTK::Transform& X_GSc = scapula.getBodyTransform(state);
    const ShoulderModelDescription& d = model.getDescription();
    const Eigen::Vector3d p_ScCentre = toEigen(~X_GSc * toVec3(model.getGlenohumeralCentre_G_m()));
    out.gh = calcGlenohumeralForceInGlenoid(toEigen(~X_GSc.R() * f_G), p_ScCentre, p_ScCentre,
                                            d.glenoid);
    out.gh.f_G_N = toEigen(f_G);
    return out;
}

void writeSamples(const std::string& path, const std::vector<std::string>& muscles,
                  const std::vector<Sample>& samples) {
    std::vector<std::string> header = {"time_s", "status",      "elevation_deg", "EM_x_m",
                                       "EM_y_m", "EM_z_m",      "EL_x_m",        "EL_y_m",
                                       "EL_z_m", "EM_error_mm", "EL_error_mm"};
    for (const std::string& m : muscles)
        header.push_back("activation_" + m);
    for (const std::string& c : {"compression_N", "shear_superior_N", "shear_anterior_N",
                                 "magnitude_N", "deviation_deg", "rim_ratio", "outside_rim"})
        header.push_back("gh_" + c);
    CsvWriter out(path, header);
    for (const Sample& s : samples) {
        std::vector<std::string> f = {formatNumber(s.time_s), s.status,
                                      formatNumber(s.elevation_deg)};
        for (const Eigen::Vector3d* p : {&s.em, &s.el})
            for (int i = 0; i < 3; ++i)
                f.push_back(formatNumber((*p)[i]));
        f.push_back(formatNumber(1e3 * s.emError_m));
        f.push_back(formatNumber(1e3 * s.elError_m));
        for (double a : s.activations)
            f.push_back(formatNumber(a));
        for (double v :
             {s.gh.compression_N, s.gh.shearSuperior_N, s.gh.shearAnterior_N, s.gh.getMagnitude_N(),
              s.gh.deviation_rad * kDeg, s.gh.rimRatio, s.gh.outsideRim ? 1.0 : 0.0})
            f.push_back(formatNumber(v));
        out.row(f);
    }
}

void writeSummary(const std::string& path, const StudyCaseResult& r) {
    CsvWriter out(path, {"scenario", "activity", "model", "completed", "steps", "saturated_steps",
                         "rom_deg", "target_max_elevation_deg", "wall_s", "stop_reason", "notes"});
    std::string notes;
    for (const std::string& n : r.notes)
        notes += (notes.empty() ? "" : "; ") + n;
    out.row({r.studyCase.scenario, r.studyCase.activity, r.studyCase.model, r.completed ? "1" : "0",
             std::to_string(r.steps), std::to_string(r.saturatedSteps),
             formatNumber(r.rangeOfMotion_deg), formatNumber(r.targetMaxElevation_deg),
             formatNumber(r.wallTime_s), r.stopReason, notes});
}

}  // namespace

std::string StudyCase::getId() const {
    return sanitise(scenario) + "__" + sanitise(fs::path(activity).stem().string()) + "__" +
           sanitise(model);
}

std::vector<double> readStudyCaseColumn(const StudyCase& studyCase, const StudySettings& settings,
                                        const std::string& column) {
    return readCsv((getCaseDirectory(settings, studyCase) / "samples.csv").string())
        .getColumn(column);
}

std::vector<StudyCase> makeStudyCases(const StudySettings& settings) {
    std::vector<StudyCase> out;
    for (const std::string& s : settings.scenarios)
        for (const std::string& a : settings.activities)
            out.push_back({s, a, settings.model});
    return out;
}

StudyCaseResult runStudyCase(const StudyCase& c, const StudySettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    StudyCaseResult r;
    r.studyCase = c;
    const fs::path dir = getCaseDirectory(settings, c);
    fs::create_directories(dir);
    try {
        if (c.model != "default")
            throw Error("model '" + c.model +
                        "': the scenario studies run on the reduced default shoulder only "
                        "(ReducedShoulderModel); imported models need their muscles' role names "
                        "and the full shoulder");
        const ScenarioInputs inputs = makeDefaultScenarioInputs(settings.muscles);
        ScenarioOptions so;
        so.muscles = settings.muscles;
        so.allowMissingMuscles = settings.allowMissingMuscles;
        const ScenarioModel sm = applyScenario(Scenario::makePredefined(c.scenario), inputs, so);
        r.notes = sm.notes;
        ReducedShoulderOptions mo;
        mo.sigmaMax_Pa = settings.sigmaMax_Pa;
        mo.numThreads = settings.threads;
        mo.activationScaleTextures = sm.activationScaleTextures;
        mo.optimalFibreStretch = sm.optimalFibreStretch;
        ReducedShoulderModel model(sm.description, sm.muscles, sm.definitions, mo);
        for (const std::string& n : model.getNotes())
            r.notes.push_back(n);
        SimTK::State state = model.initializeState();
        double duration_s = 0;
        const std::vector<LandmarkTarget> targets =
            makeActivityTargets(model, state, settings, c.activity, duration_s);
        const double end_s = settings.end_s > 0 ? settings.end_s : duration_s;
        for (double t = 0; t <= end_s + 1e-12; t += 0.01)
            for (const LandmarkTarget& lt : targets)
                if (lt.landmark.name == "EM") {
                    Eigen::Vector3d em, el, v, a;
                    lt.target->calcTarget(t, em, v, a);
                    for (const LandmarkTarget& other : targets)
                        if (other.landmark.name == "EL")
                            other.target->calcTarget(t, el, v, a);
                    r.targetMaxElevation_deg =
                        std::max(r.targetMaxElevation_deg,
                                 calcElevation_deg(em, el, model.getGlenohumeralCentre_G_m()));
                }

        ShellMuscleActuatorModel::Options ao;
        ao.activationStep = 2e-3;  // the muscles solve to 5e-4 relative
        ShellMuscleActuatorModel actuators(model.getMuscles(), ao);
        InverseController::Options options;
        options.integratorAccuracy = settings.integratorAccuracy;
        options.warn = [](const std::string&) {};
        InverseController controller(model.getSystem(), actuators, targets, options);
        controller.initializeActivations(state);
        std::vector<std::string> names;
        for (int m = 0; m < model.getMuscles().getNumMuscles(); ++m)
            names.push_back(model.getMuscles().getMuscle(m).getName());

        // one control step per piece, so that every step has its joint reaction
        const double h = 1.0 / options.rate_Hz;
        const int steps = static_cast<int>(std::floor(end_s / h + 1e-9));
        std::vector<Sample> samples{takeSample(model, state, targets, "tracked")};
        TrackingLog log;
        r.rangeOfMotion_deg = samples[0].elevation_deg;
        r.completed = true;
        for (int k = 1; k <= steps; ++k) {
            ControlRunResult piece;
            try {
                piece = controller.run(state, k * h);
            } catch (const std::exception& e) {
                piece.completed = false;
                piece.stopReason = e.what();
            }
            if (k == 1)
                log = piece.log;
            else
                for (const TrackingStep& s : piece.log.getSteps())
                    log.append(s);
            std::string status = "tracked";
            for (const TrackingStep& s : piece.log.getSteps())
                if (s.status != StepStatus::Tracked)
                    status = toString(s.status);
            r.steps += piece.steps;
            r.saturatedSteps += piece.saturatedSteps + piece.solverFailedSteps;
            if (!piece.completed) {
                r.completed = false;
                r.stopReason = piece.stopReason;
                break;
            }
            samples.push_back(takeSample(model, state, targets, status));
            const Sample& last = samples.back();
            if (std::max(last.emError_m, last.elError_m) <= settings.romTolerance_m)
                r.rangeOfMotion_deg = std::max(r.rangeOfMotion_deg, last.elevation_deg);
        }
        writeSamples((dir / "samples.csv").string(), names, samples);
        log.writeCsv((dir / "tracking.csv").string());
        log.writeSto((dir / "tracking.sto").string(), c.getId());
    } catch (const std::exception& e) {
        r.completed = false;
        r.stopReason = e.what();
    }
    r.wallTime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writeSummary((dir / "summary.csv").string(), r);
    return r;
}

std::string writeStudyJobs(const std::vector<StudyCase>& cases, const StudySettings& settings,
                           const std::string& commandPrefix) {
    fs::create_directories(settings.out);
    const fs::path out = fs::absolute(settings.out);
    const fs::path jobs = out / "jobs.txt";
    {
        std::ofstream f(jobs);
        if (!f)
            throw Error("cannot write '" + jobs.string() + "'");
        for (const StudyCase& c : cases) {
            const fs::path dir = out / "cases" / c.getId();
            f << "mkdir -p " << quote(dir.string()) << " && " << commandPrefix << " --case "
              << quote(c.scenario) << " --case-activity " << quote(c.activity) << " --case-model "
              << quote(c.model) << " > " << quote((dir / "log.txt").string()) << " 2>&1\n";
        }
    }
    const std::string merge = commandPrefix + " --merge";
    {
        std::ofstream f(out / "merge.sh");
        f << "#!/bin/sh\n# gathers cases/*/ into tables/\n" << merge << "\n";
    }
    {
        std::ofstream f(out / "study.sbatch");
        f << "#!/bin/bash\n"
          << "# One array task per line of jobs.txt; afterwards run merge.sh, e.g.\n"
          << "#   id=$(sbatch --parsable study.sbatch) && sbatch --dependency=afterany:$id "
             "merge.sh\n"
          << "#SBATCH --job-name=shellmuscle-study\n"
          << "#SBATCH --array=0-" << (cases.empty() ? 0 : cases.size() - 1) << "\n"
          << "#SBATCH --cpus-per-task=" << settings.threads << "\n"
          << "#SBATCH --output=" << (out / "slurm-%A_%a.out").string() << "\n"
          << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << quote(jobs.string()) << ")\n"
          << "exec bash -c \"$line\"\n";
    }
    {
        std::ofstream f(out / "run_parallel.sh");
        f << "#!/bin/sh\n# GNU parallel over jobs.txt (JOBS at a time, default: all cores), then "
             "the merge\n"
          << "parallel --jobs \"${JOBS:-100%}\" < " << quote(jobs.string()) << "\n"
          << merge << "\n";
    }
    for (const char* script : {"merge.sh", "study.sbatch", "run_parallel.sh"})
        fs::permissions(out / script, fs::perms::owner_exec | fs::perms::group_exec,
                        fs::perm_options::add);
    return jobs.string();
}

int runStudyJobs(const std::string& jobsPath, int jobs) {
    if (jobs < 1)
        throw Error("runStudyJobs: jobs must be >= 1");
    std::ifstream in(jobsPath);
    if (!in)
        throw Error("cannot read '" + jobsPath + "'");
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        if (!line.empty())
            lines.push_back(line);
    int failed = 0, running = 0;
    size_t next = 0;
    while (next < lines.size() || running > 0) {
        if (next < lines.size() && running < jobs) {
            const pid_t pid = fork();
            if (pid == 0) {
                execl("/bin/sh", "sh", "-c", lines[next].c_str(), static_cast<char*>(nullptr));
                _exit(127);
            }
            if (pid < 0)
                throw Error("runStudyJobs: cannot start a process for line " +
                            std::to_string(next + 1) + " of '" + jobsPath + "'");
            ++running;
            ++next;
            continue;
        }
        int status = 0;
        if (wait(&status) > 0) {
            --running;
            if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
                ++failed;
        }
    }
    return failed;
}

int mergeStudy(const StudySettings& settings) {
    const fs::path casesDir = fs::path(settings.out) / "cases";
    const fs::path tablesDir = fs::path(settings.out) / "tables";
    fs::create_directories(tablesDir);
    struct CaseData {
        std::string scenario, activity;
        CsvTable summary, samples;
        bool hasSamples = false;
        std::vector<std::string> muscles;
    };
    std::vector<CaseData> cases;
    if (fs::exists(casesDir))
        for (const auto& entry : fs::directory_iterator(casesDir)) {
            const fs::path summary = entry.path() / "summary.csv";
            if (!fs::exists(summary))
                continue;
            CaseData c;
            c.summary = readCsv(summary.string());
            if (c.summary.rows.empty())
                continue;
            c.scenario = c.summary.rows[0][c.summary.findColumn("scenario")];
            c.activity = c.summary.rows[0][c.summary.findColumn("activity")];
            const fs::path samples = entry.path() / "samples.csv";
            if (fs::exists(samples)) {
                c.samples = readCsv(samples.string());
                c.hasSamples = true;
                for (const std::string& h : c.samples.header)
                    if (h.rfind("activation_", 0) == 0)
                        c.muscles.push_back(h.substr(11));
            }
            cases.push_back(std::move(c));
        }
    // cases in the order of the settings' scenarios, then by name
    auto order = [&](const CaseData& c) {
        const auto it = std::find(settings.scenarios.begin(), settings.scenarios.end(), c.scenario);
        return std::make_pair(it - settings.scenarios.begin(), c.scenario + "/" + c.activity);
    };
    std::sort(cases.begin(), cases.end(),
              [&](const CaseData& a, const CaseData& b) { return order(a) < order(b); });
    auto find = [&](const std::string& scenario, const std::string& activity) -> const CaseData* {
        for (const CaseData& c : cases)
            if (c.scenario == scenario && c.activity == activity && c.hasSamples)
                return &c;
        return nullptr;
    };
    // the first n rows of a column (n = the shorter of two cases)
    auto head = [](std::vector<double> v, size_t n) {
        v.resize(std::min(v.size(), n));
        return v;
    };

    CsvWriter rom((tablesDir / "range_of_motion.csv").string(),
                  {"activity", "scenario", "rom_deg", "target_max_elevation_deg", "completed",
                   "saturated_steps", "wall_s", "stop_reason", "notes"});
    for (const CaseData& c : cases) {
        const auto& row = c.summary.rows[0];
        auto get = [&](const char* name) {
            const int i = c.summary.findColumn(name);
            return i >= 0 && i < static_cast<int>(row.size()) ? row[i] : std::string();
        };
        rom.row({c.activity, c.scenario, get("rom_deg"), get("target_max_elevation_deg"),
                 get("completed"), get("saturated_steps"), get("wall_s"), get("stop_reason"),
                 get("notes")});
    }

    const std::vector<std::string> components = {
        "compression_N", "shear_superior_N", "shear_anterior_N", "magnitude_N", "deviation_deg"};
    CsvWriter gh((tablesDir / "gh_force.csv").string(),
                 {"activity", "scenario", "window", "component", "mean", "sd", "max", "samples"});
    CsvWriter ghDiff((tablesDir / "gh_force_difference.csv").string(),
                     {"activity", "scenario", "reference", "component", "mean", "sd"});
    CsvWriter rim((tablesDir / "gh_outside_rim.csv").string(),
                  {"activity", "scenario", "start_s", "end_s"});
    CsvWriter distance(
        (tablesDir / "landmark_distance.csv").string(),
        {"activity", "scenario", "reference", "landmark", "mean_mm", "sd_mm", "max_mm"});
    CsvWriter activation((tablesDir / "activation_difference.csv").string(),
                         {"activity", "scenario", "reference", "muscle", "mean", "sd"});
    CsvWriter spearmanMuscles((tablesDir / "spearman_muscles.csv").string(),
                              {"activity", "scenario", "muscle_a", "muscle_b", "rho"});
    CsvWriter spearmanCases(
        (tablesDir / "spearman_vs_reference.csv").string(),
        {"activity", "scenario", "reference", "reference_muscle", "muscle", "rho"});
    CsvWriter coactivation(
        (tablesDir / "coactivation.csv").string(),
        {"activity", "scenario", "reference", "reference_muscle", "muscle", "share_pct"});
    int merged = 0;
    for (const CaseData& c : cases) {
        ++merged;
        if (!c.hasSamples)
            continue;
        // every control step, and only those at which EM and EL are tracked (after the
        // controller loses the target the arm swings and the reaction is no longer the task's)
        const std::vector<double> emError = c.samples.getColumn("EM_error_mm");
        const std::vector<double> elError = c.samples.getColumn("EL_error_mm");
        for (const std::string& comp : components)
            for (const bool tracked : {false, true}) {
                std::vector<double> values = c.samples.getColumn("gh_" + comp);
                if (tracked) {
                    std::vector<double> kept;
                    for (size_t i = 0; i < values.size() && i < emError.size(); ++i)
                        if (std::max(emError[i], elError[i]) <= 1e3 * settings.romTolerance_m)
                            kept.push_back(values[i]);
                    values = kept;
                }
                const MeanSdMax m = calcMeanSdMax(values);
                gh.row({c.activity, c.scenario, tracked ? "tracked" : "all", comp,
                        formatNumber(m.mean), formatNumber(m.sd), formatNumber(m.max),
                        std::to_string(m.count)});
            }
        {
            const std::vector<double> t = c.samples.getColumn("time_s");
            const std::vector<double> out = c.samples.getColumn("gh_outside_rim");
            for (size_t i = 0; i < out.size();) {
                if (out[i] < 0.5) {
                    ++i;
                    continue;
                }
                size_t j = i;
                while (j + 1 < out.size() && out[j + 1] >= 0.5)
                    ++j;
                rim.row({c.activity, c.scenario, formatNumber(t[i]), formatNumber(t[j])});
                i = j + 1;
            }
        }
        for (size_t a = 0; a < c.muscles.size(); ++a)
            for (size_t b = a + 1; b < c.muscles.size(); ++b)
                spearmanMuscles.row({c.activity, c.scenario, c.muscles[a], c.muscles[b],
                                     formatNumber(calcSpearmanCorrelation(
                                         c.samples.getColumn("activation_" + c.muscles[a]),
                                         c.samples.getColumn("activation_" + c.muscles[b])))});
        // comparisons with the reference and, for the transfers, with the SSC tear
        std::vector<std::string> references = {settings.reference};
        if (c.scenario.rfind("transfer_", 0) == 0)
            references.push_back("tear_ssc");
        for (const std::string& refName : references) {
            const CaseData* ref = find(refName, c.activity);
            if (!ref || ref == &c)
                continue;
            const size_t n = std::min(ref->samples.rows.size(), c.samples.rows.size());
            for (const std::string& comp : {"compression_N", "magnitude_N", "deviation_deg"}) {
                const std::vector<double> x =
                    head(c.samples.getColumn(std::string("gh_") + comp), n);
                const std::vector<double> y =
                    head(ref->samples.getColumn(std::string("gh_") + comp), n);
                std::vector<double> d(n);
                for (size_t i = 0; i < n; ++i)
                    d[i] = x[i] - y[i];
                const MeanSdMax m = calcMeanSdMax(d);
                ghDiff.row({c.activity, c.scenario, refName, comp, formatNumber(m.mean),
                            formatNumber(m.sd)});
            }
            for (const char* l : {"EM", "EL"}) {
                std::vector<double> d(n);
                for (size_t i = 0; i < n; ++i) {
                    double s = 0;
                    for (const char* axis : {"x", "y", "z"}) {
                        const std::string col = std::string(l) + "_" + axis + "_m";
                        const int ci = c.samples.findColumn(col), ri = ref->samples.findColumn(col);
                        const double e = std::strtod(c.samples.rows[i][ci].c_str(), nullptr) -
                                         std::strtod(ref->samples.rows[i][ri].c_str(), nullptr);
                        s += e * e;
                    }
                    d[i] = 1e3 * std::sqrt(s);
                }
                const MeanSdMax m = calcMeanSdMax(d);
                distance.row({c.activity, c.scenario, refName, l, formatNumber(m.mean),
                              formatNumber(m.sd), formatNumber(m.max)});
            }
            for (const std::string& muscle : c.muscles) {
                const std::vector<double> x = head(c.samples.getColumn("activation_" + muscle), n);
                if (std::find(ref->muscles.begin(), ref->muscles.end(), muscle) !=
                    ref->muscles.end()) {
                    const std::vector<double> y =
                        head(ref->samples.getColumn("activation_" + muscle), n);
                    std::vector<double> d(n);
                    for (size_t i = 0; i < n; ++i)
                        d[i] = x[i] - y[i];
                    const MeanSdMax m = calcMeanSdMax(d);
                    activation.row({c.activity, c.scenario, refName, muscle, formatNumber(m.mean),
                                    formatNumber(m.sd)});
                }
                for (const std::string& refMuscle : ref->muscles) {
                    const std::vector<double> y =
                        head(ref->samples.getColumn("activation_" + refMuscle), n);
                    spearmanCases.row({c.activity, c.scenario, refName, refMuscle, muscle,
                                       formatNumber(calcSpearmanCorrelation(x, y))});
                    coactivation.row(
                        {c.activity, c.scenario, refName, refMuscle, muscle,
                         formatNumber(calcCoactivationShare(x, y, settings.activeThreshold))});
                }
            }
        }
    }
    return merged;
}

int runScenarioStudy(const StudySettings& settings, const std::string& executable,
                     const std::string& sharedFlags, int jobs) {
    const std::vector<StudyCase> cases = makeStudyCases(settings);
    const std::string jobsPath =
        writeStudyJobs(cases, settings, quote(executable) + " " + sharedFlags);
    const int failed = runStudyJobs(jobsPath, jobs);
    mergeStudy(settings);
    int incomplete = 0;
    for (const StudyCase& c : cases) {
        const fs::path summary = getCaseDirectory(settings, c) / "summary.csv";
        if (!fs::exists(summary)) {
            ++incomplete;
            continue;
        }
        const CsvTable t = readCsv(summary.string());
        if (t.rows.empty() || t.rows[0][t.findColumn("completed")] != "1")
            ++incomplete;
    }
    return failed > 0 || incomplete > 0 ? 2 : 0;
}

}  // namespace shellmuscle
