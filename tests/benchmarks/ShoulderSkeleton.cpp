// Integration of 1 s of the passive hanging arm (muscles off, no hand load), released from the
// rest posture so that the girdle and arm sag onto the passive stabilisers and swing: the
// embedded default model (thorax contact on the exact signed distance of its mesh, BVH) and the
// primitive shoulder (analytic ellipsoid thorax). Counters: integrator steps, realizations, wall
// time per simulated second and the real-time factor (simulated s per wall s; also per CPU s), for
// RK-Merson and CPodes (BDF, Newton) at accuracies 1e-3 and 1e-5. Run:
// build/bin/bench_ShoulderSkeleton

#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MeshContactSurfaces.h>
#include <shellmuscle/bodies/model/PrimitiveShoulderDescription.h>
#include <shellmuscle/bodies/skeleton/ShoulderModel.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <memory>
#include <string>
#include <utility>

namespace {

using shellmuscle::ShoulderModel;

enum class Method { RungeKuttaMerson, CPodes };
enum class Model { Default, Primitive };

std::unique_ptr<ShoulderModel> makeModel(Model which) {
    if (which == Model::Primitive)
        return std::make_unique<ShoulderModel>(shellmuscle::makePrimitiveShoulderDescription(),
                                               shellmuscle::makePrimitiveShoulderContactSurfaces());
    const shellmuscle::ShoulderModelDescription d = shellmuscle::loadDefaultShoulderModel();
    return std::make_unique<ShoulderModel>(d, shellmuscle::makeMeshContactSurfaces(d));
}

std::unique_ptr<SimTK::Integrator> makeIntegrator(Method method, const SimTK::System& system) {
    if (method == Method::CPodes)
        return std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF,
                                                         SimTK::CPodes::Newton);
    return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
}

void passiveHangingArm(benchmark::State& st, Model which, Method method) {
    const double accuracy = 1.0 / static_cast<double>(st.range(0));
    const std::unique_ptr<ShoulderModel> owner = makeModel(which);
    ShoulderModel& model = *owner;
    const SimTK::State initial = model.initializeState();
    constexpr double kDuration_s = 1.0;
    double steps = 0, realizations = 0, wall_s = 0, cpu_s = 0;
    for (auto _ : st) {
        const auto start = std::chrono::steady_clock::now();
        const std::clock_t cpuStart = std::clock();
        auto integrator = makeIntegrator(method, model.getSystem());
        integrator->setAccuracy(accuracy);
        integrator->setInternalStepLimit(1000000);  // CPodes' default of 500 per stepTo is too few
        SimTK::TimeStepper stepper(model.getSystem(), *integrator);
        stepper.initialize(initial);
        stepper.stepTo(kDuration_s);
        benchmark::DoNotOptimize(integrator->getState().getQ()[0]);
        wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        cpu_s += static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        steps += integrator->getNumStepsTaken();
        realizations += integrator->getNumRealizations();
    }
    const double n = static_cast<double>(st.iterations());
    st.counters["steps"] = steps / n;
    st.counters["realizations"] = realizations / n;
    st.counters["wall_s_per_sim_s"] = wall_s / n / kDuration_s;
    st.counters["real_time_factor"] = kDuration_s * n / wall_s;
    // the same on CPU time: the wall figure suffers when other jobs share the machine
    st.counters["real_time_factor_cpu"] = kDuration_s * n / cpu_s;
    st.counters["accuracy"] = accuracy;
}

}  // namespace

// Every model with every integrator; the argument is 1 / accuracy.
const bool kRegistered = [] {
    for (const auto& [model, modelName] :
         {std::pair{Model::Default, "DefaultModel"}, std::pair{Model::Primitive, "Primitive"}})
        for (const auto& [method, methodName] :
             {std::pair{Method::RungeKuttaMerson, "RungeKuttaMerson"},
              std::pair{Method::CPodes, "CPodes"}})
            benchmark::RegisterBenchmark(
                (std::string("passiveHangingArm/") + modelName + "_" + methodName).c_str(),
                passiveHangingArm, model, method)
                ->Arg(1000)
                ->Arg(100000)
                ->Unit(benchmark::kMillisecond)
                ->Iterations(3);
    return true;
}();

BENCHMARK_MAIN();
