#pragma once
/// @file
/// Generated muscles as ShellMuscles on a shoulder skeleton: the settings and the one builder that
/// ReducedShoulderModel and FullShoulderModel share.

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/contact/ContactSurface.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/fields/MuscleStrengthProfile.h>
#include <shellmuscle/fields/Texture.h>
#include <shellmuscle/generation/MuscleGenerator.h>
#include <shellmuscle/simbody/ShellMuscleSubsystem.h>

#include <Simbody.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// The common specific tension of skeletal muscle (Pa), the one OpenSimMuscleAttachmentRule turns
/// an imported model's maximum isometric force into a PCSA with (models use 0.3-1.0 MPa).
inline constexpr double kPhysiologicalSigmaMax_Pa = 0.35e6;

/// How generated muscles become ShellMuscles: contact, strength, the Newton settings of their
/// static solves and how they advance in time.
struct SurfaceMuscleOptions {
    /// Contact of the muscles with their bones: the generator's law (penalty 2e8 Pa/m, smoothing
    /// 0.1 mm; of the curvature tangent only the concave part, concaveCurvatureOnly, which keeps
    /// Newton converging both in a fossa and over the interpolated grids' convex regions) with
    /// offset 0 (the mid-surface kept out of the bone). The generated rest surfaces lie on the
    /// bones, so a larger offset would start them deep in the penalty, which no solve at rest
    /// survives.
    ShellContactOptions contact = makeDefaultContactOptions();
    double contactOffset_m = 0;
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
    /// Activation-scale textures by muscle name (MuscleFields::setActivationScaleTexture: 1
    /// intact, 0 paralysed), e.g. ScenarioModel::activationScaleTextures; muscles not listed are
    /// intact. A name that is no generated muscle is an error.
    std::map<std::string, Texture> activationScaleTextures;
    /// Fibre stretch at which each listed muscle's active force peaks, relative to its rest
    /// surface (MuscleMaterialProperties::optimalFibreStretch, > 0), e.g.
    /// ScenarioModel::optimalFibreStretch of a muscle a surgery lengthened; muscles not listed
    /// peak at their rest length (1). A name that is no generated muscle is an error.
    std::map<std::string, double> optimalFibreStretch;

    static ShellContactOptions makeDefaultContactOptions();
};

/// Adds generated muscles to `subsystem` on the bodies of a skeleton built from `description`:
/// reference surface = the generated rest surface (refined along u when options.refinementU > 1),
/// origin and insertion control points attached to their bones at their rest poses X_TB, contact
/// with the muscle's contact bones, fibre direction from the generated Laplace field, thickness
/// from the muscle's definition (5 mm without one; with options.physiologicalStrength and a PCSA
/// in the definition, a MuscleStrengthProfile), sigma_max and the Newton and step settings of
/// `options`. Contact bones get 1 mm interpolated signed-distance grids (the generator's), made
/// once per bone and kept in `contactSurfaces` (bones already there are reused). A contact bone
/// that a muscle's rest surface already cuts into deeper than options.maxRestPenetration_m is left
/// out of that muscle's contact. Sets the subsystem's scheme, thread count and coupling from
/// `options`.
/// @param muscleNames muscles to add, by name; empty = all
/// @param bodies      the skeleton's mobilized bodies by bone name
/// @returns one line for each thing left out or changed (a dropped contact bone)
/// @throws shellmuscle::Error naming the model and muscle for an unknown name in muscleNames, a
///         muscle on a bone without a body or surface, a muscle without a rest surface, invalid
///         options
std::vector<std::string> addSurfaceMuscles(
    ShellMuscleSubsystem& subsystem, const ShoulderModelDescription& description,
    const std::vector<GeneratedMuscle>& muscles,
    const std::vector<MuscleSegmentDefinition>& definitions,
    const std::vector<std::string>& muscleNames, const SurfaceMuscleOptions& options,
    const std::map<std::string, SimTK::MobilizedBodyIndex>& bodies,
    std::map<std::string, std::shared_ptr<const ContactSurface>>& contactSurfaces);

}  // namespace shellmuscle
