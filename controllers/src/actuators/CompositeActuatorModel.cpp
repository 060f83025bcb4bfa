#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/actuators/CompositeActuatorModel.h>

#include <set>

namespace shellmuscle {

CompositeActuatorModel::CompositeActuatorModel(std::vector<const ActuatorModel*> parts)
    : m_parts(std::move(parts)) {
    std::set<std::string> names;
    for (size_t p = 0; p < m_parts.size(); ++p) {
        if (!m_parts[p])
            throw Error("CompositeActuatorModel: part " + std::to_string(p) + " is null");
        m_first.push_back(m_numActuators);
        for (int i = 0; i < m_parts[p]->getNumActuators(); ++i)
            if (!names.insert(m_parts[p]->getActuatorName(i)).second)
                throw Error("CompositeActuatorModel: actuator name '" +
                            m_parts[p]->getActuatorName(i) + "' is used by two parts");
        m_numActuators += m_parts[p]->getNumActuators();
    }
    m_first.push_back(m_numActuators);
}

std::pair<const ActuatorModel*, int> CompositeActuatorModel::findPart(int i) const {
    if (i < 0 || i >= m_numActuators)
        throw Error("CompositeActuatorModel: actuator index " + std::to_string(i) +
                    " out of range [0, " + std::to_string(m_numActuators) + ")");
    size_t p = 0;
    while (i >= m_first[p + 1])
        ++p;
    return {m_parts[p], i - m_first[p]};
}

const std::string& CompositeActuatorModel::getActuatorName(int i) const {
    const auto [part, j] = findPart(i);
    return part->getActuatorName(j);
}

void CompositeActuatorModel::setExcitations(SimTK::State& state,
                                            const Eigen::VectorXd& excitations) const {
    for (size_t p = 0; p < m_parts.size(); ++p)
        m_parts[p]->setExcitations(state,
                                   excitations.segment(m_first[p], m_first[p + 1] - m_first[p]));
}

void CompositeActuatorModel::getExcitations(const SimTK::State& state,
                                            Eigen::VectorXd& excitations) const {
    excitations.resize(m_numActuators);
    Eigen::VectorXd part;
    for (size_t p = 0; p < m_parts.size(); ++p) {
        m_parts[p]->getExcitations(state, part);
        excitations.segment(m_first[p], part.size()) = part;
    }
}

void CompositeActuatorModel::setActivations(SimTK::State& state,
                                            const Eigen::VectorXd& activations) const {
    for (size_t p = 0; p < m_parts.size(); ++p)
        m_parts[p]->setActivations(state,
                                   activations.segment(m_first[p], m_first[p + 1] - m_first[p]));
}

void CompositeActuatorModel::getActivations(const SimTK::State& state,
                                            Eigen::VectorXd& activations) const {
    activations.resize(m_numActuators);
    Eigen::VectorXd part;
    for (size_t p = 0; p < m_parts.size(); ++p) {
        m_parts[p]->getActivations(state, part);
        activations.segment(m_first[p], part.size()) = part;
    }
}

void CompositeActuatorModel::calcGeneralizedForcesPerUnitActivation(
    const SimTK::State& state, Eigen::MatrixXd& tauPerActivation) const {
    tauPerActivation.resize(state.getNU(), m_numActuators);
    Eigen::MatrixXd part;
    for (size_t p = 0; p < m_parts.size(); ++p) {
        m_parts[p]->calcGeneralizedForcesPerUnitActivation(state, part);
        tauPerActivation.middleCols(m_first[p], part.cols()) = part;
    }
}

void CompositeActuatorModel::calcPassiveGeneralizedForces(const SimTK::State& state,
                                                          Eigen::VectorXd& tauPassive) const {
    tauPassive = Eigen::VectorXd::Zero(state.getNU());
    Eigen::VectorXd part;
    for (const ActuatorModel* p : m_parts) {
        p->calcPassiveGeneralizedForces(state, part);
        tauPassive += part;
    }
}

const ActivationDynamics& CompositeActuatorModel::getActivationDynamics(int i) const {
    const auto [part, j] = findPart(i);
    return part->getActivationDynamics(j);
}

void CompositeActuatorModel::beginInterval(SimTK::State& state, double h_s) const {
    for (const ActuatorModel* p : m_parts)
        p->beginInterval(state, h_s);
}

void CompositeActuatorModel::endInterval(SimTK::State& state) const {
    for (const ActuatorModel* p : m_parts)
        p->endInterval(state);
}

std::string CompositeActuatorModel::getLastFailure() const {
    for (const ActuatorModel* p : m_parts) {
        std::string failure = p->getLastFailure();
        if (!failure.empty())
            return failure;
    }
    return {};
}

std::string CompositeActuatorModel::findNonFiniteValue(const SimTK::State& state,
                                                       const BodyNames& bodyNames) const {
    for (const ActuatorModel* p : m_parts) {
        std::string value = p->findNonFiniteValue(state, bodyNames);
        if (!value.empty())
            return value;
    }
    return {};
}

}  // namespace shellmuscle
