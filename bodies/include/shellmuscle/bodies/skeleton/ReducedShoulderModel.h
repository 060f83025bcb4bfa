#pragma once
/// @file
/// A reduced shoulder for tracking studies: the shoulder girdle fixed at its rest pose, the arm
/// on a ball joint about the glenohumeral centre, and generated surface muscles.

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/fields/MuscleStrengthProfile.h>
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
/// The common specific tension of skeletal muscle (Pa), the one OpenSimMuscleAttachmentRule turns
/// an imported model's maximum isometric force into a PCSA with (models use 0.3-1.0 MPa).
inline constexpr double kPhysiologicalSigmaMax_Pa = 0.35e6;

struct ReducedShoulderOptions {
    /// Gravity (the description's gravity_T_mps2) on or off.
    bool gravity = true;
    /// Muscles to keep, by name; empty = every generated muscle.
    std::vector<std::string> muscleNames;
    /// Linear damping of each of the ball joint's three angular speeds (N m s/rad, >= 0), a
    /// stand-in for the capsule's damping (the full model's GH capsule uses 0.5).
    double jointDamping_Nms_per_rad = 0.05;
    /// Contact of the muscles with their bones: the generator's law (penalty 2e8 Pa/m, smoothing
    /// 0.1 mm; of the curvature tangent only the concave part, concaveCurvatureOnly, which keeps
    /// Newton converging both in a fossa and over the interpolated grids' convex regions) with
    /// offset 0 (the mid-surface kept out of the bone). The generated rest surfaces lie on the
    /// bones, so a larger offset would start them deep in the penalty, which no solve at rest
    /// survives.
    ShellContactOptions contact = makeDefaultContactOptions();
    double contactOffset_m = 0;
    /// Contact surfaces (in the bone's frame) of bones whose meshes cannot give one, by bone
    /// name: these replace the 1 mm grids made from the description's meshes. An imported
    /// model's meshes are open, so its muscles touch the surfaces they were generated on
    /// (MuscleGeneratorBone::getContactSurface() of makeImportedMuscleGeneratorBones). Empty =
    /// every contact bone gets a grid of its mesh.
    std::map<std::string, std::shared_ptr<const ContactSurface>> contactSurfaces;
    /// A contact bone that a muscle's rest mid-surface already cuts into deeper than this (m) is
    /// left out of that muscle's contact (and noted in getNotes()): the penalty would push the
    /// sheet out through its own attachments, and the rest state has no equilibrium with it.
    double maxRestPenetration_m = 1e-3;
    /// Maximum isometric stress of every muscle's belly (Pa), one value for all muscles. 1 MPa,
    /// the top of the 0.3-1.0 MPa that musculoskeletal models use: a uniform sheet's force is
    /// sigma_max t w with w its narrowest section (6 mm for a point attachment), far below its
    /// PCSA, and at lower stresses the arm cannot be lifted against gravity. With
    /// physiologicalStrength, 0.35 MPa (kPhysiologicalSigmaMax_Pa) is the usual choice.
    double sigmaMax_Pa = 1e6;
    /// When true, a muscle whose definition gives a PCSA (MuscleSegmentDefinition::pcsa_m2) gets
    /// the maximum isometric force PCSA * sigmaMax_Pa: a thickness texture whose belly section is
    /// the PCSA and a tendon at the insertion that carries that force (MuscleStrengthProfile; the
    /// definition's tendonFraction). Otherwise the sheet has the uniform thickness of its
    /// definition. False by default: the tracking controllers are tuned to the uniform sheets.
    bool physiologicalStrength = false;
    /// The belly-tendon blend and the tendon strain of the strength profile (its force, sigma_max
    /// and tendon fraction come from the muscle's definition and sigmaMax_Pa).
    MuscleStrengthOptions strength;
    /// Newton settings of the muscles' solves (ShellNewtonOptions; full Newton, backtracking line
    /// search). Residual 5e-4 relative (of the largest force in the shell): the muscle default
    /// 1e-10 is out of reach on the interpolated bone grids (C1 distance), where Newton
    /// converges only linearly, and the energy line search keeps near-slack membranes at the
    /// minimum activation from diverging. A controller taking dtau/da by a central difference
    /// then needs an activation step of about 2e-3 (error ~ tolerance / step); a step that
    /// reaches activation 0 from the minimum 0.01 meets a slack membrane, which fails.
    /// The force scale is at least the muscle's capacity sigma_max t w (w the length of its
    /// insertion edge, >= 6 mm; ShellNewtonOptions::minForceScale_N): near the minimum activation
    /// a sheet's own forces are a few newtons, and a tolerance relative to them would ask for
    /// hundredths of a newton, far below what matters for forces of 50-700 N.
    double newtonResidualTolerance = 5e-4;
    /// Kirchhoff-Love bending of the muscle sheets (their thickness from the definitions) in
    /// addition to the membrane.
    bool bending = false;
    /// Estimated displacement error allowed, relative to the reference bounding box (1e-4, about
    /// 10 um; the muscle default 1e-6 fails where Newton converges linearly on the grids).
    double newtonIncrementTolerance = 1e-4;
    /// Newton iterations per load step. A sheet slipping over the humeral head descends slowly in
    /// energy and needs hundreds of iterations; only such hard solves use them.
    int newtonMaxIterations = 400;
    /// Shift indefinite tangents to positive definite ones in the muscles' Newton steps
    /// (ShellNewtonOptions::modifyIndefiniteTangent).
    bool modifyIndefiniteTangent = true;
    /// Start each muscle solve from a sheet moved with its bones
    /// (ShellMuscle::setFollowBonesPredictor): fewer Newton iterations in the integrator's
    /// solves, the same solutions.
    bool followBonesPredictor = true;
    /// How the muscles advance in time: stepped with their tissue mass (fixed cost per step,
    /// the default) or in static equilibrium at every state (the reference).
    ShellMuscleScheme scheme = ShellMuscleScheme::LinearizedImplicit;
    /// Time stepping of each muscle under the stepped scheme (density, solves per step, ...).
    MuscleStepOptions step;
    /// The skeleton sees the stepped muscles' condensed stiffness within a step
    /// (ShellMuscleSubsystem::setCondensedCoupling).
    bool condensedCoupling = true;
    /// Threads for the muscles' per-step work (>= 1); results do not depend on it.
    int numThreads = 1;
    /// Knot spans of each muscle surface split into this many along u, the fibre direction
    /// (>= 1): a finer sheet (about this many times the control points) of the same shape.
    int refinementU = 1;
    /// Each kept muscle is added this many times (>= 1; copies named "<name>#2", ...), e.g. to
    /// measure how the cost grows with the number of muscles.
    int copies = 1;
    /// False: the skeleton without surface muscles, for actuators of the caller's own (line
    /// muscles through updForceSubsystem(), say).
    bool surfaceMuscles = true;

    static ShellContactOptions makeDefaultContactOptions();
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
    /// (loadDefaultMuscles(), cached as DefaultMuscleOptions says).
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
