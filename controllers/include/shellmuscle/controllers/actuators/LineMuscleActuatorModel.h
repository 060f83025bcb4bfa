#pragma once
/// @file
/// Straight line muscles between two body stations whose tension is activation times a maximum
/// force: the simplest ActuatorModel, for controller tests, benchmarks and examples.

#include <shellmuscle/controllers/actuators/ActuatorModel.h>

#include <Simbody.h>

#include <string>
#include <vector>

namespace shellmuscle {

/// One line muscle: tension activation * maxForce_N along the straight line from the origin O on
/// body A to the insertion I on body B (no force-length or force-velocity dependence, no passive
/// force), with its own first-order activation dynamics.
struct LineMuscle {
    std::string name;
    SimTK::MobilizedBodyIndex originBody;
    SimTK::Vec3 p_AO_m;  ///< origin in the origin body's frame (m)
    SimTK::MobilizedBodyIndex insertionBody;
    SimTK::Vec3 p_BI_m;       ///< insertion in the insertion body's frame (m)
    double maxForce_N = 100;  ///< tension at full activation (N), > 0
    ActivationDynamics dynamics;
};

/// Line muscles applied to a Simbody system through a SimTK::Force::Custom; activations are
/// continuous state (z), excitations a discrete variable (Stage::Dynamics).
///
/// Lifetime: the force element created here belongs to `forces`; this object refers to it and must
/// not outlive the System. Adding a muscle invalidates the System's topology (call
/// realizeTopology() again before use).
class LineMuscleActuatorModel : public ActuatorModel {
public:
    LineMuscleActuatorModel(const SimTK::SimbodyMatterSubsystem& matter,
                            SimTK::GeneralForceSubsystem& forces);

    /// Adds a muscle; returns its index. @throws shellmuscle::Error for a bad maximum force or
    /// coincident origin and insertion bodies and points.
    int addMuscle(const LineMuscle& muscle);
    const LineMuscle& getMuscle(int i) const;

    /// Current muscle length (m). Needs Stage::Position.
    double calcLength(const SimTK::State& state, int i) const;

    int getNumActuators() const override;
    const std::string& getActuatorName(int i) const override;
    void setExcitations(SimTK::State& state, const Eigen::VectorXd& excitations) const override;
    void getExcitations(const SimTK::State& state, Eigen::VectorXd& excitations) const override;
    void setActivations(SimTK::State& state, const Eigen::VectorXd& activations) const override;
    void getActivations(const SimTK::State& state, Eigen::VectorXd& activations) const override;
    void calcGeneralizedForcesPerUnitActivation(const SimTK::State& state,
                                                Eigen::MatrixXd& tauPerActivation) const override;
    const ActivationDynamics& getActivationDynamics(int i) const override;

    class Implementation;

private:
    Implementation* m_impl;  // owned by the Force::Custom element
};

}  // namespace shellmuscle
