#include "loop/ControlLoop.h"

#include <shellmuscle/controllers/loop/StateCheck.h>

#include <shellmuscle/Error.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

namespace shellmuscle {

const char* getIntegratorMethodName(IntegratorMethod method) {
    switch (method) {
        case IntegratorMethod::RungeKuttaMerson:
            return "RK-Merson";
        case IntegratorMethod::CPodesBdf:
            return "CPodes BDF";
    }
    return "unknown integrator";
}

ControlLoop::ControlLoop(const SimTK::MultibodySystem& system, const ActuatorModel& actuators,
                         double rate_Hz, double accuracy)
    : m_system(system), m_actuators(actuators), m_rate_Hz(rate_Hz), m_accuracy(accuracy) {
    checkSettings("ControlLoop", rate_Hz, accuracy);
}

void ControlLoop::checkSettings(const std::string& owner, double rate_Hz, double accuracy) {
    if (!(rate_Hz > 0) || !std::isfinite(rate_Hz)) {
        std::ostringstream msg;
        msg << owner << ": the control rate must be finite and > 0 Hz, got " << rate_Hz;
        throw Error(msg.str());
    }
    if (!(accuracy > 0 && accuracy < 1)) {
        std::ostringstream msg;
        msg << owner << ": the integrator accuracy must lie in (0, 1), got " << accuracy;
        throw Error(msg.str());
    }
}

void ControlLoop::checkMaxBodyAngularSpeed(const std::string& owner, double maxAngularSpeed_radps) {
    if (!(maxAngularSpeed_radps > 0)) {
        std::ostringstream msg;
        msg << owner
            << ": the largest angular speed of a body must be > 0 rad/s (infinity for no limit), "
               "got "
            << maxAngularSpeed_radps;
        throw Error(msg.str());
    }
}

void ControlLoop::setMaxBodyAngularSpeed(double maxAngularSpeed_radps) {
    checkMaxBodyAngularSpeed("controller", maxAngularSpeed_radps);
    m_maxAngularSpeed_radps = maxAngularSpeed_radps;
}

void ControlLoop::setMaxIntegratorStepsPerInterval(int steps) {
    if (steps < 1)
        throw Error("controller: maxIntegratorStepsPerInterval must be at least 1, got " +
                    std::to_string(steps));
    m_maxIntegratorSteps = steps;
}

std::string ControlLoop::findNonFiniteValue(const SimTK::State& state, double time_s) const {
    // the actuators first: a muscle's value names the muscle, the state check only its body
    std::string found = m_actuators.findNonFiniteValue(state, m_bodyNames);
    if (found.empty())
        found = findNonFiniteStateValue(m_system, state, m_bodyNames);
    if (found.empty())
        return {};
    std::ostringstream msg;
    msg << "a non-finite value at t = " << time_s << " s: " << found;
    return msg.str();
}

ControlRunResult ControlLoop::run(
    SimTK::State& state, double endTime_s, std::vector<std::string> landmarkNames,
    const std::function<TrackingStep(SimTK::State&, double)>& step,
    const std::function<void(const ControlEvent&, int)>& report) const {
    const auto wallStart = std::chrono::steady_clock::now();
    std::vector<std::string> actuatorNames;
    for (int i = 0; i < m_actuators.getNumActuators(); ++i) {
        actuatorNames.push_back(m_actuators.getActuatorName(i));
    }
    ControlRunResult result;
    result.log = TrackingLog(std::move(landmarkNames), std::move(actuatorNames));
    result.log.setExtraColumnNames(m_extraColumnNames);
    const double t0 = state.getTime();
    const double h = 1.0 / m_rate_Hz;
    if (!std::isfinite(t0) || !std::isfinite(endTime_s) || !(endTime_s > t0)) {
        std::ostringstream msg;
        msg << "controller: the run must end at a finite time after its start (t = " << t0
            << " s), got an end time of " << endTime_s << " s";
        throw Error(msg.str());
    }
    // the last step is shorter when the duration is not a multiple of the control period
    const double stepCount = std::max(1.0, std::ceil((endTime_s - t0) / h - 1e-9));
    if (!(stepCount <= kMaxSteps)) {
        std::ostringstream msg;
        msg << "controller: the run from t = " << t0 << " s to " << endTime_s << " s at "
            << m_rate_Hz << " Hz would take " << stepCount << " control steps (at most "
            << kMaxSteps << ")";
        throw Error(msg.str());
    }
    const int steps = static_cast<int>(stepCount);
    result.log.reserve(std::min(steps, 100000));  // a longer log grows as it goes
    result.minActivation = 1e300;
    result.maxActivation = -1e300;
    Eigen::VectorXd a;
    auto noteActivations = [&](const SimTK::State& s) {
        m_actuators.getActivations(s, a);
        result.minActivation = std::min(result.minActivation, a.minCoeff());
        result.maxActivation = std::max(result.maxActivation, a.maxCoeff());
    };

    std::unique_ptr<SimTK::Integrator> integratorPtr;
    if (m_method == IntegratorMethod::CPodesBdf)
        integratorPtr = std::make_unique<SimTK::CPodesIntegrator>(m_system, SimTK::CPodes::BDF,
                                                                  SimTK::CPodes::Newton);
    else
        integratorPtr = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(m_system);
    SimTK::Integrator& integrator = *integratorPtr;
    integrator.setAccuracy(m_accuracy);
    // stepTo returns after this many internal steps, so that the loop below can stop the run
    integrator.setInternalStepLimit(m_maxIntegratorSteps);
    const std::string failureBefore = m_actuators.getLastFailure();
    for (int k = 0; k < steps; ++k) {
        const double tNext = std::min(t0 + (k + 1) * h, endTime_s);
        TrackingStep record;
        try {
            // stepped actuators linearise the interval first: the controller's dtau/da is theirs
            const auto begin = std::chrono::steady_clock::now();
            m_actuators.beginInterval(state, tNext - state.getTime());
            result.intervalWallTime_s +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            record = step(state, tNext - state.getTime());
        } catch (const std::exception& ex) {
            // e.g. a muscle step that cannot be linearised, or a muscle solve of the
            // controller's dtau/da without equilibrium
            std::ostringstream msg;
            msg << "controller: the control step at t = " << state.getTime()
                << " s failed: " << ex.what() << "; the run stops there";
            result.stopReason = msg.str();
            noteActivations(state);
            result.wallTime_s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
            return result;
        }
        noteActivations(state);
        if (record.status == StepStatus::Saturated || record.status == StepStatus::SolverFailed) {
            ControlEvent e;
            e.time_s = record.time_s;
            e.status = record.status;
            std::ostringstream msg;
            msg << "t = " << record.time_s << " s: "
                << (record.status == StepStatus::Saturated
                        ? "target out of reach, activations saturated (acceleration residual "
                        : "Ipopt failed, previous excitations kept (")
                << record.accelerationResidual_mps2 << " m/s^2, " << record.ipoptIterations
                << " Ipopt iterations)";
            e.message = msg.str();
            if (record.status == StepStatus::Saturated) {
                ++result.saturatedSteps;
            } else {
                ++result.solverFailedSteps;
            }
            result.events.push_back(e);
            report(e, static_cast<int>(result.events.size()));
        }
        result.solveWallTime_s += 1e-3 * record.solveTime_ms;
        if (m_observer)
            m_observer(state, record);
        result.log.append(std::move(record));
        // excitations are discrete state: a fresh start of the integrator at every control time
        // is the simplest exact treatment of the discontinuity
        // The integrator works on its own copy: `state` keeps the last valid state (at t_k) if
        // this step fails, and the run stops there with the reason instead of throwing away the
        // steps already logged.
        std::string failure;
        std::string runaway;
        try {
            const auto integrationStart = std::chrono::steady_clock::now();
            integrator.initialize(state);
            do {
                integrator.stepTo(tNext, tNext);
                if (integrator.isSimulationOver() &&
                    integrator.getTerminationReason() != SimTK::Integrator::ReachedFinalTime) {
                    failure = SimTK::Integrator::getTerminationReasonString(
                        integrator.getTerminationReason());
                    break;
                }
                if (integrator.getNumStepsTaken() >= m_maxIntegratorSteps &&
                    integrator.getTime() < tNext - 1e-12 * std::max(1.0, std::abs(tNext))) {
                    std::ostringstream msg;
                    msg << getIntegratorMethodName(m_method) << " took "
                        << integrator.getNumStepsTaken()
                        << " internal steps (the limit, maxIntegratorStepsPerInterval) and reached "
                           "only t = "
                        << integrator.getTime() << " s, last step "
                        << integrator.getPreviousStepSizeTaken()
                        << " s: the model has diverged or become too stiff for the integrator at "
                           "accuracy "
                        << m_accuracy;
                    failure = msg.str();
                    break;
                }
            } while (integrator.getTime() < tNext - 1e-12 * std::max(1.0, std::abs(tNext)));
            result.integratorSteps += integrator.getNumStepsTaken();
            result.maxIntegratorStepsPerInterval =
                std::max(result.maxIntegratorStepsPerInterval, integrator.getNumStepsTaken());
            const auto integrationEnd = std::chrono::steady_clock::now();
            result.integratorWallTime_s +=
                std::chrono::duration<double>(integrationEnd - integrationStart).count();
            if (failure.empty()) {
                m_next = integrator.getState();
                // the forces of the interval are checked before the actuators finish it
                failure = findNonFiniteValue(m_next, tNext);
            }
            if (failure.empty()) {
                m_actuators.endInterval(m_next);
                failure = findNonFiniteValue(m_next, tNext);
                result.intervalWallTime_s +=
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - integrationEnd)
                        .count();
            }
            if (failure.empty()) {
                m_system.realize(m_next, SimTK::Stage::Velocity);
                runaway = findRunawayBody(m_system, m_next, m_maxAngularSpeed_radps, m_bodyNames);
            }
        } catch (const std::exception& ex) {
            failure = ex.what();
        }
        if (!failure.empty() || !runaway.empty()) {
            std::ostringstream msg;
            if (!runaway.empty())
                msg << "controller: the model ran away between t = " << state.getTime() << " s and "
                    << tNext << " s: at t = " << tNext << " s " << runaway;
            else
                msg << "controller: the integrator failed between t = " << state.getTime()
                    << " s and " << tNext << " s: " << failure;
            msg << "; the run stops at t = " << state.getTime() << " s";
            const std::string cause = m_actuators.getLastFailure();
            if (!cause.empty() && cause != failureBefore)
                msg << " (last actuator failure: " << cause << ")";
            result.stopReason = msg.str();
            noteActivations(state);
            result.wallTime_s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
            return result;
        }
        state = m_next;
        ++result.steps;
    }
    noteActivations(state);
    result.completed = true;
    result.wallTime_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    return result;
}

}  // namespace shellmuscle
