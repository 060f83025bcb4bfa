#pragma once
/// @file
/// The inverse (tracking) controller: at a fixed rate, the excitations that make body landmarks
/// follow their targets, from a bound-constrained least-squares problem solved with Ipopt.

#include <shellmuscle/controllers/actuators/ActuatorModel.h>
#include <shellmuscle/controllers/inverse/ActivationQpSolver.h>
#include <shellmuscle/controllers/loop/StateCheck.h>
#include <shellmuscle/controllers/loop/TrackingLog.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>

#include <Simbody.h>
#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// A warning or failure of one step, for the run's summary.
struct ControlEvent {
    double time_s = 0;
    StepStatus status = StepStatus::Tracked;
    std::string message;
};

/// The integrator that carries the system from one control time to the next (the excitations
/// held). Both are Simbody's, with error control at the controller's accuracy.
enum class IntegratorMethod {
    /// RK-Merson: explicit, fourth order. Its step is bounded by the fastest decay rate of the
    /// system's linearisation (h |lambda| below about 3.5), however smooth the motion: a strongly
    /// damped light body (the clavicle spinning about its long axis against its capsules'
    /// damping) holds it to a small fraction of a control interval (docs/results.md, "The
    /// girdle's stiff modes and the integrator").
    RungeKuttaMerson,
    /// CPodes (SUNDIALS) with backward differentiation formulas of order 1-5 and Newton
    /// iterations on a finite-difference Jacobian: implicit, so that such stiff, strongly damped
    /// modes do not bound the step and the step follows the accuracy of the motion. Costs a
    /// Jacobian (n realizations for n states) when it restarts at every control time.
    CPodesBdf
};

/// The integrator's name in messages ("RK-Merson", "CPodes BDF").
const char* getIntegratorMethodName(IntegratorMethod method);

/// The outcome of InverseController::run() / ForwardController::run().
struct ControlRunResult {
    /// The default limit of the integrator's internal steps in one control interval (the
    /// controllers' maxIntegratorStepsPerInterval).
    static constexpr int kDefaultMaxIntegratorStepsPerInterval = 20000;
    /// One record per control step whose excitations were chosen: a run stopped by the
    /// integrator or a runaway has also logged the step it could not finish.
    TrackingLog log;
    int steps = 0;              ///< control steps completed (the intervals integrated)
    int saturatedSteps = 0;     ///< logged steps with StepStatus::Saturated
    int solverFailedSteps = 0;  ///< steps with StepStatus::SolverFailed
    std::vector<ControlEvent> events;
    double minActivation = 0;  ///< smallest activation seen at any step (including the end)
    double maxActivation = 0;  ///< largest activation seen at any step (including the end)
    /// Reached the end time. False when the integrator failed (e.g. a muscle solve without
    /// equilibrium): the run then stops at the last control time reached, the state passed to
    /// run() is left there (its last valid value) and stopReason says what failed, where and when.
    bool completed = false;
    std::string stopReason;
    double wallTime_s = 0;       ///< whole run
    double solveWallTime_s = 0;  ///< in Ipopt
    /// In the integrator (the skeleton over the intervals, with the actuators' forces) and in the
    /// actuators' interval hooks (stepped muscles: prepare and finish their steps) (s).
    double integratorWallTime_s = 0;
    double intervalWallTime_s = 0;
    /// The integrator's internal steps over the whole run, and the most in one control interval.
    long long integratorSteps = 0;
    int maxIntegratorStepsPerInterval = 0;
};

/// Appends `next`, a run that continued `all` from its end state, to `all`: its steps and events,
/// the counts, wall times and integrator figures added, the activation range widened, and its
/// completion and stop reason (the later run's).
void appendControlRun(ControlRunResult& all, const ControlRunResult& next);

/// Per step k at t_k (every 1 / rate_Hz s), with the state realized at t_k:
/// 1. wanted landmark accelerations by a critically damped PD chase of the targets,
///    acc_wanted = acc_T + kv (v_T - v) + kp clamp(p_T - p), kp = omega^2, kv = 2 zeta omega
///    (target evaluated at t_k + lookAhead_s; the position error clamped to maxPositionError_m);
/// 2. the landmark accelerations are affine in the activations a at the current state:
///    M udot = f(state) + T (a - a_now) with T the actuators' generalized forces per unit
///    activation, so acc_l(a) = acc_l,now + J_l M^-1 T (a - a_now) (J_l from calcStationJacobian,
///    acc_l,now from the realized state, which contains the bias J_l-dot u, gravity, passive forces
///    and the current activations). This assumes no constraints (M^-1 is the unconstrained
///    inverse). Options::prediction = ImplicitStep predicts the interval's mean acceleration
///    instead, for skeletons with stiff passive elements (see Prediction);
/// 3. min sum_l w_l |acc_l(a) - acc_wanted,l|^2 + eps |a|^2 + s |a - a_(k-1)|^2 over the
///    activations reachable at t_(k+1) with excitations in [0, 1] (the bounds of the activation
///    dynamics over one step, inside [0, 1]), by Ipopt (ActivationQpSolver, warm-started);
/// 4. excitations from the exact inverse of the activation dynamics, so that the activation at
///    t_(k+1) equals the solution (CMC-style, Thelen 2003: the activation lags the command by one
///    step, which the PD chase absorbs);
/// 5. integrate to t_(k+1) (RK-Merson) with the excitations held.
/// A failed solve keeps the previous excitations; a solve that leaves an RMS acceleration residual
/// above saturationResidual_mps2 is a saturated step: the target is out of reach at this step
/// (activations held at their bounds, or the wanted direction is not actuated, e.g. an arm at full
/// stretch). Both are reported (time, status) and the run goes on.
class InverseController {
public:
    /// How step 2 predicts the landmark accelerations from the activations.
    enum class Prediction {
        /// The instantaneous acceleration at t_k, M^-1 T: exact at t_k, and a good prediction of
        /// the coming interval when every passive element is soft on the interval's scale.
        Instantaneous,
        /// The mean acceleration over the coming interval h of a linearised backward-Euler step
        /// of the skeleton: ubar = (M + h C + h^2 K)^-1 (M udot_now - h K u + T (a - a_now)),
        /// with K = -(df/dq) N and C = -df/du of all applied generalized forces f (gravity,
        /// joints, ligaments, contact, the muscles' forces on the bones) taken by forward
        /// differences at t_k (2 n realizations to Dynamics for n free mobilities). A stiff
        /// passive element (a soft glenohumeral joint, the scapula's contact with the thorax)
        /// answers a change of muscle force within a few milliseconds: M^-1 alone credits the
        /// muscles with accelerating the humeral head along the joint's spring, which the spring
        /// stops long before the interval ends. Prescribed mobilities keep their prescribed
        /// accelerations.
        ImplicitStep
    };

    struct Options {
        double rate_Hz = 100;                ///< control rate (Hz); default 100
        double naturalFrequency_radps = 30;  ///< PD chase omega (rad/s): kp = omega^2
        double dampingRatio = 1.0;           ///< PD chase zeta: kv = 2 zeta omega
        double lookAhead_s = 0;              ///< target time offset (s)
        /// The position error in the PD chase is clamped to this length (m), so that a far or
        /// unreachable target asks for a bounded acceleration instead of a bang-bang swing.
        double maxPositionError_m = 0.05;
        double regularization = 1e-4;  ///< eps, weight of |a|^2 ((m/s^2)^2)
        double smoothness = 0;         ///< s, weight of |a - a_prev|^2 ((m/s^2)^2)
        /// RMS acceleration residual above which a step is reported as saturated (m/s^2)
        double saturationResidual_mps2 = 0.05;
        double integratorAccuracy = 1e-6;  ///< the integrator's relative accuracy, in (0, 1)
        IntegratorMethod integrator = IntegratorMethod::RungeKuttaMerson;
        /// The run stops (not completed, stopReason says where) when the integrator needs more
        /// internal steps than this for one control interval: a model that has diverged, or has
        /// become too stiff for an explicit integrator, would otherwise take hours per interval
        /// with step sizes near round-off. At least 1.
        int maxIntegratorStepsPerInterval = ControlRunResult::kDefaultMaxIntegratorStepsPerInterval;
        /// The run stops (not completed, stopReason names the body), keeping the state of the
        /// last control time, when a body turns faster than this (rad/s, > 0; infinity for no
        /// limit): the model has run away (see kDefaultMaxBodyAngularSpeed_radps).
        double maxBodyAngularSpeed_radps = kDefaultMaxBodyAngularSpeed_radps;
        Prediction prediction = Prediction::Instantaneous;
        /// Step of the forward differences of Prediction::ImplicitStep, in q (rad, m: along
        /// N e_j for mobility j) and u (rad/s, m/s), finite and > 0.
        double differenceStep = 1e-6;
        ActivationQpSolver::Options solver;
        /// Receives warnings (saturated or failed steps); default prints to std::cerr.
        /// At most maxWarnings are passed on; all are counted in the result.
        std::function<void(const std::string&)> warn;
        int maxWarnings = 20;
        /// Called at every control step with the state at the step's time (realized to
        /// Dynamics) and the step's record before it is logged, e.g. to fill
        /// TrackingStep::extraValues for the columns named in extraColumnNames or to show the
        /// run's progress. It must not change the state's variables. Empty: none.
        std::function<void(const SimTK::State&, TrackingStep&)> observeStep;
        /// Extra columns of the run's log (TrackingLog::setExtraColumnNames).
        std::vector<std::string> extraColumnNames;
        /// Names of the bodies (a model's bones), so that a run stopped by a non-finite value
        /// names the body (findNonFiniteStateValue); a body without one is named by its index.
        BodyNames bodyNames;
    };

    /// `system` must be realized to Topology; `actuators` belong to it.
    /// @throws shellmuscle::Error for no targets, a rate or gain that is not finite and > 0, an
    /// integrator accuracy outside (0, 1), negative or non-finite weights (naming the option).
    InverseController(const SimTK::MultibodySystem& system, const ActuatorModel& actuators,
                      std::vector<LandmarkTarget> targets, const Options& options);
    InverseController(const SimTK::MultibodySystem& system, const ActuatorModel& actuators,
                      std::vector<LandmarkTarget> targets);
    ~InverseController();

    /// Runs from state.getTime() to endTime_s; `state` ends as the final state, or the last
    /// valid one when the run stops early (ControlRunResult::completed).
    /// @throws shellmuscle::Error, before any step, unless endTime_s is finite and later than
    /// state.getTime() and the run takes at most 1e7 control steps.
    ControlRunResult run(SimTK::State& state, double endTime_s);

    /// One control step at `state` (time t_k): chooses and sets the excitations in `state` for
    /// the interval [t_k, t_k + 1/rate_Hz) and returns the record (without integrating).
    TrackingStep calcAndSetExcitations(SimTK::State& state);

    /// Initial condition: solves the step's problem with bounds [minimum activation, 1] instead of
    /// the one-step reachable range and sets the activations to the solution and the excitations
    /// to their steady-state values, so a run starts without an activation transient.
    /// Returns the record of that solve.
    TrackingStep initializeActivations(SimTK::State& state);

    /// The affine model of step 2: the landmarks' accelerations (m/s^2, ground; 3 rows per
    /// target in target order) as acc = A a + b for activations a, at `state` for an interval of
    /// h_s (used by Prediction::ImplicitStep). For inspection and tests; solving a step builds it
    /// itself. Realizes `state` to Acceleration.
    struct AccelerationModel {
        Eigen::MatrixXd A;
        Eigen::VectorXd b;
    };
    /// @throws shellmuscle::Error for h_s <= 0
    AccelerationModel calcAccelerationModel(SimTK::State& state, double h_s);

    const Options& getOptions() const { return m_options; }

private:
    void buildAccelerationModel(SimTK::State& state, double h_s);
    TrackingStep solveStep(SimTK::State& state, bool initial, double step_s);
    class Impl;
    std::unique_ptr<Impl> m_impl;
    Options m_options;
};

}  // namespace shellmuscle
