#pragma once
/// @file
/// Prescribed excitations over time: a piecewise-linear table and the controller that plays it.

#include <shellmuscle/controllers/actuators/ActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace shellmuscle {

/// Excitations of named actuators at increasing times, linear in between and held constant before
/// the first and after the last time.
class ExcitationTable {
public:
    /// values is (number of names) x (number of times), each in [0, 1].
    /// @throws shellmuscle::Error for size mismatch, non-increasing times, values outside [0, 1].
    ExcitationTable(std::vector<std::string> names, Eigen::VectorXd times_s,
                    Eigen::MatrixXd values);

    /// Reads a CSV table `time,<actuator>,<actuator>,...` (times in s, excitations in [0, 1]).
    /// @throws shellmuscle::Error naming the file and line for malformed content.
    static ExcitationTable readCsv(const std::string& path);

    const std::vector<std::string>& getNames() const { return m_names; }
    /// Excitation of column `c` at `time_s`.
    double calcExcitation(int c, double time_s) const;

private:
    std::vector<std::string> m_names;
    Eigen::VectorXd m_times_s;
    Eigen::MatrixXd m_values;
};

/// Plays an ExcitationTable on an actuator model at a fixed rate: at each control time t_k the
/// excitations are the table's values at t_k, held until t_(k+1). Actuators not in the table get
/// zero excitation. Records landmark positions (no targets) like the inverse controller.
class ForwardController {
public:
    /// @param rate_Hz control rate (Hz), finite and > 0
    /// @param integratorAccuracy the integrator's relative accuracy, in (0, 1)
    /// @throws shellmuscle::Error when a table column names no actuator of the model, or for a
    /// rate or accuracy out of range.
    ForwardController(const SimTK::MultibodySystem& system, const ActuatorModel& actuators,
                      ExcitationTable table, std::vector<Landmark> recordedLandmarks = {},
                      double rate_Hz = 100, double integratorAccuracy = 1e-6);

    /// Runs from state.getTime() to endTime_s (see InverseController::run).
    /// @throws shellmuscle::Error, before any step, unless endTime_s is finite and later than
    /// state.getTime() and the run takes at most 1e7 control steps.
    ControlRunResult run(SimTK::State& state, double endTime_s);

    /// Names of the bodies (a model's bones) for a run stopped by a non-finite value (see
    /// InverseController::Options::bodyNames).
    void setBodyNames(BodyNames bodyNames) { m_bodyNames = std::move(bodyNames); }

    /// The run stops, keeping the state of the last control time, when a body turns faster than
    /// this (rad/s, > 0; findRunawayBody). Default infinity: the excitations are prescribed, and
    /// a body they spin up is their result; kDefaultMaxBodyAngularSpeed_radps is the inverse
    /// controller's limit for a shoulder.
    /// @throws shellmuscle::Error for a limit that is not > 0.
    void setMaxBodyAngularSpeed(double maxAngularSpeed_radps);

    /// The integrator of the intervals (default RK-Merson; see IntegratorMethod).
    void setIntegrator(IntegratorMethod method) { m_integrator = method; }

private:
    const SimTK::MultibodySystem& m_system;
    const ActuatorModel& m_actuators;
    ExcitationTable m_table;
    std::vector<int> m_columnOfActuator;  // -1: not in the table
    std::vector<Landmark> m_landmarks;
    double m_rate_Hz;
    double m_accuracy;
    double m_maxAngularSpeed_radps = SimTK::Infinity;
    IntegratorMethod m_integrator = IntegratorMethod::RungeKuttaMerson;
    BodyNames m_bodyNames;
};

}  // namespace shellmuscle
