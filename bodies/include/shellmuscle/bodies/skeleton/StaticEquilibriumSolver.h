#pragma once
/// @file
/// Settles a multibody system into static equilibrium.

#include <Simbody.h>

namespace shellmuscle {

/// Finds the configuration q of a MultibodySystem in which all free generalized forces vanish
/// with u = 0, i.e. udot = 0: the static equilibrium of the passive model (e.g. the hanging arm
/// with muscles off). Optionally first integrates the damped system for a while (explicit
/// Runge–Kutta–Merson) to get close to a stable equilibrium, then runs Newton's method on the
/// free q with a finite-difference Jacobian and a backtracking line search on |f|.
///
/// Ball and Free mobilizers are switched to Euler angles in a working copy so that q and u have
/// the same size, and switched back to quaternions in the result. Prescribed mobilizers keep
/// their prescribed q(t) at the state's time and must be at rest there (zero prescribed speed)
/// for the result to be an equilibrium. Systems with constraints are not supported.
class StaticEquilibriumSolver {
public:
    struct Options {
        /// Damped integration before Newton (s of simulated time), >= 0; 0 skips it.
        double settleTime_s = 0;
        /// Integrator accuracy of the settling run (relative), > 0.
        double settleAccuracy = 1e-4;
        /// Convergence: max |generalized force| over the free mobilities (N or N m), > 0.
        double tolerance = 1e-9;
        /// Newton iterations, >= 1.
        int maxIterations = 50;
        /// Central-difference step on q (rad or m), > 0.
        double finiteDifferenceStep = 1e-7;
    };
    struct Result {
        int iterations = 0;              ///< Newton iterations used
        double residualNorm = 0;         ///< max |generalized force| at the end (N or N m)
        double initialResidualNorm = 0;  ///< the same before Newton (after settling)
    };

    explicit StaticEquilibriumSolver(const SimTK::MultibodySystem& system)
        : StaticEquilibriumSolver(system, Options()) {}
    /// @throws shellmuscle::Error for invalid options.
    StaticEquilibriumSolver(const SimTK::MultibodySystem& system, const Options& options);

    /// Moves `state` (topology realized) to static equilibrium: q at equilibrium, free u = 0,
    /// time unchanged, realized through Dynamics.
    /// @throws shellmuscle::ConvergenceError if Newton does not reach the tolerance (the state
    /// is left at the best configuration found); shellmuscle::Error if the system has
    /// constraints.
    Result solve(SimTK::State& state) const;

    /// Max |generalized force| over the free mobilities with u = 0 at the state's q (N or N m).
    double calcResidualNorm(const SimTK::State& state) const;

private:
    const SimTK::MultibodySystem* m_system;
    Options m_options;
};

}  // namespace shellmuscle
