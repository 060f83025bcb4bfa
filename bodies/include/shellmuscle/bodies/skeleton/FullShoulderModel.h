#pragma once
/// @file
/// The full shoulder with surface muscles: the ShoulderModel skeleton (free clavicle and scapula,
/// soft glenohumeral joint) and generated muscles in a ShellMuscleSubsystem on its bones.

#include <shellmuscle/bodies/forces/GlenohumeralForce.h>
#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/bodies/skeleton/ShoulderModel.h>
#include <shellmuscle/bodies/skeleton/ShoulderModelOptions.h>
#include <shellmuscle/bodies/skeleton/StaticEquilibriumSolver.h>
#include <shellmuscle/bodies/skeleton/SurfaceMuscles.h>
#include <shellmuscle/simbody/ShellMuscleSubsystem.h>

#include <Simbody.h>
#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// Settings of FullShoulderModel: the surface muscles' (SurfaceMuscleOptions) and the skeleton's.
struct FullShoulderOptions : SurfaceMuscleOptions {
    /// The skeleton: hand load, prescribed elbow and thorax motion, passive stabilisers.
    ShoulderModelOptions skeleton;
    /// Muscles to keep, by name; empty = every generated muscle.
    std::vector<std::string> muscleNames;
    /// False: the skeleton without surface muscles.
    bool surfaceMuscles = true;
    /// The muscles' contact surfaces of bones (in each bone's frame) to use instead of grids of
    /// the description's meshes, e.g. the closed offset surfaces an imported model's muscles were
    /// generated on (ImportedSurfaceMuscles::bones), whose open meshes give no signed distance.
    std::map<std::string, std::shared_ptr<const ContactSurface>> muscleContactSurfaces;
};

/// The shoulder of ShoulderModel (thorax welded or moved, clavicle on the SC ball, scapula on the
/// AC ball with the coracoclavicular ligaments and kept on the thorax by contact, humerus on a
/// Free mobilizer held by the glenohumeral joint force, elbow prescribed, capsules, gravity) with
/// generated muscles added as ShellMuscles (addSurfaceMuscles: attached at their rest poses, in
/// contact with their contact bones). The muscles pull on every bone they attach to or touch, so
/// the clavicle and scapula move under them. Ground G is the thorax frame at rest.
/// Neither copyable nor movable (Simbody subsystems refer to their system).
class FullShoulderModel {
public:
    /// @param skeletonSurfaces the ShoulderModel's contact surfaces (the thorax's for the
    ///        scapulothoracic contact); the muscles get their own grids (addSurfaceMuscles)
    /// @param muscles, definitions generated muscles in the rest posture and their definitions
    /// @throws shellmuscle::Error as ShoulderModel and addSurfaceMuscles do
    FullShoulderModel(ShoulderModelDescription description,
                      ShoulderModel::ContactSurfaceMap skeletonSurfaces,
                      const std::vector<GeneratedMuscle>& muscles,
                      const std::vector<MuscleSegmentDefinition>& definitions,
                      const FullShoulderOptions& options = {});
    FullShoulderModel(const FullShoulderModel&) = delete;
    FullShoulderModel& operator=(const FullShoulderModel&) = delete;
    ~FullShoulderModel();

    /// The default model (loadDefaultShoulderModel(), its meshes' exact signed distances for the
    /// skeleton) with its default muscles (loadDefaultMuscles(), cached as `muscles` says): those
    /// of muscles.muscleNames, else of options.muscleNames, else the rotator cuff and deltoid
    /// (getDefaultCuffAndDeltoidMuscleNames()); only those are generated.
    static std::unique_ptr<FullShoulderModel> makeDefault(const FullShoulderOptions& options = {},
                                                          const DefaultMuscleOptions& muscles = {});

    const ShoulderModelDescription& getDescription() const { return m_skeleton->getDescription(); }
    const FullShoulderOptions& getOptions() const { return m_options; }
    const ShoulderModel& getSkeleton() const { return *m_skeleton; }
    ShoulderModel& updSkeleton() { return *m_skeleton; }
    const ShellMuscleSubsystem& getMuscles() const { return *m_muscles; }
    const SimTK::MultibodySystem& getSystem() const { return m_skeleton->getSystem(); }
    SimTK::MultibodySystem& updSystem() { return m_skeleton->updSystem(); }
    const SimTK::SimbodyMatterSubsystem& getMatterSubsystem() const {
        return m_skeleton->getMatterSubsystem();
    }

    /// The rest posture: every mobilizer zero, zero speeds, time 0, default (minimum)
    /// activations, realized through Position. Not an equilibrium: see settle().
    SimTK::State initializeState();

    /// Settles the skeleton under gravity, its passive elements and the muscles at the state's
    /// activations (each muscle in static equilibrium at every configuration) into static
    /// equilibrium (StaticEquilibriumSolver; default: Newton alone to 1e-6 N or N m). Call before
    /// the muscles take their first step.
    /// @throws shellmuscle::ConvergenceError when Newton does not converge (the state is left at
    ///         the best configuration found)
    StaticEquilibriumSolver::Result settle(SimTK::State& state) const;
    StaticEquilibriumSolver::Result settle(SimTK::State& state,
                                           const StaticEquilibriumSolver::Options& options) const;

    /// @throws shellmuscle::Error for an unknown bone
    SimTK::MobilizedBodyIndex getBodyIndex(const std::string& bone) const {
        return m_skeleton->getBodyIndex(bone);
    }
    /// The bone of each mobilized body (a controller's messages name bodies with it).
    std::map<SimTK::MobilizedBodyIndex, std::string> getBodyNames() const {
        return m_skeleton->getBodyNames();
    }
    /// Station of landmark `name` in the frame of `bone` (m).
    /// @throws shellmuscle::Error for an unknown bone or landmark
    SimTK::Vec3 getLandmarkStation(const std::string& bone, const std::string& name) const;
    /// Landmark position in ground (m); Position stage.
    Eigen::Vector3d findLandmarkLocationInGround(const SimTK::State& state, const std::string& bone,
                                                 const std::string& name) const {
        return m_skeleton->findLandmarkLocationInGround(state, bone, name);
    }
    /// Glenohumeral joint force on the humerus in the glenoid frame; Velocity stage.
    GlenohumeralForce calcGlenohumeralForce(const SimTK::State& state) const {
        return m_skeleton->calcGlenohumeralForce(state);
    }
    /// The muscles' contact surface of a bone (in its frame), null if none.
    std::shared_ptr<const ContactSurface> findMuscleContactSurface(const std::string& bone) const;
    /// What the construction left out or changed, one line each (e.g. a dropped contact bone).
    const std::vector<std::string>& getNotes() const { return m_notes; }

private:
    FullShoulderOptions m_options;
    std::unique_ptr<ShoulderModel> m_skeleton;
    std::unique_ptr<ShellMuscleSubsystem> m_muscles;
    std::map<std::string, std::shared_ptr<const ContactSurface>> m_muscleSurfaces;
    std::vector<std::string> m_notes;
};

}  // namespace shellmuscle
