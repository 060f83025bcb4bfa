#pragma once
/// @file
/// Automatic generation of a surface muscle from its origin and insertion curves on the bones:
/// resampled attachment curves, a bone-avoiding initial path, a least-squares B-spline surface,
/// inflation off the bones by a follower pressure with contact on, and settling onto the bones by
/// contact once the pressure is removed. The settled surface is the muscle's rest state.

#include <shellmuscle/contact/ContactSurface.h>
#include <shellmuscle/fields/LaplaceFibreField.h>
#include <shellmuscle/generation/GeneratedMuscle.h>
#include <shellmuscle/generation/MuscleBoneSet.h>
#include <shellmuscle/generation/MuscleGenerationMetrics.h>
#include <shellmuscle/generation/MuscleGeneratorOptions.h>
#include <shellmuscle/generation/MuscleSegmentDefinition.h>
#include <shellmuscle/generation/MuscleShape.h>
#include <shellmuscle/geometry/BSplineBasis.h>
#include <shellmuscle/geometry/BSplineSurface.h>
#include <shellmuscle/geometry/KnotVector.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

/// Generates surface muscles against a fixed set of bones (a rest posture).
///
/// Steps (all deterministic: no randomness, no threads, fixed iteration counts), each a class:
///  1. MuscleAttachmentCurves: attachment curves are mapped to G, projected onto their bone's
///     surface, a single point is spread to a segment, a C1 curve (centripetal Catmull-Rom) is
///     laid through the points, resampled densely, projected and smoothed on the bone; the
///     insertion is reversed if that untwists the sheet;
///  2. MuscleInitialPath: each pair of matching points (the curves resampled by arc length to
///     numSamplesAcross points, more where the knots across were refined) is joined by a straight
///     line of numSamplesAlong points, then interior points are alternately smoothed (Laplacian
///     along and across) and pushed out of every contact bone along the distance gradient to
///     pathClearance_m;
///  3. MuscleSurfaceFit: the two attachment rows of control points are fitted to the dense
///     attachment curves by least squares, then the interior rows (degree, control counts of the
///     category) to the path grid with those edge rows fixed; v is ordered so that the normal
///     points away from the bones;
///  4. MuscleInflation: with the attachment rows fixed and contact (ShellContactTerm: a smooth
///     penalty on the quadrature points against every contact bone, stiffened in stages) on, a
///     follower pressure pushes the sheet (MuscleGenerationSheet) off the bones; if the full
///     pressure makes the sheet unstable, it is inflated as far as a converging solve goes
///     (halving the target, inflatedLoadFactor);
///  5. MuscleRelease: the pressure is removed in load steps and the sheet settles onto the bones
///     by contact (MuscleSettling where the inflation stopped short);
///  6. the settled control points are the rest state; the Laplace fibre field and the rest fibre
///     lengths are computed on it;
///  7. MuscleRetryPolicy: a stepped release that stalls removes the rest of the pressure at once
///     in one long solve (releaseStalledAt); a rest state curled tighter than
///     retryCurvature_per_m or deeper in a bone than retryPenetration_m is generated again with
///     the thicker sheet and the better of the two kept (generationSheetThickness_m); a folded
///     gradient path is generated lowered from outside too (MusclePathPush).
class MuscleGenerator {
public:
    /// @throws shellmuscle::Error on a bone name used twice or bad options
    explicit MuscleGenerator(std::vector<MuscleGeneratorBone> bones,
                             const MuscleGeneratorOptions& options = {});

    const std::vector<MuscleGeneratorBone>& getBones() const { return m_bones.getBones(); }
    const MuscleBoneSet& getBoneSet() const { return m_bones; }
    const MuscleGeneratorOptions& getOptions() const { return m_options; }
    /// @throws shellmuscle::Error if absent
    const MuscleGeneratorBone& getBone(const std::string& name) const {
        return m_bones.getBone(name);
    }

    /// Generates one segment with the resolution of its shape category.
    /// @throws shellmuscle::Error naming the muscle on an unknown bone, an empty curve or a
    ///         degenerate fit (a failed mechanical solve is reported in the result instead)
    GeneratedMuscle generate(const MuscleSegmentDefinition& definition) const;
    /// As generate() with an explicit resolution.
    GeneratedMuscle generate(const MuscleSegmentDefinition& definition,
                             const MuscleResolution& resolution) const;

    /// Measures a generated muscle on an n x n grid of parameter samples (n = 8 per element in
    /// the longer direction, at least 40), against every bone with a surface
    /// (MuscleGenerationMetrics::calc()).
    MuscleGenerationMetrics calcMetrics(const GeneratedMuscle& muscle) const;
    /// Smallest signed distance (m) to bone `bone` of the rest-surface samples that lie within
    /// `radius_m` of centre_G (1e300 if none does), e.g. contact with the humeral head.
    double calcMinDistanceNear(const GeneratedMuscle& muscle, const std::string& bone,
                               const Eigen::Vector3d& centre_G, double radius_m) const;

    /// The smallest signed distance (m) of p_G to the named bones (all bones with a surface if
    /// the list is empty), and the outward normal in G there (MuscleBoneSet).
    double findSignedDistance(const Eigen::Vector3d& p_G, const std::vector<std::string>& bones,
                              Eigen::Vector3d* n_G = nullptr) const {
        return m_bones.findSignedDistance(p_G, bones, n_G);
    }

    // The steps' helpers under the names callers have used; each forwards to the one it names.

    /// MuscleInitialPath::makeGuidedLines().
    static Eigen::Matrix3Xd makeGuidedLines(const Eigen::Matrix3Xd& origin,
                                            const Eigen::Matrix3Xd& guide,
                                            const Eigen::Matrix3Xd& insertion, int nA,
                                            std::vector<int>* guideIndex = nullptr);
    /// Polyline::resample().
    static Eigen::Matrix3Xd resamplePolyline(const Eigen::Matrix3Xd& polyline, int count);
    /// MuscleAttachmentCurves::smoothWithinBand().
    static Eigen::Matrix3Xd smoothWithinBand(const Eigen::Matrix3Xd& curve_G,
                                             const ContactSurface& surface,
                                             const Eigen::Isometry3d& X_GB, double band_m,
                                             int iterations);
    /// MuscleSurfaceFit::refineKnotsForCurves().
    static KnotVector refineKnotsForCurves(const std::vector<Eigen::Matrix3Xd>& curves,
                                           const KnotVector& initial, double tolerance_m,
                                           int maxNumBasis);
    /// MuscleSurfaceFit::fitCurveWithinTolerance().
    static Eigen::Matrix3Xd fitCurveWithinTolerance(const BSplineBasis& basis,
                                                    const Eigen::Matrix3Xd& curve,
                                                    double tolerance_m);
    /// Polyline::calcDistance().
    static double calcDistanceToPolyline(const Eigen::Vector3d& p, const Eigen::Matrix3Xd& line);

private:
    /// Steps 1-6 once, with the options as they are (the retry policy's one try).
    GeneratedMuscle generateOnce(const MuscleSegmentDefinition& definition,
                                 const MuscleResolution& resolution) const;

    MuscleBoneSet m_bones;
    MuscleGeneratorOptions m_options;
};

}  // namespace shellmuscle
