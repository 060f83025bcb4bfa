// Inverse controller cost per control step on the planar arm tracking a circle with 7, 15 and 30
// line muscles: Ipopt iterations and solve time per step (warm-started), and the whole step
// (problem assembly + solve + RK-Merson integration over 10 ms), wall and CPU time (the machine
// is shared, so wall time includes waiting for a core).
// Run: build/bin/bench_InverseController

#include <shellmuscle/controllers/inverse/InverseController.h>
#include "support/PlanarArmModel.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>

namespace {

using namespace shellmuscle;

void BM_InverseControllerStep(benchmark::State& bench) {
    PlanarArmModel::Options armOptions;
    armOptions.numMuscles = static_cast<int>(bench.range(0));
    PlanarArmModel arm(armOptions);
    const Eigen::Vector3d centre(0.30, 0.20, 0);
    const double radius = 0.08, period = 2.0;
    auto circle = std::make_shared<FunctionTargetTrajectory>(
        [=](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
            const double w = 2 * M_PI / period;
            p = centre + radius * Eigen::Vector3d(std::cos(w * t), std::sin(w * t), 0);
            v = radius * w * Eigen::Vector3d(-std::sin(w * t), std::cos(w * t), 0);
            a = -w * w * (p - centre);
        });
    double solveMs = 0, stepWall = 0, iterations = 0, steps = 0, rmse = 0, cpu_s = 0;
    for (auto _ : bench) {
        SimTK::State state = arm.makeState();
        Eigen::Vector3d p, v, a;
        circle->calcTarget(0, p, v, a);
        arm.setHandState(state, p, v);
        InverseController controller(arm.getSystem(), arm.getActuators(),
                                     {LandmarkTarget{arm.getHandLandmark(), circle, 1.0}});
        controller.initializeActivations(state);
        const std::clock_t cpuStart = std::clock();
        const ControlRunResult r = controller.run(state, 1.0);
        cpu_s += static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        for (const TrackingStep& s : r.log.getSteps()) {
            solveMs += s.solveTime_ms;
            iterations += s.ipoptIterations;
        }
        steps += r.steps;
        stepWall += r.wallTime_s;
        rmse = r.log.calcRmsError_m(0);
    }
    bench.counters["solve_ms_per_step"] = solveMs / steps;
    bench.counters["ipopt_iterations_per_step"] = iterations / steps;
    bench.counters["step_ms"] = 1e3 * stepWall / steps;
    bench.counters["step_cpu_ms"] = 1e3 * cpu_s / steps;
    bench.counters["rmse_mm"] = 1e3 * rmse;
}
BENCHMARK(BM_InverseControllerStep)->Arg(7)->Arg(15)->Arg(30)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
