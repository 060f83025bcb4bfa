#pragma once
/// @file
/// The per-step record of a controller run and its CSV / OpenSim `.sto` output.

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace shellmuscle {

/// How a control step went.
enum class StepStatus {
    Tracked,    ///< Ipopt solved; the wanted accelerations were met (residual below threshold)
    Saturated,  ///< Ipopt solved, but activations sit on their bounds and the targets are not met
    SolverFailed,  ///< Ipopt failed; the previous excitations were kept
    Prescribed,    ///< forward control: excitations from a table
};

/// "tracked", "saturated", "solver_failed", "prescribed".
const char* toString(StepStatus status);

/// One control step at time_s: state before the step, the excitations chosen for the step.
struct TrackingStep {
    double time_s = 0;
    Eigen::VectorXd landmarks_G_m;  ///< 3L: landmark positions in ground (m)
    Eigen::VectorXd targets_G_m;    ///< 3L: target positions (m), NaN without targets
    Eigen::VectorXd excitations;    ///< n, held over [time_s, time_s + step)
    Eigen::VectorXd activations;    ///< n, at time_s
    StepStatus status = StepStatus::Tracked;
    int ipoptIterations = 0;
    double solveTime_ms = 0;               ///< wall time of the Ipopt solve (ms)
    double accelerationResidual_mps2 = 0;  ///< RMS over landmarks of |acc(a) - acc_wanted|
    /// Values of the log's extra columns (TrackingLog::setExtraColumnNames), in their order;
    /// missing entries are written as NaN (an empty CSV field).
    Eigen::VectorXd extraValues;
};

/// All steps of a run plus the column names.
class TrackingLog {
public:
    TrackingLog() = default;
    TrackingLog(std::vector<std::string> landmarkNames, std::vector<std::string> actuatorNames);

    void append(TrackingStep step) { m_steps.push_back(std::move(step)); }
    void reserve(size_t steps) { m_steps.reserve(steps); }
    const std::vector<TrackingStep>& getSteps() const { return m_steps; }
    const std::vector<std::string>& getLandmarkNames() const { return m_landmarkNames; }
    const std::vector<std::string>& getActuatorNames() const { return m_actuatorNames; }
    /// Columns a caller adds to every step (e.g. joint forces and angles with their units in the
    /// name), written after the activations; each step's TrackingStep::extraValues fills them.
    void setExtraColumnNames(std::vector<std::string> names) { m_extraNames = std::move(names); }
    const std::vector<std::string>& getExtraColumnNames() const { return m_extraNames; }

    /// Distance of landmark l from its target at step k (m).
    double calcError_m(size_t k, int l) const;
    /// RMS over steps with finite targets of the landmark-target distance of landmark l (m),
    /// from step `firstStep` on.
    double calcRmsError_m(int l, size_t firstStep = 0) const;

    /// Writes a CSV table: time, per landmark <name>_x/_y/_z, <name>_target_x/_y/_z, <name>_error
    /// (m), per actuator excitation_<name> and activation_<name>, the extra columns, then status,
    /// ipopt_iterations, solve_ms, residual_mps2. @throws shellmuscle::Error when the file cannot
    /// be written.
    void writeCsv(const std::string& path) const;
    /// Writes the same numeric columns as an OpenSim storage file (version 1, tab-separated,
    /// inDegrees=no; the status column as its numeric code 0..3).
    void writeSto(const std::string& path, const std::string& name = "tracking") const;

private:
    std::vector<std::string> columnNames() const;
    std::vector<double> row(const TrackingStep& s) const;
    std::vector<std::string> m_landmarkNames;
    std::vector<std::string> m_actuatorNames;
    std::vector<std::string> m_extraNames;
    std::vector<TrackingStep> m_steps;
};

}  // namespace shellmuscle
