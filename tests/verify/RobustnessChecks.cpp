// Suite "robustness": bad input ends the programs with a clear error, a run that meets a
// non-finite value stops as partial, the readers survive their fuzz inputs, long runs hold.
//   bad_flag_type, bad_flag_range, non_finite_flag, missing_file, unwritable_output,
//   malformed_file, absurd_value   one row per case: a program of this build (found beside
//                                  shellmuscle-verify) run with the bad input exits with 1 and
//                                  its message names the culprit (flag, file and line)
//   help                           --help of every program exits with 0
//   nan_mid_run                    arm_tracking --nan-target-after 0.2 and shellmuscle run
//                                  --nan-target-after 0.1: exit 2, the reason names the landmark
//                                  and the time, tracking_partial.csv / run_partial.csv holds the
//                                  steps before it, all finite, and no complete log is written
//   fuzz_replay                    each reader's fuzz target (fuzz_replay_<reader>) on its seeds
//                                  (tests/fuzz/CMakeLists.txt) and the inputs of past crashes
//                                  (tests/fuzz/regressions/<reader>): no crash
//   long_run                       60 s of repeated scapular-plane abductions (0 -> 60 -> 0 deg
//                                  every 5 s) on the default model, stepped muscles: no failed
//                                  or saturated step, the tracking RMSE of the last cycle within
//                                  10 % of the second's (no drift), the attachment error (shell
//                                  control points vs their stations on the bones) at 60 s at
//                                  most twice that at 10 s, RSS growth from 10 s to 60 s below
//                                  20 MB (--quick: 15 s).
// A row's reference is the exit code wanted (or the bound), computed the exit code seen; a case
// whose message misses the culprit fails with the message in the status.

#include "VerifyRegistry.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace shellmuscle::verify {
namespace {

namespace fs = std::filesystem;

// The folder of this program, where the build puts the examples and the fuzz replay programs.
fs::path getProgramFolder() {
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    return error ? fs::current_path() : self.parent_path();
}

// A folder of this run for the files the cases write and read.
const fs::path& getScratchFolder() {
    static const fs::path folder = [] {
        const fs::path p =
            fs::temp_directory_path() / ("shellmuscle_robustness_" + std::to_string(::getpid()));
        fs::create_directories(p);
        return p;
    }();
    return folder;
}

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct ProgramRun {
    int exitCode = -1;   // -1: did not run or ended by a signal
    std::string output;  // stdout and stderr
};

ProgramRun runProgram(const std::string& program, const std::vector<std::string>& args) {
    ProgramRun run;
    const fs::path path = getProgramFolder() / program;
    if (!fs::exists(path)) {
        run.output = "program " + path.string() + " not found";
        return run;
    }
    std::string command = quote(path.string());
    for (const std::string& a : args)
        command += " " + quote(a);
    command += " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) {
        run.output = "cannot start " + command;
        return run;
    }
    std::array<char, 4096> buffer{};
    for (size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
        run.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    if (WIFEXITED(status))
        run.exitCode = WEXITSTATUS(status);
    return run;
}

// One bad input: the program, its arguments, the exit code and the text its message must hold.
struct Case {
    std::string program;
    std::vector<std::string> args;
    std::string culprit;
    int exitCode = 1;
};

Row checkCase(const Case& c) {
    const ProgramRun run = runProgram(c.program, c.args);
    std::string label = c.program;
    for (const std::string& a : c.args)
        label += " " + (a.empty() ? std::string("''") : a);
    for (char& ch : label)
        if (ch == ',')
            ch = ';';  // the rows are CSV
    Row row = match(label, c.exitCode, run.exitCode, 0, 1);
    if (row.passed && run.output.find(c.culprit) == std::string::npos) {
        row.passed = false;
        std::string shown = run.output.substr(0, 300);
        for (char& ch : shown)
            if (ch == '\n' || ch == ',')
                ch = ' ';
        row.status = "FAIL: the message does not name '" + c.culprit + "': " + shown;
    }
    return row;
}

std::vector<Row> checkCases(const std::vector<Case>& cases) {
    std::vector<Row> rows;
    for (const Case& c : cases)
        rows.push_back(checkCase(c));
    return rows;
}

std::string out() {
    return (getScratchFolder() / "out").string();
}

std::string writeFile(const std::string& name, const std::string& text) {
    const fs::path path = getScratchFolder() / name;
    std::ofstream(path) << text;
    return path.string();
}

const char* const kTrcHeader =
    "PathFileType\t4\t(X/Y/Z)\tt.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
    "OrigNumFrames\n"
    "100\t100\t2\t1\tmm\t100\t1\t2\n"
    "Frame#\tTime\tEM\t\t\n"
    "\t\tX1\tY1\tZ1\n"
    "\n"
    "1\t0\t10\t20\t30\n";

// A .mot of one coordinate to line 4; a row at line 5 follows.
const char* const kMot = "Coordinates\nendheader\ntime\tshoulder_elv\n0\t10\n";

std::vector<Row> flagTypeChecks(const Options&) {
    return checkCases({{"abduction", {"--accuracy", "abc", "--out", out()}, "--accuracy"},
                       {"shellmuscle-generate-muscles", {"--tautness", "abc"}, "--tautness"},
                       {"surface_arm", {"--elements-u", "1e9", "--out", out()}, "--elements-u"},
                       {"arm_tracking", {"--muscles", "six", "--out", out()}, "--muscles"},
                       {"fibre_textures", {"--steps", "1.5", "--out", out()}, "--steps"},
                       {"abduction", {"--out"}, "--out"},
                       {"abduction", {"--out", "--help"}, "--out"},
                       {"abduction", {"--no-such-flag"}, "--no-such-flag"},
                       {"shellmuscle", {"run", "abduction", "--threads", "two"}, "--threads"}});
}

std::vector<Row> flagRangeChecks(const Options&) {
    return checkCases(
        {{"abduction", {"--accuracy", "0", "--out", out()}, "--accuracy"},
         {"abduction", {"--accuracy", "10", "--out", out()}, "--accuracy"},
         {"surface_arm", {"--accuracy", "1", "--out", out()}, "--accuracy"},
         {"arm_tracking", {"--rate", "1e9", "--out", out()}, "--rate"},
         {"surface_arm", {"--elements-u", "100000", "--out", out()}, "--elements-u"},
         {"arm_tracking", {"--duration", "1e9", "--out", out()}, "--duration"},
         {"arm_tracking", {"--duration", "0", "--out", out()}, "--duration"},
         {"arm_tracking", {"--duration", "-1", "--out", out()}, "--duration"},
         {"abduction", {"--angle", "1e9", "--out", out()}, "--angle"},
         {"shoulder", {"--accuracy", "0"}, "--accuracy"},
         {"shoulder", {"--end", "inf"}, "--end"},
         {"abduction", {"--sigma-max", "0", "--out", out()}, "--sigma-max"},
         {"abduction", {"--muscles", "", "--out", out()}, "--muscles"},
         {"abduction", {"--muscles", "a,,b", "--out", out()}, "--muscles"},
         {"abduction", {"--trc-start", "2", "--trc-end", "1", "--out", out()}, "--trc-end"},
         {"shellmuscle", {"run", "abduction", "--amplitude", "5"}, "--amplitude"},
         {"shellmuscle", {"run", "abduction", "--muscles", "a,,b"}, "--muscles"},
         {"shellmuscle", {"run", "abduction", "--out", "--help"}, "--out"}});
}

std::vector<Row> nonFiniteFlagChecks(const Options&) {
    return checkCases({{"abduction", {"--accuracy", "nan", "--out", out()}, "--accuracy"},
                       {"arm_tracking", {"--duration", "inf", "--out", out()}, "--duration"},
                       {"arm_tracking", {"--radius", "nan", "--out", out()}, "--radius"},
                       {"surface_arm", {"--duration", "inf", "--out", out()}, "--duration"},
                       {"abduction", {"--end", "-inf", "--out", out()}, "--end"},
                       {"shellmuscle", {"run", "abduction", "--duration", "nan"}, "--duration"}});
}

std::vector<Row> missingFileChecks(const Options&) {
    const std::string mot = writeFile("good.mot", kMot + std::string("0.01\t11\n"));
    return checkCases({{"abduction", {"--trc", "/nonexistent/ABD01.trc", "--out", out()}, "--trc"},
                       {"arm_tracking",
                        {"--excitations", "/nonexistent/excitations.csv", "--out", out()},
                        "--excitations"},
                       {"shellmuscle", {"run", "/nonexistent/ABD01.trc"}, "/nonexistent/ABD01.trc"},
                       {"shellmuscle",
                        {"run", mot, "--motion-model", "/nonexistent/model.osim"},
                        "--motion-model"}});
}

std::vector<Row> unwritableOutputChecks(const Options&) {
    const std::string file = writeFile("a_file", "not a folder\n");
    return checkCases({{"shellmuscle-generate-muscles", {"--out", file}, "--out"},
                       {"arm_tracking", {"--out", file + "/sub"}, "--out"},
                       {"surface_arm", {"--out", "/proc/shellmuscle_output"}, "--out"},
                       {"abduction", {"--out", file, "--no-trc"}, "--out"},
                       {"fibre_textures", {"--out", file}, "--out"},
                       {"shellmuscle-generate-default-model", {file}, file},
                       {"shellmuscle", {"run", "abduction", "--out", file}, "--out"},
                       {"shellmuscle", {"generate", "--out", file}, "--out"}});
}

std::vector<Row> malformedFileChecks(const Options&) {
    const std::string trc =
        writeFile("malformed.trc", std::string(kTrcHeader) + "2\t0.01\t1\tx\t3\n");
    const std::string csv = writeFile("malformed.csv", "time,shoulder_flexor\n0,0.1\n0.1\n");
    const std::string mot = writeFile("malformed.mot", kMot + std::string("0.01\tx\n"));
    return checkCases({{"abduction", {"--trc", trc, "--out", out()}, trc + ":8:"},
                       {"arm_tracking", {"--excitations", csv, "--out", out()}, csv + ":3:"},
                       {"shellmuscle", {"run", trc}, trc + ":8:"},
                       {"shellmuscle", {"run", mot}, mot + ":5:"}});
}

std::vector<Row> absurdValueChecks(const Options&) {
    const std::string far =
        writeFile("far.trc", std::string(kTrcHeader) + "2\t0.01\t1\t1e300\t3\n");
    const std::string nan = writeFile("nan.trc", std::string(kTrcHeader) + "2\t0.01\t1\tNaN\t3\n");
    std::string metresHeader = kTrcHeader;
    metresHeader.replace(metresHeader.find("\tmm\t"), 4, "\tm\t");
    const std::string metres = writeFile("metres.trc", metresHeader + "2\t0.01\t1200\t250\t30\n");
    const std::string csv = writeFile("absurd.csv", "time,shoulder_flexor\n0,0.1\n0.1,1e300\n");
    const std::string nanMot = writeFile("nan.mot", kMot + std::string("0.01\tnan\n"));
    std::vector<Row> rows = checkCases(
        {{"abduction", {"--trc", far, "--out", out()}, far + ":8:"},
         {"abduction", {"--trc", nan, "--out", out()}, nan + ":8:"},
         {"abduction", {"--trc", metres, "--out", out()}, metres + ":8: coordinate 1200"},
         {"arm_tracking", {"--excitations", csv, "--out", out()}, csv + ":3:"},
         {"shellmuscle", {"run", far}, far + ":8:"},
         {"shellmuscle", {"run", nanMot}, nanMot + ":5:"}});
    // a muscle attachment offset of 1e300 m (it crashed the abduction): the reader's error
    // names the file and the JSON path; the programs read muscles.json through it
    std::string message;
    try {
        const ShoulderModelDescription model = loadDefaultShoulderModel();
        std::ifstream in(findDefaultShoulderModelDirectory() + "/muscles.json");
        std::stringstream text;
        text << in.rdbuf();
        std::string json = text.str();
        const size_t at = json.find("\"offset_m\"");
        if (at == std::string::npos)
            throw std::runtime_error("no offset_m in the default muscles.json");
        const size_t open = json.find('[', at), close = json.find(']', open);
        json.replace(open, close - open + 1, "[1e300, 0, 0]");
        MuscleDefinitionFile::parse(json, "muscles.json", model);
    } catch (const Error& e) {
        message = e.what();
    } catch (const std::exception& e) {
        message = std::string("not a shellmuscle::Error: ") + e.what();
    }
    Row row = match("muscles.json: attachment offset 1e300 m", 1,
                    message.rfind("muscles.json: /", 0) == 0 ? 1 : 0, 0, 1);
    if (!row.passed)
        row.status = "FAIL: " + message.substr(0, 200);
    rows.push_back(row);
    return rows;
}

std::vector<Row> helpChecks(const Options&) {
    std::vector<Case> cases;
    for (const char* program :
         {"abduction", "arm_tracking", "surface_arm", "fibre_textures", "shoulder",
          "scenario_study", "shellmuscle", "shellmuscle-generate-muscles",
          "shellmuscle-generate-default-model", "shellmuscle-verify"})
        cases.push_back({program, {"--help"}, "--help", 0});
    return checkCases(cases);
}

// The rows of a partial log `csv` (a run stopped at lastTime_s): its steps, its last time, every
// value finite; and no complete log `complete` beside it.
void checkPartialLog(const std::string& label, const fs::path& csv, const fs::path& complete,
                     int steps_wanted, double lastTime_s, std::vector<Row>& rows) {
    std::ifstream in(csv);
    int steps = 0;
    bool finite = static_cast<bool>(in);
    double lastTime = NAN;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::stringstream fields(line);
        std::string field;
        for (int c = 0; std::getline(fields, field, ','); ++c) {
            if (field.empty())
                continue;
            const double v = std::strtod(field.c_str(), nullptr);
            finite = finite && std::isfinite(v) && field.find("nan") == std::string::npos;
            if (c == 0)
                lastTime = v;
        }
        ++steps;
    }
    const std::string name = label + ": " + csv.filename().string();
    std::ostringstream window;
    window << " steps (0 to " << lastTime_s << " s)";
    rows.push_back(match(name + window.str(), steps_wanted, steps, 0));
    rows.push_back(match(name + " last time (s)", lastTime_s, lastTime, 1e-9));
    rows.push_back(match(name + " all finite", 1, finite ? 1 : 0, 0));
    rows.push_back(match(label + ": no " + complete.filename().string(), 0,
                         fs::exists(complete) ? 1 : 0, 0, 1));
}

std::vector<Row> nanMidRunChecks(const Options&) {
    const fs::path folder = getScratchFolder() / "nan_mid_run";
    std::vector<Row> rows;
    rows.push_back(
        checkCase({"arm_tracking",
                   {"--duration", "0.5", "--nan-target-after", "0.2", "--out", folder.string()},
                   "landmark 'HAND' is not finite at t = 0.21 s",
                   2}));
    // the partial log: the steps up to 0.2 s, every value finite, and no complete log
    checkPartialLog("nan_mid_run", folder / "tracking_partial.csv", folder / "tracking.csv", 21,
                    0.2, rows);
    // the shellmuscle command on one muscle of the default model (its cache, the ctest's
    // SHELLMUSCLE_CACHE_DIR): the steps to 0.1 s in run_partial.csv, exit 2
    const fs::path command = getScratchFolder() / "nan_mid_run_command";
    rows.push_back(checkCase({"shellmuscle",
                              {"run", "abduction", "--duration", "0.3", "--nan-target-after", "0.1",
                               "--muscles", "deltoid_middle", "--out", command.string(), "--quiet",
                               "--no-plots", "--pictures", "0", "--vtp-frames", "0"},
                              "landmark 'EM' is not finite at t = 0.11 s",
                              2}));
    checkPartialLog("nan_mid_run: shellmuscle run", command / "run_partial.csv",
                    command / "run.csv", 11, 0.1, rows);
    return rows;
}

std::vector<Row> fuzzReplayChecks(const Options&) {
    const fs::path fuzz = fs::path(SHELLMUSCLE_SOURCE_DIR) / "tests" / "fuzz";
    std::vector<Row> rows;
    for (const char* reader : {"trc", "marker_csv", "excitation_csv", "mot", "osim", "vtp", "ply",
                               "obj", "mesh_obj", "mesh_stl", "model_json", "muscle_json", "png"}) {
        std::vector<std::string> args{(fs::path(SHELLMUSCLE_FUZZ_SEED_DIR) / reader).string()};
        if (fs::exists(fuzz / "regressions" / reader))
            args.push_back((fuzz / "regressions" / reader).string());
        const ProgramRun run = runProgram(std::string("fuzz_replay_") + reader, args);
        Row row = match(std::string("fuzz_replay_") + reader + ": seeds and regressions", 0,
                        run.exitCode, 0, 1);
        if (!row.passed) {
            std::string shown = run.output.substr(0, 300);
            for (char& ch : shown)
                if (ch == '\n' || ch == ',')
                    ch = ' ';
            row.status = "FAIL: " + shown;
        }
        rows.push_back(row);
    }
    return rows;
}

// Resident set size of this process (MB), from /proc/self/status.
double findRss_MB() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmRSS:", 0) == 0)
            return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
    return NAN;
}

// The largest distance of a shell's attached control point from its station on the bone (m).
double calcAttachmentError_m(const ReducedShoulderModel& model, const SimTK::State& state) {
    const ShellMuscleSubsystem& muscles = model.getMuscles();
    const SimTK::SimbodyMatterSubsystem& matter = model.getSystem().getMatterSubsystem();
    double error = 0;
    for (int m = 0; m < muscles.getNumMuscles(); ++m) {
        const ShellMuscleSolution& solution = muscles.getSolution(state, m);
        for (const ShellMuscleAttachment& a : muscles.getMuscle(m).getAttachments()) {
            const SimTK::Transform& X_GB = matter.getMobilizedBody(a.body).getBodyTransform(state);
            for (size_t i = 0; i < a.controlPoints.size(); ++i) {
                const SimTK::Vec3 p_G = X_GB * a.stations_B[i];
                const Eigen::Vector3d x = solution.x_G.col(a.controlPoints[i]);
                error = std::max(error, (x - Eigen::Vector3d(p_G[0], p_G[1], p_G[2])).norm());
            }
        }
    }
    return error;
}

std::vector<Row> longRunChecks(const Options& opt) {
    constexpr double kCycle_s = 5.0, kAngle_rad = M_PI / 3;
    const double end_s = opt.quick ? 15.0 : 60.0;
    std::vector<Row> rows;
    try {
        auto model = ReducedShoulderModel::makeDefault();
        SimTK::State state = model->initializeState();
        ShellMuscleActuatorModel actuators(model->getMuscles());
        // the lift 0 -> 60 deg over half a cycle, played forwards then backwards, every cycle
        const ScapularPlaneAbduction lift =
            makeScapularPlaneAbduction(*model, kAngle_rad, kCycle_s / 2);
        std::vector<LandmarkTarget> targets = lift.targets;
        for (LandmarkTarget& t : targets) {
            const std::shared_ptr<const TargetTrajectory> once = t.target;
            t.target = std::make_shared<FunctionTargetTrajectory>(
                [once](double time, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
                    const double phase = std::fmod(time, kCycle_s);
                    const bool back = phase > kCycle_s / 2;
                    once->calcTarget(back ? kCycle_s - phase : phase, p, v, a);
                    if (back)
                        v = -v;
                });
        }
        InverseController::Options options;
        options.integratorAccuracy = 1e-4;
        options.maxWarnings = 3;
        InverseController controller(model->getSystem(), actuators, targets, options);
        controller.initializeActivations(state);
        int failed = 0, saturated = 0, steps = 0;
        double rss10_MB = NAN, attachment10_m = NAN, attachmentEnd_m = NAN;
        std::vector<double> cycleRmse_m;
        bool completed = true;
        std::string reason;
        for (double t = kCycle_s; t <= end_s + 1e-9 && completed; t += kCycle_s) {
            const ControlRunResult r = controller.run(state, t);
            completed = r.completed;
            reason = r.stopReason;
            failed += r.solverFailedSteps;
            saturated += r.saturatedSteps;
            steps += r.steps;
            cycleRmse_m.push_back(std::max(r.log.calcRmsError_m(0), r.log.calcRmsError_m(1)));
            model->getSystem().realize(state, SimTK::Stage::Dynamics);
            const double attachment_m = calcAttachmentError_m(*model, state);
            std::cerr << "[robustness] long run to " << t << " s: cycle RMSE "
                      << 1e3 * cycleRmse_m.back() << " mm, attachment error " << 1e3 * attachment_m
                      << " mm, RSS " << findRss_MB() << " MB, wall " << r.wallTime_s << " s\n";
            if (std::abs(t - 2 * kCycle_s) < 1e-9) {
                rss10_MB = findRss_MB();
                attachment10_m = attachment_m;
            }
            attachmentEnd_m = attachment_m;
        }
        const double rssEnd_MB = findRss_MB();
        const std::string span = opt.quick ? "15 s" : "60 s";
        rows.push_back(match("long_run " + span + ": completed", 1, completed ? 1 : 0, 0));
        if (!completed)
            rows.back().status = "FAIL: " + reason.substr(0, 200);
        rows.push_back(
            match("long_run " + span + ": control steps", std::round(end_s * 100), steps, 0));
        rows.push_back(
            bound("long_run " + span + ": failed or saturated steps", 0.0, failed + saturated));
        // the first cycle starts from rest; the second is the steady one compared with the last
        const double second = cycleRmse_m.size() > 1 ? cycleRmse_m[1] : NAN;
        rows.push_back(match("long_run " + span + ": RMSE of the last cycle vs the second (m)",
                             second, cycleRmse_m.back(), 0.1));
        rows.push_back(bound("long_run " + span + ": attachment error at the end (m)",
                             std::max(2 * attachment10_m, 1e-6), attachmentEnd_m));
        rows.push_back(bound("long_run " + span + ": RSS growth after 10 s (MB)", 20.0,
                             std::max(0.0, rssEnd_MB - rss10_MB)));
        std::cerr << "[robustness] long run: RSS " << rss10_MB << " MB at 10 s, " << rssEnd_MB
                  << " MB at " << end_s << " s; attachment error " << 1e3 * attachment10_m
                  << " mm at 10 s, " << 1e3 * attachmentEnd_m << " mm at the end\n";
    } catch (const std::exception& e) {
        Row row;
        row.suite = "robustness";
        row.check = "long_run";
        row.status = std::string("ERROR: ") + e.what();
        rows.push_back(row);
    }
    return rows;
}

SHELLMUSCLE_VERIFY_CHECK("robustness", "bad_flag_type", flagTypeChecks);
SHELLMUSCLE_VERIFY_CHECK("robustness", "bad_flag_range", flagRangeChecks);
SHELLMUSCLE_VERIFY_CHECK("robustness", "non_finite_flag", nonFiniteFlagChecks);
SHELLMUSCLE_VERIFY_CHECK("robustness", "missing_file", missingFileChecks);
SHELLMUSCLE_VERIFY_CHECK("robustness", "unwritable_output", unwritableOutputChecks);
SHELLMUSCLE_VERIFY_CHECK("robustness", "malformed_file", malformedFileChecks);
SHELLMUSCLE_VERIFY_CHECK("robustness", "absurd_value", absurdValueChecks);
SHELLMUSCLE_VERIFY_CHECK("robustness", "help", helpChecks);
SHELLMUSCLE_VERIFY_CHECK("robustness", "nan_mid_run", nanMidRunChecks);
SHELLMUSCLE_VERIFY_CHECK("robustness", "fuzz_replay", fuzzReplayChecks);
SHELLMUSCLE_VERIFY_CHECK("robustness", "long_run", longRunChecks);

}  // namespace
}  // namespace shellmuscle::verify
