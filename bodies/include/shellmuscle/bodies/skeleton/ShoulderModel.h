#pragma once
/// @file
/// The Simbody shoulder skeleton built from a ShoulderModelDescription.

#include <shellmuscle/bodies/forces/GlenohumeralForce.h>
#include <shellmuscle/bodies/forces/GlenohumeralJointForce.h>
#include <shellmuscle/bodies/forces/JointCapsuleSpring.h>
#include <shellmuscle/bodies/forces/ScapulothoracicContactForce.h>
#include <shellmuscle/bodies/forces/TensionOnlyLigament.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/bodies/skeleton/ShoulderModelOptions.h>
#include <shellmuscle/contact/ContactSurface.h>

#include <Simbody.h>
#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// The shoulder skeleton as a SimTK::MultibodySystem:
/// - thorax welded to ground (X_GT = the thorax's X_TB, normally identity), or moved by a
///   prescribed Bushing (ShoulderModelOptions::thoraxMotion); gravity is the description's
///   gravity_T_mps2, fixed in ground at the thorax's rest pose;
/// - clavicle on a Ball mobilizer at the sternoclavicular centre, scapula on a Ball at the
///   acromioclavicular centre, conoid and trapezoid ligaments as TensionOnlyLigament;
/// - scapula free-hanging on the thorax through ScapulothoracicContactForce (no ellipsoid joint,
///   no rhythm);
/// - humerus on a Free mobilizer relative to the scapula (origin at the socket, so the six q are
///   the head's rotation and translation from the rest posture) held by GlenohumeralJointForce;
/// - forearm + hand on an elbow Pin whose angle is prescribed (ShoulderModelOptions), with the
///   optional hand load merged into it as a point mass;
/// - joint capsules on SC, AC and GH as JointCapsuleSpring (PassiveStabilizerParameters).
/// All mobilizers are zero (identity rotation, zero translation) in the description's rest
/// posture; the forearm's rest pose is taken as zero elbow flexion.
///
/// More force subsystems (e.g. the muscle subsystem) are added through updSystem() before
/// initializeState(); adding one afterwards invalidates the topology and the next
/// initializeState() realizes it again (states made before are then invalid for this system).
/// The model is neither copyable nor movable: Simbody subsystems refer to their system.
class ShoulderModel {
public:
    using ContactSurfaceMap = std::map<std::string, std::shared_ptr<const ContactSurface>>;

    /// @param contactSurfaces signed-distance surfaces by bone name, in each bone's frame; the
    /// thorax's is required when the description has scapulothoracic contact points, the others
    /// are kept for muscle wrapping.
    /// @throws shellmuscle::Error naming the model and the bone, joint or parameter for a
    /// missing bone, a non-positive mass, an invalid inertia, joint centres that do not coincide
    /// in the rest posture (> 1 mm apart), a ligament on an unknown bone, a surface for an unknown
    /// bone or a null surface, invalid options.
    ShoulderModel(ShoulderModelDescription description, ContactSurfaceMap contactSurfaces,
                  ShoulderModelOptions options = {});
    ~ShoulderModel();
    ShoulderModel(const ShoulderModel&) = delete;
    ShoulderModel& operator=(const ShoulderModel&) = delete;

    const ShoulderModelDescription& getDescription() const { return m_description; }
    const ShoulderModelOptions& getOptions() const { return m_options; }

    const SimTK::MultibodySystem& getSystem() const { return m_system; }
    /// Writable system, to adopt more subsystems before initializeState().
    SimTK::MultibodySystem& updSystem() { return m_system; }
    const SimTK::SimbodyMatterSubsystem& getMatterSubsystem() const { return m_matter; }
    SimTK::SimbodyMatterSubsystem& updMatterSubsystem() { return m_matter; }
    const SimTK::GeneralForceSubsystem& getForceSubsystem() const { return m_forces; }
    SimTK::GeneralForceSubsystem& updForceSubsystem() { return m_forces; }

    /// Realizes the topology (again if the system changed) and returns the default state: the
    /// rest posture, zero velocities, time 0, realized through Position.
    SimTK::State initializeState();

    /// Names of the bones, in mobilized-body order (thorax first).
    std::vector<std::string> getBoneNames() const;
    /// @throws shellmuscle::Error for an unknown bone name.
    SimTK::MobilizedBodyIndex getBodyIndex(const std::string& bone) const;
    /// The bone of each mobilized body (a controller's messages name bodies with it).
    std::map<SimTK::MobilizedBodyIndex, std::string> getBodyNames() const;
    const SimTK::MobilizedBody& getMobilizedBody(const std::string& bone) const;
    /// The elbow Pin (its angle is prescribed).
    SimTK::MobilizedBodyIndex getElbowIndex() const { return getBodyIndex(bone::kForearm); }

    const ContactSurfaceMap& getContactSurfaces() const { return m_contactSurfaces; }
    /// Null when the bone has no surface.
    std::shared_ptr<const ContactSurface> findContactSurface(const std::string& bone) const;

    /// Landmark `name` of `bone` in ground (m); Position stage.
    /// @throws shellmuscle::Error for an unknown bone or landmark.
    Eigen::Vector3d findLandmarkLocationInGround(const SimTK::State& state, const std::string& bone,
                                                 const std::string& name) const;

    /// Glenohumeral joint force on the humerus in the glenoid frame: Velocity stage for the soft
    /// joint, Acceleration stage for the Ball (ShoulderModelOptions::glenohumeralJoint).
    GlenohumeralForce calcGlenohumeralForce(const SimTK::State& state) const;
    /// Largest penetration of a scapular contact point into the thorax (m, >= 0); Position stage.
    double calcMaxScapulothoracicPenetration_m(const SimTK::State& state) const;

    /// Gravitational acceleration in ground (m/s^2).
    Eigen::Vector3d getGravity_G_mps2() const;
    /// Mass carried by the glenohumeral joint in a static posture: humerus, forearm + hand and
    /// the hand load, from the description and options (kg).
    double getMassBelowGlenohumeral_kg() const;

    /// The force elements, for inspection (owned by the force subsystem).
    /// @throws shellmuscle::Error with a Ball glenohumeral joint (it has no force element).
    const GlenohumeralJointForce& getGlenohumeralJoint() const;
    /// Null when the description has no scapulothoracic contact points.
    const ScapulothoracicContactForce* findScapulothoracicContact() const { return m_contact; }
    const std::vector<const TensionOnlyLigament*>& getLigaments() const { return m_ligaments; }
    /// Capsules in the order sternoclavicular, acromioclavicular, glenohumeral.
    const std::vector<const JointCapsuleSpring*>& getJointCapsules() const { return m_capsules; }

private:
    void build();

    ShoulderModelDescription m_description;
    ContactSurfaceMap m_contactSurfaces;
    ShoulderModelOptions m_options;

    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter;
    SimTK::GeneralForceSubsystem m_forces;

    std::map<std::string, SimTK::MobilizedBodyIndex> m_bodyIndex;
    const GlenohumeralJointForce* m_glenohumeral = nullptr;  // null for the Ball
    Eigen::Vector3d m_p_ScSocket = Eigen::Vector3d::Zero();
    const ScapulothoracicContactForce* m_contact = nullptr;
    std::vector<const TensionOnlyLigament*> m_ligaments;
    std::vector<const JointCapsuleSpring*> m_capsules;
};

}  // namespace shellmuscle
