#pragma once
/// @file
/// A reduced shoulder for tracking studies: the shoulder girdle fixed at its rest pose, the arm
/// on a ball joint about the glenohumeral centre, and generated surface muscles.

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/bodies/skeleton/SurfaceMuscles.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/generation/MuscleGenerator.h>
#include <shellmuscle/simbody/ShellMuscleSubsystem.h>

#include <Simbody.h>
#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// Settings of ReducedShoulderModel.
struct ReducedShoulderOptions : SurfaceMuscleOptions {
    /// Gravity (the description's gravity_T_mps2) on or off.
    bool gravity = true;
    /// Muscles to keep, by name; empty = every generated muscle.
    std::vector<std::string> muscleNames;
    /// Linear damping of each of the ball joint's three angular speeds (N m s/rad, >= 0), a
    /// stand-in for the capsule's damping (the full model's GH capsule uses 0.5).
    double jointDamping_Nms_per_rad = 0.05;
    /// Contact surfaces (in the bone's frame) of bones whose meshes cannot give one, by bone
    /// name: these replace the 1 mm grids made from the description's meshes. An imported
    /// model's meshes are open, so its muscles touch the surfaces they were generated on
    /// (MuscleGeneratorBone::getContactSurface() of makeImportedMuscleGeneratorBones). Empty =
    /// every contact bone gets a grid of its mesh.
    std::map<std::string, std::shared_ptr<const ContactSurface>> contactSurfaces;
    /// False: the skeleton without surface muscles, for actuators of the caller's own (line
    /// muscles through updForceSubsystem(), say).
    bool surfaceMuscles = true;
};

/// The reduced shoulder as a SimTK::MultibodySystem (frame G = the thorax frame T at rest):
/// - thorax, clavicle and scapula welded to ground at their rest poses (X_TB of the description);
/// - humerus on a Ball mobilizer about the humeral-head centre (q = identity in the rest
///   posture), with a light linear damper per angular speed and no other passive element;
/// - forearm + hand welded to the humerus at the rest elbow angle;
/// - gravity (optional) and the generated muscles in a ShellMuscleSubsystem: reference surface =
///   the generated rest surface, origin and insertion control points attached to their bones,
///   contact with the muscle's contact bones (the generator's 1 mm signed-distance grids), fibre
///   direction from the generated Laplace field, thickness from the muscle's definition: a
///   strength profile from its PCSA (physiologicalStrength), else its uniform thickness (a
///   contact bone the rest surface already cuts into is left out, see maxRestPenetration_m).
/// No Simbody constraints, so the unconstrained M^-1 the inverse controller uses is exact.
/// Neither copyable nor movable (Simbody subsystems refer to their system).
class ReducedShoulderModel {
public:
    /// @param muscles      generated muscles (e.g. loadDefaultMuscles()) in the rest posture
    /// @param definitions  their definitions (PCSA, tendon fraction and thickness; a muscle
    ///                     without one gets a uniform 5 mm)
    /// @throws shellmuscle::Error for a missing bone, a muscle on an unknown bone, an unknown
    ///         name in options.muscleNames, a non-positive mass or invalid options
    ReducedShoulderModel(ShoulderModelDescription description,
                         const std::vector<GeneratedMuscle>& muscles,
                         const std::vector<MuscleSegmentDefinition>& definitions,
                         const ReducedShoulderOptions& options = {});
    ReducedShoulderModel(const ReducedShoulderModel&) = delete;
    ReducedShoulderModel& operator=(const ReducedShoulderModel&) = delete;

    /// The default model (loadDefaultShoulderModel()) with its default muscles
    /// (loadDefaultMuscles(), cached as DefaultMuscleOptions says): those of
    /// muscles.muscleNames, else of options.muscleNames, else the rotator cuff and deltoid
    /// (getDefaultCuffAndDeltoidMuscleNames()); only those are generated.
    static std::unique_ptr<ReducedShoulderModel> makeDefault(
        const ReducedShoulderOptions& options = {}, const DefaultMuscleOptions& muscles = {});

    const ShoulderModelDescription& getDescription() const { return m_description; }
    const ReducedShoulderOptions& getOptions() const { return m_options; }
    const SimTK::MultibodySystem& getSystem() const { return m_system; }
    SimTK::MultibodySystem& updSystem() { return m_system; }
    const SimTK::SimbodyMatterSubsystem& getMatterSubsystem() const { return m_matter; }
    const ShellMuscleSubsystem& getMuscles() const { return m_muscles; }
    /// The force subsystem of gravity and the joint damping, where other force elements may be
    /// added (before initializeState()).
    SimTK::GeneralForceSubsystem& updForceSubsystem() { return m_forces; }

    /// Realizes the topology and returns the rest state (time 0, zero speeds, default
    /// activations), realized through Position.
    SimTK::State initializeState();

    /// @throws shellmuscle::Error for an unknown bone
    SimTK::MobilizedBodyIndex getBodyIndex(const std::string& bone) const;
    /// The bone of each mobilized body (a controller's messages name bodies with it).
    std::map<SimTK::MobilizedBodyIndex, std::string> getBodyNames() const;
    SimTK::MobilizedBodyIndex getHumerusIndex() const { return getBodyIndex(bone::kHumerus); }
    /// Station of landmark `name` in the frame of `bone` (m).
    /// @throws shellmuscle::Error for an unknown bone or landmark
    SimTK::Vec3 getLandmarkStation(const std::string& bone, const std::string& name) const;
    /// Landmark position in ground (m); Position stage.
    Eigen::Vector3d findLandmarkLocationInGround(const SimTK::State& state, const std::string& bone,
                                                 const std::string& name) const;
    /// The glenohumeral (ball joint) centre in ground (m); fixed.
    const Eigen::Vector3d& getGlenohumeralCentre_G_m() const { return m_centre_G_m; }
    /// The contact surface of a bone (in its frame), null if none.
    std::shared_ptr<const ContactSurface> findContactSurface(const std::string& bone) const;
    /// Gravity in ground (m/s^2; zero when switched off).
    Eigen::Vector3d getGravity_G_mps2() const;
    /// What the construction left out or changed, one line each (e.g. a dropped contact bone).
    const std::vector<std::string>& getNotes() const { return m_notes; }

private:
    ShoulderModelDescription m_description;
    ReducedShoulderOptions m_options;
    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter;
    SimTK::GeneralForceSubsystem m_forces;
    ShellMuscleSubsystem m_muscles;
    std::map<std::string, SimTK::MobilizedBodyIndex> m_bodyIndex;
    std::map<std::string, std::shared_ptr<const ContactSurface>> m_surfaces;
    Eigen::Vector3d m_centre_G_m = Eigen::Vector3d::Zero();
    std::vector<std::string> m_notes;
};

}  // namespace shellmuscle
