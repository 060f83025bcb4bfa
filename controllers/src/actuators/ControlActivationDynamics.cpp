#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/actuators/ControlActivationDynamics.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shellmuscle {

ControlActivationDynamics::ControlActivationDynamics(const Parameters& parameters)
    : m_parameters(parameters) {
    if (!(parameters.tauActivation_s > 0) || !(parameters.tauDeactivation_s > 0)) {
        std::ostringstream msg;
        msg << "ControlActivationDynamics: time constants must be > 0 (got activation "
            << parameters.tauActivation_s << " s, deactivation " << parameters.tauDeactivation_s
            << " s)";
        throw Error(msg.str());
    }
    if (!(parameters.minActivation >= 0 && parameters.minActivation < 1)) {
        std::ostringstream msg;
        msg << "ControlActivationDynamics: minActivation must be in [0, 1) (got "
            << parameters.minActivation << ")";
        throw Error(msg.str());
    }
}

namespace {
double effectiveExcitation(const ControlActivationDynamics::Parameters& p, double excitation) {
    const double e = std::clamp(excitation, 0.0, 1.0);
    return p.minActivation + (1.0 - p.minActivation) * e;
}
}  // namespace

double ControlActivationDynamics::calcActivationRate(double excitation, double activation) const {
    const double u = effectiveExcitation(m_parameters, excitation);
    const double tau =
        u > activation ? m_parameters.tauActivation_s : m_parameters.tauDeactivation_s;
    return (u - activation) / tau;
}

double ControlActivationDynamics::calcActivationAfter(double activation, double excitation,
                                                      double step_s) const {
    const double u = effectiveExcitation(m_parameters, excitation);
    const double tau =
        u > activation ? m_parameters.tauActivation_s : m_parameters.tauDeactivation_s;
    return u + (activation - u) * std::exp(-step_s / tau);
}

void ControlActivationDynamics::calcReachableActivationRange(double activation, double step_s,
                                                             double& lowest,
                                                             double& highest) const {
    lowest = calcActivationAfter(activation, 0.0, step_s);
    highest = calcActivationAfter(activation, 1.0, step_s);
    if (lowest > highest) {  // only when activation is outside [aMin, 1]
        std::swap(lowest, highest);
    }
}

double ControlActivationDynamics::calcExcitationForActivation(double activation,
                                                              double wantedActivation,
                                                              double step_s) const {
    // rising needs the activation constant, falling the deactivation one; solve
    // wanted = u + (a - u) d for u with d = exp(-h / tau), then e from u
    const double tau = wantedActivation > activation ? m_parameters.tauActivation_s
                                                     : m_parameters.tauDeactivation_s;
    const double d = std::exp(-step_s / tau);
    const double u = (wantedActivation - activation * d) / (1.0 - d);
    const double e = (u - m_parameters.minActivation) / (1.0 - m_parameters.minActivation);
    return std::clamp(e, 0.0, 1.0);
}

}  // namespace shellmuscle
