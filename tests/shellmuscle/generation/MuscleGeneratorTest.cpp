#include <shellmuscle/Error.h>
#include <shellmuscle/contact/PlaneContactSurface.h>
#include <shellmuscle/contact/SphereContactSurface.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <gtest/gtest.h>
#include <support/SphereArc.h>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <utility>

using namespace shellmuscle;

namespace {

constexpr double kAttachmentTolerance_m = 1e-4;
constexpr double kPenetrationTolerance_m = 5e-4;

// An analytic sphere as a bone.
class SphereSurface : public ContactSurface {
public:
    SphereSurface(Eigen::Vector3d centre, double radius) : m_c(centre), m_r(radius) {}
    ContactQuery findSignedDistance(const Eigen::Vector3d& p) const override {
        ContactQuery q;
        const Eigen::Vector3d d = p - m_c;
        const double r = d.norm();
        q.n_B = r > 0 ? Eigen::Vector3d(d / r) : Eigen::Vector3d::UnitX();
        q.distance_m = r - m_r;
        q.p_BClosest = m_c + m_r * q.n_B;
        return q;
    }

private:
    Eigen::Vector3d m_c;
    double m_r;
};

constexpr double kRadius = 0.024;

// An arc of the sphere at longitude alpha around z, latitudes in [-beta, beta].
Eigen::Matrix3Xd makeArc(double alpha, double beta, int count) {
    return testsupport::makeSphereArc(kRadius, alpha, beta, count);
}

MuscleGenerator makeGenerator(MuscleGeneratorOptions options = {}) {
    MuscleGeneratorBone head{"head",
                             std::make_shared<SphereSurface>(Eigen::Vector3d::Zero(), kRadius),
                             Eigen::Isometry3d::Identity()};
    return MuscleGenerator({head}, options);
}

MuscleSegmentDefinition makeWrap() {
    MuscleSegmentDefinition def;
    def.name = "wrap";
    def.origin = {"head", makeArc(-1.75, 0.3, 5)};
    def.insertion = {"head", makeArc(1.75, 0.3, 5)};
    def.shape = MuscleShape::BroadToBroad;
    return def;
}

}  // namespace

TEST(MuscleGenerator, ResamplesPolylineByArcLength) {
    Eigen::Matrix3Xd line(3, 3);
    line << 0, 1, 3, 0, 0, 0, 0, 0, 0;
    const Eigen::Matrix3Xd r = MuscleGenerator::resamplePolyline(line, 4);
    ASSERT_EQ(r.cols(), 4);
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(r(0, k), k * 1.0, 1e-14);
    EXPECT_THROW(MuscleGenerator::resamplePolyline(Eigen::Matrix3Xd(3, 0), 3), Error);
    EXPECT_NEAR(MuscleGenerator::calcDistanceToPolyline(Eigen::Vector3d(2, 1, 0), line), 1.0,
                1e-14);
}

TEST(MuscleGenerator, RejectsBadInput) {
    const MuscleGenerator generator = makeGenerator();
    MuscleSegmentDefinition def = makeWrap();
    def.origin.bone = "nowhere";
    EXPECT_THROW(generator.generate(def), Error);
    def = makeWrap();
    def.insertion.p_B_m.resize(3, 0);
    EXPECT_THROW(generator.generate(def), Error);
    def = makeWrap();
    def.origin.p_B_m(0, 0) = std::nan("");
    EXPECT_THROW(generator.generate(def), Error);
}

TEST(MuscleGenerator, WrapsASphereWithoutPenetration) {
    const MuscleGenerator generator = makeGenerator();
    const MuscleSegmentDefinition def = makeWrap();
    const GeneratedMuscle m = generator.generate(def);
    const BSplineSurface& s = *m.restSurface;
    const SphereSurface sphere(Eigen::Vector3d::Zero(), kRadius);

    // the straight line between the attachment centres passes through the sphere
    const Eigen::Vector3d mid = 0.5 * (def.origin.p_B_m.col(2) + def.insertion.p_B_m.col(2));
    EXPECT_LT(sphere.findSignedDistance(mid).distance_m, -0.01);

    double minDistance = 1e300, minJacobian = 1e300, maxEdgeError = 0;
    const int n = 60;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const SurfaceDerivatives d = s.calcDerivatives(double(i) / n, double(j) / n);
            minDistance = std::min(minDistance, sphere.findSignedDistance(d.x).distance_m);
            // orientation: normal away from the sphere, so the Jacobian sign is meaningful
            minJacobian = std::min(minJacobian, d.xu.cross(d.xv).dot(d.x.normalized()));
        }
    for (int j = 0; j <= n; ++j) {
        maxEdgeError =
            std::max(maxEdgeError, MuscleGenerator::calcDistanceToPolyline(
                                       s.calcPoint(0.0, double(j) / n), m.originCurve_G));
        maxEdgeError =
            std::max(maxEdgeError, MuscleGenerator::calcDistanceToPolyline(
                                       s.calcPoint(1.0, double(j) / n), m.insertionCurve_G));
    }
    EXPECT_GT(minDistance, -kPenetrationTolerance_m);
    EXPECT_LT(minDistance, 2e-3) << "the sheet should rest on the sphere";
    EXPECT_GT(minJacobian, 0.0);
    EXPECT_LT(maxEdgeError, kAttachmentTolerance_m);
    // the attachment curves lie on the sphere
    for (int k = 0; k < m.originCurve_G.cols(); ++k)
        EXPECT_NEAR(m.originCurve_G.col(k).norm(), kRadius, 1e-9);
    // settled: shorter than the inflated sheet would be, longer than the chord
    const double chord = (def.origin.p_B_m.col(2) - def.insertion.p_B_m.col(2)).norm();
    const double fibre = m.restFibreLength_m[m.restFibreLength_m.size() / 2];
    EXPECT_GT(fibre, chord);
    EXPECT_GT(m.inflationIterations, 0);
    EXPECT_GT(m.releaseIterations, 0);
    // a stable sheet takes the full inflation pressure and releases all of it
    EXPECT_EQ(m.inflatedLoadFactor, 1.0);
    EXPECT_EQ(m.releasedLoadFactor, 0.0);
    std::printf(
        "wrap: fibre %.2f mm (chord %.2f, arc %.2f), min distance %.3f mm, edge error %.2e m,"
        " iterations %d + %d, %.3f s\n",
        1e3 * fibre, 1e3 * chord, 1e3 * kRadius * 2 * (M_PI - 1.75), 1e3 * minDistance,
        maxEdgeError, m.inflationIterations, m.releaseIterations, m.totalTime_s);
}

// Attachments on opposite sides of the sphere (y < 0 and y > 0, at the equator, across x):
// the straight lines between them pass either side of the centre (x < 0 and x > 0).
MuscleSegmentDefinition makeSplitAroundCentre() {
    MuscleSegmentDefinition def;
    def.name = "split";
    Eigen::Matrix3Xd origin(3, 5), insertion(3, 5);
    for (int k = 0; k < 5; ++k) {
        const double a = -0.4 + 0.2 * k;
        origin.col(k) = kRadius * Eigen::Vector3d(std::sin(a), -std::cos(a), 0);
        insertion.col(k) = kRadius * Eigen::Vector3d(std::sin(a), std::cos(a), 0);
    }
    def.origin = {"head", origin};
    def.insertion = {"head", insertion};
    def.shape = MuscleShape::BroadToBroad;
    return def;
}

TEST(MuscleGenerator, LowersAPathThatWouldSplitAroundABone) {
    MuscleGeneratorOptions options;
    options.runMechanics = false;
    const MuscleSegmentDefinition def = makeSplitAroundCentre();
    const SphereSurface sphere(Eigen::Vector3d::Zero(), kRadius);

    // pushed along the distance gradient the paths leave the sphere on both sides of the
    // centre: the fit through them folds
    options.pathPush = MusclePathPush::Gradient;
    const MuscleGenerator gradientGenerator = makeGenerator(options);
    const GeneratedMuscle split = gradientGenerator.generate(def);
    const MuscleGenerationMetrics splitMetrics = gradientGenerator.calcMetrics(split);
    ASSERT_TRUE(split.fittedSurface->getControlPoints().allFinite());
    EXPECT_LE(splitMetrics.minNeighbourNormalCosine, 0.0);

    // lowered from outside, the paths go round the sphere together (the band slides off the
    // top to one side as the strings tighten, twisted near the attachments): no fold, and the
    // path clears the sphere
    options.pathPush = MusclePathPush::LoweredFromOutside;
    const MuscleGenerator loweredGenerator = makeGenerator(options);
    const GeneratedMuscle lowered = loweredGenerator.generate(def);
    const MuscleGenerationMetrics q = loweredGenerator.calcMetrics(lowered);
    EXPECT_GT(q.minNeighbourNormalCosine, 0.0);
    double minPathDistance = 1e300;
    for (int b = 0; b < lowered.numPathAcross; ++b)
        for (int a = 1; a + 1 < lowered.numPathAlong; ++a)
            minPathDistance = std::min(
                minPathDistance,
                sphere.findSignedDistance(lowered.initialPath_G.col(a + lowered.numPathAlong * b))
                    .distance_m);
    EXPECT_GT(minPathDistance, 0.9 * options.pathClearance_m);
    EXPECT_EQ(lowered.pathPush, MusclePathPush::LoweredFromOutside);

    // the default tries the gradient first and keeps the lowered path here
    options.pathPush = MusclePathPush::GradientThenLowered;
    const MuscleGenerator autoGenerator = makeGenerator(options);
    const GeneratedMuscle chosen = autoGenerator.generate(def);
    EXPECT_EQ(chosen.pathPush, MusclePathPush::LoweredFromOutside);
    EXPECT_EQ((chosen.initialPath_G - lowered.initialPath_G).cwiseAbs().maxCoeff(), 0.0);
    std::printf(
        "split: gradient curvature %.0f 1/m, normal cosine %.3f; lowered %.0f 1/m, %.3f, "
        "path clearance %.3f mm\n",
        splitMetrics.maxCurvature_per_m, splitMetrics.minNeighbourNormalCosine,
        q.maxCurvature_per_m, q.minNeighbourNormalCosine, 1e3 * minPathDistance);
}

TEST(MuscleGenerator, IsDeterministic) {
    const MuscleGenerator generator = makeGenerator();
    const GeneratedMuscle a = generator.generate(makeWrap());
    const GeneratedMuscle b = generator.generate(makeWrap());
    EXPECT_EQ((a.restSurface->getControlPoints() - b.restSurface->getControlPoints())
                  .cwiseAbs()
                  .maxCoeff(),
              0.0);
}

TEST(MuscleGenerator, SpreadsASinglePointAttachment) {
    const MuscleGenerator generator = makeGenerator();
    MuscleSegmentDefinition def = makeWrap();
    def.insertion.p_B_m = makeArc(1.75, 0.0, 2).leftCols<1>();
    def.shape = MuscleShape::BroadToNarrow;
    const GeneratedMuscle m = generator.generate(def);
    const double width =
        (m.insertionCurve_G.leftCols<1>() - m.insertionCurve_G.rightCols<1>()).norm();
    EXPECT_NEAR(width, generator.getOptions().narrowWidth_m, 2e-4);
    for (int k = 0; k < m.insertionCurve_G.cols(); ++k)
        EXPECT_NEAR(m.insertionCurve_G.col(k).norm(), kRadius, 1e-9);
}

namespace {

// An infinite prism along z with a regular n-gon cross-section of circumradius r: a faceted
// bone whose facets sag r (1 - cos(pi / n)) below the circumscribed cylinder.
class PrismSurface : public ContactSurface {
public:
    PrismSurface(int numSides, double radius) : m_n(numSides), m_r(radius) {}
    ContactQuery findSignedDistance(const Eigen::Vector3d& p) const override {
        const Eigen::Vector2d q(p.x(), p.y());
        double inside = -1e300, outside = 1e300;
        Eigen::Vector2d inNormal = Eigen::Vector2d::UnitX(), outClosest = q;
        for (int i = 0; i < m_n; ++i) {
            const Eigen::Vector2d a = vertex(i), b = vertex(i + 1);
            const Eigen::Vector2d e = b - a;
            const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
            const double line = n.dot(q - a);
            if (line > inside) {
                inside = line;
                inNormal = n;
            }
            const double t = std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
            const Eigen::Vector2d c = a + t * e;
            if ((q - c).norm() < outside) {
                outside = (q - c).norm();
                outClosest = c;
            }
        }
        ContactQuery r;
        Eigen::Vector2d n2 = inNormal;
        if (inside > 0) {
            r.distance_m = outside;
            if (outside > 0)
                n2 = (q - outClosest) / outside;
        } else {
            r.distance_m = inside;
        }
        r.n_B = Eigen::Vector3d(n2.x(), n2.y(), 0);
        r.p_BClosest = p - r.distance_m * r.n_B;
        return r;
    }

private:
    Eigen::Vector2d vertex(int i) const {
        const double a = 2 * M_PI * i / m_n;
        return m_r * Eigen::Vector2d(std::cos(a), std::sin(a));
    }
    int m_n;
    double m_r;
};

// Largest distance (m) of a least-squares fit with these knots (uniform parameters) from the
// curve, sampled densely.
double calcFitError(const KnotVector& knots, const Eigen::Matrix3Xd& curve) {
    const BSplineBasis basis(knots);
    const int m = static_cast<int>(curve.cols()), n = basis.getNumBasis();
    Eigen::MatrixXd N(m, n);
    for (int r = 0; r < m; ++r) {
        const std::vector<double> values = basis.calcAll(double(r) / (m - 1), 0);
        for (int c = 0; c < n; ++c)
            N(r, c) = values[c];
    }
    const Eigen::MatrixXd P = N.colPivHouseholderQr().solve(Eigen::MatrixXd(curve.transpose()));
    double worst = 0;
    for (int k = 0; k <= 1000; ++k) {
        const std::vector<double> values = basis.calcAll(k / 1000.0, 0);
        Eigen::Vector3d x = Eigen::Vector3d::Zero();
        for (int c = 0; c < n; ++c)
            x += values[c] * P.row(c).transpose();
        worst = std::max(worst, MuscleGenerator::calcDistanceToPolyline(x, curve));
    }
    return worst;
}

}  // namespace

TEST(MuscleGenerator, SmoothsAFacetedCurveWithinTheBand) {
    // a curve around a 24-gon prism of radius 24 mm, rising in z, on the facets: its distance
    // from the axis zig-zags by the facet sag (0.2 mm)
    const int numSides = 24;
    const PrismSurface prism(numSides, kRadius);
    const double sag = kRadius * (1 - std::cos(M_PI / numSides));
    const int count = 121;
    Eigen::Matrix3Xd curve(3, count);
    for (int k = 0; k < count; ++k) {
        // where the ray at angle a meets the facets
        const double a = 0.1 + 1.5 * M_PI * k / (count - 1);
        const double facet = 2 * M_PI / numSides;
        const double mid = (std::floor(a / facet) + 0.5) * facet;
        const double r = kRadius * std::cos(M_PI / numSides) / std::cos(a - mid);
        curve.col(k) = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.01 * a);
    }
    auto radialSpread = [](const Eigen::Matrix3Xd& c) {
        double lo = 1e300, hi = -1e300;
        for (int k = 0; k < c.cols(); ++k) {
            const double r = c.col(k).head<2>().norm();
            lo = std::min(lo, r);
            hi = std::max(hi, r);
        }
        return hi - lo;
    };
    EXPECT_NEAR(radialSpread(curve), sag, 0.1 * sag);
    const double band = 0.25 * sag;
    const Eigen::Isometry3d X_GB = Eigen::Isometry3d::Identity();
    const Eigen::Matrix3Xd smooth =
        MuscleGenerator::smoothWithinBand(curve, prism, X_GB, band, 300);
    ASSERT_EQ(smooth.cols(), count);
    for (int k = 0; k < count; ++k) {
        // on the bone to the band, moved along the (horizontal) normals only
        EXPECT_LE(std::abs(prism.findSignedDistance(smooth.col(k)).distance_m), band + 1e-12);
        EXPECT_NEAR(smooth(2, k), curve(2, k), 1e-15);
    }
    // the zig-zag is flattened by at least one band width (a smooth curve inside the band
    // would need sag <= 2 band; here sag = 4 band, so sag - 2 band is the limit)
    EXPECT_LT(radialSpread(smooth), sag - band);
    EXPECT_GT(radialSpread(smooth), sag - 2 * band - 1e-9);
    // with the band closed the curve stays on the facets
    const Eigen::Matrix3Xd none = MuscleGenerator::smoothWithinBand(curve, prism, X_GB, 0.0, 50);
    for (int k = 0; k < count; ++k)
        EXPECT_LT(std::abs(prism.findSignedDistance(none.col(k)).distance_m), 1e-12);
    EXPECT_THROW(MuscleGenerator::smoothWithinBand(curve, prism, X_GB, -1e-4, 10), Error);
    Eigen::Matrix3Xd bad = curve;
    bad(0, 3) = std::nan("");
    EXPECT_THROW(MuscleGenerator::smoothWithinBand(bad, prism, X_GB, band, 10), Error);
}

TEST(MuscleGenerator, RefinesKnotsOnlyWhereAnEdgeCannotFollow) {
    // a 50 mm straight curve with a 0.5 mm bump of 3 mm width at 70 % of its length, and an arc
    const int count = 201;
    Eigen::Matrix3Xd bump(3, count), arc(3, count);
    for (int k = 0; k < count; ++k) {
        const double s = double(k) / (count - 1);
        bump.col(k) = Eigen::Vector3d(0.05 * s, 5e-4 * std::exp(-std::pow((s - 0.7) / 0.05, 2)), 0);
        arc.col(k) = kRadius * Eigen::Vector3d(std::cos(s), std::sin(s), 0);
    }
    const KnotVector initial = KnotVector::openUniform(2, 4);
    const double tolerance = 2e-5;
    EXPECT_GT(calcFitError(initial, bump), 5 * tolerance);
    const KnotVector refined =
        MuscleGenerator::refineKnotsForCurves({arc, bump}, initial, tolerance, 30);
    EXPECT_GT(refined.getNumBasis(), initial.getNumBasis());
    // (the refinement checks 16 points per span; this check samples 1000 along the curve)
    EXPECT_LE(calcFitError(refined, bump), 1.05 * tolerance);
    // every added knot lies in the spans around the bump
    for (double k : refined.getKnots())
        if (std::find(initial.getKnots().begin(), initial.getKnots().end(), k) ==
            initial.getKnots().end()) {
            EXPECT_GT(k, 0.5);
            EXPECT_LT(k, 0.9);
        }
    // a curve the initial basis already follows gets no knot
    EXPECT_LE(calcFitError(initial, arc), tolerance);
    EXPECT_EQ(MuscleGenerator::refineKnotsForCurves({arc}, initial, tolerance, 30).getKnots(),
              initial.getKnots());
    // the cap on the number of basis functions holds
    EXPECT_EQ(MuscleGenerator::refineKnotsForCurves({bump}, initial, 1e-9, 8).getNumBasis(), 8);
    EXPECT_THROW(MuscleGenerator::refineKnotsForCurves({bump}, initial, 0.0, 8), Error);
}

TEST(MuscleGenerator, AttachmentCurvesStayOnTheBone) {
    MuscleGeneratorOptions fitOnly;
    fitOnly.runMechanics = false;
    const MuscleGenerator fast = makeGenerator(fitOnly);
    const GeneratedMuscle m = fast.generate(makeWrap());
    const MuscleGenerationMetrics q = fast.calcMetrics(m);
    EXPECT_LE(q.maxAttachmentCurveDistance_m, fitOnly.attachmentBand_m + 1e-12);
    EXPECT_LT(q.maxAttachmentError_m, kAttachmentTolerance_m);
}

// The release with the pressure frozen into a dead load (conservative, modified indefinite
// tangent) and the release of the follower pressure itself both settle the wrap onto the sphere
// and end at nearly the same rest state: only the path to the unloaded equilibrium differs.
TEST(MuscleGenerator, ConservativeReleaseSettlesLikeTheFollowerRelease) {
    MuscleGeneratorOptions follower;
    follower.conservativeRelease = false;
    const GeneratedMuscle a = makeGenerator().generate(makeWrap());
    const GeneratedMuscle b = makeGenerator(follower).generate(makeWrap());
    ASSERT_TRUE(a.mechanicsConverged) << a.mechanicsMessage;
    ASSERT_TRUE(b.mechanicsConverged) << b.mechanicsMessage;
    EXPECT_EQ(a.releasedLoadFactor, 0.0);
    EXPECT_EQ(b.releasedLoadFactor, 0.0);
    const SphereSurface sphere(Eigen::Vector3d::Zero(), kRadius);
    double maxDifference = 0, minDistance = 1e300;
    for (int i = 0; i <= 40; ++i)
        for (int j = 0; j <= 40; ++j) {
            const Eigen::Vector3d x = a.restSurface->calcPoint(i / 40.0, j / 40.0);
            maxDifference =
                std::max(maxDifference, (x - b.restSurface->calcPoint(i / 40.0, j / 40.0)).norm());
            minDistance = std::min(minDistance, sphere.findSignedDistance(x).distance_m);
        }
    EXPECT_GT(minDistance, -kPenetrationTolerance_m);
    EXPECT_LT(maxDifference, 0.05e-3);
    std::printf("conservative vs follower release: max difference %.4f mm, iterations %d / %d\n",
                1e3 * maxDifference, a.releaseIterations, b.releaseIterations);
}

// The second try with a thicker sheet: below the bound the thin sheet's rest state is kept as
// it is; above it (the bound set below the wrap's curvature 1/R, about 42 1/m) both sheets are
// generated and the kept one is, to the last bit, the better of the two generated on their own
// (settled and released first, then max(penetration / gap, curvature x clearance)).
TEST(MuscleGenerator, RetriesWithTheThickerSheetAndKeepsTheBetter) {
    MuscleGeneratorOptions thinOnly, thickOnly;
    thinOnly.retryCurvature_per_m = 0;
    thickOnly.retryCurvature_per_m = 0;
    thickOnly.sheetThickness_m = thinOnly.retrySheetThickness_m;
    thickOnly.contactSidePoints = thinOnly.retryContactSidePoints;
    const GeneratedMuscle thin = makeGenerator(thinOnly).generate(makeWrap());
    const GeneratedMuscle thick = makeGenerator(thickOnly).generate(makeWrap());
    EXPECT_EQ(thin.generationSheetThickness_m, thinOnly.sheetThickness_m);
    EXPECT_EQ(thick.generationSheetThickness_m, thickOnly.sheetThickness_m);
    const auto difference = [](const GeneratedMuscle& a, const GeneratedMuscle& b) {
        return (a.restSurface->getControlPoints() - b.restSurface->getControlPoints())
            .cwiseAbs()
            .maxCoeff();
    };
    ASSERT_GT(difference(thin, thick), 1e-9) << "the two sheets should settle differently";

    MuscleGeneratorOptions high, low;
    high.retryCurvature_per_m = 1e6;
    low.retryCurvature_per_m = 1.0;
    const MuscleGenerator lowGenerator = makeGenerator(low);
    const GeneratedMuscle kept = makeGenerator(high).generate(makeWrap());
    EXPECT_EQ(difference(kept, thin), 0.0);

    const auto rank = [&](const GeneratedMuscle& m) {
        const MuscleGenerationMetrics q = lowGenerator.calcMetrics(m);
        const double shape =
            q.minNeighbourNormalCosine > 0 ? q.maxCurvature_per_m * low.pathClearance_m : 1e300;
        return std::make_pair(m.mechanicsConverged && m.releasedLoadFactor == 0 ? 0 : 1,
                              std::max(q.maxPenetration_m / low.contactGap_m, shape));
    };
    const bool thickBetter = rank(thick) < rank(thin);
    const GeneratedMuscle retried = lowGenerator.generate(makeWrap());
    EXPECT_EQ(difference(retried, thickBetter ? thick : thin), 0.0);
    EXPECT_EQ(retried.generationSheetThickness_m,
              thickBetter ? thick.generationSheetThickness_m : thin.generationSheetThickness_m);

    // the penetration bound alone triggers the second try too (the attachment rows lie on the
    // sphere, so a bound far below the thin sheet's penetration is exceeded)
    const double thinPenetration = lowGenerator.calcMetrics(thin).maxPenetration_m;
    ASSERT_GT(thinPenetration, 0.0);
    MuscleGeneratorOptions deep = high;
    deep.retryPenetration_m = 0.5 * thinPenetration;
    const GeneratedMuscle retriedForDepth = makeGenerator(deep).generate(makeWrap());
    EXPECT_EQ(difference(retriedForDepth, thickBetter ? thick : thin), 0.0);

    MuscleGeneratorOptions bad;
    bad.retrySheetThickness_m = 0;
    EXPECT_THROW(makeGenerator(bad), Error);
    bad = MuscleGeneratorOptions();
    bad.retryCurvature_per_m = -1;
    EXPECT_THROW(makeGenerator(bad), Error);
    std::printf(
        "retry: thin curvature %.0f 1/m, penetration %.2e m; thick %.0f 1/m; kept the %s sheet\n",
        lowGenerator.calcMetrics(thin).maxCurvature_per_m, thinPenetration,
        lowGenerator.calcMetrics(thick).maxCurvature_per_m, thickBetter ? "thick" : "thin");
}

// A sheet too thick for the bend of its fitted path (half the thickness above the bend radius
// over an obstacle) is no valid shell there: without validStart no solve can start; with it the
// generation starts from a stress-free state pulled towards the flat straight lines.
TEST(MuscleGenerator, StartsFromAValidStateWhenTheFitIsNoShell) {
    const double bump = 8e-3;
    MuscleGeneratorBone plate{"plate", std::make_shared<PlaneContactSurface>(),
                              Eigen::Isometry3d::Identity()};
    MuscleGeneratorBone knob{"knob", std::make_shared<SphereContactSurface>(bump),
                             Eigen::Isometry3d::Identity()};
    MuscleSegmentDefinition def;
    def.name = "over the knob";
    Eigen::Matrix3Xd origin(3, 2), insertion(3, 2);
    origin << -0.03, -0.03, -0.01, 0.01, 0, 0;
    insertion << 0.03, 0.03, -0.01, 0.01, 0, 0;
    def.origin = {"plate", origin};
    def.insertion = {"plate", insertion};
    def.shape = MuscleShape::NarrowToNarrow;
    MuscleGeneratorOptions options;
    options.sheetThickness_m = 2.5 * bump;
    options.tautness = 0.1;  // a stress-free state close to the fit: no valid shell either
    options.validStart = false;
    const GeneratedMuscle stuck = MuscleGenerator({plate, knob}, options).generate(def);
    EXPECT_FALSE(stuck.mechanicsConverged);
    EXPECT_EQ(stuck.inflationIterations, 0) << "the fitted surface should be no valid shell";
    options.validStart = true;
    const GeneratedMuscle started = MuscleGenerator({plate, knob}, options).generate(def);
    EXPECT_GT(started.generationTautness, options.tautness);
    EXPECT_GT(started.inflationIterations, 0);
    std::printf("valid start: tautness %.2f, converged %d, iterations %d + %d (%s)\n",
                started.generationTautness, started.mechanicsConverged ? 1 : 0,
                started.inflationIterations, started.releaseIterations,
                started.mechanicsMessage.c_str());
}

namespace {
// Largest distance of the edge with control points `row` (basis `basis`) from `curve`, and its
// bending integral int |x''|^2 dv, both sampled at 2000 points.
std::pair<double, double> measureEdge(const BSplineBasis& basis, const Eigen::Matrix3Xd& row,
                                      const Eigen::Matrix3Xd& curve) {
    double worst = 0, bending = 0;
    const int count = 2000;
    for (int k = 0; k <= count; ++k) {
        const double v = double(k) / count;
        const std::vector<double> n0 = basis.calcAll(v, 0), n2 = basis.calcAll(v, 2);
        Eigen::Vector3d x = Eigen::Vector3d::Zero(), xvv = Eigen::Vector3d::Zero();
        for (int j = 0; j < basis.getNumBasis(); ++j) {
            x += n0[j] * row.col(j);
            xvv += n2[j] * row.col(j);
        }
        worst = std::max(worst, MuscleGenerator::calcDistanceToPolyline(x, curve));
        bending += xvv.squaredNorm() / count;
    }
    return {worst, bending};
}
}  // namespace

TEST(MuscleGenerator, FitsTheSmoothestEdgeWithinTolerance) {
    // a 10 mm straight curve with 0.05 mm ripples of 1 mm wavelength (the facet bumps of a
    // short insertion) and a basis refined for another, longer curve: the plain fit follows the
    // ripples
    const int count = 121;
    Eigen::Matrix3Xd curve(3, count);
    for (int k = 0; k < count; ++k) {
        const double s = double(k) / (count - 1);
        curve.col(k) = Eigen::Vector3d(0.01 * s, 5e-5 * std::sin(2 * M_PI * 10 * s), 0);
    }
    const BSplineBasis basis(KnotVector::openUniform(2, 14));
    const Eigen::Matrix3Xd plain = MuscleGenerator::fitCurveWithinTolerance(basis, curve, 1e-6);
    const auto [plainError, plainBending] = measureEdge(basis, plain, curve);
    EXPECT_GT(plainError, 1e-6);  // the plain fit, returned as the tolerance is out of reach
    const double tolerance = 9e-5;
    const Eigen::Matrix3Xd faired =
        MuscleGenerator::fitCurveWithinTolerance(basis, curve, tolerance);
    const auto [fairedError, fairedBending] = measureEdge(basis, faired, curve);
    // within the tolerance (checked at 16 points per span; here at 2000 along the edge) ...
    EXPECT_LE(fairedError, 1.05 * tolerance);
    EXPECT_GT(fairedError, plainError);
    // ... and far smoother: the ripples of amplitude 0.05 mm are mostly gone
    EXPECT_LT(fairedBending, 0.1 * plainBending);
    // a straight curve stays straight (the fairing has nothing to remove)
    Eigen::Matrix3Xd line(3, count);
    for (int k = 0; k < count; ++k)
        line.col(k) = Eigen::Vector3d(0.01 * k / (count - 1.0), 0, 0);
    const Eigen::Matrix3Xd lineRow = MuscleGenerator::fitCurveWithinTolerance(basis, line, 1e-5);
    EXPECT_LT(measureEdge(basis, lineRow, line).first, 1e-9);
    EXPECT_THROW(MuscleGenerator::fitCurveWithinTolerance(basis, curve, 0.0), Error);
    EXPECT_THROW(MuscleGenerator::fitCurveWithinTolerance(basis, curve.leftCols(1), 1e-4), Error);
}

TEST(MuscleGenerator, GuidedLinesPassThroughTheGuide) {
    const int nB = 3, nA = 11;
    Eigen::Matrix3Xd origin(3, nB), insertion(3, nB), guide(3, nB);
    for (int b = 0; b < nB; ++b) {
        origin.col(b) = Eigen::Vector3d(0, 0.01 * b, 0);
        insertion.col(b) = Eigen::Vector3d(0.1, 0.01 * b, 0);
        guide.col(b) = Eigen::Vector3d(0.03 + 0.02 * b, 0.01 * b, -0.02);  // below the lines
    }
    // no guide: straight lines
    const Eigen::Matrix3Xd straight =
        MuscleGenerator::makeGuidedLines(origin, Eigen::Matrix3Xd(3, 0), insertion, nA);
    EXPECT_NEAR((straight.col(5 + nA) - Eigen::Vector3d(0.05, 0.01, 0)).norm(), 0, 1e-15);
    std::vector<int> index;
    const Eigen::Matrix3Xd grid =
        MuscleGenerator::makeGuidedLines(origin, guide, insertion, nA, &index);
    ASSERT_EQ(index.size(), size_t(nB));
    for (int b = 0; b < nB; ++b) {
        // the guide at the sample nearest its projection onto the straight line (t = 0.3, 0.5,
        // 0.7)
        EXPECT_EQ(index[b], 3 + 2 * b);
        EXPECT_NEAR((grid.col(index[b] + nA * b) - guide.col(b)).norm(), 0, 1e-15);
        EXPECT_NEAR((grid.col(nA * b) - origin.col(b)).norm(), 0, 1e-15);
        EXPECT_NEAR((grid.col(nA - 1 + nA * b) - insertion.col(b)).norm(), 0, 1e-15);
        // both legs straight and uniform
        for (int a = 1; a + 1 < nA; ++a)
            if (a != index[b])
                EXPECT_NEAR(
                    (grid.col(a - 1 + nA * b) + grid.col(a + 1 + nA * b) - 2 * grid.col(a + nA * b))
                        .norm(),
                    0, 1e-15);
    }
    // a guide beyond the insertion is clamped to the last interior sample
    Eigen::Matrix3Xd far = guide;
    far.row(0).setConstant(0.5);
    MuscleGenerator::makeGuidedLines(origin, far, insertion, nA, &index);
    EXPECT_EQ(index[0], nA - 2);
    EXPECT_THROW(MuscleGenerator::makeGuidedLines(origin, guide.leftCols(2), insertion, nA), Error);
    EXPECT_THROW(MuscleGenerator::makeGuidedLines(origin, guide, insertion, 2), Error);
}
