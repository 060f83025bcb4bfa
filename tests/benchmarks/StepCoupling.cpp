// How the skeleton sees a stepped muscle inside a step (ShellMuscleSubsystem::
// setCondensedCoupling): the element with its condensed stiffness, or its wrench held over the
// step (explicit coupling), both in one process.
// - BM_StepCouplingLightArm: the four-muscle arm of surface_arm with a lighter forearm (range(0)
//   in units of 0.1 g, its inertia scaled with its mass) and strips 30 % tendon (stiff),
//   1 s at 5 ms steps under the prescribed excitations: the largest elbow angle of each coupling
//   against a condensed run at 1 ms, and the integrator's steps.
// - BM_StepCouplingAbduction: the reduced shoulder's 3 s scapular-plane abduction under inverse
//   control with each coupling: wall per simulated second and EM/EL RMSE.
// - BM_StepTangentAbduction: the same abduction with the step's tangent taking the geometric
//   stiffness of the tension only (MuscleStepOptions::tensionOnlyGeometricStiffness, the
//   default) and with the exact tangent: wall per simulated second, EM/EL RMSE, factorisations
//   and sub-stepped steps.
// Run: SHELLMUSCLE_CACHE_DIR=build/muscle_cache build/bin/bench_StepCoupling

#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>

#include "support/SurfaceArm.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace {

using namespace shellmuscle;

struct ArmRun {
    double maxAngle_rad = 0, wall_s = 0;
    long long integratorSteps = 0;
};

ArmRun runLightArm(double forearmMass_kg, bool condensed, double h_s) {
    surface_arm::ArmSettings settings;
    settings.forearmMass_kg = forearmMass_kg;
    settings.tendonRatio = 0.3;
    settings.elementsU = 8;
    settings.elementsV = 1;
    settings.scheme = ShellMuscleScheme::LinearizedImplicit;
    surface_arm::SurfaceArm arm(settings);
    arm.updMuscles().setCondensedCoupling(condensed);
    SimTK::State state = arm.updSystem().realizeTopology();
    SimTK::RungeKuttaMersonIntegrator integrator(arm.getSystem());
    integrator.setAccuracy(1e-6);
    ArmRun run;
    const auto start = std::chrono::steady_clock::now();
    const int steps = static_cast<int>(std::lround(1.0 / h_s));
    for (int k = 0; k < steps; ++k) {
        surface_arm::applyExcitations(arm, state);
        arm.getMuscles().prepareStep(state, h_s);
        integrator.initialize(state);
        const double tEnd = (k + 1) * h_s;
        while (integrator.getTime() < tEnd - 1e-12)
            integrator.stepTo(tEnd, tEnd);
        run.integratorSteps += integrator.getNumStepsTaken();
        state = integrator.getState();
        arm.getMuscles().finishStep(state);
        run.maxAngle_rad = std::max(run.maxAngle_rad, std::abs(arm.getElbowAngle(state)));
    }
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return run;
}

void BM_StepCouplingLightArm(benchmark::State& bench) {
    const double mass_kg = static_cast<double>(bench.range(0)) * 1e-4;
    ArmRun reference, condensed, explicitCoupling;
    for (auto _ : bench) {
        reference = runLightArm(mass_kg, true, 0.001);
        condensed = runLightArm(mass_kg, true, 0.005);
        explicitCoupling = runLightArm(mass_kg, false, 0.005);
    }
    bench.counters["forearm_mass_kg"] = mass_kg;
    bench.counters["reference_max_angle_rad"] = reference.maxAngle_rad;
    bench.counters["condensed_max_angle_error"] =
        std::abs(condensed.maxAngle_rad - reference.maxAngle_rad) / reference.maxAngle_rad;
    bench.counters["explicit_max_angle_error"] =
        std::abs(explicitCoupling.maxAngle_rad - reference.maxAngle_rad) / reference.maxAngle_rad;
    bench.counters["condensed_integrator_steps"] = static_cast<double>(condensed.integratorSteps);
    bench.counters["explicit_integrator_steps"] =
        static_cast<double>(explicitCoupling.integratorSteps);
    bench.counters["condensed_wall_s"] = condensed.wall_s;
    bench.counters["explicit_wall_s"] = explicitCoupling.wall_s;
}

struct AbductionRun {
    double wall_s = 0, simulated_s = 0, rmse_m = 0;
    bool completed = false;
    long long factorizations = 0, substeppedSteps = 0;
};

AbductionRun runAbduction(bool condensed, bool tensionOnly = true) {
    ReducedShoulderOptions options;
    options.condensedCoupling = condensed;
    options.step.tensionOnlyGeometricStiffness = tensionOnly;
    auto model = ReducedShoulderModel::makeDefault(options);
    SimTK::State state = model->initializeState();
    ShellMuscleActuatorModel actuators(model->getMuscles());
    InverseController::Options controllerOptions;
    controllerOptions.warn = [](const std::string&) {};
    controllerOptions.integratorAccuracy = 1e-4;
    const ScapularPlaneAbduction task = makeScapularPlaneAbduction(*model, M_PI / 2, 3.0);
    InverseController controller(model->getSystem(), actuators, task.targets, controllerOptions);
    controller.initializeActivations(state);
    const ControlRunResult r = controller.run(state, 3.0);
    AbductionRun run;
    run.wall_s = r.wallTime_s;
    run.simulated_s = state.getTime();
    run.rmse_m = std::max(r.log.calcRmsError_m(0), r.log.calcRmsError_m(1));
    run.completed = r.completed;
    const ShellMuscleStepStatistics statistics = model->getMuscles().getStepStatistics();
    run.factorizations = statistics.factorizations;
    run.substeppedSteps = statistics.substeps;
    return run;
}

void BM_StepCouplingAbduction(benchmark::State& bench) {
    AbductionRun condensed, explicitCoupling;
    for (auto _ : bench) {
        condensed = runAbduction(true);
        explicitCoupling = runAbduction(false);
    }
    bench.counters["condensed_wall_per_simulated_s"] = condensed.wall_s / condensed.simulated_s;
    bench.counters["explicit_wall_per_simulated_s"] =
        explicitCoupling.wall_s / explicitCoupling.simulated_s;
    bench.counters["ratio_condensed_over_explicit"] =
        (condensed.wall_s / condensed.simulated_s) /
        (explicitCoupling.wall_s / explicitCoupling.simulated_s);
    bench.counters["condensed_rmse_mm"] = 1e3 * condensed.rmse_m;
    bench.counters["explicit_rmse_mm"] = 1e3 * explicitCoupling.rmse_m;
    bench.counters["failed"] = (condensed.completed ? 0 : 1) + (explicitCoupling.completed ? 0 : 1);
}

void BM_StepTangentAbduction(benchmark::State& bench) {
    AbductionRun tensionOnly, exact;
    for (auto _ : bench) {
        tensionOnly = runAbduction(true, true);
        exact = runAbduction(true, false);
    }
    bench.counters["tension_only_wall_per_simulated_s"] =
        tensionOnly.wall_s / tensionOnly.simulated_s;
    bench.counters["exact_wall_per_simulated_s"] = exact.wall_s / exact.simulated_s;
    bench.counters["ratio_tension_only_over_exact"] =
        (tensionOnly.wall_s / tensionOnly.simulated_s) / (exact.wall_s / exact.simulated_s);
    bench.counters["tension_only_rmse_mm"] = 1e3 * tensionOnly.rmse_m;
    bench.counters["exact_rmse_mm"] = 1e3 * exact.rmse_m;
    bench.counters["tension_only_factorizations"] = static_cast<double>(tensionOnly.factorizations);
    bench.counters["exact_factorizations"] = static_cast<double>(exact.factorizations);
    bench.counters["tension_only_substepped_steps"] =
        static_cast<double>(tensionOnly.substeppedSteps);
    bench.counters["exact_substepped_steps"] = static_cast<double>(exact.substeppedSteps);
    bench.counters["failed"] = (tensionOnly.completed ? 0 : 1) + (exact.completed ? 0 : 1);
}

}  // namespace

// forearm mass in units of 0.1 g: 1 kg, 10 g, 1 g, 0.1 g
BENCHMARK(BM_StepCouplingLightArm)
    ->Arg(10000)
    ->Arg(100)
    ->Arg(10)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_StepCouplingAbduction)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_StepTangentAbduction)->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
