// ShellMuscleSubsystem speed.
// - BM_WarmResolve{Contact,Free}/n: one force evaluation (Stage::Dynamics) of one muscle after a
//   small motion (1e-3 rad of the pin, about 0.1 mm at the insertion), warm-started from the
//   accepted solution, for n x n/2 control points (8 x 4, 16 x 8, 32 x 16); "Contact" wraps the
//   strip 0.5 rad over a cylinder (examples/verify/MuscleSubsystemRigs.h), "Free" is the straight
//   strip; "ContactModifiedNewton" keeps the tangent factorisation across solves. Counter
//   newton_per_solve: Newton iterations per evaluation.
// - BM_SurfaceArmOneSecond/i: 1 s of the surface_arm example (four muscles, 18 x 4 control points
//   each, two wrapping) under RK-Merson (i = 0) or CPodes (i = 1), accuracy 1e-4: steps, muscle
//   solves (force evaluations), Newton iterations, real-time factor (simulated / wall time).

#include "support/MuscleSubsystemRigs.h"
#include "support/SurfaceArm.h"

#include <benchmark/benchmark.h>

#include <chrono>

namespace {

using namespace shellmuscle;

template <class Rig>
void runWarmResolve(benchmark::State& bench, Rig& rig, double q0) {
    SimTK::State state = rig.system.realizeTopology();
    rig.muscles.setActivation(state, 0, 0.5);
    const int approach = 10;
    for (int i = 1; i <= approach; ++i) {
        rig.matter.getMobilizedBody(rig.arm).setOneQ(state, 0, q0 * i / approach);
        rig.muscles.acceptSolution(state);
    }
    const long long iterations0 = rig.muscles.getNumNewtonIterations();
    const long long solves0 = rig.muscles.getNumSolves();
    int i = 0;
    for (auto _ : bench) {
        rig.matter.getMobilizedBody(rig.arm).setOneQ(state, 0, q0 + 1e-3 * (++i % 2));
        rig.system.realize(state, SimTK::Stage::Dynamics);
        bench.PauseTiming();
        state.autoUpdateDiscreteVariables();
        bench.ResumeTiming();
    }
    const double solves = static_cast<double>(rig.muscles.getNumSolves() - solves0);
    bench.counters["newton_per_solve"] =
        (rig.muscles.getNumNewtonIterations() - iterations0) / std::max(1.0, solves);
    bench.counters["control_points"] = rig.muscles.getShellModel(0).getNumControlPoints();
}

void BM_WarmResolveContact(benchmark::State& bench) {
    const int n = static_cast<int>(bench.range(0));
    rigs::WrapRig rig(false, 0.02, 0.01, n - 2, n / 2 - 2);
    runWarmResolve(bench, rig, -0.5);
}
BENCHMARK(BM_WarmResolveContact)->Arg(8)->Arg(16)->Arg(32)->Unit(benchmark::kMicrosecond);

// The same with modified Newton (tangent factorisation kept across solves, refreshed when an
// iteration reduces |r| by less than 4x): cheaper, but the result then depends on the solver's
// history at the level of the tolerance, not on the state alone, so it is not the default.
void BM_WarmResolveContactModifiedNewton(benchmark::State& bench) {
    const int n = static_cast<int>(bench.range(0));
    ShellNewtonOptions newton = ShellMuscle::makeDefaultNewtonOptions();
    newton.reuseTangent = true;
    rigs::WrapRig rig(false, 0.02, 0.01, n - 2, n / 2 - 2, 1e9, newton);
    runWarmResolve(bench, rig, -0.5);
}
BENCHMARK(BM_WarmResolveContactModifiedNewton)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Unit(benchmark::kMicrosecond);

void BM_WarmResolveFree(benchmark::State& bench) {
    const int n = static_cast<int>(bench.range(0));
    rigs::PinStripRig rig(n - 2, n / 2 - 2);
    runWarmResolve(bench, rig, 0.3);
}
BENCHMARK(BM_WarmResolveFree)->Arg(8)->Arg(16)->Arg(32)->Unit(benchmark::kMicrosecond);

void BM_SurfaceArmOneSecond(benchmark::State& bench) {
    const bool cpodes = bench.range(0) == 1;
    for (auto _ : bench) {
        surface_arm::SurfaceArm arm;
        SimTK::State state = arm.updSystem().realizeTopology();
        surface_arm::applyExcitations(arm, state);
        std::unique_ptr<SimTK::Integrator> integrator;
        if (cpodes)
            integrator = std::make_unique<SimTK::CPodesIntegrator>(arm.getSystem());
        else
            integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(arm.getSystem());
        integrator->setAccuracy(1e-4);
        SimTK::TimeStepper stepper(arm.getSystem(), *integrator);
        stepper.initialize(state);
        const auto start = std::chrono::steady_clock::now();
        stepper.stepTo(1.0);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        bench.counters["steps"] = integrator->getNumStepsTaken();
        bench.counters["muscle_solves"] = static_cast<double>(arm.getMuscles().getNumSolves());
        bench.counters["newton_iterations"] =
            static_cast<double>(arm.getMuscles().getNumNewtonIterations());
        bench.counters["realtime_factor"] = 1.0 / wall;
        bench.counters["final_angle_rad"] = arm.getElbowAngle(integrator->getState());
    }
}
BENCHMARK(BM_SurfaceArmOneSecond)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
