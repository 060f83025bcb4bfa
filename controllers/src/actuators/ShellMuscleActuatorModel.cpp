#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace shellmuscle {

ShellMuscleActuatorModel::ShellMuscleActuatorModel(const ShellMuscleSubsystem& muscles)
    : ShellMuscleActuatorModel(muscles, Options()) {}

ShellMuscleActuatorModel::ShellMuscleActuatorModel(const ShellMuscleSubsystem& muscles,
                                                   const Options& options)
    : m_muscles(muscles), m_options(options) {
    if (muscles.getNumMuscles() == 0) {
        throw Error("ShellMuscleActuatorModel: the subsystem has no muscles (add them first)");
    }
    if (!(options.activationStep > 0 && options.activationStep < 0.5)) {
        std::ostringstream msg;
        msg << "ShellMuscleActuatorModel: activationStep must be in (0, 0.5) (got "
            << options.activationStep << ")";
        throw Error(msg.str());
    }
    for (int i = 0; i < muscles.getNumMuscles(); ++i)
        m_names.push_back(muscles.getMuscle(i).getName());
}

void ShellMuscleActuatorModel::checkSize(const char* what, const Eigen::VectorXd& values) const {
    if (values.size() != getNumActuators()) {
        std::ostringstream msg;
        msg << "ShellMuscleActuatorModel::" << what << ": " << values.size() << " values for "
            << getNumActuators() << " muscles";
        throw Error(msg.str());
    }
}

void ShellMuscleActuatorModel::checkIndex(const char* what, int i) const {
    if (i < 0 || i >= getNumActuators()) {
        std::ostringstream msg;
        msg << "ShellMuscleActuatorModel::" << what << ": muscle index " << i
            << " out of range [0, " << getNumActuators() << ")";
        throw Error(msg.str());
    }
}

int ShellMuscleActuatorModel::getNumActuators() const {
    return static_cast<int>(m_names.size());
}

const std::string& ShellMuscleActuatorModel::getActuatorName(int i) const {
    checkIndex("getActuatorName", i);
    return m_names[i];
}

void ShellMuscleActuatorModel::setExcitations(SimTK::State& state,
                                              const Eigen::VectorXd& excitations) const {
    checkSize("setExcitations", excitations);
    for (int i = 0; i < getNumActuators(); ++i) {
        m_muscles.setExcitation(state, i, excitations[i]);
    }
}

void ShellMuscleActuatorModel::getExcitations(const SimTK::State& state,
                                              Eigen::VectorXd& excitations) const {
    excitations.resize(getNumActuators());
    for (int i = 0; i < getNumActuators(); ++i)
        excitations[i] = m_muscles.getExcitation(state, i);
}

void ShellMuscleActuatorModel::setActivations(SimTK::State& state,
                                              const Eigen::VectorXd& activations) const {
    checkSize("setActivations", activations);
    for (int i = 0; i < getNumActuators(); ++i) {
        m_muscles.setActivation(state, i, activations[i]);
    }
}

void ShellMuscleActuatorModel::getActivations(const SimTK::State& state,
                                              Eigen::VectorXd& activations) const {
    activations.resize(getNumActuators());
    for (int i = 0; i < getNumActuators(); ++i) {
        activations[i] = m_muscles.getActivation(state, i);
    }
}

void ShellMuscleActuatorModel::calcGeneralizedForcesPerUnitActivation(
    const SimTK::State& state, Eigen::MatrixXd& tauPerActivation) const {
    const auto start = std::chrono::steady_clock::now();
    const long long solves0 = m_muscles.getNumSolves();
    const long long newton0 = m_muscles.getNumNewtonIterations();
    const int n = getNumActuators();
    const int nu = state.getNU();
    tauPerActivation.resize(nu, n);
    for (int i = 0; i < n; ++i) {
        const SimTK::Vector column =
            m_muscles.calcGeneralizedForcePerUnitActivation(state, i, m_options.activationStep);
        for (int j = 0; j < nu; ++j) {
            tauPerActivation(j, i) = column[j];
        }
    }
    m_derivativeWallTime_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++m_derivativeCalls;
    m_derivativeSolves += m_muscles.getNumSolves() - solves0;
    m_derivativeNewtonIterations += m_muscles.getNumNewtonIterations() - newton0;
}

void ShellMuscleActuatorModel::calcPassiveGeneralizedForces(const SimTK::State& state,
                                                            Eigen::VectorXd& tauPassive) const {
    const int nu = state.getNU();
    tauPassive.setZero(nu);
    for (int i = 0; i < getNumActuators(); ++i) {
        const SimTK::Vector tau = m_muscles.calcGeneralizedForces(state, i);
        const SimTK::Vector slope =
            m_muscles.calcGeneralizedForcePerUnitActivation(state, i, m_options.activationStep);
        const double a = m_muscles.getActivation(state, i);
        for (int j = 0; j < nu; ++j) {
            tauPassive[j] += tau[j] - a * slope[j];
        }
    }
}

const ActivationDynamics& ShellMuscleActuatorModel::getActivationDynamics(int i) const {
    checkIndex("getActivationDynamics", i);
    return m_muscles.getMuscle(i).getActivationDynamics();
}

void ShellMuscleActuatorModel::beginInterval(SimTK::State& state, double h_s) const {
    if (m_muscles.getScheme() == ShellMuscleScheme::LinearizedImplicit)
        m_muscles.prepareStep(state, h_s);
}

void ShellMuscleActuatorModel::endInterval(SimTK::State& state) const {
    if (m_muscles.getScheme() == ShellMuscleScheme::LinearizedImplicit)
        m_muscles.finishStep(state);
}

std::string ShellMuscleActuatorModel::findNonFiniteValue(const SimTK::State& state,
                                                         const BodyNames& bodyNames) const {
    std::string found = ActuatorModel::findNonFiniteValue(state, bodyNames);
    if (!found.empty() || state.getSystemStage() < SimTK::Stage::Dynamics)
        return found;
    const auto finite = [](const SimTK::Vec3& v) { return v.isFinite(); };
    for (int i = 0; i < getNumActuators(); ++i) {
        const ShellMuscleSolution& solution = m_muscles.getSolution(state, i);
        if (!solution.x_G.allFinite())
            return "shell (control points) of muscle '" + m_names[i] + "'";
        for (const auto* loads : {&solution.attachmentLoads, &solution.contactLoads})
            for (const ShellMuscleBodyLoad& load : *loads)
                if (!finite(load.force_G_N) || !finite(load.moment_G_Nm))
                    return "load of muscle '" + m_names[i] + "' on " +
                           describeBody(load.body, bodyNames);
    }
    return {};
}

}  // namespace shellmuscle
