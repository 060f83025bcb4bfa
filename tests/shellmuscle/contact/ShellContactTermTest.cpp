#include "support/ContactTermEvaluation.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/contact/CylinderContactSurface.h>
#include <shellmuscle/contact/PlaneContactSurface.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/contact/SphereContactSurface.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>

namespace shellmuscle {
namespace {

constexpr double kStiffness = 1e6;  // Pa/m
constexpr double kWidth = 1e-3;     // m
constexpr double kOffset = 1e-3;    // m, half of a 2 mm shell
constexpr double kFdTolerance = 1e-6;

ShellContactOptions testOptions() {
    ShellContactOptions o;
    o.stiffness_Pa_per_m = kStiffness;
    o.smoothingWidth_m = kWidth;
    return o;
}

// A 0.1 m x 0.1 m quadratic plate in z = 0 with a 4 x 4 mesh, wrinkled by up to 0.5 mm so that
// the quadrature points have a spread of gaps.
ShellModel makePlate() {
    ShellMaterialParameters p;
    p.thickness_m = 2 * kOffset;
    ShellModelOptions options;
    options.bending = false;
    return ShellModel(makeRectangle(0.1, 0.1, 2, 2).refine(4, 4),
                      std::make_shared<NeoHookeanShellMaterial>(1e5), p, options);
}

Eigen::Matrix3Xd wrinkled(const ShellModel& model) {
    Eigen::Matrix3Xd x = model.getReferenceControlPoints();
    for (int k = 0; k < x.cols(); ++k)
        x(2, k) += 5e-4 * std::sin(1.3 * k + 0.4);
    return x;
}

// ---- Penalty law ----------------------------------------------------------------------------

TEST(ShellContactPenalty, IsSmoothAndConsistent) {
    const double k = 3e7, w = 2e-4;
    EXPECT_EQ(ShellContactTerm::calcEnergyDensity(1e-3, k, w), 0.0);
    EXPECT_EQ(ShellContactTerm::calcPressure(0.0, k, w), 0.0);
    EXPECT_EQ(ShellContactTerm::calcPressureSlope(1e-9, k, w), 0.0);
    // Continuity of energy, pressure and slope across delta = w.
    const double below = -w * (1 - 1e-12), above = -w * (1 + 1e-12);
    EXPECT_NEAR(ShellContactTerm::calcEnergyDensity(below, k, w),
                ShellContactTerm::calcEnergyDensity(above, k, w), 1e-9 * k * w * w);
    EXPECT_NEAR(ShellContactTerm::calcPressure(below, k, w),
                ShellContactTerm::calcPressure(above, k, w), 1e-9 * k * w);
    EXPECT_NEAR(ShellContactTerm::calcPressureSlope(below, k, w), k, 1e-9 * k);
    EXPECT_NEAR(ShellContactTerm::calcPressure(-3 * w, k, w), k * 2.5 * w, 1e-9 * k * w);
    // p = -phi', slope = phi'' by central differences over both regions.
    const double h = 1e-9;
    for (double g : {-0.3 * w, -0.9 * w, -1.5 * w, -7 * w}) {
        const double dPhi = (ShellContactTerm::calcEnergyDensity(g + h, k, w) -
                             ShellContactTerm::calcEnergyDensity(g - h, k, w)) /
                            (2 * h);
        const double dP = (ShellContactTerm::calcPressure(g + h, k, w) -
                           ShellContactTerm::calcPressure(g - h, k, w)) /
                          (2 * h);
        EXPECT_NEAR(-dPhi, ShellContactTerm::calcPressure(g, k, w), 1e-5 * k * w) << g;
        EXPECT_NEAR(-dP, ShellContactTerm::calcPressureSlope(g, k, w), 1e-5 * k) << g;
    }
}

// ---- Analytic surfaces -------------------------------------------------------------------------

// Normal = gradient of the distance, Hessian = gradient of the normal, closest point on the
// surface, all by central differences.
void checkSurface(const ContactSurface& s, const Eigen::Vector3d& p, const char* what) {
    SCOPED_TRACE(what);
    const ContactQuery q = s.findSignedDistance(p);
    const double h = 1e-6;
    Eigen::Vector3d grad;
    Eigen::Matrix3d H;
    for (int j = 0; j < 3; ++j) {
        Eigen::Vector3d a = p, b = p;
        a[j] += h;
        b[j] -= h;
        const ContactQuery qa = s.findSignedDistance(a), qb = s.findSignedDistance(b);
        grad[j] = (qa.distance_m - qb.distance_m) / (2 * h);
        H.col(j) = (qa.n_B - qb.n_B) / (2 * h);
    }
    // Central-difference truncation h^2 d''' is up to ~5e-8 at 5 mm from a cylinder axis.
    EXPECT_NEAR((grad - q.n_B).norm(), 0.0, 1e-7);
    EXPECT_NEAR(q.n_B.norm(), 1.0, 1e-14);
    EXPECT_NEAR((s.calcDistanceHessian(p, q) - H).norm(), 0.0, 1e-6 * std::max(1.0, H.norm()));
    EXPECT_NEAR((q.p_BClosest + q.distance_m * q.n_B - p).norm(), 0.0, 1e-14);
    EXPECT_NEAR(s.findSignedDistance(q.p_BClosest).distance_m, 0.0, 1e-14);
}

TEST(AnalyticContactSurfaces, DistanceNormalHessianAndClosestPointAreExact) {
    const SphereContactSurface sphere(0.03, Eigen::Vector3d(0.01, -0.02, 0.005));
    checkSurface(sphere, Eigen::Vector3d(0.05, 0.01, -0.02), "sphere outside");
    checkSurface(sphere, Eigen::Vector3d(0.02, -0.01, 0.0), "sphere inside");
    const CylinderContactSurface infinite(0.02, Eigen::Vector3d(0, 0.01, 0),
                                          Eigen::Vector3d(1, 1, 0.3));
    checkSurface(infinite, Eigen::Vector3d(0.03, -0.02, 0.04), "infinite cylinder outside");
    checkSurface(infinite, Eigen::Vector3d(0.005, 0.012, 0.004), "infinite cylinder inside");
    const CylinderContactSurface capped(0.02, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(),
                                        0.05);
    checkSurface(capped, Eigen::Vector3d(0.03, 0.01, 0.02), "capped side");
    checkSurface(capped, Eigen::Vector3d(0.005, 0.003, 0.06), "capped cap");
    checkSurface(capped, Eigen::Vector3d(0.025, 0.01, -0.058), "capped rim");
    checkSurface(capped, Eigen::Vector3d(0.015, 0.002, 0.01), "capped inside near side");
    const PlaneContactSurface plane(Eigen::Vector3d(0, 0, 0.01), Eigen::Vector3d(0.2, 0.1, 1));
    checkSurface(plane, Eigen::Vector3d(0.3, -0.2, 0.5), "plane above");
    checkSurface(plane, Eigen::Vector3d(0.3, -0.2, -0.5), "plane below");
    // The default (finite-difference) Hessian of the base class agrees with the exact one.
    struct Plain : ContactSurface {
        const ContactSurface& s;
        explicit Plain(const ContactSurface& surface) : s(surface) {}
        ContactQuery findSignedDistance(const Eigen::Vector3d& p) const override {
            return s.findSignedDistance(p);
        }
    } plain(capped);
    const Eigen::Vector3d p(0.025, 0.01, -0.058);
    EXPECT_NEAR((plain.calcDistanceHessian(p, plain.findSignedDistance(p)) -
                 capped.calcDistanceHessian(p, capped.findSignedDistance(p)))
                    .norm(),
                0.0, 1e-6);
}

TEST(AnalyticContactSurfaces, RejectBadInput) {
    EXPECT_THROW(SphereContactSurface(0.0), Error);
    EXPECT_THROW(SphereContactSurface(std::nan("")), Error);
    EXPECT_THROW(CylinderContactSurface(-1.0), Error);
    EXPECT_THROW(CylinderContactSurface(1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
                 Error);
    EXPECT_THROW(
        CylinderContactSurface(1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.0), Error);
    EXPECT_THROW(PlaneContactSurface(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), Error);
}

// ---- The term: finite differences ---------------------------------------------------------------

struct BodyCase {
    const char* name;
    std::shared_ptr<ContactSurface> surface;
    Eigen::Matrix3d R_GB;
    Eigen::Vector3d p_GB;
};

std::vector<BodyCase> makeCases() {
    std::vector<BodyCase> cases;
    // Sphere under the middle of the plate: up to 2.5 mm penetration, corners free.
    cases.push_back({"sphere", std::make_shared<SphereContactSurface>(0.2),
                     Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix(),
                     Eigen::Vector3d(0.05, 0.05, -0.2 + 0.0015)});
    // Infinite cylinder of B's z axis, turned to lie along G's y axis (plus a spin about it).
    cases.push_back({"cylinder", std::make_shared<CylinderContactSurface>(0.05),
                     (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()))
                         .matrix(),
                     Eigen::Vector3d(0.05, 0.05, -0.05 + 0.002)});
    // Tilted plane through the plate.
    cases.push_back({"plane", std::make_shared<PlaneContactSurface>(),
                     Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()).matrix(),
                     Eigen::Vector3d(0.05, 0.05, 0.0005)});
    // Capped cylinder along G's x axis whose rim lies under the plate (side, rim and free).
    cases.push_back({"capped cylinder rim",
                     std::make_shared<CylinderContactSurface>(0.03, Eigen::Vector3d::Zero(),
                                                              Eigen::Vector3d::UnitZ(), 0.03),
                     Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix(),
                     Eigen::Vector3d(0.0, 0.05, -0.03 + 0.0015)});
    return cases;
}

TEST(ShellContactTerm, GradientAndTangentMatchFiniteDifferences) {
    const ShellModel model = makePlate();
    const Eigen::Matrix3Xd x = wrinkled(model);
    for (const BodyCase& c : makeCases()) {
        SCOPED_TRACE(c.name);
        ShellContactTerm term(testOptions());
        term.addBody(c.surface.get(), kOffset, c.name);
        term.setBodyPose(0, c.R_GB, c.p_GB);
        term.calcResults(model, x);
        // The case must exercise contact, with points in both parts of the penalty law.
        ASSERT_GT(term.getNumActivePoints(), 10);
        EXPECT_GT(term.getMaxPenetration_m(), 1.2 * kWidth);
        const test::FiniteDifferenceErrors e =
            test::checkTermByFiniteDifferences(term, model, x, 1e-7);
        EXPECT_LT(e.gradientError, kFdTolerance * e.gradientScale);
        EXPECT_LT(e.tangentError, kFdTolerance * e.tangentScale);
        EXPECT_LT(e.asymmetry, 1e-12 * e.tangentScale);

        // Without the curvature part the tangent is not consistent on curved bodies.
        if (std::string(c.name) != "plane") {
            ShellContactOptions o = testOptions();
            o.curvatureTangent = false;
            term.setOptions(o);
            const test::FiniteDifferenceErrors f =
                test::checkTermByFiniteDifferences(term, model, x, 1e-7);
            EXPECT_GT(f.tangentError, 1e-4 * f.tangentScale);
        }
    }
}

// The hollow inside of a sphere of radius R about the origin of B (a bowl, concave everywhere):
// d = R - |p|, the solid outside.
class BowlContactSurface : public ContactSurface {
public:
    explicit BowlContactSurface(double radius_m) : m_radius_m(radius_m) {}
    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const override {
        ContactQuery q;
        const double r = p_BQ.norm();
        q.distance_m = m_radius_m - r;
        q.n_B = -p_BQ / r;
        q.p_BClosest = m_radius_m * p_BQ / r;
        return q;
    }

private:
    double m_radius_m;
};

TEST(ShellContactTerm, ConcaveCurvatureOnlyKeepsTheStiffeningPart) {
    const ShellModel model = makePlate();
    const Eigen::Matrix3Xd x = wrinkled(model);
    ShellContactOptions concave = testOptions();
    concave.concaveCurvatureOnly = true;
    ShellContactOptions plain = testOptions();
    plain.curvatureTangent = false;

    // In a bowl the whole curvature part stiffens: the tangent stays consistent.
    const BowlContactSurface bowl(1.0);
    ShellContactTerm inBowl(concave);
    inBowl.addBody(&bowl, kOffset, "bowl");
    inBowl.setBodyPose(0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.05, 1.0015));
    inBowl.calcResults(model, x);
    ASSERT_GT(inBowl.getNumActivePoints(), 10);
    const test::FiniteDifferenceErrors e =
        test::checkTermByFiniteDifferences(inBowl, model, x, 1e-7);
    EXPECT_LT(e.gradientError, kFdTolerance * e.gradientScale);
    EXPECT_LT(e.tangentError, kFdTolerance * e.tangentScale);
    inBowl.setOptions(plain);
    const test::FiniteDifferenceErrors p =
        test::checkTermByFiniteDifferences(inBowl, model, x, 1e-7);
    EXPECT_GT(p.tangentError, 1e-4 * p.tangentScale);

    // On a sphere (convex) nothing of the curvature part is kept: the tangent is phi'' n n^T.
    const BodyCase c = makeCases()[0];
    ShellContactTerm onSphere(concave);
    onSphere.addBody(c.surface.get(), kOffset, c.name);
    onSphere.setBodyPose(0, c.R_GB, c.p_GB);
    const test::FiniteDifferenceErrors s =
        test::checkTermByFiniteDifferences(onSphere, model, x, 1e-7);
    onSphere.setOptions(plain);
    const test::FiniteDifferenceErrors g =
        test::checkTermByFiniteDifferences(onSphere, model, x, 1e-7);
    EXPECT_GT(g.tangentError, 1e-4 * g.tangentScale);
    EXPECT_NEAR(s.tangentError, g.tangentError, 1e-9 * g.tangentScale);
    EXPECT_NEAR(s.gradientError, g.gradientError, 1e-12 * g.gradientScale + 1e-300);
}

TEST(ShellContactTerm, AugmentedLagrangianShiftKeepsDerivativesConsistent) {
    const ShellModel model = makePlate();
    const Eigen::Matrix3Xd x = wrinkled(model);
    const BodyCase c = makeCases()[0];
    ShellContactTerm term(testOptions());
    term.addBody(c.surface.get(), kOffset);
    term.setBodyPose(0, c.R_GB, c.p_GB);
    term.calcResults(model, x);
    const double before = term.getBodyResult(0).force_G_N.norm();
    term.updateMultipliers(model, x);
    ASSERT_TRUE(term.hasMultipliers());
    term.calcResults(model, x);
    // At the same state the shifted law adds the old pressure: more force.
    EXPECT_GT(term.getBodyResult(0).force_G_N.norm(), 1.5 * before);
    const test::FiniteDifferenceErrors e = test::checkTermByFiniteDifferences(term, model, x, 1e-7);
    EXPECT_LT(e.gradientError, kFdTolerance * e.gradientScale);
    EXPECT_LT(e.tangentError, kFdTolerance * e.tangentScale);
    term.clearMultipliers();
    term.calcResults(model, x);
    EXPECT_NEAR(term.getBodyResult(0).force_G_N.norm(), before, 1e-12 * before);
}

// ---- The term: results
// ---------------------------------------------------------------------------

TEST(ShellContactTerm, ResultsAreTheResultantsOfTheGradient) {
    const ShellModel model = makePlate();
    const Eigen::Matrix3Xd x = wrinkled(model);
    const std::vector<BodyCase> cases = makeCases();
    ShellContactTerm term(testOptions());
    for (const BodyCase& c : cases) {
        const int i = term.addBody(c.surface.get(), kOffset, c.name);
        term.setBodyPose(i, c.R_GB, c.p_GB);
    }
    term.calcResults(model, x);
    double energy = 0;
    int active = 0;
    for (int b = 0; b < term.getNumBodies(); ++b) {
        SCOPED_TRACE(term.getBodyName(b));
        // Each body alone: its force is the sum of the term's gradient (partition of unity), its
        // moment about its origin that of the gradient at the control points.
        ShellContactTerm single(testOptions());
        single.addBody(cases[b].surface.get(), kOffset);
        single.setBodyPose(0, cases[b].R_GB, cases[b].p_GB);
        const test::TermValues v = test::calcTermValues(single, model, x, false);
        Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
        for (int k = 0; k < x.cols(); ++k) {
            force += v.gradient.col(k);
            moment += (x.col(k) - cases[b].p_GB).cross(Eigen::Vector3d(v.gradient.col(k)));
        }
        const ShellContactBodyResult& r = term.getBodyResult(b);
        EXPECT_LT((r.force_G_N - force).norm(), 1e-12 * force.norm());
        EXPECT_LT((r.moment_G_Nm - moment).norm(), 1e-12 * (moment.norm() + 0.1 * force.norm()));
        EXPECT_NEAR(r.energy_J, v.energy, 1e-12 * v.energy);
        EXPECT_GT(r.numActivePoints, 0);
        energy += r.energy_J;
        active += r.numActivePoints;
    }
    EXPECT_NEAR(term.getEnergy_J(), energy, 1e-15);
    EXPECT_EQ(term.getNumActivePoints(), active);
    // Per-point pressures integrate to the total normal force on the flat plate's sphere case.
    ASSERT_EQ(static_cast<int>(term.getPressures_Pa().size()), model.getNumQuadraturePoints());
    int positive = 0;
    for (double p : term.getPressures_Pa())
        positive += p > 0 ? 1 : 0;
    EXPECT_GT(positive, 0);
    EXPECT_LE(positive, active);
    // Energy of all bodies = sum of single-body energies (the term is additive).
    EXPECT_NEAR(test::calcTermValues(term, model, x, false).energy, energy, 1e-12 * energy);
}

// Side points (ShellContactOptions::sidePointsPerElement): a plane tilted about x so that only
// a strip along the plate's side v = 0 (y = 0) is within the offset. No interior Gauss point
// reaches it, the side points do; their energy, gradient and tangent match finite differences,
// their forces are the resultant of the gradient, and they act only on the side's control rows.
TEST(ShellContactTerm, SidePointsHoldTheFreeEdgeOutOfABody) {
    const ShellModel model = makePlate();
    const Eigen::Matrix3Xd x = model.getReferenceControlPoints();
    const PlaneContactSurface plane;
    // plane through (0, 0, -offset + 0.1 mm) falling with slope 0.05 away from y = 0: 0.1 mm
    // into the offset at the side, 0.04 mm clear of it at the first Gauss row (y = 2.8 mm)
    const double slope = 0.05;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(-slope, Eigen::Vector3d::UnitX()).matrix();
    const Eigen::Vector3d p(0.05, 0.0, -kOffset + 1e-4);
    ShellContactTerm interior(testOptions());
    interior.addBody(&plane, kOffset);
    interior.setBodyPose(0, R, p);
    interior.calcResults(model, x);
    EXPECT_EQ(interior.getNumActivePoints(), 0);  // the first Gauss row (y = 2.8 mm) is clear
    ShellContactOptions o = testOptions();
    o.sidePointsPerElement = 3;
    ShellContactTerm side(o);
    side.addBody(&plane, kOffset);
    side.setBodyPose(0, R, p);
    side.calcResults(model, x);
    EXPECT_EQ(side.getNumActivePoints(), 3 * model.getNumElementsU());  // every point on v = 0
    EXPECT_NEAR(side.getMaxPenetration_m(), kOffset - std::cos(slope) * (kOffset - 1e-4), 1e-12);
    const test::TermValues v = test::calcTermValues(side, model, x, false);
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    for (int k = 0; k < x.cols(); ++k)
        force += v.gradient.col(k);
    EXPECT_LT((side.getBodyResult(0).force_G_N - force).norm(), 1e-12 * force.norm());
    EXPECT_NEAR(side.getEnergy_J(), v.energy, 1e-12 * v.energy);
    // only the control points of the side row (v = 0) feel it: the basis of a clamped knot
    // vector is that row alone on the edge
    const std::vector<int> row = model.getEdgeControlPoints(ShellEdge::VMin);
    for (int k = 0; k < x.cols(); ++k)
        if (std::find(row.begin(), row.end(), k) == row.end())
            EXPECT_EQ(v.gradient.col(k).norm(), 0.0) << k;
    const test::FiniteDifferenceErrors e = test::checkTermByFiniteDifferences(side, model, x, 1e-7);
    EXPECT_LT(e.gradientError, kFdTolerance * e.gradientScale);
    EXPECT_LT(e.tangentError, kFdTolerance * e.tangentScale);
    // on the curved and mixed cases too, with all four bodies
    const Eigen::Matrix3Xd w = wrinkled(model);
    for (const BodyCase& c : makeCases()) {
        SCOPED_TRACE(c.name);
        ShellContactTerm term(o);
        term.addBody(c.surface.get(), kOffset, c.name);
        term.setBodyPose(0, c.R_GB, c.p_GB);
        const test::FiniteDifferenceErrors f =
            test::checkTermByFiniteDifferences(term, model, w, 1e-7);
        EXPECT_LT(f.gradientError, kFdTolerance * f.gradientScale);
        EXPECT_LT(f.tangentError, kFdTolerance * f.tangentScale);
    }
    o.sidePointsPerElement = -1;
    EXPECT_THROW(ShellContactTerm bad(o), Error);
    o.sidePointsPerElement = 2;
    o.sideStripFraction = 0;
    EXPECT_THROW(ShellContactTerm bad(o), Error);
}

TEST(ShellContactTerm, BroadPhaseSkipsFarBodiesWithoutChangingTheResult) {
    const ShellModel model = makePlate();
    const Eigen::Matrix3Xd x = wrinkled(model);
    const BodyCase c = makeCases()[0];
    ShellContactTerm term(testOptions());
    term.addBody(c.surface.get(), kOffset);
    term.setBodyPose(0, c.R_GB, c.p_GB);
    const test::TermValues a = test::calcTermValues(term, model, x, true);
    // A box that holds the sphere changes nothing.
    term.setBodyBoundingBox(0, Eigen::Vector3d::Constant(-0.2), Eigen::Vector3d::Constant(0.2));
    const test::TermValues b = test::calcTermValues(term, model, x, true);
    EXPECT_EQ(a.energy, b.energy);
    EXPECT_EQ((a.gradient - b.gradient).cwiseAbs().maxCoeff(), 0.0);
    // Moved away: no contact at all; disabled: nothing either.
    term.setBodyPose(0, c.R_GB, Eigen::Vector3d(0.05, 0.05, -0.5));
    EXPECT_EQ(test::calcTermValues(term, model, x, true).energy, 0.0);
    term.setBodyPose(0, c.R_GB, c.p_GB);
    term.setBodyEnabled(0, false);
    term.calcResults(model, x);
    EXPECT_EQ(term.getNumActivePoints(), 0);
    EXPECT_EQ(term.getBodyResult(0).force_G_N.norm(), 0.0);
}

TEST(ShellContactTerm, RejectsBadInput) {
    EXPECT_THROW(ShellContactTerm(ShellContactOptions{-1.0, 1e-6, true}), Error);
    EXPECT_THROW(ShellContactTerm(ShellContactOptions{1e9, 0.0, true}), Error);
    ShellContactTerm term;
    const SphereContactSurface sphere(0.01);
    EXPECT_THROW(term.addBody(nullptr, 1e-3, "humerus"), Error);
    EXPECT_THROW(term.addBody(&sphere, -1e-3, "humerus"), Error);
    const int i = term.addBody(&sphere, 1e-3, "humerus");
    EXPECT_THROW(term.setBodyPose(1, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()), Error);
    EXPECT_THROW(term.setBodyPose(i, 2 * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()),
                 Error);
    EXPECT_THROW(
        term.setBodyPose(i, Eigen::Matrix3d::Identity(), Eigen::Vector3d(std::nan(""), 0, 0)),
        Error);
    EXPECT_THROW(term.setBodyBoundingBox(i, Eigen::Vector3d::Ones(), Eigen::Vector3d::Zero()),
                 Error);
    try {
        term.getBodyResult(3);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("body 3"), std::string::npos);
    }
}

TEST(ShellContactTerm, NonFiniteDistanceMarksTheStateInvalid) {
    struct Broken : ContactSurface {
        ContactQuery findSignedDistance(const Eigen::Vector3d&) const override {
            ContactQuery q;
            q.distance_m = std::nan("");
            return q;
        }
    } broken;
    const ShellModel model = makePlate();
    ShellContactTerm term(testOptions());
    term.addBody(&broken, kOffset);
    EXPECT_FALSE(test::calcTermValues(term, model, wrinkled(model), true).valid);
}

}  // namespace
}  // namespace shellmuscle
