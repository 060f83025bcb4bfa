// abduction: the inverse controller drives the default model's seven generated surface muscles on
// a reduced shoulder (girdle fixed, humerus on a ball) so that the epicondyles EM and EL follow a
// scapular-plane abduction 0 -> 90 deg in 3 s, then (when the data is present) the ABD01 trial of
// the thoracoscapular data set. Writes CSV / .sto logs and .vtp frames. See README.md.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/skeleton/MuscleSceneVtpWriter.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/controllers/motion/TrcFile.h>

#include "ExampleCommandLine.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace shellmuscle;

// The longest simulated time a flag accepts (s).
constexpr double kMaxTime_s = 3600;

struct Arguments {
    std::string out = "abduction_output";
    double duration_s = 3.0;  // of the 0 -> angle rotation
    double angle_deg = 90.0;
    double end_s = -1;  // simulated time (default: duration)
    int vtpFrames = 4;  // .vtp frames after t = 0 (evenly spaced)
    std::string trc = SHELLMUSCLE_SHARED_DATA_DIR "/thoracoscapular-seth2019/markers/ABD01.trc";
    bool runTrc = true;
    double trcStart_s = 3.0, trcEnd_s = 4.6;
    bool trcRaw = false;
    bool trcModelLandmarks = false;
    std::vector<std::string> muscles;  // empty = all
    bool gravity = true;
    bool strength = false;
    double sigmaMax_Pa = 1e6;
    bool physiological = false;
    double accuracy = 1e-4;  // RK-Merson; the controller's 1e-6 costs 8.5x the solves
    bool bending = false;
    bool quasiStatic = false;  // the reference scheme instead of the stepped one
    int threads = 1;
};

// The flags of README.md, with their defaults from Arguments.
void addFlags(CLI::App& app, Arguments& a) {
    app.add_option("--out", a.out, "output folder");
    app.add_option("--duration", a.duration_s, "duration of the 0 -> angle rotation (s)")
        ->check(examples::above(0, kMaxTime_s));
    app.add_option("--angle", a.angle_deg, "abduction angle (deg)")
        ->check(examples::between(-180, 180));
    app.add_option("--end", a.end_s, "simulated time (s)")
        ->default_str("the duration")
        ->check(examples::above(0, kMaxTime_s));
    app.add_option("--vtp-frames", a.vtpFrames,
                   ".vtp frames after t = 0 (evenly spaced; the run is split there)")
        ->check(examples::integerBetween(0, 1000));
    // a given trial must exist; only the default one is skipped when missing
    app.add_option("--trc", a.trc, "trial (.trc marker file)")->check(CLI::ExistingFile);
    app.add_flag("--no-trc", "skip the trial")->each([&a](const std::string&) {
        a.runTrc = false;
    });
    app.add_option("--trc-start", a.trcStart_s, "start of the trial's window (s)")
        ->check(examples::between(0, kMaxTime_s));
    app.add_option("--trc-end", a.trcEnd_s, "end of the trial's window (s)")
        ->check(examples::above(0, kMaxTime_s));
    app.add_flag("--trc-raw", a.trcRaw,
                 "registered markers as they are (no GH re-centring, no scaling)");
    app.add_flag("--trc-model-landmarks", a.trcModelLandmarks,
                 "targets = the model's own EM, EL rotated by the subject's humerus rotation");
    app.add_option_function<std::string>(
           "--muscles",
           [&a](const std::string& list) { a.muscles = examples::splitNames("--muscles", list); },
           "keep only these muscles (comma-separated)")
        ->type_name("NAME,NAME,...")
        ->default_str("all");
    app.add_flag("--no-gravity", "switch gravity off")->each([&a](const std::string&) {
        a.gravity = false;
    });
    app.add_flag("--strength", a.strength,
                 "print each muscle's insertion force at activation 1 in the rest posture");
    app.add_option("--sigma-max", a.sigmaMax_Pa, "maximum isometric stress of every muscle (Pa)")
        ->check(examples::above(0, 1e7));
    app.add_flag("--physiological", a.physiological,
                 "each muscle's maximum isometric force is its PCSA times sigma_max (thickness "
                 "texture with a tendon; use with --sigma-max 3.5e5)");
    app.add_option("--accuracy", a.accuracy, "RK-Merson accuracy of the controller's integration")
        ->check(examples::strictlyBetween(0, 1));
    app.add_flag("--bending", a.bending,
                 "Kirchhoff-Love bending of the muscle sheets (default: membranes)");
    app.add_flag("--quasi-static", a.quasiStatic,
                 "muscles in static equilibrium at every state (the reference scheme; slow) "
                 "instead of stepped with their tissue mass");
    app.add_option("--threads", a.threads, "threads for the muscles' per-step work")
        ->check(examples::integerBetween(1, 256));
}

// Runs the controller to endTime_s in vtp.getNumFrames() pieces, writing a .vtp frame at the
// start and after each piece; returns the concatenated result.
ControlRunResult runWithFrames(InverseController& controller, const ReducedShoulderModel& model,
                               SimTK::State& state, double endTime_s, int frames,
                               MuscleSceneVtpWriter& vtp) {
    model.getSystem().realize(state, SimTK::Stage::Dynamics);
    vtp.writeFrame(state);
    ControlRunResult all;
    const double t0 = state.getTime();
    const int pieces = std::max(1, frames);
    for (int p = 1; p <= pieces; ++p) {
        const double t1 = t0 + (endTime_s - t0) * p / pieces;
        ControlRunResult r;
        try {
            r = controller.run(state, t1);
        } catch (const std::exception& e) {
            // keep what ran: the pieces before this one
            std::cout << "  run stopped in (" << state.getTime() << ", " << t1
                      << "] s: " << e.what() << "\n";
            all.completed = false;
            return all;
        }
        if (p == 1) {
            all = r;
        } else {
            appendControlRun(all, r);
        }
        if (!r.completed)
            return all;
        if (frames > 0) {
            model.getSystem().realize(state, SimTK::Stage::Dynamics);
            vtp.writeFrame(state);
        }
    }
    return all;
}

// Writes <name>.csv/.sto, or <name>_partial.csv/.sto when the run stopped before its end, so
// that a partial log is never mistaken for a complete one.
void writeLog(const ControlRunResult& r, const std::string& out, const std::string& name) {
    const std::string base = out + "/" + name + (r.completed ? "" : "_partial");
    r.log.writeCsv(base + ".csv");
    r.log.writeSto(base + ".sto", name);
    std::cout << "  wrote " << base << ".csv, .sto" << (r.completed ? "" : " (INCOMPLETE run)")
              << "\n";
}

void report(const std::string& name, const ControlRunResult& r,
            const ShellMuscleActuatorModel& actuators, const ShellMuscleSubsystem& muscles,
            double derivative0_s, long long derivativeSolves0, long long solves0, long long newton0,
            long long derivativeNewton0, double simulated_s) {
    double maxError = 0;
    for (size_t k = 0; k < r.log.getSteps().size(); ++k)
        for (int l = 0; l < 2; ++l)
            maxError = std::max(maxError, r.log.calcError_m(k, l));
    const double derivative = actuators.getDerivativeWallTime_s() - derivative0_s;
    const long long dSolves = actuators.getNumDerivativeSolves() - derivativeSolves0;
    const long long dNewton = actuators.getNumDerivativeNewtonIterations() - derivativeNewton0;
    const long long solves = muscles.getNumSolves() - solves0 - dSolves;
    const long long newton = muscles.getNumNewtonIterations() - newton0 - dNewton;
    const double rest = r.wallTime_s - r.solveWallTime_s - derivative;
    // muscle solves inside the integrator, at the dtau/da cost per Newton iteration
    const double perNewton = dNewton > 0 ? derivative / dNewton : 0;
    const std::vector<std::string>& names = r.log.getActuatorNames();
    std::cout << "  activation range per muscle:";
    for (size_t i = 0; i < names.size(); ++i) {
        double lo = 1e300, hi = -1e300;
        for (const TrackingStep& s : r.log.getSteps()) {
            lo = std::min(lo, s.activations[i]);
            hi = std::max(hi, s.activations[i]);
        }
        std::cout << " " << names[i] << " [" << lo << ", " << hi << "]";
    }
    std::cout << "\n";
    std::cout << name << ": EM RMSE " << 1e3 * r.log.calcRmsError_m(0) << " mm, EL RMSE "
              << 1e3 * r.log.calcRmsError_m(1) << " mm, max error " << 1e3 * maxError
              << " mm; steps " << r.steps << ", saturated " << r.saturatedSteps
              << ", Ipopt failures " << r.solverFailedSteps << ", activations [" << r.minActivation
              << ", " << r.maxActivation << "]\n"
              << "  wall " << r.wallTime_s << " s for " << simulated_s
              << " s simulated (real-time factor " << simulated_s / r.wallTime_s << "): Ipopt "
              << r.solveWallTime_s << " s, dtau/da muscle re-solves " << derivative << " s ("
              << dSolves << " solves, " << dNewton << " Newton iterations), integrator " << rest
              << " s (" << solves << " muscle solves, " << newton << " Newton iterations, about "
              << perNewton * newton << " s of them at the re-solve cost per iteration)\n";
}

// The program once its flags are parsed.
int run(const Arguments& args) {
    // every input checked before the work: the flags that depend on each other, the output
    // folder, then (once the model is built) the trial's file
    if (args.runTrc && !(args.trcEnd_s > args.trcStart_s)) {
        std::ostringstream msg;
        msg << "--trc-end (" << args.trcEnd_s << " s) must be later than --trc-start ("
            << args.trcStart_s << " s)";
        throw Error(msg.str());
    }
    examples::prepareOutputFolder("--out", args.out);
    bool runTrial = args.runTrc;
    if (runTrial && !std::filesystem::exists(args.trc)) {
        // only the default path can be missing here (a given --trc must exist): the shared data
        // is not beside the checkout
        std::cout << "note: trial " << args.trc << " not found (no ../shared/data), skipped\n";
        runTrial = false;
    }
    if (runTrial)
        readTrcFile(args.trc);  // its errors (file and line) before the model is built
    const auto build0 = std::chrono::steady_clock::now();
    ReducedShoulderOptions modelOptions;
    modelOptions.muscleNames = args.muscles;
    modelOptions.gravity = args.gravity;
    modelOptions.sigmaMax_Pa = args.sigmaMax_Pa;
    modelOptions.physiologicalStrength = args.physiological;
    modelOptions.bending = args.bending;
    modelOptions.scheme =
        args.quasiStatic ? ShellMuscleScheme::QuasiStatic : ShellMuscleScheme::LinearizedImplicit;
    modelOptions.numThreads = args.threads;
    auto model = ReducedShoulderModel::makeDefault(modelOptions);
    SimTK::State state = model->initializeState();
    const ShellMuscleSubsystem& muscles = model->getMuscles();
    std::cout << "reduced shoulder with " << muscles.getNumMuscles() << " muscles built in "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - build0).count()
              << " s\n";
    for (const std::string& note : model->getNotes())
        std::cout << "  note: " << note << "\n";
    if (args.strength) {
        // each muscle's pull at full activation in the rest posture (the others at minimum)
        std::cout << "insertion force at activation 1, rest posture:";
        for (int m = 0; m < muscles.getNumMuscles(); ++m) {
            SimTK::State s = state;
            muscles.setActivation(s, m, 1.0);
            try {
                model->getSystem().realize(s, SimTK::Stage::Dynamics);
                std::cout << " " << muscles.getMuscle(m).getName() << " "
                          << muscles.getInsertionLoad(s, m).force_G_N.norm() << " N";
            } catch (const std::exception&) {
                std::cout << " " << muscles.getMuscle(m).getName() << " (no solve)";
            }
        }
        std::cout << "\n";
    }
    ShellMuscleActuatorModel::Options actuatorOptions;
    actuatorOptions.activationStep = 2e-3;  // the muscles solve to 5e-4 relative
    ShellMuscleActuatorModel actuators(muscles, actuatorOptions);
    InverseController::Options options;
    options.integratorAccuracy = args.accuracy;
    options.warn = [](const std::string& m) { std::cerr << "abduction: " << m << "\n"; };
    options.bodyNames = model->getBodyNames();

    // the trial is read and checked before any simulation
    MarkerAbduction trial;
    if (runTrial) {
        MarkerAbductionOptions mo;
        mo.start_s = args.trcStart_s;
        mo.end_s = args.trcEnd_s;
        mo.relativeToGlenohumeral = !args.trcRaw;
        mo.scaleToModel = !args.trcRaw;
        mo.modelLandmarks = args.trcModelLandmarks;
        trial = makeMarkerAbduction(*model, args.trc, mo);
    }

    bool incomplete = false;  // a run that stopped early makes the exit status 2

    // 1. scapular-plane abduction
    const ScapularPlaneAbduction task =
        makeScapularPlaneAbduction(*model, args.angle_deg * M_PI / 180, args.duration_s);
    std::cout << "scapular plane " << task.planeAngleFromFrontal_deg
              << " deg anterior of the frontal plane, axis (" << task.axis_G.transpose() << ")\n";
    // One controlled phase: frames, log and report under `name`.
    auto runPhase = [&](const std::string& name, const std::string& title,
                        const std::vector<LandmarkTarget>& targets, SimTK::State& st,
                        double end_s) {
        MuscleSceneVtpWriter vtp(muscles, args.out, name, 21, 9);
        for (const std::string& b : {"thorax", "clavicle", "scapula", "humerus", "forearm"})
            vtp.addBone(b, model->getBodyIndex(b), model->getDescription().getBone(b).mesh);
        InverseController controller(model->getSystem(), actuators, targets, options);
        const double d0 = actuators.getDerivativeWallTime_s();
        const long long ds0 = actuators.getNumDerivativeSolves(),
                        dn0 = actuators.getNumDerivativeNewtonIterations(),
                        s0 = muscles.getNumSolves(), n0 = muscles.getNumNewtonIterations();
        controller.initializeActivations(st);
        const ControlRunResult r =
            runWithFrames(controller, *model, st, end_s, args.vtpFrames, vtp);
        writeLog(r, args.out, name);
        std::cout << "  wrote " << vtp.getIndexPath() << "\n";
        report(title, r, actuators, muscles, d0, ds0, s0, n0, dn0, st.getTime());
        incomplete = incomplete || !r.completed;
    };
    runPhase("abduction", "scapular-plane abduction", task.targets, state,
             args.end_s > 0 ? args.end_s : args.duration_s);

    // 2. the ABD01 trial
    if (runTrial) {
        std::cout << "trial " << args.trc << " [" << args.trcStart_s << ", " << args.trcEnd_s
                  << "] s: thorax registration RMS " << 1e3 * trial.registration.rmsResidual_m
                  << " mm, scale " << trial.scale << ", elevation " << trial.startElevation_deg
                  << " -> max " << trial.maxElevation_deg << " deg, initial pose fit "
                  << 1e3 * trial.initialFitResidual_m << " mm\n";
        SimTK::State s = model->initializeState();
        setHumerusRotation(*model, s, trial.R_initial);
        model->getSystem().realize(s, SimTK::Stage::Position);
        runPhase("trial", "trial", trial.targets, s, trial.duration_s);
    }
    return incomplete ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    return examples::runProgram<Arguments>(
        argc, argv, "abduction",
        "The inverse controller drives the default model's seven surface muscles "
        "through a scapular-plane abduction and the ABD01 trial (see README.md).",
        addFlags, run);
}
