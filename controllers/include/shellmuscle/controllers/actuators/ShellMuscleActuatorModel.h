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
/// names).
///
/// Activation law. The subsystem and the controllers use the same first-order law
/// da/dt = (u - a) / tau with the same time constants (taken from each muscle's
/// ShellMuscle::getActivationDynamics()), but they map the excitation e to the effective
/// excitation u differently:
///   subsystem:   u = clamp(e_s, aMin, 1)
///   controllers: u = aMin + (1 - aMin) clamp(e_c, 0, 1)
/// The two agree only for aMin = 0. This adapter makes them agree exactly by storing
/// e_s = aMin + (1 - aMin) clamp(e_c, 0, 1) in the subsystem's excitation state, so the
/// controller's one-step inverse is exact; getExcitations() returns the controller's e_c
/// (e_s below aMin, which the subsystem treats as aMin, reads back as 0). The excitations written
/// to outputs by the controllers are therefore e_c, not the subsystem's stored e_s; the
/// difference is reported by getActivationLawNote() and isExcitationMapped().
///
/// Generalized force per unit activation: the subsystem's
/// calcGeneralizedForcePerUnitActivation() (central difference in activation with the shell
/// re-solved at fixed bone poses, 2 solves per muscle). A shell's generalized force is not linear
/// in activation (the equilibrium shape changes with it), so the controllers' affine model holds
/// to first order about the current activation.
///
/// Passive generalized forces: the affine intercept tau_i(a_now) - a_now dtau_i/da at the current
/// state, summed over muscles, i.e. what the controller's model predicts at activation 0. It
/// equals the muscles' forces at activation 0 only as far as tau is linear in a (no extra solve).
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

    /// True when some muscle has aMin > 0, so the adapter rescales excitations (see above).
    bool isExcitationMapped() const { return m_mapped; }
    /// One sentence on how the subsystem's and the controllers' activation laws compare.
    const std::string& getActivationLawNote() const { return m_note; }
    /// The subsystem excitation e_s stored for controller excitation e_c of muscle i.
    double calcSubsystemExcitation(int i, double controllerExcitation) const;

    /// Wall time (s) spent in calcGeneralizedForcesPerUnitActivation() since construction (the
    /// muscle re-solves of the controller's linearisation), and the number of calls.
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
    const ControlActivationDynamics& getActivationDynamics(int i) const override;
    /// ShellMuscleSubsystem::getLastSolveFailure().
    std::string getLastFailure() const override { return m_muscles.getLastSolveFailure(); }

private:
    void checkSize(const char* what, const Eigen::VectorXd& values) const;
    void checkIndex(const char* what, int i) const;

    const ShellMuscleSubsystem& m_muscles;
    Options m_options;
    std::vector<std::string> m_names;
    std::vector<ControlActivationDynamics> m_dynamics;
    bool m_mapped = false;
    std::string m_note;
    mutable double m_derivativeWallTime_s = 0;
    mutable long long m_derivativeCalls = 0;
    mutable long long m_derivativeSolves = 0;
    mutable long long m_derivativeNewtonIterations = 0;
};

}  // namespace shellmuscle
