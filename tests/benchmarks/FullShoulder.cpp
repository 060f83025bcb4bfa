// Tracking cost of the full default shoulder (free clavicle and scapula, soft glenohumeral joint,
// the eight scapulothoracic line stand-ins) with its seven muscles as surface muscles and, in the
// same process, as straight line muscles between the centres of the same attachment curves
// (maximum force PCSA x 0.35 MPa). Both settle passively for 0.3 s (not timed), then the inverse
// controller (100 Hz, implicit-step prediction) raises the elbow by 5 deg about the scapular-plane
// normal through the GH centre in 0.5 s with the scapula's landmarks held (weight 0.3), 0.6 s in
// all. Counters: wall time per simulated second of the controlled run, the real-time factor, the
// largest landmark error, saturated steps; BM_FullShoulderSurfaceOverLines reports the ratio of
// the two costs. The passive dampings are those of examples/shoulder (x10). Both use the
// integrator of runFullShoulderTrial (CPodes BDF); BM_FullShoulderBdfOverRkMerson runs the
// surface model with CPodes BDF and with RK-Merson and reports the ratio of their costs.
// Run: SHELLMUSCLE_CACHE_DIR=build/muscle_cache build/bin/bench_FullShoulder

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/actuators/CompositeActuatorModel.h>
#include <shellmuscle/controllers/actuators/GirdleStandIns.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/forward/ForwardController.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/FullShoulderElevation.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace shellmuscle;

constexpr double kSettle_s = 0.3, kMotion_s = 0.5, kRun_s = 0.6, kAngle_deg = 5;
constexpr double kLineStress_Pa = 0.35e6;

struct HoldRun {
    double wall_s = 0, simulated_s = 0, maxError_m = 0;
    int saturated = 0;
    long long integratorSteps = 0;
    bool completed = false;
};

HoldRun runFullShoulder(bool surface, IntegratorMethod method) {
    FullShoulderOptions options;
    options.surfaceMuscles = surface;
    options.skeleton.passive = options.skeleton.passive.withDampingScaledBy(10);
    auto model = FullShoulderModel::makeDefault(options);
    const ShoulderModelDescription& description = model->getDescription();
    LineMuscleActuatorModel lines(model->getMatterSubsystem(),
                                  model->updSkeleton().updForceSubsystem());
    auto addLine = [&](const std::string& name, const std::string& originBone,
                       const Eigen::Vector3d& origin_B, const std::string& insertionBone,
                       const Eigen::Vector3d& insertion_B, double force_N) {
        LineMuscle m;
        m.name = name;
        m.originBody = model->getBodyIndex(originBone);
        m.p_AO_m = toVec3(origin_B);
        m.insertionBody = model->getBodyIndex(insertionBone);
        m.p_BI_m = toVec3(insertion_B);
        m.maxForce_N = force_N;
        lines.addMuscle(m);
    };
    addDefaultGirdleStandIns(*model, lines);
    if (!surface) {
        const std::vector<GeneratedMuscle> muscles =
            loadDefaultMuscles(description, withDefaultMuscleNames({}));
        const std::vector<MuscleSegmentDefinition> definitions =
            MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), description);
        for (const GeneratedMuscle& g : muscles) {
            double pcsa_m2 = 0;
            for (const MuscleSegmentDefinition& d : definitions)
                if (d.name == g.name)
                    pcsa_m2 = d.pcsa_m2;
            const Eigen::Vector3d origin_G = g.originCurve_G.rowwise().mean();
            const Eigen::Vector3d insertion_G = g.insertionCurve_G.rowwise().mean();
            addLine(g.name, g.originBone,
                    description.getBone(g.originBone).X_TB.inverse() * origin_G, g.insertionBone,
                    description.getBone(g.insertionBone).X_TB.inverse() * insertion_G,
                    pcsa_m2 * kLineStress_Pa);
        }
    }
    SimTK::State state = model->initializeState();
    ShellMuscleActuatorModel::Options shellOptions;
    shellOptions.activationStep = 2e-3;
    std::unique_ptr<ShellMuscleActuatorModel> shells;
    std::vector<const ActuatorModel*> parts;
    if (surface) {
        shells = std::make_unique<ShellMuscleActuatorModel>(model->getMuscles(), shellOptions);
        parts.push_back(shells.get());
    }
    parts.push_back(&lines);
    const CompositeActuatorModel actuators(parts);
    {
        std::vector<std::string> names;
        for (int i = 0; i < actuators.getNumActuators(); ++i)
            names.push_back(actuators.getActuatorName(i));
        const ExcitationTable table(names, Eigen::VectorXd::Zero(1),
                                    Eigen::MatrixXd::Zero(static_cast<int>(names.size()), 1));
        ForwardController settle(model->getSystem(), actuators, table, {}, 100, 1e-4);
        settle.setIntegrator(method);
        if (!settle.run(state, kSettle_s).completed)
            return {};
    }
    model->getSystem().realize(state, SimTK::Stage::Velocity);
    const SimTK::SimbodyMatterSubsystem& matter = model->getMatterSubsystem();
    const SimTK::MobilizedBody& humerus = matter.getMobilizedBody(model->getBodyIndex("humerus"));
    const SimTK::MobilizedBody& scapula = matter.getMobilizedBody(model->getBodyIndex("scapula"));
    const FullShoulderScapularPlane plane = calcFullShoulderScapularPlane(*model, state);
    MinimumJerkAngle angle;
    angle.amplitude_rad = kAngle_deg * M_PI / 180;
    angle.duration_s = kMotion_s;
    angle.start_s = state.getTime();
    std::vector<LandmarkTarget> targets;
    for (const char* name : {"EM", "EL"})
        targets.push_back({Landmark{name, humerus.getMobilizedBodyIndex(),
                                    model->getLandmarkStation("humerus", name)},
                           std::make_shared<RotatedPointTarget>(
                               plane.centre_G_m, plane.axis_G,
                               model->findLandmarkLocationInGround(state, "humerus", name), angle),
                           1.0});
    for (const char* name : {"AA", "TS", "AI"}) {
        const Eigen::Vector3d p = model->findLandmarkLocationInGround(state, "scapula", name);
        targets.push_back(
            {Landmark{name, scapula.getMobilizedBodyIndex(),
                      model->getLandmarkStation("scapula", name)},
             std::make_shared<FunctionTargetTrajectory>(
                 [=](double, Eigen::Vector3d& q, Eigen::Vector3d& v, Eigen::Vector3d& a) {
                     q = p;
                     v.setZero();
                     a.setZero();
                 }),
             0.3});
    }
    InverseController::Options co;
    co.integratorAccuracy = 1e-4;
    co.integrator = method;
    co.prediction = InverseController::Prediction::ImplicitStep;
    co.warn = [](const std::string&) {};
    co.bodyNames = model->getBodyNames();
    InverseController controller(model->getSystem(), actuators, targets, co);
    controller.initializeActivations(state);
    const double start_s = state.getTime();
    const ControlRunResult r = controller.run(state, start_s + kRun_s);
    HoldRun out;
    out.completed = r.completed;
    out.wall_s = r.wallTime_s;
    out.simulated_s = state.getTime() - start_s;
    out.saturated = r.saturatedSteps;
    out.integratorSteps = r.integratorSteps;
    for (size_t k = 0; k < r.log.getSteps().size(); ++k)
        for (int l = 0; l < static_cast<int>(targets.size()); ++l)
            out.maxError_m = std::max(out.maxError_m, r.log.calcError_m(k, l));
    return out;
}

void report(benchmark::State& bench, const HoldRun& run, const std::string& prefix) {
    if (!run.completed || run.simulated_s <= 0) {
        bench.SkipWithError((prefix + ": the run did not complete").c_str());
        return;
    }
    bench.counters[prefix + "wall_per_simulated_s"] = run.wall_s / run.simulated_s;
    bench.counters[prefix + "real_time_factor"] = run.simulated_s / run.wall_s;
    bench.counters[prefix + "max_error_mm"] = 1e3 * run.maxError_m;
    bench.counters[prefix + "saturated_steps"] = run.saturated;
    bench.counters[prefix + "integrator_steps"] = static_cast<double>(run.integratorSteps);
}

// Reports both runs and the ratio of their costs (wall time per simulated second, a over b).
void reportPair(benchmark::State& bench, const HoldRun& a, const std::string& nameA,
                const HoldRun& b, const std::string& nameB) {
    report(bench, a, nameA + "_");
    report(bench, b, nameB + "_");
    if (a.completed && b.completed)
        bench.counters["cost_ratio_" + nameA + "_over_" + nameB] =
            (a.wall_s / a.simulated_s) / (b.wall_s / b.simulated_s);
}

void BM_FullShoulderSurfaceOverLines(benchmark::State& bench) {
    HoldRun surface, lines;
    for (auto _ : bench) {
        surface = runFullShoulder(true, IntegratorMethod::CPodesBdf);
        lines = runFullShoulder(false, IntegratorMethod::CPodesBdf);
    }
    reportPair(bench, surface, "surface", lines, "lines");
}
BENCHMARK(BM_FullShoulderSurfaceOverLines)->Unit(benchmark::kSecond)->Iterations(1);

void BM_FullShoulderBdfOverRkMerson(benchmark::State& bench) {
    HoldRun bdf, merson;
    for (auto _ : bench) {
        bdf = runFullShoulder(true, IntegratorMethod::CPodesBdf);
        merson = runFullShoulder(true, IntegratorMethod::RungeKuttaMerson);
    }
    reportPair(bench, bdf, "bdf", merson, "rk_merson");
}
BENCHMARK(BM_FullShoulderBdfOverRkMerson)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
