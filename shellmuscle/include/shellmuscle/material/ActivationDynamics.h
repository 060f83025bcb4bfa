#pragma once
/// @file
/// First-order activation dynamics of a muscle: excitation e drives activation a with a faster
/// time constant when a rises than when it falls (Winters 1995, in Winters & Woo (eds.), "Multiple
/// Muscle Systems", ch. 5; the form used by Thelen 2003 with its activation-dependent scaling
/// left out, so that the response to a step is an exact exponential).

namespace shellmuscle {

/// Parameters of ActivationDynamics.
struct ActivationDynamicsParameters {
    /// Time constant while activation rises (s), > 0. Default 0.010 s (Thelen 2003).
    double activationTimeConstant_s = 0.010;
    /// Time constant while activation falls (s), > 0. Default 0.040 s (Thelen 2003).
    double deactivationTimeConstant_s = 0.040;
    /// Lowest activation (dimensionless), in [0, 1): excitations below it are raised to it, so
    /// that a relaxed muscle keeps a small tension (and a stiff membrane). Default 0.01.
    double minimumActivation = 0.01;
};

/// da/dt = (u - a) / tau, u = clamp(e, a_min, 1), tau = tau_act if u > a else tau_deact.
/// For a constant excitation the activation relaxes exponentially to u:
/// a(t) = u + (a0 - u) exp(-t / tau) (tau fixed by the sign of u - a0, which never changes).
class ActivationDynamics {
public:
    /// @throws shellmuscle::Error on a non-positive time constant or a minimum activation
    /// outside [0, 1)
    explicit ActivationDynamics(const ActivationDynamicsParameters& parameters = {});

    const ActivationDynamicsParameters& getParameters() const { return m_parameters; }

    /// The excitation the dynamics sees: e clamped to [minimumActivation, 1] (NaN throws).
    /// @throws shellmuscle::Error if e is not finite
    double calcEffectiveExcitation(double excitation) const;
    /// da/dt (1/s) at excitation e and activation a.
    /// @throws shellmuscle::Error if e or a is not finite
    double calcActivationRate(double excitation, double activation) const;
    /// The exact activation after t_s seconds at constant excitation e starting from a0.
    double calcStepResponse(double excitation, double activation0, double t_s) const;

private:
    ActivationDynamicsParameters m_parameters;
};

}  // namespace shellmuscle
