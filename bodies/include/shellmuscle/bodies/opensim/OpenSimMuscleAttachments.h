#pragma once
/// @file
/// The rule that turns an imported line muscle (an OpenSim path actuator, kept by
/// OpenSimShoulderImporter as a MusclePathDescription) into the origin and insertion curves of a
/// surface muscle on the bone meshes, ready for MuscleGenerator.

#include <shellmuscle/bodies/mesh/MeshOffsetSurface.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <Eigen/Core>

#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace shellmuscle {

/// Settings of the spreading rule (see OpenSimMuscleAttachmentRule).
struct OpenSimAttachmentOptions {
    /// Specific tension (Pa) that turns max isometric force into a physiological cross-section
    /// area, PCSA = F_max / sigma. 0.35 MPa: the common value (models use 0.3-1.0 MPa, see
    /// /work/shared/REFERENCES.md, "Muscle constants").
    double specificTension_Pa = 0.35e6;
    /// Width over thickness of the muscle's cross-section; the origin width is
    /// sqrt(aspect * PCSA) (1 = a square cross-section). An assumption, not a measured value.
    double crossSectionAspect = 1.0;
    /// Bounds of the origin width (m): a path point cannot tell how far its bone's attachment
    /// area extends, and a curve much wider than the bone feature runs around its edges.
    double minWidth_m = 6e-3;
    double maxWidth_m = 0.05;
    /// Insertion width = this fraction of the origin width (tendinous insertions are narrower
    /// than fleshy origins; an assumption), at least minWidth_m.
    double insertionWidthRatio = 0.4;
    /// An end at least this wide counts as broad for the shape category (m).
    double broadWidth_m = 0.015;
    /// Largest angle (rad) between the bone's normal along an attachment curve and at its
    /// middle: the curve is narrowed (equally on both sides, to at least minWidth_m) to where
    /// the normal has turned this far. A curve wider than the bone feature (the clavicle's
    /// shaft, the tip of the coracoid) would otherwise run around it, so that part of the
    /// attachment faces away from the muscle, which must then wrap its own bone and folds.
    double maxNormalTurn_rad = M_PI / 3;
    /// Points of each attachment curve (odd, >= 3); the middle one is the projected path point
    /// (before the smoothing below). The generator joins them by straight segments, so a
    /// curve of few points over a curved bone has corners that its surface edge must follow.
    int numCurvePoints = 33;
    /// Width (m, standard deviation of a Gaussian in arc length) over which each attachment
    /// curve is smoothed on its bone after the march (step 7); 0 = off. The march follows the
    /// facets of the bone mesh, whose normals jump by several degrees at each edge; those jumps
    /// turn the curve within the bone's tangent plane, where the generator's band smoothing
    /// (along the bone normal only) does not act.
    double curveSmoothingWidth_m = 2e-3;
    /// A path point farther than this (m) from its bone's mesh is an error: it is not an
    /// attachment on that bone.
    double maxProjectionDistance_m = 0.02;
    /// Bones whose mesh comes within this distance (m) of the straight path (the polyline
    /// through the path points at rest) join the contact bones.
    double contactMargin_m = 0.01;
    /// Step 5b: when the point after the origin is a via point on another bone, the origin
    /// curve runs along the origin bone towards it instead of across the line of action.
    bool originAlongBoneToVia = true;
    /// Muscle thickness given to the definitions (m; MuscleSegmentDefinition::thickness_m).
    double thickness_m = 5e-3;
    /// Largest tendon fraction given to a definition (step 4b), in [0, 0.8].
    double maxTendonFraction = 0.7;
};

/// The surface-muscle definition made from one muscle path, and what the rule did.
struct OpenSimMuscleAttachments {
    MuscleSegmentDefinition definition;
    double pcsa_m2 = 0;           ///< F_max / specificTension_Pa
    double originWidth_m = 0;     ///< width the origin curve was spread to (after the bounds)
    double insertionWidth_m = 0;  ///< width of the insertion curve
    bool widthClamped = false;    ///< the PCSA width fell outside [minWidth_m, maxWidth_m]
    /// The curve was narrowed to originWidth_m / insertionWidth_m by maxNormalTurn_rad (from the
    /// width of the PCSA rule).
    bool originNarrowed = false, insertionNarrowed = false;
    /// The origin curve runs along its bone towards a via point on another bone (step 5b).
    bool originAlongBone = false;
    /// Distance (m) from each path point (origin, insertion) to its bone's mesh.
    double originProjection_m = 0, insertionProjection_m = 0;
    /// Unit line of action at each end in the generation frame G: towards the next path point
    /// from the origin, towards the previous one from the insertion.
    Eigen::Vector3d originDirection_G = Eigen::Vector3d::Zero();
    Eigen::Vector3d insertionDirection_G = Eigen::Vector3d::Zero();
};

/// The documented rule that spreads an imported muscle path into attachment curves.
///
/// The importer has already resolved the path at the rest pose: conditional points are kept
/// only while active, moving points sit at their location for the rest coordinates, points on
/// bodies that are not bones are dropped (OpenSimShoulderImporter, step 9). On that path:
///  1. Origin = the first path point on its bone, insertion = the last path point on its bone;
///     via points between them (also on other bones) only set the line of action and the
///     contact bones.
///  2. Contact bones = the bones of all path points plus every bone with a surface that comes
///     within contactMargin_m of the straight path (the polyline through the points, posed by
///     the bones' X_GB).
///  3. Each end point is projected onto its bone's surface (closest point of the bone's
///     measuring surface, MuscleGeneratorBone::getMeasureSurface(): the exact mesh distance for
///     bones from makeMuscleGeneratorBones); farther than maxProjectionDistance_m is an error.
///  4. Widths: PCSA = F_max / specificTension_Pa, origin width sqrt(crossSectionAspect PCSA)
///     bounded to [minWidth_m, maxWidth_m], insertion width insertionWidthRatio times that (at
///     least minWidth_m). Shape: BroadToBroad if both ends are at least broadWidth_m wide,
///     BroadToNarrow if only the origin is, NarrowToNarrow otherwise.
///  4b. Strength: the definition's pcsa_m2 is that PCSA and its tendonFraction the tendon's
///     share of the musculotendon length at optimal fibre length, L_ts / (L_ts + L_opt cos
///     alpha) (tendon slack length, optimal fibre length, pennation angle of the path), at most
///     maxTendonFraction. A sheet built with sigma_max = specificTension_Pa then has the path's
///     maximum isometric force, and its belly is as long as the line model's fibres.
///  5. Spreading: the line of action d at an end is the unit vector towards the next path point
///     (origin) or the previous one (insertion) that lies more than 1 mm away. From the
///     projected point the curve is marched along the bone in both directions a = n x d (n the
///     mesh normal at the current point, so a is tangent to the bone and perpendicular to the
///     line of action), in numCurvePoints - 1 steps of width / (numCurvePoints - 1), each step
///     projected back onto the mesh: a polyline on the bone of arc length about the width,
///     centred on the path point. Where d is along the normal (n x d vanishes) the tangent
///     perpendicular to the direction to the other end of the muscle is used, else the one
///     perpendicular to the bone's x axis.
///  5b. Origin along the bone: when the path's second point is a via point (not the insertion)
///     on another bone than the origin, the fibres leave the origin bone over its neighbour,
///     which a line model can only express by that via point (the thoracoscapular model's
///     DeltoideusClavicle_A: clavicle, a via point in front of the acromion, humerus). Its fibres
///     arise along the bone up to the joint (the clavicular deltoid from the lateral third of
///     the clavicle up to the acromioclavicular joint, Gray's Anatomy, 41st ed.), so the origin
///     curve starts at the projected origin point and follows the straight segment to the via
///     point projected onto the origin bone (0.5 mm samples, each at its closest point on the
///     mesh), until the projection stops advancing (the bone's end) or the arc length reaches
///     the origin width of step 4. It is resampled to numCurvePoints by arc length and
///     smoothed as in step 7; its width is its arc length, and it is not narrowed. A curve
///     shorter than minWidth_m falls back to step 5. Only the origin: the insertion keeps
///     steps 5-6 (tendinous insertions are narrow; the previous point sets their line of
///     action). Off with originAlongBoneToVia = false.
///  6. Narrowing: each side of a curve is first marched in 0.5 mm steps; where the normal has
///     turned more than maxNormalTurn_rad from the middle one, that side ends. The curve's width
///     becomes twice the shorter side's reach (at most the width of step 4, at least
///     minWidth_m), then it is spread as in step 5. The shape category uses the final widths.
///  7. Smoothing: every point but the two ends is moved to 2 G(x) - G(G(x)) and projected back
///     onto the mesh, G(x) the Gaussian-weighted mean by arc length (standard deviation
///     curveSmoothingWidth_m, window of three deviations) with the curve continued beyond each
///     end by its point reflection through the end. The twicing cancels the shrinking of a
///     plain mean on a curved course (about sigma^2 kappa / 2), so only corners are removed;
///     the middle point then lies a fraction of a millimetre from the projected path point.
/// Multi-element muscles of a model (e.g. the thoracoscapular model's three deltoid parts) stay
/// separate surface muscles, one per path actuator: each keeps its own line of action and
/// force, and neighbouring sheets need not be fused for contact with the bones.
class OpenSimMuscleAttachmentRule {
public:
    /// The rule for the muscle paths of `model` (copied; the model need not outlive the rule)
    /// on `bones`, the generator's bones (e.g. makeImportedMuscleGeneratorBones(model)): their
    /// surfaces and poses X_GB in the generation frame G. A bone of the model absent from
    /// `bones` or without a surface cannot carry an attachment.
    /// @throws shellmuscle::Error on bad options (non-positive widths or tension,
    ///         numCurvePoints even or < 3)
    OpenSimMuscleAttachmentRule(const ShoulderModelDescription& model,
                                std::vector<MuscleGeneratorBone> bones,
                                const OpenSimAttachmentOptions& options = {});

    const OpenSimAttachmentOptions& getOptions() const { return m_options; }

    /// Applies the rule to one path.
    /// @throws shellmuscle::Error naming the muscle for a path with fewer than 2 points, a point
    ///         on an unknown bone or on a bone without surface, an end point farther than
    ///         maxProjectionDistance_m from its bone, or coincident origin and insertion
    OpenSimMuscleAttachments spread(const MusclePathDescription& path) const;

    /// Applies the rule to the model's paths with the given names (all paths if empty).
    /// @throws shellmuscle::Error as spread(), or naming a requested path that is absent
    std::vector<OpenSimMuscleAttachments> spreadPaths(
        const std::vector<std::string>& names = {}) const;

private:
    /// The bone of that name (null if the model has it but `bones` do not).
    const MuscleGeneratorBone* findBone(const std::string& muscle, const std::string& name) const;
    Eigen::Matrix3Xd spreadEnd(const std::string& muscle, const std::string& boneName,
                               const Eigen::Vector3d& p_B, const Eigen::Vector3d& d_G,
                               const Eigen::Vector3d& other_G, double width_m, double* projection_m,
                               double* spreadWidth_m) const;
    /// Step 5b: the origin curve along its bone towards the via point at via_G; empty when
    /// shorter than minWidth_m.
    Eigen::Matrix3Xd spreadAlongBone(const std::string& muscle, const std::string& boneName,
                                     const Eigen::Vector3d& p_B, const Eigen::Vector3d& via_G,
                                     double maxLength_m, double* length_m) const;

    std::string m_source;  ///< the model's source, for messages
    std::vector<MusclePathDescription> m_paths;
    OpenSimAttachmentOptions m_options;
    std::set<std::string> m_modelBones;
    std::vector<MuscleGeneratorBone> m_bones;  ///< in the given order (contact bone order)
};

/// Offset surfaces of imported bones for muscle generation: 1 mm outside the mesh, remeshed at
/// the 1.5 mm grid step and not coarsened (MeshOffsetOptions' default coarsens edges up to 3 mm,
/// and the attachment curves and the settled sheets follow the kinks between such facets, which
/// shows as curvature and penetration of the generated muscles).
inline MeshOffsetOptions makeMuscleBoneOffsetOptions() {
    MeshOffsetOptions options;
    options.targetEdgeLength_m = options.spacing_m;
    return options;
}

/// The bones of an imported model for MuscleGenerator and OpenSimMuscleAttachmentRule, G = T,
/// as makeMuscleGeneratorBones makes them from closed meshes. A mesh that is not a closed
/// outward surface (the OpenSim shoulder models' meshes have holes, non-manifold edges and
/// self-intersections) is replaced by makeClosedOffsetSurface(mesh, offsetOptions), the surface
/// `offsetOptions.offset_m` outside it (so muscles are generated and measured against a bone
/// that much larger); except the thorax, whose mesh (ribs, spine, sternum) is too large for
/// that: it gets ThoraxEllipsoidStandIn::muscleSurface (the stand-in ellipsoid with its top
/// lowered off the clavicle and scapula) as both its generation and its measuring surface. A bone
/// whose offset surface fails is left out. Each replacement or omission is appended to `notes` if
/// given.
/// @throws shellmuscle::Error as ThoraxEllipsoidStandIn::calcFromDescription
std::vector<MuscleGeneratorBone> makeImportedMuscleGeneratorBones(
    const ShoulderModelDescription& model, std::vector<std::string>* notes = nullptr,
    const MeshOffsetOptions& offsetOptions = makeMuscleBoneOffsetOptions());

}  // namespace shellmuscle
