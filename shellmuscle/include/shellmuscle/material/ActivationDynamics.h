#pragma once
/// @file
/// First-order activation dynamics of a muscle: excitation e drives activation a with a faster
/// time constant when a rises than when it falls (Winters 1995, in Winters & Woo (eds.), "Multiple
/// Muscle Systems", ch. 5; the form used by Thelen 2003 with its activation-dependent scaling
/// left out, so that the response to an excitation held over a step is an exact exponential),
/// with the exact inverse over one step that controllers use to choose excitations.

namespace shellmuscle {

/// Parameters of ActivationDynamics.
struct ActivationDynamicsParameters {
    /// Time constant while activation rises (s), > 0. Default 0.010 s (Thelen 2003).
    double activationTimeConstant_s = 0.010;
    /// Time constant while activation falls (s), > 0. Default 0.040 s (Thelen 2003).
    double deactivationTimeConstant_s = 0.040;
    /// Activation at zero excitation (dimensionless), in [0, 1): a relaxed muscle keeps a small
    /// tension (and a taut membrane). Default 0.01.
    double minimumActivation = 0.01;
};

/// da/dt = (u - a) / tau with the effective excitation u = a_min + (1 - a_min) clamp(e, 0, 1)
/// and tau = activationTimeConstant_s if u > a, else deactivationTimeConstant_s. For an
/// excitation held constant the sign of u - a never changes, so tau is constant and
/// a(t + h) = u + (a(t) - u) exp(-h / tau) exactly; calcExcitationForActivation() inverts it.
/// This is the one activation law of the project: the muscle subsystem integrates it and the
/// controllers invert it.
class ActivationDynamics {
public:
    /// @throws shellmuscle::Error on a non-positive or non-finite time constant or a minimum
    /// activation outside [0, 1)
    explicit ActivationDynamics(const ActivationDynamicsParameters& parameters = {});
    const ActivationDynamicsParameters& getParameters() const { return m_parameters; }

    /// u = a_min + (1 - a_min) clamp(e, 0, 1).
    /// @throws shellmuscle::Error if e is not finite
    double calcEffectiveExcitation(double excitation) const;
    /// da/dt (1/s) at excitation e and activation a.
    /// @throws shellmuscle::Error if e or a is not finite
    double calcActivationRate(double excitation, double activation) const;
    /// The exact activation after step_s seconds of constant excitation e from activation a.
    double calcActivationAfter(double activation, double excitation, double step_s) const;
    /// The activations reachable after step_s from `activation`: [a(e = 0), a(e = 1)].
    void calcReachableActivationRange(double activation, double step_s, double& lowest,
                                      double& highest) const;
    /// The excitation in [0, 1] whose constant value over step_s takes `activation` to
    /// `wantedActivation` (the exact inverse of calcActivationAfter(); clamped to [0, 1] when the
    /// wanted value is outside the reachable range).
    double calcExcitationForActivation(double activation, double wantedActivation,
                                       double step_s) const;

private:
    ActivationDynamicsParameters m_parameters;
};

}  // namespace shellmuscle
