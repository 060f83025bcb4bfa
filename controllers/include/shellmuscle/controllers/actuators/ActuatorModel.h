#pragma once
/// @file
/// What a controller needs to know about the actuators (muscles) of a Simbody model. The inverse
/// and forward controllers talk only to this interface, so line muscles (LineMuscleActuatorModel,
/// for tests and examples) and surface muscles (a ShellMuscleSubsystem adapter) are
/// interchangeable.

#include <shellmuscle/controllers/actuators/BodyNames.h>
#include <shellmuscle/material/ActivationDynamics.h>

#include <Simbody.h>
#include <Eigen/Dense>

#include <string>

namespace shellmuscle {

/// Abstract actuator set with activation as state and excitation as input.
///
/// Contract, which the controllers rely on:
/// - the generalized force of actuator i is linear in its activation at a given state:
///   tau_i(state) = activation_i * calcGeneralizedForcesPerUnitActivation(state).col(i)
///   (+ passive terms that do not depend on activation), and it is included in the forces the
///   model's System applies;
/// - activations are continuous state driven by the excitations through getActivationDynamics(i)
///   (the project's one activation law, so that the controller's inverse is exact);
/// - excitations are discrete state; setting them invalidates Stage::Dynamics and later.
///
/// A ShellMuscleSubsystem adapter implements it by forwarding to the subsystem's
/// calcGeneralizedForcePerUnitActivation(state, muscle) (one column per muscle), its excitation and
/// activation accessors and its muscles' ActivationDynamics.
class ActuatorModel {
public:
    virtual ~ActuatorModel() = default;

    /// Number of actuators n.
    virtual int getNumActuators() const = 0;
    /// Name of actuator i (used in output column headers).
    virtual const std::string& getActuatorName(int i) const = 0;

    /// Sets the excitations (n values in [0, 1]) in `state`.
    virtual void setExcitations(SimTK::State& state, const Eigen::VectorXd& excitations) const = 0;
    /// The excitations stored in `state` (n values).
    virtual void getExcitations(const SimTK::State& state, Eigen::VectorXd& excitations) const = 0;
    /// Sets the activations (continuous state) in `state`, e.g. for initial conditions.
    virtual void setActivations(SimTK::State& state, const Eigen::VectorXd& activations) const = 0;
    /// The activations in `state` (n values in [0, 1]).
    virtual void getActivations(const SimTK::State& state, Eigen::VectorXd& activations) const = 0;

    /// Generalized force of each actuator per unit activation, one column per actuator
    /// (nu x n; N or N m per unit activation, per mobility). Needs Stage::Velocity.
    virtual void calcGeneralizedForcesPerUnitActivation(
        const SimTK::State& state, Eigen::MatrixXd& tauPerActivation) const = 0;
    /// Generalized forces of the actuators that do not scale with activation (passive fibre and
    /// tendon forces; nu values). Needs Stage::Velocity. The default is zero.
    virtual void calcPassiveGeneralizedForces(const SimTK::State& state,
                                              Eigen::VectorXd& tauPassive) const;

    /// The activation dynamics of actuator i.
    virtual const ActivationDynamics& getActivationDynamics(int i) const = 0;
    /// Called by the control loop at the start of every control interval of length h_s (s), before
    /// the controller chooses the interval's excitations: actuators whose state advances in
    /// steps (surface muscles under ShellMuscleScheme::LinearizedImplicit) prepare the step here,
    /// so that the controller's calcGeneralizedForcesPerUnitActivation() is that of the step.
    /// Default: nothing.
    virtual void beginInterval(SimTK::State& state, double h_s) const {}
    /// Called after the system was integrated to the end of the interval. Default: nothing.
    virtual void endInterval(SimTK::State& state) const {}
    /// What the actuators' most recent failed force evaluation said (e.g. a muscle solve without
    /// equilibrium inside an integrator step, which the integrator reports only as a failed
    /// step); empty if none failed or the model does not record it.
    virtual std::string getLastFailure() const { return {}; }
    /// The first value of the actuators in `state` that is not finite, as "<what> of muscle
    /// '<name>'" (activation, excitation; surface muscles also their shell's control points and
    /// loads, which need Stage::Dynamics, the bodies named by `bodyNames`), or empty if every
    /// value is finite. The control loop checks this after every interval, with the model's
    /// names of its bodies, so that a run stops at the first non-finite value.
    virtual std::string findNonFiniteValue(const SimTK::State& state,
                                           const BodyNames& bodyNames) const;
};

}  // namespace shellmuscle
