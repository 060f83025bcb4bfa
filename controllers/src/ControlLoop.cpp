#include "ControlLoop.h"

#include <shellmuscle/Error.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace shellmuscle {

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
    const double t0 = state.getTime();
    const double h = 1.0 / m_rate_Hz;
    // the last step is shorter when the duration is not a multiple of the control period
    const int steps = std::max(0, static_cast<int>(std::ceil((endTime_s - t0) / h - 1e-9)));
    result.log.reserve(steps);
    result.minActivation = 1e300;
    result.maxActivation = -1e300;
    Eigen::VectorXd a;
    auto noteActivations = [&](const SimTK::State& s) {
        m_actuators.getActivations(s, a);
        result.minActivation = std::min(result.minActivation, a.minCoeff());
        result.maxActivation = std::max(result.maxActivation, a.maxCoeff());
    };

    SimTK::RungeKuttaMersonIntegrator integrator(m_system);
    integrator.setAccuracy(m_accuracy);
    for (int k = 0; k < steps; ++k) {
        const double tNext = std::min(t0 + (k + 1) * h, endTime_s);
        TrackingStep record = step(state, tNext - state.getTime());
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
        result.log.append(std::move(record));
        // excitations are discrete state: a fresh start of the integrator at every control time
        // is the simplest exact treatment of the discontinuity
        integrator.initialize(state);
        SimTK::Integrator::SuccessfulStepStatus status;
        do {
            try {
                status = integrator.stepTo(tNext, tNext);
            } catch (const std::exception& ex) {
                std::ostringstream msg;
                msg << "controller: the integrator failed at t = " << integrator.getTime()
                    << " s: " << ex.what();
                throw Error(msg.str());
            }
            if (integrator.isSimulationOver() &&
                integrator.getTerminationReason() != SimTK::Integrator::ReachedFinalTime) {
                std::ostringstream msg;
                msg << "controller: the integrator failed at t = " << integrator.getTime() << " s ("
                    << SimTK::Integrator::getTerminationReasonString(
                           integrator.getTerminationReason())
                    << ")";
                state = integrator.getState();
                throw Error(msg.str());
            }
        } while (integrator.getTime() < tNext - 1e-12 * std::max(1.0, std::abs(tNext)));
        (void)status;
        state = integrator.getState();
        ++result.steps;
    }
    noteActivations(state);
    result.completed = true;
    result.wallTime_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    return result;
}

}  // namespace shellmuscle
