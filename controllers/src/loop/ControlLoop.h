#pragma once
// The fixed-rate loop shared by the inverse and forward controllers: at every control time the
// actuators begin the interval (stepped muscles linearise their step), the step function chooses
// the excitations (given the length of the coming interval, shorter for a last partial one), the
// excitations are held while the integrator (RK-Merson or CPodes) goes to the next control time,
// and the actuators end the interval; the records and the summary are collected.

#include <shellmuscle/controllers/actuators/ActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/loop/StateCheck.h>

#include <functional>
#include <string>

namespace shellmuscle {

class ControlLoop {
public:
    /// @throws shellmuscle::Error as checkSettings.
    ControlLoop(const SimTK::MultibodySystem& system, const ActuatorModel& actuators,
                double rate_Hz, double accuracy);

    /// The controllers check their settings with this when they are made: the rate finite and
    /// > 0 (Hz), the integrator accuracy in (0, 1) (the integrator's relative accuracy).
    /// @throws shellmuscle::Error naming `owner` and the setting.
    static void checkSettings(const std::string& owner, double rate_Hz, double accuracy);

    /// Runs from state.getTime() to endTime_s (see the file's comment).
    /// @throws shellmuscle::Error unless the start time is finite and the end time finite and
    /// later, and the run takes at most kMaxSteps control steps.

    ControlRunResult run(SimTK::State& state, double endTime_s,
                         std::vector<std::string> landmarkNames,
                         const std::function<TrackingStep(SimTK::State&, double)>& step,
                         const std::function<void(const ControlEvent&, int)>& report) const;

    // Called with the state at each control time and the step's record before it is logged;
    // the log gets the extra columns named here.
    void setObserver(std::function<void(const SimTK::State&, TrackingStep&)> observer,
                     std::vector<std::string> extraColumnNames) {
        m_observer = std::move(observer);
        m_extraColumnNames = std::move(extraColumnNames);
    }

    /// The integrator of the intervals (default RK-Merson).
    void setIntegrator(IntegratorMethod method) { m_method = method; }

    /// The most internal steps one interval may take before the run stops (at least 1).
    /// @throws shellmuscle::Error for a limit below 1.
    void setMaxIntegratorStepsPerInterval(int steps);

    /// Checks a limit of setMaxBodyAngularSpeed: > 0 rad/s (infinity for no limit).
    /// @throws shellmuscle::Error naming `owner` and the value.
    static void checkMaxBodyAngularSpeed(const std::string& owner, double maxAngularSpeed_radps);

    /// The run stops, keeping the last accepted state, when a body turns faster than this
    /// (rad/s, > 0; infinity, the default, for no limit) at the end of an interval
    /// (findRunawayBody).
    /// @throws shellmuscle::Error for a limit that is not > 0.
    void setMaxBodyAngularSpeed(double maxAngularSpeed_radps);

    /// Names of the bodies in the messages of findNonFiniteValue (findNonFiniteStateValue).
    void setBodyNames(BodyNames bodyNames) { m_bodyNames = std::move(bodyNames); }

    /// Empty if every value of `state` at time_s is finite, else which is not: a muscle's value
    /// (ActuatorModel::findNonFiniteValue), then the state's (findNonFiniteStateValue).
    std::string findNonFiniteValue(const SimTK::State& state, double time_s) const;

    /// The longest run, in control steps (at 100 Hz, about 28 hours of simulated time).
    static constexpr double kMaxSteps = 1e7;

private:
    const SimTK::MultibodySystem& m_system;
    const ActuatorModel& m_actuators;
    double m_rate_Hz;
    double m_accuracy;
    IntegratorMethod m_method = IntegratorMethod::RungeKuttaMerson;
    int m_maxIntegratorSteps = ControlRunResult::kDefaultMaxIntegratorStepsPerInterval;
    double m_maxAngularSpeed_radps = SimTK::Infinity;
    std::function<void(const SimTK::State&, TrackingStep&)> m_observer;
    std::vector<std::string> m_extraColumnNames;
    BodyNames m_bodyNames;
    // the state at the end of an interval, before it is accepted
    mutable SimTK::State m_next;
};

}  // namespace shellmuscle
