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
    return std::clamp(excitation, m_parameters.minimumActivation, 1.0);
}

double ActivationDynamics::calcActivationRate(double excitation, double activation) const {
    if (!std::isfinite(activation))
        throw Error("ActivationDynamics: activation is not finite");
    const double u = calcEffectiveExcitation(excitation);
    const double tau = u > activation ? m_parameters.activationTimeConstant_s
                                      : m_parameters.deactivationTimeConstant_s;
    return (u - activation) / tau;
}

double ActivationDynamics::calcStepResponse(double excitation, double activation0,
                                            double t_s) const {
    const double u = calcEffectiveExcitation(excitation);
    const double tau = u > activation0 ? m_parameters.activationTimeConstant_s
                                       : m_parameters.deactivationTimeConstant_s;
    return u + (activation0 - u) * std::exp(-t_s / tau);
}

}  // namespace shellmuscle
