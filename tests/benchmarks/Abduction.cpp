// End-to-end abduction: the reduced default shoulder (ReducedShoulderModel; muscles from the
// cache, set SHELLMUSCLE_CACHE_DIR) tracking EM and EL through a scapular-plane abduction 0 -> 90
// deg in 3 s at 100 Hz with gravity (InverseController, RK-Merson at 1e-4), one thread.
// - BM_AbductionSchemes: in one process, the seven surface muscles stepped (the whole 3 s), the
//   same muscles quasi-static (the first 0.5 s: the reference scheme takes minutes), and line
//   muscles on the same skeleton and attachments (origin and insertion at the centroids of the
//   attached control points, maximum force the surface muscle's sigma_max t w) with the same
//   controller: wall per simulated second of each and their ratios, and the stepped run's split
//   per step (muscle assembly, factorisation, back-substitution, the rest of the muscle steps,
//   skeleton integration, Ipopt, the rest of the controller).
// - BM_AbductionScaling: the stepped run's first second with 7, 14 and 28 muscles (each default
//   muscle 1, 2 or 4 times), sheets with 1x or about 2x the control points along the fibres, on
//   1 or 2 threads: muscle work per step.
// Run: SHELLMUSCLE_CACHE_DIR=build/muscle_cache build/bin/bench_Abduction

#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace shellmuscle;

constexpr double kDuration_s = 3.0;  // of the abduction's targets

struct RunFigures {
    double simulated_s = 0, wall_s = 0, ipopt_s = 0, integrator_s = 0, interval_s = 0, rmse_m = 0;
    int steps = 0, saturated = 0, failed = 0;
    bool completed = false;
    ShellMuscleStepStatistics muscles;  // of this run only
};

InverseController::Options makeControllerOptions() {
    InverseController::Options options;
    options.warn = [](const std::string&) {};
    options.integratorAccuracy = 1e-4;
    return options;
}

RunFigures track(ReducedShoulderModel& model, const ActuatorModel& actuators, double end_s) {
    SimTK::State state = model.initializeState();
    const ScapularPlaneAbduction task = makeScapularPlaneAbduction(model, M_PI / 2, kDuration_s);
    InverseController controller(model.getSystem(), actuators, task.targets,
                                 makeControllerOptions());
    const ShellMuscleStepStatistics before = model.getMuscles().getStepStatistics();
    controller.initializeActivations(state);
    const ControlRunResult r = controller.run(state, end_s);
    const ShellMuscleStepStatistics after = model.getMuscles().getStepStatistics();
    RunFigures f;
    f.simulated_s = state.getTime();
    f.wall_s = r.wallTime_s;
    f.ipopt_s = r.solveWallTime_s;
    f.integrator_s = r.integratorWallTime_s;
    f.interval_s = r.intervalWallTime_s;
    f.steps = r.steps;
    f.saturated = r.saturatedSteps;
    f.failed = r.solverFailedSteps;
    f.completed = r.completed;
    f.rmse_m = std::max(r.log.calcRmsError_m(0), r.log.calcRmsError_m(1));
    f.muscles.steps = after.steps - before.steps;
    f.muscles.factorizations = after.factorizations - before.factorizations;
    f.muscles.substeps = after.substeps - before.substeps;
    f.muscles.assemblyWall_s = after.assemblyWall_s - before.assemblyWall_s;
    f.muscles.factorizationWall_s = after.factorizationWall_s - before.factorizationWall_s;
    f.muscles.solveWall_s = after.solveWall_s - before.solveWall_s;
    return f;
}

RunFigures trackSurfaceMuscles(ShellMuscleScheme scheme, double end_s, int copies = 1,
                               int refinementU = 1, int threads = 1) {
    ReducedShoulderOptions options;
    options.scheme = scheme;
    options.copies = copies;
    options.refinementU = refinementU;
    options.numThreads = threads;
    auto model = ReducedShoulderModel::makeDefault(options);
    ShellMuscleActuatorModel::Options actuatorOptions;
    actuatorOptions.activationStep = 2e-3;  // quasi-static: the muscles solve to 5e-4 relative
    ShellMuscleActuatorModel actuators(model->getMuscles(), actuatorOptions);
    return track(*model, actuators, end_s);
}

RunFigures trackLineMuscles(double end_s) {
    // the surface muscles' attachments, as line muscles on a skeleton without surface muscles
    auto surface = ReducedShoulderModel::makeDefault();
    const ShellMuscleSubsystem& shells = surface->getMuscles();
    ReducedShoulderOptions options;
    options.surfaceMuscles = false;
    auto model = ReducedShoulderModel::makeDefault(options);
    LineMuscleActuatorModel lines(model->getMatterSubsystem(), model->updForceSubsystem());
    for (int m = 0; m < shells.getNumMuscles(); ++m) {
        const ShellMuscle& shell = shells.getMuscle(m);
        LineMuscle line;
        line.name = shell.getName();
        const auto centroid = [](const ShellMuscleAttachment& a) {
            SimTK::Vec3 sum(0);
            for (const SimTK::Vec3& p : a.stations_B)
                sum += p;
            return sum / static_cast<double>(a.stations_B.size());
        };
        line.originBody = shell.getAttachments()[0].body;
        line.p_AO_m = centroid(shell.getAttachments()[0]);
        line.insertionBody = shell.getAttachments()[1].body;
        line.p_BI_m = centroid(shell.getAttachments()[1]);
        line.maxForce_N = shell.getNewtonOptions().minForceScale_N;  // sigma_max t w
        line.dynamics = shell.getActivationDynamics();
        lines.addMuscle(line);
    }
    return track(*model, lines, end_s);
}

void report(benchmark::State& bench, const std::string& prefix, const RunFigures& f) {
    bench.counters[prefix + "wall_per_simulated_s"] = f.wall_s / f.simulated_s;
    bench.counters[prefix + "simulated_s"] = f.simulated_s;
    bench.counters[prefix + "rmse_mm"] = 1e3 * f.rmse_m;
    bench.counters[prefix + "saturated_steps"] = f.saturated;
    bench.counters[prefix + "failed"] = f.failed + (f.completed ? 0 : 1);
}

void BM_AbductionSchemes(benchmark::State& bench) {
    RunFigures stepped, quasiStatic, line;
    for (auto _ : bench) {
        stepped = trackSurfaceMuscles(ShellMuscleScheme::LinearizedImplicit, kDuration_s);
        quasiStatic = trackSurfaceMuscles(ShellMuscleScheme::QuasiStatic, 0.5);
        line = trackLineMuscles(kDuration_s);
    }
    report(bench, "stepped_", stepped);
    report(bench, "quasistatic_", quasiStatic);
    report(bench, "line_", line);
    const double steppedCost = stepped.wall_s / stepped.simulated_s;
    bench.counters["ratio_stepped_over_line"] = steppedCost / (line.wall_s / line.simulated_s);
    bench.counters["ratio_quasistatic_over_stepped"] =
        quasiStatic.wall_s / quasiStatic.simulated_s / steppedCost;
    // the stepped run's split per control step (ms)
    const double n = stepped.steps, ms = 1e3;
    const ShellMuscleStepStatistics& m = stepped.muscles;
    bench.counters["step_ms"] = ms * stepped.wall_s / n;
    bench.counters["step_assembly_ms"] = ms * m.assemblyWall_s / n;
    bench.counters["step_factorization_ms"] = ms * m.factorizationWall_s / n;
    bench.counters["step_backsubstitution_ms"] = ms * m.solveWall_s / n;
    bench.counters["step_muscle_other_ms"] =
        ms * (stepped.interval_s - m.assemblyWall_s - m.factorizationWall_s - m.solveWall_s) / n;
    bench.counters["step_skeleton_ms"] = ms * stepped.integrator_s / n;
    bench.counters["step_ipopt_ms"] = ms * stepped.ipopt_s / n;
    bench.counters["step_controller_other_ms"] =
        ms * (stepped.wall_s - stepped.interval_s - stepped.integrator_s - stepped.ipopt_s) / n;
    bench.counters["factorizations_per_muscle_step"] =
        static_cast<double>(m.factorizations) / (7.0 * static_cast<double>(m.steps));
    bench.counters["substepped_muscle_steps"] = static_cast<double>(m.substeps);
}

// range(0): copies of each muscle (7 muscles each); range(1): refinement along u; range(2):
// threads
void BM_AbductionScaling(benchmark::State& bench) {
    const int copies = static_cast<int>(bench.range(0));
    const int refinement = static_cast<int>(bench.range(1));
    const int threads = static_cast<int>(bench.range(2));
    RunFigures f;
    for (auto _ : bench)
        f = trackSurfaceMuscles(ShellMuscleScheme::LinearizedImplicit, 1.0, copies, refinement,
                                threads);
    const double n = f.steps;
    bench.counters["muscles"] = 7 * copies;
    bench.counters["refinement_u"] = refinement;
    bench.counters["threads"] = threads;
    bench.counters["muscle_work_per_step_ms"] = 1e3 * f.interval_s / n;
    bench.counters["step_ms"] = 1e3 * f.wall_s / n;
    bench.counters["rmse_mm"] = 1e3 * f.rmse_m;
    bench.counters["failed"] = f.failed + (f.completed ? 0 : 1);
}

}  // namespace

BENCHMARK(BM_AbductionSchemes)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_AbductionScaling)
    ->Args({1, 1, 1})
    ->Args({2, 1, 1})
    ->Args({4, 1, 1})
    ->Args({1, 2, 1})
    ->Args({4, 1, 2})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
