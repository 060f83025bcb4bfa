#pragma once
// The fixed-rate loop shared by the inverse and forward controllers: call the step function at
// every control time (with the length of the coming interval, shorter for a last partial one), hold
// its excitations while RK-Merson integrates to the next control time, collect the records and the
// summary.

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

private:
    const SimTK::MultibodySystem& m_system;
    const ActuatorModel& m_actuators;
    double m_rate_Hz;
    double m_accuracy;
};

}  // namespace shellmuscle
