// Suite "tracking": the inverse (Ipopt) controller and its inputs.
// - the activation QP without bounds equals closed-form regularised least squares (<= 1e-6);
// - the TNLP's gradient and Hessian equal central finite differences of its objective;
// - the planar two-joint arm with six line muscles (incl. two biarticular) tracks a circle of the
//   hand (r = 8 cm, 2 s period, gravity on) with RMSE <= 1 mm;
// - an out-of-reach target (1 m away, the arm reaches 0.6 m) and a too-fast circle (4 Hz): the
//   runs complete, steps are reported saturated with warnings, full activation is reached;
// - activation bounds 0 <= a <= 1 hold at every step of every run above;
// - a forward (prescribed-excitation) run follows the exact activation dynamics;
// - the .trc reader against ABD01.trc's own header (marker count, frame count, rate), when the
//   shared data is present.

#include "VerifyRegistry.h"
#include "support/SharedData.h"

#include <shellmuscle/controllers/forward/ForwardController.h>
#include <shellmuscle/controllers/inverse/ActivationQpSolver.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/TrcFile.h>
#include "support/PlanarArmModel.h"
#include "support/RandomActivationQp.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

namespace shellmuscle::verify {
namespace {

constexpr double kClosedFormTolerance = 1e-6;
constexpr double kFdTolerance = 1e-6;
constexpr double kMaxRmse_m = 1e-3;
const Eigen::Vector3d kCentre_m(0.30, 0.20, 0.0);
constexpr double kRadius_m = 0.08;

// a row requiring computed >= lower
Row atLeast(const std::string& check, double lower, double computed) {
    Row row;
    row.check = check;
    row.reference = lower;
    row.computed = computed;
    row.tolerance = 0;
    row.relError = std::max(0.0, lower - computed);
    row.passed = std::isfinite(computed) && computed >= lower;
    row.status = row.passed ? "pass" : "FAIL";
    return row;
}

std::shared_ptr<const TargetTrajectory> circle(double period_s) {
    return std::make_shared<FunctionTargetTrajectory>(
        [period_s](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
            const double w = 2 * M_PI / period_s;
            p = kCentre_m + kRadius_m * Eigen::Vector3d(std::cos(w * t), std::sin(w * t), 0);
            v = kRadius_m * w * Eigen::Vector3d(-std::sin(w * t), std::cos(w * t), 0);
            a = -w * w * (p - kCentre_m);
        });
}

std::vector<Row> qpChecks(const Options&) {
    std::vector<Row> rows;
    // |bounds| >= 1e19 are infinite for Ipopt: the unconstrained problem
    const ActivationQpProblem p = test::makeRandomActivationQp(9, 7, 1, 1e20);
    ActivationQpSolver solver;
    const ActivationQpSolver::Result& r = solver.solve(p);
    const Eigen::VectorXd ls = ActivationQpSolver::solveUnconstrained(p);
    rows.push_back(
        bound("unconstrained QP (7 activations): |a_ipopt - a_closed_form| / |a_closed_form|",
              kClosedFormTolerance, r.succeeded ? (r.activations - ls).norm() / ls.norm() : NAN));

    const ActivationQpProblem q = test::makeRandomActivationQp(6, 5, 3, 1.0);
    const Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(5, 0.1, 0.9);
    const Eigen::VectorXd g = solver.calcGradient(q, a);
    const Eigen::MatrixXd H = solver.calcHessian(q, a);
    double gradError = 0, hessError = 0;
    const double h = 1e-5;
    for (int i = 0; i < 5; ++i) {
        Eigen::VectorXd ap = a, am = a;
        ap[i] += h;
        am[i] -= h;
        const double fd = (solver.calcObjective(q, ap) - solver.calcObjective(q, am)) / (2 * h);
        gradError = std::max(gradError, std::abs(g[i] - fd) / (std::abs(fd) + 1.0));
        const Eigen::VectorXd dg =
            (solver.calcGradient(q, ap) - solver.calcGradient(q, am)) / (2 * h);
        for (int j = 0; j < 5; ++j) {
            hessError = std::max(hessError, std::abs(H(j, i) - dg[j]) / (std::abs(dg[j]) + 1.0));
        }
    }
    rows.push_back(
        bound("TNLP gradient vs central differences (max rel. error)", kFdTolerance, gradError));
    rows.push_back(bound("TNLP Hessian vs central differences of the gradient (max rel. error)",
                         kFdTolerance, hessError));
    return rows;
}

struct RunSummary {
    double minActivation = 1e300;
    double maxActivation = -1e300;
    void add(const ControlRunResult& r) {
        minActivation = std::min(minActivation, r.minActivation);
        maxActivation = std::max(maxActivation, r.maxActivation);
    }
};

std::vector<Row> armChecks(const Options&) {
    std::vector<Row> rows;
    RunSummary all;
    int warnings = 0;
    InverseController::Options options;
    options.warn = [&warnings](const std::string&) { ++warnings; };

    {  // circle
        PlanarArmModel arm;
        SimTK::State state = arm.makeState();
        const auto target = circle(2.0);
        Eigen::Vector3d p, v, a;
        target->calcTarget(0, p, v, a);
        arm.setHandState(state, p, v);
        InverseController controller(arm.getSystem(), arm.getActuators(),
                                     {LandmarkTarget{arm.getHandLandmark(), target, 1.0}}, options);
        controller.initializeActivations(state);
        const ControlRunResult r = controller.run(state, 2.0);
        all.add(r);
        rows.push_back(bound("planar arm, 6 muscles: hand circle RMSE over 2 s (m)", kMaxRmse_m,
                             r.completed ? r.log.calcRmsError_m(0) : NAN));
        rows.push_back(
            bound("planar arm circle: steps with Ipopt failure", 0.0, r.solverFailedSteps));
    }
    {  // out of reach
        PlanarArmModel arm;
        SimTK::State state = arm.makeState();
        arm.setHandState(state, Eigen::Vector3d(0.3, 0.2, 0), Eigen::Vector3d::Zero());
        const Eigen::Vector3d far(0.8, 0.6, 0);
        auto fixed = std::make_shared<FunctionTargetTrajectory>(
            [far](double, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
                p = far;
                v.setZero();
                a.setZero();
            });
        warnings = 0;
        InverseController controller(arm.getSystem(), arm.getActuators(),
                                     {LandmarkTarget{arm.getHandLandmark(), fixed, 1.0}}, options);
        const ControlRunResult r = controller.run(state, 1.0);
        all.add(r);
        rows.push_back(match("out-of-reach target: run completes (steps of 100)", 100.0,
                             r.completed ? r.steps : 0, 0.0));
        rows.push_back(
            atLeast("out-of-reach target: saturated steps reported", 1.0, r.saturatedSteps));
        rows.push_back(atLeast("out-of-reach target: warnings issued", 1.0, warnings));
        double closest = 1e9;
        for (size_t k = 0; k < r.log.getSteps().size(); ++k) {
            closest = std::min(closest, r.log.calcError_m(k, 0));
        }
        rows.push_back(match("out-of-reach target: largest activation (saturated at 1)", 1.0,
                             r.maxActivation, 1e-3));
        rows.push_back(
            bound("out-of-reach target: closest approach (m; reach limit 0.4 m)", 0.42, closest));
    }
    {  // too fast
        PlanarArmModel arm;
        SimTK::State state = arm.makeState();
        const auto target = circle(0.25);
        Eigen::Vector3d p, v, a;
        target->calcTarget(0, p, v, a);
        arm.setHandState(state, p, Eigen::Vector3d::Zero());
        warnings = 0;
        InverseController controller(arm.getSystem(), arm.getActuators(),
                                     {LandmarkTarget{arm.getHandLandmark(), target, 1.0}}, options);
        const ControlRunResult r = controller.run(state, 0.5);
        all.add(r);
        rows.push_back(match("too-fast circle (4 Hz): run completes (steps of 50)", 50.0,
                             r.completed ? r.steps : 0, 0.0));
        rows.push_back(atLeast("too-fast circle: saturated steps reported", 1.0, r.saturatedSteps));
        rows.push_back(atLeast("too-fast circle: warnings issued", 1.0, warnings));
        rows.push_back(match("too-fast circle: largest activation (saturated at 1)", 1.0,
                             r.maxActivation, 1e-3));
    }
    {  // forward control with the exact activation dynamics as reference
        PlanarArmModel arm;
        SimTK::State state = arm.makeState();
        state.updQ()[1] = 1.0;
        Eigen::VectorXd t(2);
        t << 0.0, 0.3;
        Eigen::MatrixXd e(1, 2);
        e << 0.0, 1.0;
        ForwardController controller(arm.getSystem(), arm.getActuators(),
                                     ExcitationTable({"shoulder_flexor"}, t, e), {}, 100, 1e-9);
        const ControlRunResult r = controller.run(state, 0.3);
        all.add(r);
        const ActivationDynamics& dynamics = arm.getActuators().getActivationDynamics(0);
        double exact = dynamics.getParameters().minimumActivation, worst = 0;
        for (const TrackingStep& s : r.log.getSteps()) {
            worst = std::max(worst, std::abs(s.activations[0] - exact));
            exact = dynamics.calcActivationAfter(exact, s.excitations[0], 0.01);
        }
        Eigen::VectorXd final;
        arm.getActuators().getActivations(state, final);
        worst = std::max(worst, std::abs(final[0] - exact));
        rows.push_back(
            bound("forward control: activation vs exact dynamics (max abs. error)", 1e-6, worst));
    }
    rows.push_back(atLeast("all runs: smallest activation at any step", 0.0, all.minActivation));
    rows.push_back(bound("all runs: largest activation at any step", 1.0, all.maxActivation));
    return rows;
}

std::vector<Row> trcChecks(const Options&) {
    const std::string path =
        test::getSharedDataPath("thoracoscapular-seth2019/markers/ABD01.trc").string();
    if (std::vector<Row> missing; !hasSharedData(path, "ABD01.trc: .trc reader rows", missing))
        return missing;
    TrcHeader header;
    const MarkerTrajectories m = readTrcFile(path, &header);
    std::vector<Row> rows;
    rows.push_back(match("ABD01.trc: markers read vs header NumMarkers", header.numMarkers,
                         m.getNumMarkers(), 0.0));
    rows.push_back(match("ABD01.trc: frames read vs header NumFrames", header.numFrames,
                         m.getNumFrames(), 0.0));
    rows.push_back(match("ABD01.trc: rate from the time column vs header DataRate (Hz)",
                         header.dataRate_Hz, m.calcSampleRate_Hz(), 1e-9));
    return rows;
}

SHELLMUSCLE_VERIFY_CHECK("tracking", "activation QP", qpChecks);
SHELLMUSCLE_VERIFY_CHECK("tracking", "planar arm", armChecks);
SHELLMUSCLE_VERIFY_CHECK("tracking", "trc reader", trcChecks);

}  // namespace
}  // namespace shellmuscle::verify
