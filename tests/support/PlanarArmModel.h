#pragma once
/// @file
/// A planar two-joint arm (shoulder and elbow pins about z) moved by line muscles: the test and
/// benchmark model of the controllers.

#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>

#include <Simbody.h>

#include <map>
#include <memory>
#include <string>

namespace shellmuscle {

/// Upper arm and forearm as uniform rods in the x-y plane of ground, shoulder at the origin,
/// gravity along -y (optional). Segment frames have x along the segment from its proximal joint.
/// The six muscles of the base set (maxForce_N each in the options' scale):
///   0 shoulder flexor, 1 shoulder extensor (ground - upper arm),
///   2 elbow flexor, 3 elbow extensor (upper arm - forearm),
///   4 biarticular flexor, 5 biarticular extensor (ground - forearm).
/// Sets with more muscles repeat the base set with attachment points shifted along the segments,
/// so that every set is redundant and spans both directions of both joints.
class PlanarArmModel {
public:
    struct Options {
        int numMuscles = 6;   ///< >= 1 (6: the base set)
        bool gravity = true;  ///< 9.81 m/s^2 along -y
        double upperArmLength_m = 0.30;
        double forearmLength_m = 0.30;
        double upperArmMass_kg = 2.0;
        double forearmMass_kg = 1.5;
        double maxForceScale = 1.0;  ///< multiplies the base maximum forces (800, 600, 700 N)
        ActivationDynamicsParameters activation;  ///< of every muscle
        /// > 0: the shoulder is soft, a pin on a planar translation held by a linear spring of
        /// this stiffness (N/m) along x and y of ground with shoulderTranslationDamping_Nspm
        /// (like a glenohumeral joint whose head translates); 0: a plain pin.
        double shoulderTranslationStiffness_Npm = 0;
        double shoulderTranslationDamping_Nspm = 0;
    };

    PlanarArmModel() : PlanarArmModel(Options()) {}
    explicit PlanarArmModel(const Options& options);
    PlanarArmModel(const PlanarArmModel&) = delete;
    PlanarArmModel& operator=(const PlanarArmModel&) = delete;

    const SimTK::MultibodySystem& getSystem() const { return m_system; }
    /// The force subsystem, to add loads or perturbations before makeState().
    SimTK::GeneralForceSubsystem& updForces() { return m_forces; }
    const LineMuscleActuatorModel& getActuators() const { return *m_actuators; }
    const Options& getOptions() const { return m_options; }
    /// The hand landmark "HAND" at the end of the forearm.
    Landmark getHandLandmark() const;
    /// The bodies by name, "upper_arm" and "forearm" (for the controllers' messages).
    std::map<SimTK::MobilizedBodyIndex, std::string> getBodyNames() const {
        return {{m_upperArm, "upper_arm"}, {m_forearm, "forearm"}};
    }

    /// A default state (realized to Topology) with minimum activations.
    SimTK::State makeState() const;
    /// Sets shoulder and elbow angles and rates so that the hand is at p_G (m) with velocity
    /// v_G (m/s), elbow bent with positive angle. @throws shellmuscle::Error when p_G is out of
    /// reach or at the shoulder. A soft shoulder is taken at its rest point (its translation in
    /// the state is left as it is).
    void setHandState(SimTK::State& state, const Eigen::Vector3d& p_G_m,
                      const Eigen::Vector3d& v_G_mps) const;
    /// Hand position in ground (m). Needs Stage::Position.
    Eigen::Vector3d findHandLocation(const SimTK::State& state) const;
    /// Translation of the soft shoulder from its rest point (m, ground); zero for a pin.
    Eigen::Vector3d findShoulderTranslation(const SimTK::State& state) const;
    /// The largest angular speed of a body in ground (rad/s); realizes `state` to Velocity.
    double calcLargestAngularSpeed_radps(const SimTK::State& state) const;

private:
    Options m_options;
    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter;
    SimTK::GeneralForceSubsystem m_forces;
    std::unique_ptr<LineMuscleActuatorModel> m_actuators;
    SimTK::MobilizedBodyIndex m_upperArm, m_forearm;
    int m_elbowQ = 1;  // q index of the elbow angle (3 behind a soft shoulder's x, y)
};

}  // namespace shellmuscle
