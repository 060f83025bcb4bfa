#include <shellmuscle/controllers/actuators/ActuatorModel.h>

#include <cmath>

namespace shellmuscle {

void ActuatorModel::calcPassiveGeneralizedForces(const SimTK::State& state,
                                                 Eigen::VectorXd& tauPassive) const {
    tauPassive.setZero(state.getNU());
}

std::string ActuatorModel::findNonFiniteValue(const SimTK::State& state,
                                              const BodyNames& /*bodyNames*/) const {
    Eigen::VectorXd values;
    getActivations(state, values);
    for (int i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            return "activation of muscle '" + getActuatorName(i) + "'";
    getExcitations(state, values);
    for (int i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            return "excitation of muscle '" + getActuatorName(i) + "'";
    return {};
}

}  // namespace shellmuscle
