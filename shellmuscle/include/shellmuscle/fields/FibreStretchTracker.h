#pragma once
/// @file
/// Fibre stretch at the quadrature points of a muscle shell and the stretch rate between two
/// solves, which feeds the force–velocity factor of MuscleShellMaterial.

#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Core>

#include <vector>

namespace shellmuscle {

/// Keeps the fibre stretch of every quadrature point from the last recorded solve. The rate used
/// by the next solve is the backward difference (lambda_n - lambda_{n-1}) / dt of the last two
/// solves: lagged by one step, so that the material stays a gradient (symmetric tangent) during a
/// solve. Activate force–velocity with MuscleMaterialProperties::useForceVelocity.
class FibreStretchTracker {
public:
    /// Fibre stretch sqrt(a_ab f^a f^b / A_ab f^a f^b) at every quadrature point for control
    /// points x_G (3 x N); f is each point's fibreDirection. Resizes `stretches`.
    /// @throws shellmuscle::Error if the sizes do not match or a fibre direction is zero
    static void calcFibreStretches(const ShellModel& model, const Eigen::Matrix3Xd& x_G,
                                   std::vector<double>& stretches);

    /// Remembers the stretches at x_G (e.g. the solution of the first solve).
    void record(const ShellModel& model, const Eigen::Matrix3Xd& x_G);
    bool hasRecord() const { return !m_previous.empty(); }
    /// Sets every point's fibreStretchRate_per_s to (lambda(x_G) - lambda_recorded) / dt_s and
    /// records x_G. Without a previous record the rates are set to 0.
    /// @throws shellmuscle::Error if dt_s <= 0 or the model changed size
    void updateRates(ShellModel& model, const Eigen::Matrix3Xd& x_G, double dt_s);
    /// Stretches of the last record.
    const std::vector<double>& getStretches() const { return m_previous; }

private:
    std::vector<double> m_previous, m_current;
};

}  // namespace shellmuscle
