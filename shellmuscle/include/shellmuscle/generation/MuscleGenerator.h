#pragma once
/// @file
/// Automatic generation of a surface muscle from its origin and insertion curves on the bones:
/// resampled attachment curves, a bone-avoiding initial path, a least-squares B-spline surface,
/// inflation off the bones by a follower pressure with contact on, and settling onto the bones by
/// contact once the pressure is removed. The settled surface is the muscle's rest state.

#include <shellmuscle/contact/ContactSurface.h>
#include <shellmuscle/fields/LaplaceFibreField.h>
#include <shellmuscle/geometry/BSplineSurface.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

/// Shape category of a muscle segment by the kind of its origin and insertion; it sets the
/// resampling and the number of control points across and along (getMuscleResolution()).
enum class MuscleShape {
    BroadToBroad,    ///< broad line to broad line (subscapularis, trapezius, serratus anterior)
    BroadToNarrow,   ///< fan (deltoid parts, pectoralis major, infraspinatus, supraspinatus)
    NarrowToNarrow,  ///< strap (teres minor, teres major, coracobrachialis)
};

/// Parses "broadToBroad", "broadToNarrow" or "narrowToNarrow".
/// @throws shellmuscle::Error naming the text otherwise
MuscleShape parseMuscleShape(const std::string& text);
const char* getMuscleShapeName(MuscleShape shape);

/// Discretisation of a generated surface. u runs along the muscle (origin at u = 0, insertion at
/// u = 1), v across it.
struct MuscleResolution {
    int numControlAlong = 8;    ///< control points along (u), >= degree + 1
    int numControlAcross = 6;   ///< control points across (v), >= degree + 1
    int numSamplesAlong = 24;   ///< points of the initial path along each fibre
    int numSamplesAcross = 15;  ///< points each attachment curve is resampled to
};

/// The resolution a category implies: fans and broad sheets get more control points across than
/// straps; every category has enough points along to wrap a humeral head.
MuscleResolution getMuscleResolution(MuscleShape shape);

/// A bone the generator knows: its signed-distance query (may be null for a bone that carries an
/// attachment but is never touched) and its pose in the generation frame G.
struct MuscleGeneratorBone {
    std::string name;
    std::shared_ptr<const ContactSurface> surface;
    Eigen::Isometry3d X_GB = Eigen::Isometry3d::Identity();
    /// Optional exact query of the same bone, used by the metrics (calcMetrics,
    /// calcMinDistanceNear) when `surface` is an approximation such as an interpolated grid;
    /// null = measure against `surface`.
    std::shared_ptr<const ContactSurface> exactSurface;
    /// Optional view of `surface` for the contact solves (null = `surface`): the same answers
    /// inside the bone and near it, and only a lower bound of the distance for points far
    /// outside, where contact exerts no force (e.g. OutsideBoundedGridView). The initial path,
    /// which must climb out of deep inside, and the metrics do not use it.
    std::shared_ptr<const ContactSurface> contactSurface;
    const ContactSurface* getMeasureSurface() const {
        return exactSurface ? exactSurface.get() : surface.get();
    }
    const ContactSurface* getContactSurface() const {
        return contactSurface ? contactSurface.get() : surface.get();
    }
};

/// An attachment curve: an ordered polyline (or point set in curve order) in the frame of its
/// bone (m). A single point marks a narrow attachment; it is spread into a short segment (see
/// MuscleGeneratorOptions::narrowWidth_m).
struct MuscleAttachmentCurve {
    std::string bone;
    Eigen::Matrix3Xd p_B_m;
};

/// One muscle segment to generate.
struct MuscleSegmentDefinition {
    std::string name;
    MuscleAttachmentCurve origin, insertion;
    /// Bones the surface may touch (contact during generation); empty = every bone with a surface.
    std::vector<std::string> contactBones;
    /// Optional guide curve (empty p_B_m = none): points in the frame of its bone, in the same
    /// order across as the origin, that the initial path passes through (each straight line
    /// origin -> insertion becomes origin -> guide point -> insertion before it is smoothed and
    /// pushed out of the bones). It only chooses on which side of a bone feature the path
    /// starts (e.g. the subscapularis below the coracoid root); it is not projected onto its
    /// bone, not a via point of the mechanics and not part of the rest state.
    MuscleAttachmentCurve guide;
    MuscleShape shape = MuscleShape::BroadToNarrow;
    /// Muscle thickness (m), > 0 (kept for the muscle's material; the generation solve uses
    /// MuscleGeneratorOptions::sheetThickness_m).
    double thickness_m = 5e-3;
};

/// How the initial path between the attachments is pushed out of bone (step 2).
enum class MusclePathPush {
    /// Every path point moves along the distance gradient of the bone it is in: the nearest way
    /// out. Neighbouring points deep inside a bone (a straight line through the middle of the
    /// humeral head) or inside a thin feature can leave it on opposite sides, and the sheet
    /// fitted through them folds.
    Gradient,
    /// The straight lines are lifted off to one side of their ruled sheet (the side most of the
    /// depth inside the bones points to) on an arc sin(pi t) high enough to clear every bone,
    /// then lowered onto the bones in steps of half the clearance, each point brought into a
    /// bone pushed back out along the gradient (near the surface, to the side it came from);
    /// then smoothed and pushed as Gradient. Every path wraps the bones on the same side.
    LoweredFromOutside,
    /// Gradient; where its fit has a fold or a cusp (a degenerate or flipped normal, or a
    /// curvature beyond 1 / pathClearance_m), the muscle is generated with LoweredFromOutside
    /// too and the better result kept (GeneratedMuscle::pathPush says which): mechanics
    /// converged and released first, then the smaller of max penetration / contactGap_m and
    /// max curvature x pathClearance_m (a fold counts as unbounded). totalTime_s counts both.
    /// Not with a guide curve (the guide decides the side).
    GradientThenLowered,
};

/// Settings of the generation. Defaults suit shoulder muscles on the default bones.
struct MuscleGeneratorOptions {
    /// Degree of the surface in both directions (>= 2, C1 for bending).
    int degree = 2;
    /// Gap the initial path keeps from the bones (m).
    double pathClearance_m = 1e-3;
    /// Iterations of push-out and smoothing of the initial path.
    int pathIterations = 300;
    /// Laplacian smoothing factor per iteration (0..1): the share of the way to the neighbours'
    /// mean a path point moves.
    double pathSmoothing = 0.5;
    /// How the initial path is pushed out of bone (MusclePathPush).
    MusclePathPush pathPush = MusclePathPush::GradientThenLowered;
    /// Width (m) a single-point attachment is spread to, perpendicular to the line of action and
    /// tangent to the bone.
    double narrowWidth_m = 6e-3;
    /// Attachment curves on a faceted bone mesh pick up bumps from the facets (sag of the order of
    /// h^2 / 8R for edges h and bone radius R: 0.1-0.4 mm on the default meshes) that no edge of
    /// a few control points can follow. They are smoothed along the bone normal within this band
    /// (m) of the bone's measured surface (MuscleGeneratorBone::getMeasureSurface()), so the
    /// stored curve stays on the bone to band_m (see smoothWithinBand()). 0 = off.
    double attachmentBand_m = 0.08e-3;
    /// Smoothing steps of that band smoothing.
    int attachmentBandIterations = 300;
    /// The knots across are refined (refineKnotsForCurves()) until both attachment edges lie
    /// within this distance (m) of their curves, up to maxControlAcross control points across;
    /// the samples across grow with them (at least 3 per knot span).
    double attachmentFitTolerance_m = 0.09e-3;
    int maxControlAcross = 16;
    /// Fairing of the surface fit (>= 0): weight of the second differences of the control
    /// points across relative to the samples (0 = plain least squares). It keeps a crease of the
    /// initial path (neighbouring paths pushed to either side of a bone edge) from curling the
    /// sheet's free sides.
    double fitFairing = 0.03;
    /// Run the mechanical steps (inflation, settling). False stops after the fit.
    bool runMechanics = true;
    /// The sheet of the generation solve: a neo-Hookean shell of this shear modulus (Pa) and
    /// thickness (m). Only its membrane stiffness mu t against the pressure and contact matters;
    /// it is thinner than a muscle so that its bending stiffness stays small and tight wraps
    /// keep valid shifted metrics through the thickness.
    double sheetShearModulus_Pa = 1e5;
    double sheetThickness_m = 5e-4;
    /// Tautness (0..1]: the stress-free state of the generation sheet lies this fraction of the
    /// way from the initial path to the straight lines between the attachments (1 = straight),
    /// so that the released sheet is stretched over the bones and settles onto them. Half way:
    /// at 0.1 the thoracoscapular posterior deltoid's free side settled 1.90 mm off the humeral
    /// head (0.3: 1.15 mm, 0.5: 0.61 mm); a tauter sheet presses on the bones harder.
    double tautness = 0.5;
    /// Inflation pressure as a multiple of mu t / L (dimensionless), L the muscle length.
    double inflationPressureScale = 2.0;
    /// Contact: penalty stiffness (Pa/m, pressure per penetration) and the gap at which it
    /// engages (m; the mid-surface rests about this far from the bone).
    double contactStiffness_Pa_per_m = 2e8;
    double contactGap_m = 0.6e-3;
    /// Smoothing width of the contact law (m, see ShellContactOptions).
    double contactSmoothingWidth_m = 1e-4;
    /// Include the curvature part of the contact tangent (see ShellContactOptions).
    bool contactCurvatureTangent = false;
    /// Contact points per element on the sheet's free sides v = 0, 1
    /// (ShellContactOptions::sidePointsPerElement; 0 = only the interior Gauss points). Off in
    /// the first try: with the 0.5 mm sheet 3 moved some thoracoscapular sheets onto worse
    /// states; the second try uses them (retryContactSidePoints: with the 1 mm sheet they kept
    /// one side out of the humerus, penetration 0.60 -> 0.10 mm; docs/generation.md, Status).
    int contactSidePoints = 0;
    /// Second try with a thicker sheet: a rest state whose largest principal curvature exceeds
    /// retryCurvature_per_m (a radius below 1 mm: a free side curled where no bone holds it, a
    /// crease over a bone's edge) or that lies deeper than retryPenetration_m inside a bone (a
    /// free side between the Gauss points) is generated again with a sheet of
    /// retrySheetThickness_m and retryContactSidePoints contact points per side element, and
    /// the better rest state is kept (settled and released first, then the smaller of
    /// penetration per contact gap and curvature times pathClearance_m, as for
    /// MusclePathPush::GradientThenLowered). The thicker sheet (bending stiffness x 8 at twice
    /// the thickness) holds such curls open but twists a fan's skewed insertion corner more (the
    /// default posterior deltoid: 687 1/m with 0.5 mm, 1186 with 1 mm, at tautness 0.1), so it
    /// is the second try only. retryCurvature_per_m = 0: never retry.
    double retryCurvature_per_m = 1000;
    double retryPenetration_m = 0.5e-3;
    double retrySheetThickness_m = 1e-3;
    int retryContactSidePoints = 3;
    /// Backtracking line search in the generation solves (else the safeguard line search).
    bool backtracking = true;
    /// Load steps of the inflation and of the release.
    int numLoadSteps = 4;
    /// Release with a conservative load: the follower pressure's forces at the inflated state
    /// are frozen into a dead load that the release scales down, and the release solves modify
    /// an indefinite tangent (ShellNewtonOptions::modifyIndefiniteTangent) with the energy
    /// backtracking line search. The follower pressure's tangent is not symmetric, so a
    /// compressed, wrinkling sheet (an indefinite tangent) cannot be helped there; with the dead
    /// load every term has a potential and each release step descends in energy. The equilibrium
    /// at zero load (the rest state asked for) is the same, only the path to it changes. False:
    /// release the follower pressure itself.
    bool conservativeRelease = true;
    /// When the fitted surface is outside the shell model's domain (a cusp or a curl tighter
    /// than half the sheet thickness: Newton cannot start), start the mechanics from the sheet's
    /// stress-free state instead, and pull that further towards the straight lines (tautness
    /// doubled up to 1) until it is a valid shell (GeneratedMuscle::generationTautness).
    /// False: such a muscle keeps its fitted surface and reports the failed mechanics.
    bool validStart = true;
};

/// A generated muscle: its rest state and what the generation did.
struct GeneratedMuscle {
    std::string name;
    MuscleShape shape = MuscleShape::BroadToNarrow;
    /// Rest (reference) surface in G: u along (origin at u = 0), v across.
    std::shared_ptr<const BSplineSurface> restSurface;
    /// The least-squares fit before the mechanical steps.
    std::shared_ptr<const BSplineSurface> fittedSurface;
    /// Fibre field on the rest surface (Laplace problem from UMin to UMax).
    std::shared_ptr<const LaplaceFibreField> fibreField;
    /// Bones of the attachments and the control points fixed to them (rows u = 0 and u = 1).
    std::string originBone, insertionBone;
    std::vector<int> originControlPoints, insertionControlPoints;
    /// Attachment curves as used (spread, projected, resampled densely), in G (m).
    Eigen::Matrix3Xd originCurve_G, insertionCurve_G;
    /// Initial bone-avoiding path grid (numSamplesAlong x numSamplesAcross, column a + nA b).
    Eigen::Matrix3Xd initialPath_G;
    /// How that path was pushed out of bone (Gradient or LoweredFromOutside). Not cached.
    MusclePathPush pathPush = MusclePathPush::Gradient;
    int numPathAlong = 0, numPathAcross = 0;
    /// Rest fibre length (m) along u at each of numPathAcross equally spaced v.
    std::vector<double> restFibreLength_m;
    /// Bones contact was enforced against.
    std::vector<std::string> contactBones;
    /// Newton iterations of the inflation and of the release, and the wall time (s) per stage.
    int inflationIterations = 0, releaseIterations = 0;
    /// Fraction of the inflation pressure still acting on the rest state: 0 when the release
    /// converged all the way, else the last load factor it converged at.
    double releasedLoadFactor = 1.0;
    /// Load factor at which the stepped release stalled and the rest of the pressure was removed
    /// at once (MuscleGeneratorOptions::conservativeRelease; see MuscleGenerator::generate,
    /// step 5); -1 when the stepped release went through. Not cached.
    double releaseStalledAt = -1;
    /// Fraction of the inflation pressure the sheet was inflated to: 1 normally, less when the
    /// full pressure made it unstable (see MuscleGenerator::generate, step 4).
    double inflatedLoadFactor = 1.0;
    /// Tautness of the generation sheet used: MuscleGeneratorOptions::tautness, more when the
    /// fitted surface was no valid shell (MuscleGeneratorOptions::validStart). Not cached.
    double generationTautness = 0;
    /// Thickness (m) of the generation sheet of the kept rest state: sheetThickness_m, or
    /// retrySheetThickness_m when the second try was better (see retryCurvature_per_m).
    double generationSheetThickness_m = 0;
    /// Whether inflation and release converged. If not, the rest state is the fitted surface
    /// and mechanicsMessage says why.
    bool mechanicsConverged = false;
    std::string mechanicsMessage;
    double pathTime_s = 0, fitTime_s = 0, mechanicsTime_s = 0, totalTime_s = 0;
};

/// Quality measures of a generated muscle (see MuscleGenerator::calcMetrics).
struct MuscleGenerationMetrics {
    /// Largest distance (m) of the surface's attachment edges (u = 0, u = 1) from their curves.
    double maxAttachmentError_m = 0;
    /// Largest distance (m) of the attachment curves' points from their bones' measured surface
    /// (the curves are smoothed within MuscleGeneratorOptions::attachmentBand_m of it).
    double maxAttachmentCurveDistance_m = 0;
    /// Largest penetration (m, >= 0) of the rest surface into any bone, and that bone.
    double maxPenetration_m = 0;
    std::string deepestBone;
    /// Smallest |a1 x a2| over the samples relative to its mean (> 0: no degenerate point), and
    /// the smallest cosine between the normals of neighbouring samples (> 0: no fold).
    double minJacobianRatio = 0;
    double minNeighbourNormalCosine = 0;
    /// Largest absolute principal curvature (1/m).
    double maxCurvature_per_m = 0;
    /// Straight lines between matching attachment points: the deepest point (m, > 0 inside a
    /// bone) of any line, of the line between the curves' midpoints, and the fraction of lines
    /// that pass through bone.
    double straightLineMaxDepth_m = 0;
    double straightLineMidDepth_m = 0;
    double straightLineFractionThroughBone = 0;
    /// Number of surface samples used (per direction).
    int numSamples = 0;
};

/// Generates surface muscles against a fixed set of bones (a rest posture).
///
/// Steps (all deterministic: no randomness, no threads, fixed iteration counts):
///  1. attachment curves are mapped to G, projected onto their bone's surface, a single point
///     is spread to a segment, a C1 curve (centripetal Catmull-Rom) is laid through the points,
///     resampled densely, projected and smoothed on the bone, and resampled by arc length to
///     numSamplesAcross points; the insertion is reversed if that untwists the sheet;
///  2. each pair of matching points is joined by a straight line of numSamplesAlong points,
///     then interior points are alternately smoothed (Laplacian along and across) and pushed
///     out of every contact bone along the distance gradient to pathClearance_m;
///  3. the two attachment rows of control points are fitted to the dense attachment curves by
///     least squares, then the interior rows (degree, control counts of the category) to the
///     path grid with those edge rows fixed; v is ordered so that the normal points away from
///     the bones;
///  4. with the attachment rows fixed and contact (ShellContactTerm: a smooth penalty on the
///     quadrature points against every contact bone, stiffened in stages) on, a follower pressure
///     pushes the sheet off the bones; if the full pressure makes the sheet unstable, it is
///     inflated as far as a converging solve goes (halving the target, inflatedLoadFactor);
///  5. the pressure is removed in load steps and the sheet settles onto the bones by contact;
///     where a step stalls (the load path has a limit point), the conservative release removes
///     the rest of the pressure at once in one long solve (releaseStalledAt);
///  6. the settled control points are the rest state; the Laplace fibre field and the rest fibre
///     lengths are computed on it;
///  7. a rest state curled tighter than retryCurvature_per_m or deeper in a bone than
///     retryPenetration_m is generated again with the thicker sheet and the better of the two
///     kept (generationSheetThickness_m).
class MuscleGenerator {
public:
    /// @throws shellmuscle::Error on a bone name used twice or bad options
    explicit MuscleGenerator(std::vector<MuscleGeneratorBone> bones,
                             const MuscleGeneratorOptions& options = {});

    const std::vector<MuscleGeneratorBone>& getBones() const { return m_bones; }
    const MuscleGeneratorOptions& getOptions() const { return m_options; }
    /// @throws shellmuscle::Error if absent
    const MuscleGeneratorBone& getBone(const std::string& name) const;

    /// Generates one segment with the resolution of its shape category.
    /// @throws shellmuscle::Error naming the muscle on an unknown bone, an empty curve or a
    ///         degenerate fit (a failed mechanical solve is reported in the result instead)
    GeneratedMuscle generate(const MuscleSegmentDefinition& definition) const;
    /// As generate() with an explicit resolution.
    GeneratedMuscle generate(const MuscleSegmentDefinition& definition,
                             const MuscleResolution& resolution) const;

    /// Measures a generated muscle on an n x n grid of parameter samples (n = 8 per element in
    /// the longer direction, at least 40), against every bone with a surface.
    MuscleGenerationMetrics calcMetrics(const GeneratedMuscle& muscle) const;
    /// Smallest signed distance (m) to bone `bone` of the rest-surface samples that lie within
    /// `radius_m` of centre_G (1e300 if none does), e.g. contact with the humeral head.
    double calcMinDistanceNear(const GeneratedMuscle& muscle, const std::string& bone,
                               const Eigen::Vector3d& centre_G, double radius_m) const;

    /// Initial path lines through a guide curve: column a + nA b is the point at t = a / (nA - 1)
    /// of the polyline origin(b) -> guide(b) -> insertion(b), each leg uniform, with guide(b)
    /// at the sample a_b nearest to the parameter of its projection onto the straight line
    /// origin(b) -> insertion(b), a_b in [1, nA - 2] (guideIndex[b] = a_b if given; the path
    /// keeps these points fixed while it is smoothed). origin, guide and insertion have nB
    /// columns; an empty guide gives the straight lines (guideIndex empty).
    /// @throws shellmuscle::Error on mismatched sizes or nA < 3
    static Eigen::Matrix3Xd makeGuidedLines(const Eigen::Matrix3Xd& origin,
                                            const Eigen::Matrix3Xd& guide,
                                            const Eigen::Matrix3Xd& insertion, int nA,
                                            std::vector<int>* guideIndex = nullptr);
    /// Points at equal arc length along a polyline (first and last kept); a single point is
    /// repeated. @throws shellmuscle::Error if the polyline is empty or count < 1
    static Eigen::Matrix3Xd resamplePolyline(const Eigen::Matrix3Xd& polyline, int count);
    /// A curve near a bone made smooth along the bone's normal while it stays on the bone:
    /// `iterations` Jacobi steps move each point, along the surface normal only, against the
    /// fourth difference of the curve (two ghost points at each end continue it cubically;
    /// curves of fewer than 4 points are returned as they are), and
    /// every point is then moved back along the distance gradient into the band
    /// |signed distance| <= band_m. The course of the curve along the bone is unchanged, an arc
    /// of constant curvature stays where it is, and bumps of a faceted surface a few point
    /// spacings long are flattened down to the band. curve_G in G (m), surface in its frame B
    /// with pose X_GB.
    /// @throws shellmuscle::Error on a negative band or iteration count or a non-finite point
    static Eigen::Matrix3Xd smoothWithinBand(const Eigen::Matrix3Xd& curve_G,
                                             const ContactSurface& surface,
                                             const Eigen::Isometry3d& X_GB, double band_m,
                                             int iterations);
    /// Knots across for edges that follow their attachment curves: starting from `initial`, the
    /// knot span holding the largest distance of any curve's least-squares fit (uniform
    /// parameters, as the attachment rows are fitted) from that curve is halved, until every
    /// fit is within tolerance_m or the basis has maxNumBasis functions. Knots are added only
    /// where an edge cannot follow its curve.
    /// @throws shellmuscle::Error on a non-positive tolerance or a curve of fewer than 2 points
    static KnotVector refineKnotsForCurves(const std::vector<Eigen::Matrix3Xd>& curves,
                                           const KnotVector& initial, double tolerance_m,
                                           int maxNumBasis);
    /// Control points (3 x basis.getNumBasis()) of the smoothest edge within tolerance_m of a
    /// curve: the least-squares fit of `curve` (uniform parameters, as the attachment rows are
    /// fitted) plus lambda times the bending integral of the edge over its parameter,
    /// int |x''(v)|^2 dv, with lambda the largest of a geometric ladder whose fit stays within
    /// tolerance_m of the curve (16 samples per knot span). Where knots were refined for another
    /// curve, a plain fit follows this curve's facet bumps into wiggles between the close
    /// control points; the fairing removes them as far as the tolerance allows. If even the
    /// plain fit (lambda = 0) is farther than tolerance_m, the plain fit is returned.
    /// @throws shellmuscle::Error on a non-positive tolerance or fewer than 2 curve points
    static Eigen::Matrix3Xd fitCurveWithinTolerance(const BSplineBasis& basis,
                                                    const Eigen::Matrix3Xd& curve,
                                                    double tolerance_m);
    /// Distance (m) from p to a polyline (a point set of one point: the distance to it).
    static double calcDistanceToPolyline(const Eigen::Vector3d& p, const Eigen::Matrix3Xd& line);

    /// The smallest signed distance (m) of p_G to the named bones (all bones with a surface if
    /// the list is empty), and the outward normal in G there.
    double findSignedDistance(const Eigen::Vector3d& p_G, const std::vector<std::string>& bones,
                              Eigen::Vector3d* n_G = nullptr) const;

private:
    /// Ranking of two candidate rest states (smaller is better): 0 if settled and released all
    /// the way (else 1), then max(penetration / contactGap_m, curvature x pathClearance_m), a
    /// fold counting as unbounded.
    std::pair<int, double> calcBadness(const GeneratedMuscle& muscle) const;
    /// `iterations` of smoothing and push-out along the distance gradient of the path grid
    /// (column a + nA b) from `start` (MusclePathPush::Gradient).
    Eigen::Matrix3Xd pushAlongGradient(const Eigen::Matrix3Xd& start, int nA, int nB,
                                       const std::vector<int>& guideIndex,
                                       const std::vector<std::string>& contactBones,
                                       int iterations) const;
    /// The path grid lowered onto the bones from outside (MusclePathPush::LoweredFromOutside),
    /// from the straight lines `lines` (same layout).
    Eigen::Matrix3Xd lowerOntoBones(const Eigen::Matrix3Xd& lines, int nA, int nB,
                                    const std::vector<int>& guideIndex,
                                    const std::vector<std::string>& contactBones) const;
    Eigen::Matrix3Xd prepareAttachment(const MuscleSegmentDefinition& def,
                                       const MuscleAttachmentCurve& curve,
                                       const Eigen::Vector3d& towards_G) const;

    std::vector<MuscleGeneratorBone> m_bones;
    MuscleGeneratorOptions m_options;
};

}  // namespace shellmuscle
