#pragma once
/// @file
/// The controllers' ActuatorModel over a ShellMuscleSubsystem: surface muscles driven by the
/// inverse and forward controllers.

#include <shellmuscle/controllers/actuators/ActuatorModel.h>
#include <shellmuscle/simbody/ShellMuscleSubsystem.h>

#include <Simbody.h>
#include <Eigen/Dense>

#include <string>
#include <vector>

namespace shellmuscle {

/// Adapter from a ShellMuscleSubsystem to ActuatorModel (one actuator per muscle, same order and
/// names). Excitations, activations and the activation law are the subsystem's (each muscle's
/// ShellMuscle::getActivationDynamics()), so the controllers' one-step inverse is exact.
///
/// Generalized force per unit activation: the subsystem's
/// calcGeneralizedForcePerUnitActivation(). Under the stepped scheme
/// (ShellMuscleScheme::LinearizedImplicit) it is the exact derivative of the interval's step, from
/// the factorisation made by beginInterval(); under the quasi-static scheme a central difference
/// in activation with the shell re-solved at fixed bone poses (2 solves per muscle). Either way a
/// shell's force is not linear in activation (its shape changes with it), so the controllers'
/// affine model holds to first order about the current activation.
///
/// Passive generalized forces: the affine intercept tau_i(a_now) - a_now dtau_i/da at the current
/// state, summed over muscles, i.e. what the controller's model predicts at activation 0.
///
/// Stepping: under the stepped scheme beginInterval() and endInterval() are the subsystem's
/// prepareStep() and finishStep(); under the quasi-static scheme they do nothing.
///
/// Lifetime: refers to the subsystem, which must outlive it. The system's topology must be
/// realized before the first call that takes a state.
class ShellMuscleActuatorModel : public ActuatorModel {
public:
    struct Options {
        /// Activation step of the subsystem's central difference (dimensionless), > 0.
        double activationStep = 1e-3;
    };

    /// @throws shellmuscle::Error if the subsystem has no muscles or the step is not > 0.
    explicit ShellMuscleActuatorModel(const ShellMuscleSubsystem& muscles);
    ShellMuscleActuatorModel(const ShellMuscleSubsystem& muscles, const Options& options);

    const ShellMuscleSubsystem& getSubsystem() const { return m_muscles; }

    /// Wall time (s) spent in calcGeneralizedForcesPerUnitActivation() since construction (under
    /// the quasi-static scheme the muscle re-solves of the controller's linearisation), and the
    /// number of calls.
    double getDerivativeWallTime_s() const { return m_derivativeWallTime_s; }
    long long getNumDerivativeCalls() const { return m_derivativeCalls; }
    /// Muscle solves and Newton iterations of those calls (from the subsystem's counters).
    long long getNumDerivativeSolves() const { return m_derivativeSolves; }
    long long getNumDerivativeNewtonIterations() const { return m_derivativeNewtonIterations; }

    int getNumActuators() const override;
    const std::string& getActuatorName(int i) const override;
    void setExcitations(SimTK::State& state, const Eigen::VectorXd& excitations) const override;
    void getExcitations(const SimTK::State& state, Eigen::VectorXd& excitations) const override;
    void setActivations(SimTK::State& state, const Eigen::VectorXd& activations) const override;
    void getActivations(const SimTK::State& state, Eigen::VectorXd& activations) const override;
    void calcGeneralizedForcesPerUnitActivation(const SimTK::State& state,
                                                Eigen::MatrixXd& tauPerActivation) const override;
    void calcPassiveGeneralizedForces(const SimTK::State& state,
                                      Eigen::VectorXd& tauPassive) const override;
    const ActivationDynamics& getActivationDynamics(int i) const override;
    void beginInterval(SimTK::State& state, double h_s) const override;
    void endInterval(SimTK::State& state) const override;
    /// ShellMuscleSubsystem::getLastSolveFailure().
    std::string getLastFailure() const override { return m_muscles.getLastSolveFailure(); }
    /// ActuatorModel's check, then, if `state` is realized to Stage::Dynamics, each muscle's shell
    /// (control points) and the loads on its bones ("load of muscle 'm' on body 'humerus'
    /// (mobilized body 3)", describeBody()).
    std::string findNonFiniteValue(const SimTK::State& state,
                                   const BodyNames& bodyNames) const override;

private:
    void checkSize(const char* what, const Eigen::VectorXd& values) const;
    void checkIndex(const char* what, int i) const;

    const ShellMuscleSubsystem& m_muscles;
    Options m_options;
    std::vector<std::string> m_names;
    mutable double m_derivativeWallTime_s = 0;
    mutable long long m_derivativeCalls = 0;
    mutable long long m_derivativeSolves = 0;
    mutable long long m_derivativeNewtonIterations = 0;
};

}  // namespace shellmuscle
