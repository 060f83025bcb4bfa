#pragma once
/// @file
/// Several actuator models of one system seen as one, e.g. surface muscles and line muscles on the
/// same skeleton under one controller.

#include <shellmuscle/controllers/actuators/ActuatorModel.h>

#include <string>
#include <vector>

namespace shellmuscle {

/// The actuators of its parts one after the other (part 0's first). Every call is forwarded to
/// the parts on their slices of the vectors and columns; the interval hooks go to every part in
/// order. The parts must act on the same System and outlive this object; actuator names must be
/// unique across the parts.
class CompositeActuatorModel : public ActuatorModel {
public:
    /// @throws shellmuscle::Error for a null part or a name used twice (naming it)
    explicit CompositeActuatorModel(std::vector<const ActuatorModel*> parts);

    int getNumActuators() const override { return m_numActuators; }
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
    /// The first part's non-empty failure message, empty if none.
    std::string getLastFailure() const override;
    /// The first part's non-finite value (ActuatorModel::findNonFiniteValue), empty if none.
    std::string findNonFiniteValue(const SimTK::State& state,
                                   const BodyNames& bodyNames) const override;

    /// The part that owns actuator i and i's index within it.
    std::pair<const ActuatorModel*, int> findPart(int i) const;

private:
    std::vector<const ActuatorModel*> m_parts;
    std::vector<int> m_first;  // first actuator of each part, then the total
    int m_numActuators = 0;
};

}  // namespace shellmuscle
