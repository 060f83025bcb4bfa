#pragma once
/// @file
/// First-order activation dynamics with separate activation and deactivation time constants, and
/// its exact inverse over one control interval (the excitation that reaches a wanted activation).

namespace shellmuscle {

/// da/dt = (u - a) / tau with u = aMin + (1 - aMin) e the effective excitation for excitation
/// e in [0, 1], and tau = tauActivation_s when u > a, tauDeactivation_s otherwise (the two time
/// constants of Winters 1995 and Thelen 2003, without Thelen's activation-dependent scaling so that
/// the law has a closed-form solution). For an excitation held constant over a step, u - a keeps
/// its sign, tau is constant and a(t + h) = u + (a(t) - u) exp(-h / tau) exactly; the controller
/// inverts this formula to choose excitations (calcExcitationForActivation()).
///
/// Not the core's shellmuscle::ActivationDynamics (<shellmuscle/ActivationDynamics.h>, the law
/// the ShellMuscleSubsystem integrates): that one maps u = clamp(e, aMin, 1) and has no inverse.
/// The two classes had the same name, which broke linking of any program using both;
/// ShellMuscleActuatorModel reconciles their excitation maps.
class ControlActivationDynamics {
public:
    struct Parameters {
        double tauActivation_s = 0.010;    ///< activation time constant (s), > 0; default 10 ms
        double tauDeactivation_s = 0.040;  ///< deactivation time constant (s), > 0; default 40 ms
        double minActivation = 0.01;       ///< activation at zero excitation, in [0, 1); 0.01
    };

    /// @throws shellmuscle::Error for non-positive time constants or minActivation outside [0, 1).
    ControlActivationDynamics() : ControlActivationDynamics(Parameters()) {}
    explicit ControlActivationDynamics(const Parameters& parameters);

    const Parameters& getParameters() const { return m_parameters; }

    /// da/dt (1/s) for excitation e (clamped to [0, 1]) at activation a.
    double calcActivationRate(double excitation, double activation) const;
    /// Activation after `step_s` seconds of constant excitation e from activation a (exact).
    double calcActivationAfter(double activation, double excitation, double step_s) const;
    /// The activations reachable after `step_s` from `activation`: [a(e = 0), a(e = 1)].
    void calcReachableActivationRange(double activation, double step_s, double& lowest,
                                      double& highest) const;
    /// The excitation in [0, 1] whose constant value over `step_s` takes `activation` to
    /// `wantedActivation` (exact inverse of calcActivationAfter(); clamped to [0, 1] when the
    /// wanted value is outside the reachable range).
    double calcExcitationForActivation(double activation, double wantedActivation,
                                       double step_s) const;

private:
    Parameters m_parameters;
};

}  // namespace shellmuscle
