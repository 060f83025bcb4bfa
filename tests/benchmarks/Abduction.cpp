// End-to-end abduction: the reduced default shoulder with its seven generated surface muscles
// (ReducedShoulderModel; muscles from the cache, set SHELLMUSCLE_CACHE_DIR) tracking EM and EL
// through a scapular-plane abduction 0 -> 90 deg in 3 s at 100 Hz, with gravity
// (InverseController, ShellMuscleActuatorModel). Reports wall time and real-time factor of the
// whole run and its split: Ipopt, the dtau/da muscle re-solves of the controller, and the
// integrator (RK-Merson with its own muscle solves); the integrator's muscle-solve share is
// estimated from its Newton iterations at the re-solves' cost per iteration. One iteration (a run
// takes minutes; both integrator accuracies). Run: SHELLMUSCLE_CACHE_DIR=build/muscle_cache
// build/bin/bench_Abduction

#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>

namespace {

using namespace shellmuscle;

void BM_Abduction(benchmark::State& bench) {
    const double duration_s = static_cast<double>(bench.range(0)) / 10;
    const double accuracy = std::pow(10.0, -static_cast<double>(bench.range(1)));
    auto model = ReducedShoulderModel::makeDefault();
    const ShellMuscleSubsystem& muscles = model->getMuscles();
    double wall = 0, ipopt = 0, derivative = 0, cpu = 0, rmse = 0, solves = 0, newton = 0,
           dNewton = 0, saturated = 0;
    for (auto _ : bench) {
        SimTK::State state = model->initializeState();
        ShellMuscleActuatorModel::Options actuatorOptions;
        actuatorOptions.activationStep = 2e-3;  // the muscles solve to 5e-4 relative
        ShellMuscleActuatorModel actuators(muscles, actuatorOptions);
        const ScapularPlaneAbduction task = makeScapularPlaneAbduction(*model, M_PI / 2, 3.0);
        InverseController::Options options;
        options.warn = [](const std::string&) {};
        options.integratorAccuracy = accuracy;
        InverseController controller(model->getSystem(), actuators, task.targets, options);
        controller.initializeActivations(state);
        const long long s0 = muscles.getNumSolves(), n0 = muscles.getNumNewtonIterations();
        const double d0 = actuators.getDerivativeWallTime_s();
        const long long dn0 = actuators.getNumDerivativeNewtonIterations(),
                        ds0 = actuators.getNumDerivativeSolves();
        const std::clock_t c0 = std::clock();
        const ControlRunResult r = controller.run(state, duration_s);
        cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        wall += r.wallTime_s;
        ipopt += r.solveWallTime_s;
        derivative += actuators.getDerivativeWallTime_s() - d0;
        dNewton += actuators.getNumDerivativeNewtonIterations() - dn0;
        solves += muscles.getNumSolves() - s0 - (actuators.getNumDerivativeSolves() - ds0);
        newton += muscles.getNumNewtonIterations() - n0 -
                  (actuators.getNumDerivativeNewtonIterations() - dn0);
        saturated += r.saturatedSteps;
        rmse = std::max(r.log.calcRmsError_m(0), r.log.calcRmsError_m(1));
    }
    const double n = static_cast<double>(bench.iterations());
    const double integrator = (wall - ipopt - derivative) / n;
    bench.counters["simulated_s"] = duration_s;
    bench.counters["integrator_accuracy"] = accuracy;
    bench.counters["wall_s"] = wall / n;
    bench.counters["cpu_s"] = cpu / n;
    bench.counters["real_time_factor"] = duration_s * n / wall;
    bench.counters["ipopt_s"] = ipopt / n;
    bench.counters["dtau_da_resolves_s"] = derivative / n;
    bench.counters["integrator_s"] = integrator;
    bench.counters["integrator_muscle_solves"] = solves / n;
    bench.counters["integrator_newton_iterations"] = newton / n;
    bench.counters["integrator_muscle_solves_s_est"] =
        dNewton > 0 ? derivative / dNewton * newton / n : 0;
    bench.counters["saturated_steps"] = saturated / n;
    bench.counters["rmse_mm"] = 1e3 * rmse;
}
// The follow-the-bones predictor of the muscle solves (ReducedShoulderOptions::
// followBonesPredictor) on and off in one process, over the first 0.5 s of the same abduction
// (accuracy 1e-4): integrator Newton iterations and wall time of each, and their ratios.
void BM_AbductionPredictor(benchmark::State& bench) {
    struct Run {
        double wall_s = 0;
        long long newton = 0, fallbacks = 0;
        double rmse_m = 0;
    };
    const auto run = [](bool predictor) {
        ReducedShoulderOptions shoulder;
        shoulder.followBonesPredictor = predictor;
        auto model = ReducedShoulderModel::makeDefault(shoulder);
        const ShellMuscleSubsystem& muscles = model->getMuscles();
        SimTK::State state = model->initializeState();
        ShellMuscleActuatorModel::Options actuatorOptions;
        actuatorOptions.activationStep = 2e-3;
        ShellMuscleActuatorModel actuators(muscles, actuatorOptions);
        const ScapularPlaneAbduction task = makeScapularPlaneAbduction(*model, M_PI / 2, 3.0);
        InverseController::Options options;
        options.warn = [](const std::string&) {};
        options.integratorAccuracy = 1e-4;
        InverseController controller(model->getSystem(), actuators, task.targets, options);
        controller.initializeActivations(state);
        const long long n0 = muscles.getNumNewtonIterations();
        const long long dn0 = actuators.getNumDerivativeNewtonIterations();
        const ControlRunResult r = controller.run(state, 0.5);
        Run out;
        out.wall_s = r.wallTime_s;
        out.newton = muscles.getNumNewtonIterations() - n0 -
                     (actuators.getNumDerivativeNewtonIterations() - dn0);
        out.fallbacks = muscles.getNumPredictorFallbacks();
        out.rmse_m = std::max(r.log.calcRmsError_m(0), r.log.calcRmsError_m(1));
        return out;
    };
    Run on, off;
    for (auto _ : bench) {
        on = run(true);
        off = run(false);
    }
    bench.counters["newton_with"] = static_cast<double>(on.newton);
    bench.counters["newton_without"] = static_cast<double>(off.newton);
    bench.counters["newton_ratio"] = static_cast<double>(off.newton) / on.newton;
    bench.counters["wall_with_s"] = on.wall_s;
    bench.counters["wall_without_s"] = off.wall_s;
    bench.counters["wall_ratio"] = off.wall_s / on.wall_s;
    bench.counters["fallbacks"] = static_cast<double>(on.fallbacks);
    bench.counters["rmse_with_mm"] = 1e3 * on.rmse_m;
    bench.counters["rmse_without_mm"] = 1e3 * off.rmse_m;
}

// arguments: simulated time in tenths of a second (30 = the whole 3 s abduction) and the
// RK-Merson accuracy 10^-k: the controller's default 1e-6 and the 1e-4 the abduction example and
// verify.abduction use, in the same process (compare wall_s and integrator_muscle_solves)
BENCHMARK(BM_Abduction)->Args({30, 4})->Args({30, 6})->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_AbductionPredictor)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
