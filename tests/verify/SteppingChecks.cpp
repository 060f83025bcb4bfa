// Suite "stepping": the stepped scheme of the muscles (ShellMuscleScheme::LinearizedImplicit,
// MuscleShellStepper) against known answers.
// - Quasi-static limit: bones moved slowly by prescribed motion; the stepped shells' moment arm
//   (a strip wrapping a cylinder, swept 90 deg in 10 s) and force (a straight strip) against
//   the quasi-static scheme's at the same poses.
// - Dynamics: a strip hanging from a pin line, released 0.3 rad off the vertical: its period at
//   5 ms steps against the converged one (0.1 ms), and the error of the swing falling at least
//   linearly with the step.
// - Balance: a step iterated to convergence: the forces and moments the shell applies to its
//   bones (attachments, contact) plus its inertial force and weight sum to zero.
// - Robustness: the reduced shoulder's 3 s scapular-plane abduction and the ABD01 window run with
//   no failed step; EM/EL RMSE <= 0.2 mm and within 0.5 mm of the quasi-static run (over its
//   first 0.5 s with --quick, the whole 3 s otherwise: the quasi-static run takes minutes per
//   simulated tenth of a second).

#include "VerifyRegistry.h"

#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>

#include "support/MuscleSubsystemRigs.h"
#include "support/SharedData.h"
#include "support/StripStepperRig.h"

#include <cmath>
#include <iostream>

namespace shellmuscle::verify {
namespace {

constexpr double kStep_s = 0.01;

// Sweeps the pin of `rig` (a rig with `system`, `matter`, `muscles`, `arm`) from 0 to
// qEnd over duration_s at constant speed, with the stepped scheme in `stepped` and the
// quasi-static one in `reference` (same rig type), activation a. Returns the largest relative
// difference of value(rig, state) between the two, sampled every sample_s.
template <class Rig, class Value>
double sweepDifference(Rig& stepped, Rig& reference, double qEnd, double duration_s, double a,
                       double sample_s, const Value& value, double& largestValue) {
    const double speed = qEnd / duration_s;
    const auto prepare = [&](Rig& rig, double q, double t) {
        SimTK::State state = rig.system.realizeTopology();
        rig.matter.getMobilizedBody(rig.arm).setOneQ(state, 0, q);
        rig.matter.getMobilizedBody(rig.arm).setOneU(state, 0, speed);
        rig.muscles.setActivation(state, 0, a);
        state.setTime(t);
        return state;
    };
    SimTK::State s = prepare(stepped, 0, 0);
    SimTK::State r = prepare(reference, 0, 0);
    double worst = 0;
    largestValue = 0;
    const int steps = static_cast<int>(std::lround(duration_s / kStep_s));
    const int perSample = static_cast<int>(std::lround(sample_s / kStep_s));
    for (int k = 1; k <= steps; ++k) {
        stepped.muscles.prepareStep(s, kStep_s);
        const double t = k * kStep_s, q = speed * t;
        stepped.matter.getMobilizedBody(stepped.arm).setOneQ(s, 0, q);
        s.setTime(t);
        stepped.muscles.finishStep(s);
        if (k % perSample != 0)
            continue;
        stepped.system.realize(s, SimTK::Stage::Dynamics);
        reference.matter.getMobilizedBody(reference.arm).setOneQ(r, 0, q);
        reference.system.realize(r, SimTK::Stage::Dynamics);
        reference.muscles.acceptSolution(r);
        const double v = value(reference, r);
        worst = std::max(worst, std::abs(value(stepped, s) - v) / std::abs(v));
        largestValue = std::max(largestValue, std::abs(v));
    }
    return worst;
}

std::vector<Row> quasiStaticLimitChecks(const Options& opt) {
    std::vector<Row> rows;
    // a strip wrapping a cylinder of 20 mm, the arm swept to -90 deg in 10 s
    {
        const int elements = opt.quick ? 16 : 32;
        rigs::WrapRig stepped(false, 0.02, 0.01, elements, 2, 1e9);
        rigs::WrapRig reference(false, 0.02, 0.01, elements, 2, 1e9);
        stepped.muscles.setScheme(ShellMuscleScheme::LinearizedImplicit);
        double largest = 0;
        const double difference = sweepDifference(
            stepped, reference, -M_PI / 2, 10.0, 0.3, 0.5,
            [](rigs::WrapRig& rig, const SimTK::State& state) {
                return rig.muscles.calcMomentArms(state, 0)[0];
            },
            largest);
        std::cerr << "[stepping] wrapped strip: largest moment arm " << 1e3 * largest
                  << " mm, largest relative difference stepped / quasi-static " << difference
                  << "\n";
        rows.push_back(bound(
            "quasi-static limit: strip wrapping a 20 mm cylinder, swept 90 deg in 10 s at 10 ms "
            "steps: moment arm, largest relative difference from the quasi-static scheme",
            0.01, difference));
    }
    // a free (straight) strip between ground and the arm, swept 0.5 rad in 10 s
    {
        rigs::PinStripRig stepped(opt.quick ? 8 : 16, 2);
        rigs::PinStripRig reference(opt.quick ? 8 : 16, 2);
        stepped.muscles.setScheme(ShellMuscleScheme::LinearizedImplicit);
        double largest = 0;
        const double difference = sweepDifference(
            stepped, reference, 0.5, 10.0, 0.3, 0.5,
            [](rigs::PinStripRig& rig, const SimTK::State& state) {
                return rig.muscles.getInsertionLoad(state, 0).force_G_N.norm();
            },
            largest);
        std::cerr << "[stepping] straight strip: largest force " << largest
                  << " N, largest relative difference stepped / quasi-static " << difference
                  << "\n";
        rows.push_back(bound(
            "quasi-static limit: straight strip, swept 0.5 rad in 10 s at 10 ms steps: insertion "
            "force, largest relative difference from the quasi-static scheme",
            0.005, difference));
    }
    return rows;
}

std::vector<Row> dynamicsChecks(const Options&) {
    std::vector<Row> rows;
    const double duration = 0.75, angle = 0.3;
    const stepping::HangingStripRun reference = stepping::runHangingStrip(1e-4, angle, duration);
    const double amplitude = reference.centreZ_m.front();
    std::vector<double> errors;
    const std::vector<double> steps = {0.01, 0.005, 0.0025};
    for (double h : steps) {
        const stepping::HangingStripRun run = stepping::runHangingStrip(h, angle, duration);
        double error = 0;
        for (size_t i = 0; i < run.centreZ_m.size() && i < reference.centreZ_m.size(); ++i)
            error = std::max(error, std::abs(run.centreZ_m[i] - reference.centreZ_m[i]));
        errors.push_back(error / amplitude);
        std::cerr << "[stepping] hanging strip, h = " << 1e3 * h << " ms: period " << run.period_s
                  << " s (converged " << reference.period_s << " s), swing error " << errors.back()
                  << " of the amplitude\n";
        if (h == 0.005)
            rows.push_back(
                match("hanging strip released 0.3 rad off the vertical: first period at "
                      "5 ms steps vs the converged one (0.1 ms) (s)",
                      reference.period_s, run.period_s, 0.02));
    }
    for (size_t i = 1; i < errors.size(); ++i)
        rows.push_back(bound(
            "hanging strip: swing error at h = " + std::to_string(1e3 * steps[i]).substr(0, 4) +
                " ms over the error at twice the step (at most 0.6: at least "
                "linear convergence)",
            0.6, errors[i] / errors[i - 1]));
    return rows;
}

std::vector<Row> balanceChecks(const Options&) {
    std::vector<Row> rows;
    const stepping::StepBalance b = stepping::calcConvergedStepBalance();
    std::cerr << "[stepping] balance: " << b.report.factorizations << " factorisations, residual "
              << b.report.residualNorm_N << " N of " << b.report.forceScale_N << " N, force "
              << b.force_N.norm() << " N, moment " << b.moment_Nm.norm() << " N m (scale "
              << b.forceScale_N << " N)\n";
    rows.push_back(
        bound("balance of a converged step (strip on two bones over a third, gravity): "
              "|forces on the bones + inertial force + weight| / sum of |forces|",
              1e-9, b.force_N.norm() / b.forceScale_N));
    rows.push_back(
        bound("balance of a converged step: |moments on the bones + moment of inertial "
              "force and weight| / (sum of |forces| * strip length)",
              1e-9, b.moment_Nm.norm() / (b.forceScale_N * b.length_m)));
    return rows;
}

// A controller run of the reduced shoulder with its stepped or quasi-static muscles.
struct TrackedRun {
    ControlRunResult result;
    std::string error;
};

TrackedRun runAbduction(ShellMuscleScheme scheme, double end_s, const std::string& trc) {
    TrackedRun run;
    try {
        ReducedShoulderOptions modelOptions;
        modelOptions.scheme = scheme;
        auto model = ReducedShoulderModel::makeDefault(modelOptions);
        SimTK::State state = model->initializeState();
        ShellMuscleActuatorModel::Options actuatorOptions;
        actuatorOptions.activationStep = 2e-3;  // quasi-static: the muscles solve to 5e-4
        ShellMuscleActuatorModel actuators(model->getMuscles(), actuatorOptions);
        InverseController::Options options;
        options.integratorAccuracy = 1e-4;
        options.warn = [](const std::string&) {};
        std::vector<LandmarkTarget> targets;
        double end = end_s;
        if (trc.empty()) {
            targets = makeScapularPlaneAbduction(*model, M_PI / 2, 3.0).targets;
        } else {
            MarkerAbductionOptions mo;
            mo.start_s = 3.0;  // the raising and lowering of the arm, 11 -> 86 deg
            mo.end_s = 4.6;
            const MarkerAbduction trial = makeMarkerAbduction(*model, trc, mo);
            targets = trial.targets;
            setHumerusRotation(*model, state, trial.R_initial);
            end = trial.duration_s;
        }
        InverseController controller(model->getSystem(), actuators, targets, options);
        controller.initializeActivations(state);
        run.result = controller.run(state, end);
        if (!run.result.completed)
            run.error = run.result.stopReason;
    } catch (const std::exception& e) {
        run.error = e.what();
    }
    return run;
}

std::vector<Row> robustnessChecks(const Options& opt) {
    std::vector<Row> rows;
    const TrackedRun stepped = runAbduction(ShellMuscleScheme::LinearizedImplicit, 3.0, "");
    const ControlRunResult& s = stepped.result;
    const bool ok = stepped.error.empty();
    std::cerr << "[stepping] abduction, stepped: " << s.steps << " steps, " << s.saturatedSteps
              << " saturated, wall " << s.wallTime_s << " s"
              << (ok ? "" : " (" + stepped.error + ")") << "\n";
    rows.push_back(
        bound("scapular-plane abduction 0->90 deg in 3 s, stepped muscles: failed steps "
              "(muscle, integrator or Ipopt)",
              0.0, ok ? s.solverFailedSteps : NAN));
    rows.push_back(bound("scapular-plane abduction, stepped: EM/EL RMSE, larger of the two (m)",
                         2e-4,
                         ok ? std::max(s.log.calcRmsError_m(0), s.log.calcRmsError_m(1)) : NAN));
    // against the quasi-static scheme's run over the same targets
    const double window = opt.quick ? 0.5 : 3.0;
    const TrackedRun quasiStatic = runAbduction(ShellMuscleScheme::QuasiStatic, window, "");
    double difference = NAN;
    if (ok && quasiStatic.error.empty()) {
        difference = 0;
        const auto& a = s.log.getSteps();
        const auto& b = quasiStatic.result.log.getSteps();
        for (size_t k = 0; k < a.size() && k < b.size(); ++k)
            difference = std::max(difference, (a[k].landmarks_G_m - b[k].landmarks_G_m)
                                                  .reshaped(3, a[k].landmarks_G_m.size() / 3)
                                                  .colwise()
                                                  .norm()
                                                  .maxCoeff());
    }
    std::cerr << "[stepping] abduction, quasi-static over " << window << " s: wall "
              << quasiStatic.result.wallTime_s << " s; largest EM/EL distance from the stepped run "
              << 1e3 * difference << " mm\n";
    rows.push_back(
        bound("scapular-plane abduction: largest EM/EL distance between the stepped and "
              "the quasi-static run over the first " +
                  std::to_string(window).substr(0, 3) + " s (m)",
              5e-4, difference));
    // the ABD01 trial window
    const std::filesystem::path trc =
        test::getSharedDataPath("thoracoscapular-seth2019/markers/ABD01.trc");
    if (hasSharedData(trc, "stepping: ABD01 window", rows)) {
        const TrackedRun trial =
            runAbduction(ShellMuscleScheme::LinearizedImplicit, 0, trc.string());
        std::cerr << "[stepping] ABD01 window, stepped: " << trial.result.steps << " steps, "
                  << trial.result.saturatedSteps << " saturated, wall " << trial.result.wallTime_s
                  << " s" << (trial.error.empty() ? "" : " (" + trial.error + ")") << "\n";
        rows.push_back(
            bound("ABD01 window (3.0-4.6 s), stepped muscles: failed steps (muscle, "
                  "integrator or Ipopt)",
                  0.0, trial.error.empty() ? trial.result.solverFailedSteps : NAN));
    }
    return rows;
}

}  // namespace

SHELLMUSCLE_VERIFY_CHECK("stepping", "quasi-static limit", quasiStaticLimitChecks);
SHELLMUSCLE_VERIFY_CHECK("stepping", "dynamics", dynamicsChecks);
SHELLMUSCLE_VERIFY_CHECK("stepping", "balance", balanceChecks);
SHELLMUSCLE_VERIFY_CHECK("stepping", "robustness", robustnessChecks);

}  // namespace shellmuscle::verify
