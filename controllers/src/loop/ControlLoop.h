#pragma once
// The fixed-rate loop shared by the inverse and forward controllers: at every control time the
// actuators begin the interval (stepped muscles linearise their step), the step function chooses
// the excitations (given the length of the coming interval, shorter for a last partial one), the
// excitations are held while RK-Merson integrates to the next control time, and the actuators end
// the interval; the records and the summary are collected.

#include <shellmuscle/controllers/actuators/ActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>

#include <functional>

namespace shellmuscle {

class ControlLoop {
public:
    ControlLoop(const SimTK::MultibodySystem& system, const ActuatorModel& actuators,
                double rate_Hz, double accuracy)
        : m_system(system), m_actuators(actuators), m_rate_Hz(rate_Hz), m_accuracy(accuracy) {}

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

private:
    const SimTK::MultibodySystem& m_system;
    const ActuatorModel& m_actuators;
    double m_rate_Hz;
    double m_accuracy;
    std::function<void(const SimTK::State&, TrackingStep&)> m_observer;
    std::vector<std::string> m_extraColumnNames;
    // the state at the end of an interval, before it is accepted
    mutable SimTK::State m_next;
};

}  // namespace shellmuscle
