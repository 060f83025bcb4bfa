#include <shellmuscle/Error.h>
#include <shellmuscle/material/ActivationDynamics.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shellmuscle {

ActivationDynamics::ActivationDynamics(const ActivationDynamicsParameters& parameters)
    : m_parameters(parameters) {
    if (!(parameters.activationTimeConstant_s > 0) ||
        !std::isfinite(parameters.activationTimeConstant_s))
        throw Error("ActivationDynamics: activation time constant must be positive, got " +
                    std::to_string(parameters.activationTimeConstant_s) + " s");
    if (!(parameters.deactivationTimeConstant_s > 0) ||
        !std::isfinite(parameters.deactivationTimeConstant_s))
        throw Error("ActivationDynamics: deactivation time constant must be positive, got " +
                    std::to_string(parameters.deactivationTimeConstant_s) + " s");
    if (!(parameters.minimumActivation >= 0 && parameters.minimumActivation < 1))
        throw Error("ActivationDynamics: minimum activation must be in [0, 1), got " +
                    std::to_string(parameters.minimumActivation));
}

double ActivationDynamics::calcEffectiveExcitation(double excitation) const {
    if (!std::isfinite(excitation))
        throw Error("ActivationDynamics: excitation is not finite");
    const double aMin = m_parameters.minimumActivation;
    return aMin + (1.0 - aMin) * std::clamp(excitation, 0.0, 1.0);
}

double ActivationDynamics::calcActivationRate(double excitation, double activation) const {
    if (!std::isfinite(activation))
        throw Error("ActivationDynamics: activation is not finite");
    const double u = calcEffectiveExcitation(excitation);
    const double tau = u > activation ? m_parameters.activationTimeConstant_s
                                      : m_parameters.deactivationTimeConstant_s;
    return (u - activation) / tau;
}

double ActivationDynamics::calcActivationAfter(double activation, double excitation,
                                               double step_s) const {
    const double u = calcEffectiveExcitation(excitation);
    const double tau = u > activation ? m_parameters.activationTimeConstant_s
                                      : m_parameters.deactivationTimeConstant_s;
    return u + (activation - u) * std::exp(-step_s / tau);
}

void ActivationDynamics::calcReachableActivationRange(double activation, double step_s,
                                                      double& lowest, double& highest) const {
    lowest = calcActivationAfter(activation, 0.0, step_s);
    highest = calcActivationAfter(activation, 1.0, step_s);
    if (lowest > highest)  // only when the activation is outside [a_min, 1]
        std::swap(lowest, highest);
}

double ActivationDynamics::calcExcitationForActivation(double activation, double wantedActivation,
                                                       double step_s) const {
    // rising needs the activation constant, falling the deactivation one; solve
    // wanted = u + (a - u) d for u with d = exp(-h / tau), then e from u
    const double tau = wantedActivation > activation ? m_parameters.activationTimeConstant_s
                                                     : m_parameters.deactivationTimeConstant_s;
    const double d = std::exp(-step_s / tau);
    const double u = (wantedActivation - activation * d) / (1.0 - d);
    const double aMin = m_parameters.minimumActivation;
    return std::clamp((u - aMin) / (1.0 - aMin), 0.0, 1.0);
}

}  // namespace shellmuscle
