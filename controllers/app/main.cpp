// The shellmuscle command: run an activity or a trial on the shoulder, describe a model,
// generate its muscles, run the verification suites.

#include <shellmuscle/Error.h>
#include <shellmuscle/app/ModelInfo.h>
#include <shellmuscle/app/ProgressBar.h>
#include <shellmuscle/app/ScenarioRun.h>
#include <shellmuscle/app/ShoulderRun.h>
#include <shellmuscle/bodies/skeleton/MuscleSceneVtpWriter.h>
#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>
#include <shellmuscle/controllers/activities/ShoulderActivity.h>

#include <ExampleCommandLine.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

using namespace shellmuscle;

namespace {

// exit statuses
constexpr int kOk = 0;
constexpr int kBadInput = 1;
constexpr int kIncompleteRun = 2;

std::string listActivities() {
    std::ostringstream o;
    for (const ShoulderActivityDefinition& d : getBuiltInActivities())
        o << "  " << std::setw(18) << std::left << d.name << d.title << " (" << d.defaultDuration_s
          << " s)\n";
    return o.str();
}

// messages on stderr and, unless quiet, a progress bar per run
app::RunCallbacks makeCallbacks(std::unique_ptr<app::ProgressBar>& bar, const std::string& label,
                                const std::string& subcommand, bool quiet) {
    app::RunCallbacks callbacks;
    callbacks.message = [subcommand](const std::string& m) {
        std::cerr << "shellmuscle " << subcommand << ": " << m << "\n";
    };
    if (!quiet) {
        callbacks.start = [&bar, label](double total_s) {
            app::ProgressBar::Options o;
            o.terminal = app::isStderrTerminal();
            bar = std::make_unique<app::ProgressBar>(std::cerr, label, total_s, o);
        };
        callbacks.progress = [&bar](double t, int saturated) {
            if (bar)
                bar->update(t, saturated);
        };
        callbacks.finish = [&bar](double t, int saturated, bool completed) {
            if (bar)
                bar->finish(t, saturated, completed);
        };
    }
    return callbacks;
}

int runCommand(const app::RunOptions& options, bool quiet) {
    // an unusable output folder fails before the model is built
    if (!options.out.empty())
        examples::prepareOutputFolder("--out", options.out);
    std::unique_ptr<app::ProgressBar> bar;
    const app::RunCallbacks callbacks = makeCallbacks(bar, options.input, "run", quiet);
    std::cout << "shellmuscle run " << options.input << " on the " << options.model
              << " model (building the model; the first run generates the muscles, about a "
                 "minute)\n";
    const app::RunOutcome outcome = app::runShoulder(options, callbacks);
    const app::RunSummary& s = outcome.summary;
    std::cout << std::setprecision(4) << s.input << ": " << s.steps << " steps, "
              << s.saturatedSteps << " saturated, " << s.failedSteps << " failed; RMSE";
    for (size_t l = 0; l < s.landmarks.size(); ++l)
        std::cout << " " << s.landmarks[l] << " " << s.rmse_mm[l] << " mm";
    std::cout << "; GH force peak " << s.peakGhForce_N << " N, mean " << s.meanGhForce_N << " N; "
              << s.simulated_s << " s simulated in " << s.wall_s << " s wall (real-time factor "
              << s.realTimeFactor << "; model built in " << s.buildWall_s << " s)\n";
    if (!options.out.empty())
        std::cout << "wrote " << s.files.size() << " files to " << options.out << "/ ("
                  << s.files.front()
                  << ", plots/*.png, pictures/*.png, run.pvd for ParaView, summary.json)\n";
    if (!s.completed) {
        std::cerr << "shellmuscle run: INCOMPLETE: " << s.stopReason << "\n";
        return kIncompleteRun;
    }
    return kOk;
}

std::string formatNumber(double x) {
    if (!std::isfinite(x))
        return "-";
    std::ostringstream o;
    o << std::fixed << std::setprecision(std::fabs(x) < 10 ? 3 : 1) << x;
    return o.str();
}

int scenarioCommand(app::ScenarioRunOptions& options, const std::string& name,
                    const std::vector<std::string>& muscles, double activationScale, bool quiet) {
    if (!options.run.out.empty())
        examples::prepareOutputFolder("--out", options.run.out);
    options.run.scenario = app::makeCommandScenario(name, muscles, activationScale);
    std::unique_ptr<app::ProgressBar> bar;
    const app::RunCallbacks callbacks = makeCallbacks(bar, options.run.input, "scenario", quiet);
    std::cout << "shellmuscle scenario " << options.run.scenario.getName() << ": "
              << options.run.input << " on the intact shoulder, then with\n"
              << options.run.scenario.describe()
              << "(a scenario that moves bones regenerates its muscles the first time, minutes)\n";
    const app::ScenarioComparison c = app::runScenarioComparison(options, callbacks);
    const app::RunSummary& a = c.intact.summary;
    const app::RunSummary& b = c.changed.summary;
    std::cout << std::left << std::setw(28) << "" << std::right << std::setw(12) << "intact"
              << std::setw(14) << c.scenario.substr(0, 13) << std::setw(12) << "difference\n";
    auto row = [](const std::string& label, double x, double y) {
        std::cout << std::left << std::setw(28) << label << std::right << std::setw(12)
                  << formatNumber(x) << std::setw(14) << formatNumber(y) << std::setw(12)
                  << formatNumber(y - x) << "\n";
    };
    row("steps saturated", a.saturatedSteps, b.saturatedSteps);
    row("range of motion (deg)", c.intact.rangeOfMotion_deg, c.changed.rangeOfMotion_deg);
    row("GH force peak (N)", a.peakGhForce_N, b.peakGhForce_N);
    row("GH force mean (N)", a.meanGhForce_N, b.meanGhForce_N);
    row("GH force mean, both tracked", c.intactTrackedMeanGhForce_N,
        c.scenarioTrackedMeanGhForce_N);
    for (const app::MuscleComparison& m : c.muscles)
        row("peak activation " + m.muscle.substr(0, 12), m.intactPeak, m.scenarioPeak);
    if (!options.run.out.empty())
        std::cout << "wrote " << options.run.out << "/summary.json (the differences), plots/, "
                  << "intact/ and " << app::getScenarioRunFolderName(options.run.scenario)
                  << "/ (each as 'shellmuscle run' writes)\n";
    if (!c.completed) {
        std::cerr << "shellmuscle scenario: INCOMPLETE:"
                  << (a.completed ? "" : " intact: " + a.stopReason)
                  << (b.completed ? "" : " " + c.scenario + ": " + b.stopReason) << "\n";
        return kIncompleteRun;
    }
    return kOk;
}

int generateCommand(const std::string& model, const std::string& out, bool noCache) {
    if (model != "default")
        throw Error("--model " + model +
                    ": generate makes the default model's muscles; the muscles of an imported "
                    ".osim model are generated by 'shellmuscle verify generation' "
                    "(docs/generation.md)");
    examples::prepareOutputFolder("--out", out);
    DefaultMuscleOptions muscleOptions;
    muscleOptions.useCache = !noCache;
    std::cout << "generating the default model's muscles"
              << (noCache ? "" : " (or reading the cache " + findMuscleCacheDirectory() + ")")
              << "\n";
    auto reduced = ReducedShoulderModel::makeDefault({}, muscleOptions);
    SimTK::State state = reduced->initializeState();
    reduced->getSystem().realize(state, SimTK::Stage::Dynamics);
    const ShellMuscleSubsystem& muscles = reduced->getMuscles();
    for (int m = 0; m < muscles.getNumMuscles(); ++m)
        std::cout << "  " << muscles.getMuscle(m).getName() << "\n";
    for (const std::string& n : reduced->getNotes())
        std::cout << "  note: " << n << "\n";
    MuscleSceneVtpWriter vtp(muscles, out, "muscles");
    for (const char* b : {"thorax", "clavicle", "scapula", "humerus", "forearm"})
        vtp.addBone(b, reduced->getBodyIndex(b), reduced->getDescription().getBone(b).mesh);
    vtp.writeFrame(state);
    std::cout << "wrote " << vtp.getIndexPath() << " (rest posture, for ParaView)\n";
    return kOk;
}

// shellmuscle-verify sits next to this program (build/bin or the installed bin/).
int verifyCommand(const std::vector<std::string>& args) {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::filesystem::path verify = self.parent_path() / "shellmuscle-verify";
    if (ec || !std::filesystem::exists(verify))
        throw Error("verify: shellmuscle-verify not found next to " + self.string() +
                    " (build the target shellmuscle-verify)");
    std::vector<std::string> all = {verify.string()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    std::cout.flush();
    execv(verify.c_str(), argv.data());
    throw Error("verify: cannot start " + verify.string());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "shellmuscle: simulations of the human shoulder with muscles as thin B-spline shells that "
        "wrap on the bones.",
        "shellmuscle"};
    app.option_defaults()->always_capture_default();
    app.set_help_flag("-h,--help", "print the subcommands and flags with their defaults and exit");
    app.require_subcommand(1);
    app.footer(
        "Examples:\n"
        "  shellmuscle run abduction --out results        the 3 s scapular-plane abduction\n"
        "  shellmuscle run comb_hair --duration 5 --hand-load-kg 0.5\n"
        "  shellmuscle run ABD01.mot --motion-model TSM_subject_noWeight.osim --duration 2\n"
        "  shellmuscle scenario tear --muscle supraspinatus --activity abduction\n"
        "  shellmuscle info default                       bones, joints, muscles, strengths\n"
        "  shellmuscle verify shells tracking             the verification suites\n"
        "Exit status: 0 done, 1 bad input (the message names the flag or file), 2 a run that "
        "stopped before its end (its outputs are written as far as it went).\n"
        "Each subcommand has --help.");

    app::RunOptions run;
    bool quiet = false;
    CLI::App* runApp = app.add_subcommand(
        "run", "an inverse-controlled simulation of an activity or a trial on the shoulder");
    runApp
        ->add_option("input", run.input,
                     "a built-in activity, a .trc marker trial or a .mot coordinate file")
        ->required();
    runApp->add_option("--model", run.model, "'default' (the embedded model)");
    runApp->add_option("--motion-model", run.motionModel,
                       "the OpenSim .osim model whose coordinates a .mot holds");
    runApp->add_option("--hand-load-kg", run.handLoad_kg, "mass held in the hand (kg)")
        ->check(examples::between(0, 100));
    runApp
        ->add_option("--duration", run.duration_s,
                     "simulated time (s): an activity's duration, a trial's window")
        ->check(examples::between(0, 3600))
        ->default_str("the activity's default or the whole trial");
    runApp->add_option("--amplitude", run.amplitude, "scale of an activity's joint angles")
        ->check(examples::between(0.05, 1.5));
    runApp->add_option("--trial-start", run.trialStart_s, "start of a trial's window (s)")
        ->check(examples::between(0, 1e5));
    runApp->add_option("--threads", run.threads, "threads for the muscles' per-step work")
        ->check(examples::integerBetween(1, 256));
    runApp
        ->add_option("--control-rate", run.controlRate_Hz,
                     "inverse-control rate (Hz); a trial with abrupt frame-to-frame changes is "
                     "tracked closer at 200")
        ->check(examples::between(10, 1000));
    runApp
        ->add_option_function<std::string>(
            "--muscles",
            [&run](const std::string& list) {
                run.muscles = examples::splitNames("--muscles", list);
            },
            "keep only these muscles (comma-separated)")
        ->type_name("NAME,NAME,...")
        ->default_str("all");
    runApp->add_option("--out", run.out, "output folder");
    runApp->add_option("--vtp-frames", run.vtpFrames, ".vtp frames after t = 0")
        ->check(examples::integerBetween(0, 100000));
    runApp->add_option("--pictures", run.pictures, "pictures of the shoulder (frames)")
        ->check(examples::integerBetween(0, 1000));
    runApp->add_flag("--free-girdle", run.freeGirdle,
                     "the full shoulder (free clavicle and scapula) tracking a .trc trial on the "
                     "default model, from its markers registered on the thorax");
    runApp->add_flag("--no-plots", "skip the PNG/SVG plots")->each([&run](const std::string&) {
        run.plots = false;
    });
    runApp->add_flag("--physiological", run.physiologicalStrength,
                     "each muscle's strength from its PCSA at 0.35 MPa instead of uniform 1 MPa "
                     "sheets");
    runApp->add_flag("--quiet", quiet, "no progress bar");
    runApp
        ->add_option("--nan-target-after", run.nanTargetAfter_s,
                     "test of the run's numerical guard: the targets are NaN after this time (s), "
                     "so the run stops there, writes run_partial.csv/.sto and exits with 2")
        ->check(examples::between(0, 3600))
        ->default_str("off");
    runApp->footer("Built-in activities:\n" + listActivities() +
                   "Examples:\n"
                   "  shellmuscle run abduction --out results\n"
                   "  shellmuscle run forward_flexion --amplitude 0.5 --duration 3\n"
                   "  shellmuscle run trial.trc --trial-start 1 --duration 2\n"
                   "Writes run.csv, run.sto, run.pvd + .vtp, summary.json, plots/, pictures/ "
                   "to --out.");

    app::ScenarioRunOptions scenario;
    scenario.run.out = "scenario_results";
    scenario.run.vtpFrames = 5;
    scenario.run.pictures = 2;
    std::string scenarioName;
    std::vector<std::string> scenarioMuscles;
    double activationScale = 0;
    bool scenarioQuiet = false;
    CLI::App* scenarioApp = app.add_subcommand(
        "scenario",
        "a clinical scenario against the intact shoulder: the same activity on both, then the "
        "differences of activations, glenohumeral force and range of motion");
    scenarioApp
        ->add_option("scenario", scenarioName,
                     "paralysis, tear, rsa, transfer (with --muscle), or a predefined name")
        ->required();
    scenarioApp
        ->add_option_function<std::string>(
            "--muscle",
            [&scenarioMuscles](const std::string& list) {
                std::stringstream names(list);
                for (std::string name; std::getline(names, name, ',');)
                    scenarioMuscles.push_back(name);
            },
            "the muscles of the scenario (comma-separated)")
        ->type_name("NAME,...")
        ->default_str(
            "paralysis: infraspinatus, tear: supraspinatus, rsa: none, transfer: the "
            "clavicular pectoralis major");
    scenarioApp
        ->add_option("--activation-scale", activationScale,
                     "paralysis: the muscles' activation scale (0 = paralysed)")
        ->check(examples::between(0, 1));
    scenarioApp->add_option("--activity", scenario.run.input,
                            "a built-in activity or a .trc trial (as 'run')");
    scenarioApp
        ->add_option("--duration", scenario.run.duration_s,
                     "simulated time (s): an activity's duration, a trial's window")
        ->check(examples::between(0, 3600))
        ->default_str("the activity's default");
    scenarioApp->add_option("--amplitude", scenario.run.amplitude, "scale of the activity's angles")
        ->check(examples::between(0.05, 1.5));
    scenarioApp
        ->add_option("--hand-load-kg", scenario.run.handLoad_kg, "mass held in the hand (kg)")
        ->check(examples::between(0, 100));
    scenarioApp
        ->add_option("--rom-tolerance", scenario.romTolerance_m,
                     "range of motion: the highest elevation with every landmark this close to "
                     "its target (m)")
        ->check(examples::strictlyBetween(0, 1));
    scenarioApp->add_option("--threads", scenario.run.threads, "threads for the muscles")
        ->check(examples::integerBetween(1, 256));
    scenarioApp->add_option("--out", scenario.run.out, "output folder");
    scenarioApp->add_option("--vtp-frames", scenario.run.vtpFrames, ".vtp frames of each run")
        ->check(examples::integerBetween(0, 100000));
    scenarioApp->add_option("--pictures", scenario.run.pictures, "pictures of each run (frames)")
        ->check(examples::integerBetween(0, 1000));
    scenarioApp->add_flag("--no-plots", "skip the PNG/SVG plots")
        ->each([&scenario](const std::string&) { scenario.run.plots = false; });
    scenarioApp->add_flag("--quiet", scenarioQuiet, "no progress bar");
    {
        std::string predefined;
        for (const std::string& n : Scenario::getPredefinedNames())
            predefined += (predefined.empty() ? "" : ", ") + n;
        scenarioApp->footer(
            "Scenarios: paralysis (--muscle, --activation-scale), tear (--muscle: its tendon "
            "torn, the muscle removed), rsa (reverse shoulder arthroplasty; --muscle adds a "
            "tear), transfer (pectoralis major onto the subscapularis footprint; needs a model "
            "with a pectoralis major), or a predefined one: " +
            predefined +
            ".\nExamples:\n"
            "  shellmuscle scenario tear --muscle supraspinatus --activity abduction --out ssp\n"
            "  shellmuscle scenario paralysis --muscle infraspinatus --activation-scale 0.2\n"
            "  shellmuscle scenario rsa --activity abduction --duration 2\n"
            "  shellmuscle scenario tear_massive --activity drink\n"
            "Writes intact/ and <scenario>/ (each as 'run' writes), summary.json (scenario "
            "minus intact: activations, GH force, range of motion) and plots/compare_*.png/.svg "
            "to --out. Exit status 2 when a run stopped early.");
    }

    std::string infoModel = "default";
    CLI::App* infoApp =
        app.add_subcommand("info", "a model's bones, joints, muscles, landmarks and strengths");
    infoApp->add_option("model", infoModel, "'default' or an OpenSim .osim file");
    infoApp->footer("Examples:\n  shellmuscle info\n  shellmuscle info TSM_subject_noWeight.osim");

    std::string generateModel = "default", generateOut = "muscles";
    bool noCache = false;
    CLI::App* generateApp =
        app.add_subcommand("generate", "generate a model's surface muscles (cached)");
    generateApp->add_option("--model", generateModel, "'default'");
    generateApp->add_option("--out", generateOut, "output folder (muscles.pvd, .vtp)");
    generateApp->add_flag("--no-cache", noCache, "regenerate instead of reading the cache");
    generateApp->footer("Example:\n  shellmuscle generate --out muscles");

    std::vector<std::string> verifyArgs;
    CLI::App* verifyApp = app.add_subcommand(
        "verify", "run the verification suites (shellmuscle-verify; its --help lists them)");
    verifyApp->allow_extras();
    verifyApp->prefix_command();
    verifyApp->footer(
        "Examples:\n  shellmuscle verify shells fibres skeleton tracking wrapping\n"
        "  shellmuscle verify --list\n"
        "Arguments are passed to shellmuscle-verify; it prints one CSV row per check and exits "
        "non-zero if a row fails.");

    // "--out --help" would otherwise make a folder named --help and run
    for (CLI::App* sub : {runApp, scenarioApp, infoApp, generateApp})
        for (CLI::Option* option : sub->get_options())
            if (option->get_items_expected_max() > 0)
                option->check(examples::notAFlag());

    // CLI11 would only say that a subcommand is required
    const std::set<std::string> subcommands = {"run", "scenario", "info", "generate", "verify"};
    if (argc > 1 && argv[1][0] != '-' && !subcommands.count(argv[1])) {
        std::cerr << "shellmuscle: unknown subcommand '" << argv[1]
                  << "' (run, scenario, info, generate, verify; see shellmuscle --help)\n";
        return kBadInput;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? kOk : kBadInput;
    }
    try {
        if (runApp->parsed())
            return runCommand(run, quiet);
        if (scenarioApp->parsed())
            return scenarioCommand(scenario, scenarioName, scenarioMuscles, activationScale,
                                   scenarioQuiet);
        if (infoApp->parsed()) {
            app::printModelInfo(infoModel, std::cout);
            return kOk;
        }
        if (generateApp->parsed())
            return generateCommand(generateModel, generateOut, noCache);
        if (verifyApp->parsed())
            return verifyCommand(verifyApp->remaining());
    } catch (const std::exception& e) {
        std::cerr << "shellmuscle: " << e.what() << "\n";
        return kBadInput;
    }
    return kOk;
}
