#include <shellmuscle/controllers/actuators/ActuatorModel.h>

namespace shellmuscle {

void ActuatorModel::calcPassiveGeneralizedForces(const SimTK::State& state,
                                                 Eigen::VectorXd& tauPassive) const {
    tauPassive.setZero(state.getNU());
}

}  // namespace shellmuscle
