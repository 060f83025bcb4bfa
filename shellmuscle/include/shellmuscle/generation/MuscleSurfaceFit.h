#pragma once
/// @file
/// Step 3 of MuscleGenerator: the B-spline surface fitted to the initial path.

#include <shellmuscle/generation/MuscleBoneSet.h>
#include <shellmuscle/generation/MuscleGeneratorOptions.h>
#include <shellmuscle/generation/MuscleInitialPath.h>
#include <shellmuscle/generation/MuscleShape.h>
#include <shellmuscle/geometry/BSplineBasis.h>
#include <shellmuscle/geometry/BSplineSurface.h>
#include <shellmuscle/geometry/KnotVector.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// The least-squares surface through an initial path (MuscleInitialPath), u along (origin at
/// u = 0), v across, of MuscleGeneratorOptions::degree in both directions. The two attachment
/// rows of control points are fitted to the dense attachment curves (fitCurveWithinTolerance(),
/// knots across from calcKnotsAcross()), then the interior rows to the path grid with those edge
/// rows fixed, with a fairing term across (MuscleGeneratorOptions::fitFairing). v is then
/// ordered so that the normal a1 x a2 points away from the contact bones on average; where that
/// reverses v, the knots across are mirrored and isFlipped() is true.
class MuscleSurfaceFit {
public:
    /// Knots across for the attachment curves origin_G and insertion_G (G, m): those of the
    /// resolution (numControlAcross), refined where an edge cannot follow its curve
    /// (refineKnotsForCurves() with attachmentFitTolerance_m and up to maxControlAcross).
    static KnotVector calcKnotsAcross(const Eigen::Matrix3Xd& origin_G,
                                      const Eigen::Matrix3Xd& insertion_G,
                                      const MuscleResolution& resolution,
                                      const MuscleGeneratorOptions& options);
    /// Path samples across for those knots: at least numSamplesAcross and enough that every
    /// knot span holds three.
    static int calcNumSamplesAcross(const KnotVector& knotsV, int numSamplesAcross);

    /// Fits the path of muscle `muscleName` with numControlAlong control points along and the
    /// knots knotsV across; origin_G and insertion_G are the dense attachment curves (G, m) the
    /// edge rows follow, contactBones the bones of `bones` the normal points away from.
    /// @throws shellmuscle::Error naming the muscle where the origin and insertion coincide or
    ///         the fit is singular
    MuscleSurfaceFit(const MuscleBoneSet& bones, const MuscleGeneratorOptions& options,
                     const std::string& muscleName, const MuscleInitialPath& path,
                     const Eigen::Matrix3Xd& origin_G, const Eigen::Matrix3Xd& insertion_G,
                     const KnotVector& knotsV, int numControlAlong,
                     const std::vector<std::string>& contactBones);

    /// The fitted surface in G (m), oriented.
    const BSplineSurface& getSurface() const { return m_surface; }
    /// Whether v was reversed to orient the normal: the attachment curves run the other way.
    bool isFlipped() const { return m_flipped; }
    /// Parameters of the path samples along (the mean normalised arc length of the paths, nA
    /// values) and across (uniform, nB values), before any flip.
    const std::vector<double>& getParamsU() const { return m_paramsU; }
    const std::vector<double>& getParamsV() const { return m_paramsV; }
    /// Control points of the attachment rows u = 0 and u = 1 of getSurface().
    std::vector<int> getOriginControlPoints() const;
    std::vector<int> getInsertionControlPoints() const;

    /// Control points (layout of getSurface()) of the same fit of another grid grid_G (G, m;
    /// the path's layout): the same edge rows, the fairing and the orientation.
    /// @throws shellmuscle::Error naming the muscle if the fit is singular
    Eigen::Matrix3Xd calcControlPointsThrough(const Eigen::Matrix3Xd& grid_G) const;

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

private:
    // The fit with the edge rows fixed, on the bases of m_surface as it is.
    Eigen::Matrix3Xd fitWithEdges(const Eigen::Matrix3Xd& points) const;
    // Control points of m_surface's layout with v reversed.
    Eigen::Matrix3Xd mirrorAcross(const Eigen::Matrix3Xd& P) const;

    std::string m_where;
    double m_fairing = 0;
    int m_numAlong = 0, m_numAcross = 0;
    std::vector<double> m_paramsU, m_paramsV;
    Eigen::Matrix3Xd m_originRow, m_insertionRow;
    BSplineSurface m_surface;
    bool m_flipped = false;
};

}  // namespace shellmuscle
