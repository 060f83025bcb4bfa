#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplineSurface.h>
#include "support/WavySurface.h"

#include <gtest/gtest.h>
#include <support/CountingOperatorNew.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace shellmuscle {
namespace {

// Measured errors are recorded in the test XML output (--gtest_output=xml).
std::string formatNumber(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3e", x);
    return buffer;
}

constexpr double kExact = 1e-12;

// A wavy rational surface of degree (3, 2) with non-uniform knots and a double interior knot,
// so that every code path (rational quotient rule, repeated knots) is exercised.
BSplineSurface makeWavyRationalSurface() {
    return test::makeWavySurface(KnotVector(3, {0, 0, 0, 0, 0.3, 0.5, 0.5, 1, 1, 1, 1}),
                                 KnotVector(2, {-1, -1, -1, 0.2, 1.5, 2, 2, 2}),
                                 {0.3, 0.05, 0.4, 0.02, 0.2, 1.3, 0.7, 0.4, 0.9, 1.7});
}

BSplineSurface makeWavyPolynomialSurface() {
    const BSplineSurface r = makeWavyRationalSurface();
    return BSplineSurface(r.getKnotsU(), r.getKnotsV(), r.getControlPoints());
}

std::vector<std::pair<double, double>> samplePoints(const BSplineSurface& s, int n,
                                                    unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> du(s.getKnotsU().getDomainStart(),
                                              s.getKnotsU().getDomainEnd());
    std::uniform_real_distribution<double> dv(s.getKnotsV().getDomainStart(),
                                              s.getKnotsV().getDomainEnd());
    std::vector<std::pair<double, double>> pts;
    for (int i = 0; i < n; ++i)
        pts.emplace_back(du(rng), dv(rng));
    // Domain corners and a repeated knot are included on purpose.
    pts.emplace_back(s.getKnotsU().getDomainStart(), s.getKnotsV().getDomainStart());
    pts.emplace_back(s.getKnotsU().getDomainEnd(), s.getKnotsV().getDomainEnd());
    pts.emplace_back(0.5, 0.2);
    return pts;
}

TEST(BSplineSurface, RejectsWrongSizesAndWeights) {
    const KnotVector k = KnotVector::openUniform(2, 2);  // 4 basis functions
    EXPECT_THROW(BSplineSurface(k, k, Eigen::Matrix3Xd::Zero(3, 15)), Error);
    EXPECT_NO_THROW(BSplineSurface(k, k, Eigen::Matrix3Xd::Zero(3, 16)));
    EXPECT_THROW(BSplineSurface(k, k, Eigen::Matrix3Xd::Zero(3, 16), Eigen::VectorXd::Ones(15)),
                 Error);
    Eigen::VectorXd w = Eigen::VectorXd::Ones(16);
    w[5] = 0.0;
    EXPECT_THROW(BSplineSurface(k, k, Eigen::Matrix3Xd::Zero(3, 16), w), Error);
    w[5] = -1.0;
    EXPECT_THROW(BSplineSurface(k, k, Eigen::Matrix3Xd::Zero(3, 16), w), Error);
    w[5] = std::nan("");
    EXPECT_THROW(BSplineSurface(k, k, Eigen::Matrix3Xd::Zero(3, 16), w), Error);
    Eigen::Matrix3Xd P = Eigen::Matrix3Xd::Zero(3, 16);
    P(1, 3) = std::nan("");
    EXPECT_THROW(BSplineSurface(k, k, P), Error);
    BSplineSurface s(k, k, Eigen::Matrix3Xd::Zero(3, 16));
    EXPECT_THROW(s.setControlPoints(Eigen::Matrix3Xd::Zero(3, 12)), Error);
    EXPECT_THROW(s.calcPoint(std::nan(""), 0.5), Error);
    try {
        BSplineSurface(k, k, Eigen::Matrix3Xd::Zero(3, 15));
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("4 x 4 = 16"), std::string::npos) << e.what();
    }
}

TEST(BSplineSurface, EqualWeightsAreNotRational) {
    const KnotVector k = KnotVector::openUniform(2, 2);
    BSplineSurface s(k, k, Eigen::Matrix3Xd::Random(3, 16), Eigen::VectorXd::Constant(16, 2.5));
    EXPECT_FALSE(s.isRational());
    EXPECT_TRUE(makeWavyRationalSurface().isRational());
}

TEST(BSplineSurface, RationalBasisIsPartitionOfUnity) {
    for (const BSplineSurface& s : {makeWavyRationalSurface(), makeWavyPolynomialSurface()}) {
        SurfaceBasisValues b;
        for (auto [u, v] : samplePoints(s, 200)) {
            s.calcBasis(u, v, b);
            ASSERT_EQ(b.count, (s.getDegreeU() + 1) * (s.getDegreeV() + 1));
            for (int r = 0; r < 6; ++r)
                EXPECT_NEAR(b.values.row(r).sum(), r == 0 ? 1.0 : 0.0, 1e-12) << "row " << r;
            EXPECT_GE(b.values.row(0).minCoeff(), 0.0);
        }
    }
}

TEST(BSplineSurface, RationalBasisDerivativesMatchFiniteDifferences) {
    const BSplineSurface s = makeWavyRationalSurface();
    const double h = 1e-6;
    double maxError = 0.0;
    // Points kept away from knots so that the central differences do not straddle a kink.
    for (auto [u, v] : std::vector<std::pair<double, double>>{
             {0.1, -0.5}, {0.41, 0.9}, {0.77, 1.8}, {0.2, 1.2}, {0.6, -0.9}}) {
        SurfaceBasisValues b, bu1, bu0, bv1, bv0;
        s.calcBasis(u, v, b);
        s.calcBasis(u + h, v, bu1);
        s.calcBasis(u - h, v, bu0);
        s.calcBasis(u, v + h, bv1);
        s.calcBasis(u, v - h, bv0);
        ASSERT_EQ(bu1.spanU, b.spanU);
        ASSERT_EQ(bv1.spanV, b.spanV);
        for (int c = 0; c < b.count; ++c) {
            const double fdU = (bu1.values(0, c) - bu0.values(0, c)) / (2 * h);
            const double fdV = (bv1.values(0, c) - bv0.values(0, c)) / (2 * h);
            const double fdUU = (bu1.values(1, c) - bu0.values(1, c)) / (2 * h);
            const double fdUV = (bv1.values(1, c) - bv0.values(1, c)) / (2 * h);
            const double fdVU = (bu1.values(2, c) - bu0.values(2, c)) / (2 * h);
            const double fdVV = (bv1.values(2, c) - bv0.values(2, c)) / (2 * h);
            const double tol = 1e-6 * (1.0 + b.values.col(c).cwiseAbs().maxCoeff());
            EXPECT_NEAR(b.values(1, c), fdU, tol);
            EXPECT_NEAR(b.values(2, c), fdV, tol);
            EXPECT_NEAR(b.values(3, c), fdUU, tol);
            EXPECT_NEAR(b.values(4, c), fdUV, tol);
            EXPECT_NEAR(b.values(4, c), fdVU, tol);
            EXPECT_NEAR(b.values(5, c), fdVV, tol);
            maxError =
                std::max({maxError, std::abs(b.values(1, c) - fdU), std::abs(b.values(3, c) - fdUU),
                          std::abs(b.values(4, c) - fdUV), std::abs(b.values(5, c) - fdVV)});
        }
    }
    RecordProperty("maxFiniteDifferenceError", formatNumber(maxError));
}

TEST(BSplineSurface, EvaluateDerivativesMatchFiniteDifferences) {
    const BSplineSurface s = makeWavyRationalSurface();
    const double h = 1e-6;
    for (auto [u, v] : std::vector<std::pair<double, double>>{{0.15, -0.3}, {0.7, 1.7}}) {
        const SurfaceDerivatives d = s.calcDerivatives(u, v);
        EXPECT_LT((d.x - s.calcPoint(u, v)).norm(), kExact);
        const SurfaceDerivatives u1 = s.calcDerivatives(u + h, v);
        const SurfaceDerivatives u0 = s.calcDerivatives(u - h, v);
        const SurfaceDerivatives v1 = s.calcDerivatives(u, v + h);
        const SurfaceDerivatives v0 = s.calcDerivatives(u, v - h);
        const double tol = 1e-6;
        EXPECT_LT((d.xu - (u1.x - u0.x) / (2 * h)).norm(), tol);
        EXPECT_LT((d.xv - (v1.x - v0.x) / (2 * h)).norm(), tol);
        EXPECT_LT((d.xuu - (u1.xu - u0.xu) / (2 * h)).norm(), tol);
        EXPECT_LT((d.xuv - (v1.xu - v0.xu) / (2 * h)).norm(), tol);
        EXPECT_LT((d.xuv - (u1.xv - u0.xv) / (2 * h)).norm(), tol);
        EXPECT_LT((d.xvv - (v1.xv - v0.xv) / (2 * h)).norm(), tol);
    }
}

TEST(BSplineSurface, EvaluateDerivativesWithOtherControlPoints) {
    const BSplineSurface s = makeWavyRationalSurface();
    Eigen::Matrix3Xd moved = 2.0 * s.getControlPoints();
    moved.row(2).array() += 1.0;  // translation: the rational basis sums to one
    const SurfaceDerivatives a = s.calcDerivatives(0.3, 0.4);
    const SurfaceDerivatives b = s.calcDerivatives(0.3, 0.4, moved);
    EXPECT_LT((b.x - (2.0 * a.x + Eigen::Vector3d::UnitZ())).norm(), kExact);
    EXPECT_LT((b.xu - 2.0 * a.xu).norm(), kExact);
    EXPECT_LT((b.xuv - 2.0 * a.xuv).norm(), 1e-11);
    EXPECT_THROW(s.calcDerivatives(0.3, 0.4, Eigen::Matrix3Xd::Zero(3, 5)), Error);
}

// Largest distance between two surfaces over random points of the (shared) domain, plus corners.
// The largest value seen is recorded per test in the XML output.
double g_largestDistance = 0.0;
double maxDistance(const BSplineSurface& a, const BSplineSurface& b) {
    double d = 0.0;
    for (auto [u, v] : samplePoints(a, 400, 11))
        d = std::max(d, (a.calcPoint(u, v) - b.calcPoint(u, v)).norm());
    g_largestDistance = std::max(g_largestDistance, d);
    return d;
}

// Resets and records g_largestDistance around a test body.
struct DistanceRecorder {
    DistanceRecorder() { g_largestDistance = 0.0; }
    ~DistanceRecorder() {
        testing::Test::RecordProperty("maxDistance", formatNumber(g_largestDistance));
    }
};

// Unclamped (uniform) knots in both directions, rational.
BSplineSurface makeUnclampedRationalSurface() {
    const KnotVector ku = KnotVector::uniform(3, 6), kv = KnotVector::uniform(2, 5);
    Eigen::Matrix3Xd P(3, 30);
    Eigen::VectorXd w(30);
    for (int k = 0; k < 30; ++k) {
        P.col(k) << k % 6, k / 6, std::cos(0.8 * k);
        w[k] = 1.2 + 0.5 * std::sin(1.1 * k);
    }
    return BSplineSurface(ku, kv, P, w);
}

TEST(BSplineSurface, KnotInsertionKeepsTheSurface) {
    const DistanceRecorder recorder;
    for (const BSplineSurface& s :
         {makeWavyRationalSurface(), makeWavyPolynomialSurface(), makeUnclampedRationalSurface()}) {
        const BSplineSurface a = s.insertKnotU(0.37);
        EXPECT_EQ(a.getNumU(), s.getNumU() + 1);
        EXPECT_EQ(a.getNumV(), s.getNumV());
        EXPECT_EQ(a.isRational(), s.isRational());
        EXPECT_LT(maxDistance(s, a), kExact);
        const BSplineSurface b = s.insertKnotV(0.61, 2);
        EXPECT_EQ(b.getNumV(), s.getNumV() + 2);
        EXPECT_EQ(b.getKnotsV().getMultiplicity(0.61), 2);
        EXPECT_LT(maxDistance(s, b), kExact);
        EXPECT_EQ(s.insertKnotU(0.37, 0).getNumU(), s.getNumU());
    }
    // Raising an existing knot to full multiplicity p (C0).
    const BSplineSurface s = makeWavyRationalSurface();
    const BSplineSurface c = s.insertKnotU(0.5);
    EXPECT_EQ(c.getKnotsU().getMultiplicity(0.5), 3);
    EXPECT_LT(maxDistance(s, c), kExact);
}

TEST(BSplineSurface, KnotInsertionRejectsBadInput) {
    const BSplineSurface s = makeWavyRationalSurface();
    EXPECT_THROW(s.insertKnotU(0.5, 2), Error);  // multiplicity 4 > degree 3
    EXPECT_THROW(s.insertKnotU(0.0), Error);     // domain end
    EXPECT_THROW(s.insertKnotU(1.5), Error);
    EXPECT_THROW(s.insertKnotV(std::nan("")), Error);
    EXPECT_THROW(s.insertKnotV(0.5, -1), Error);
    try {
        s.insertKnotU(0.5, 2);
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("more than the degree"), std::string::npos)
            << e.what();
    }
}

TEST(BSplineSurface, RefineSplitsElementsAndKeepsTheSurface) {
    const DistanceRecorder recorder;
    for (const BSplineSurface& s : {makeWavyRationalSurface(), makeUnclampedRationalSurface()}) {
        const BSplineSurface r = s.refine(3, 2);
        EXPECT_EQ(r.getKnotsU().getNumElements(), 3 * s.getKnotsU().getNumElements());
        EXPECT_EQ(r.getKnotsV().getNumElements(), 2 * s.getKnotsV().getNumElements());
        EXPECT_EQ(r.getNumU(), s.getNumU() + 2 * s.getKnotsU().getNumElements());
        EXPECT_EQ(r.getNumV(), s.getNumV() + s.getKnotsV().getNumElements());
        EXPECT_LT(maxDistance(s, r), kExact);
        // The first and second derivatives are those of the same surface as well.
        const SurfaceDerivatives a = s.calcDerivatives(0.23, 0.71);
        const SurfaceDerivatives b = r.calcDerivatives(0.23, 0.71);
        EXPECT_LT((a.xu - b.xu).norm(), 1e-10);
        EXPECT_LT((a.xuv - b.xuv).norm(), 1e-9);
        EXPECT_LT((a.xvv - b.xvv).norm(), 1e-9);
    }
    EXPECT_EQ(makeWavyRationalSurface().refine(1, 1).getNumControlPoints(),
              makeWavyRationalSurface().getNumControlPoints());
    EXPECT_THROW(makeWavyRationalSurface().refine(0, 2), Error);
}

TEST(BSplineSurface, DegreeElevationKeepsTheSurfaceAndContinuity) {
    const DistanceRecorder recorder;
    for (const BSplineSurface& s :
         {makeWavyRationalSurface(), makeWavyPolynomialSurface(), makeUnclampedRationalSurface()}) {
        const BSplineSurface a = s.elevateDegreeU();
        EXPECT_EQ(a.getDegreeU(), s.getDegreeU() + 1);
        EXPECT_EQ(a.getNumU(), s.getNumU() + s.getKnotsU().getNumElements());
        EXPECT_EQ(a.getKnotsU().getDomainStart(), s.getKnotsU().getDomainStart());
        EXPECT_EQ(a.getKnotsU().getDomainEnd(), s.getKnotsU().getDomainEnd());
        for (double knot : s.getKnotsU().getBreakpoints())
            EXPECT_EQ(a.getKnotsU().getMultiplicity(knot), s.getKnotsU().getMultiplicity(knot) + 1);
        EXPECT_EQ(a.isRational(), s.isRational());
        EXPECT_LT(maxDistance(s, a), kExact);
        const BSplineSurface b = s.elevateDegreeV(2);
        EXPECT_EQ(b.getDegreeV(), s.getDegreeV() + 2);
        for (double knot : s.getKnotsV().getBreakpoints())
            EXPECT_EQ(b.getKnotsV().getMultiplicity(knot), s.getKnotsV().getMultiplicity(knot) + 2);
        EXPECT_LT(maxDistance(s, b), kExact);
        const BSplineSurface c = s.elevateDegreeU(2).elevateDegreeV().refine(2, 2);
        EXPECT_LT(maxDistance(s, c), kExact);
    }
    EXPECT_THROW(makeWavyRationalSurface().elevateDegreeU(6), Error);  // 3 + 6 > 8
    EXPECT_THROW(makeWavyRationalSurface().elevateDegreeV(-1), Error);
}

TEST(BSplineSurface, FitReproducesASurfaceOfTheSpace) {
    const DistanceRecorder recorder;
    const BSplineSurface s = makeWavyPolynomialSurface();
    std::vector<double> pu, pv;
    for (int a = 0; a < 13; ++a)
        pu.push_back(std::pow(a / 12.0, 1.3));  // non-uniform, ends included
    for (int b = 0; b < 9; ++b)
        pv.push_back(-1.0 + 3.0 * b / 8.0 + 0.05 * std::sin(b));
    pv.back() = 2.0;
    Eigen::Matrix3Xd points(3, pu.size() * pv.size());
    for (size_t b = 0; b < pv.size(); ++b)
        for (size_t a = 0; a < pu.size(); ++a)
            points.col(a + pu.size() * b) = s.calcPoint(pu[a], pv[b]);
    const BSplineSurface fit =
        BSplineSurface::fitLeastSquares(points, pu, pv, s.getKnotsU(), s.getKnotsV());
    EXPECT_FALSE(fit.isRational());
    const double controlError =
        (fit.getControlPoints() - s.getControlPoints()).cwiseAbs().maxCoeff();
    RecordProperty("maxControlPointError", formatNumber(controlError));
    EXPECT_LT(controlError, 1e-10);
    EXPECT_LT(maxDistance(s, fit), 1e-10);
}

TEST(BSplineSurface, FitOfAPlaneWithChordLengthParameters) {
    // Unevenly spaced points on the plane z = 0.5 x - y. The fit is linear and applied per
    // coordinate, so its control points, and with them the whole fitted surface, lie on the plane.
    const int numU = 8, numV = 6;
    Eigen::Matrix3Xd points(3, numU * numV);
    for (int b = 0; b < numV; ++b)
        for (int a = 0; a < numU; ++a) {
            const double x = 0.1 * a * a, y = 0.3 * b + 0.02 * a;
            points.col(a + numU * b) << x, y, 0.5 * x - y;
        }
    const auto [pu, pv] = BSplineSurface::chordLengthParameters(points, numU, numV);
    ASSERT_EQ(pu.size(), size_t(numU));
    ASSERT_EQ(pv.size(), size_t(numV));
    EXPECT_EQ(pu.front(), 0.0);
    EXPECT_EQ(pu.back(), 1.0);
    for (int a = 1; a < numU; ++a)
        EXPECT_GT(pu[a], pu[a - 1]);
    // Every grid line along u is the first one shifted, so the average is that line's
    // normalised chord length.
    double total = 0.0;
    std::vector<double> chord(numU, 0.0);
    for (int a = 1; a < numU; ++a)
        chord[a] = total += (points.col(a) - points.col(a - 1)).norm();
    for (int a = 0; a < numU; ++a)
        EXPECT_NEAR(pu[a], chord[a] / total, 1e-14) << a;
    // Along v the grid lines are straight and evenly spaced.
    for (int b = 0; b < numV; ++b)
        EXPECT_NEAR(pv[b], b / (numV - 1.0), 1e-14);
    const BSplineSurface fit = BSplineSurface::fitLeastSquares(
        points, pu, pv, KnotVector::openUniform(2, 3), KnotVector::openUniform(2, 2));
    for (auto [u, v] : samplePoints(fit, 100)) {
        const Eigen::Vector3d x = fit.calcPoint(u, v);
        EXPECT_NEAR(x.z() - 0.5 * x.x() + x.y(), 0.0, 1e-12);
    }
}

TEST(BSplineSurface, FitRejectsUnderdeterminedProblems) {
    const KnotVector k = KnotVector::openUniform(2, 4);  // 6 basis functions
    std::vector<double> five = {0, 0.25, 0.5, 0.75, 1};
    std::vector<double> six = {0, 0.2, 0.4, 0.6, 0.8, 1};
    EXPECT_THROW(BSplineSurface::fitLeastSquares(Eigen::Matrix3Xd::Zero(3, 30), five, six, k, k),
                 Error);
    try {
        BSplineSurface::fitLeastSquares(Eigen::Matrix3Xd::Zero(3, 30), five, six, k, k);
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("underdetermined in u"), std::string::npos)
            << e.what();
    }
    // Enough points, but none in the last two elements: the last basis functions are not fixed.
    std::vector<double> clustered = {0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.45, 0.5};
    try {
        BSplineSurface::fitLeastSquares(Eigen::Matrix3Xd::Zero(3, 48), six, clustered, k, k);
        ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("underdetermined in v"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(BSplineSurface::fitLeastSquares(Eigen::Matrix3Xd::Zero(3, 35), six, six, k, k),
                 Error);
    std::vector<double> outside = {0, 0.2, 0.4, 0.6, 0.8, 1.2};
    EXPECT_THROW(BSplineSurface::fitLeastSquares(Eigen::Matrix3Xd::Zero(3, 36), six, outside, k, k),
                 Error);
}

TEST(BSplineSurface, ChordLengthSkipsDegenerateLines) {
    // A fan: grid line b = 0 along u collapses to one point (a pole).
    const int numU = 5, numV = 4;
    Eigen::Matrix3Xd points(3, numU * numV);
    for (int b = 0; b < numV; ++b)
        for (int a = 0; a < numU; ++a)
            points.col(a + numU * b) << b * std::cos(0.3 * a), b * std::sin(0.3 * a), 0.0;
    const auto [pu, pv] = BSplineSurface::chordLengthParameters(points, numU, numV);
    for (int a = 0; a < numU; ++a)
        EXPECT_NEAR(pu[a], a / (numU - 1.0), 1e-14);
    for (double value : pu)
        EXPECT_TRUE(std::isfinite(value));
    EXPECT_THROW(BSplineSurface::chordLengthParameters(Eigen::Matrix3Xd::Zero(3, 20), 5, 4), Error);
    EXPECT_THROW(BSplineSurface::chordLengthParameters(points, 4, 4), Error);
}

TEST(BSplineSurface, EvaluationDoesNotAllocate) {
    const BSplineSurface s = makeWavyRationalSurface();
    const Eigen::Matrix3Xd moved = 1.5 * s.getControlPoints();
    SurfaceBasisValues b;
    double sum = 0.0;
    const long before = test::getNumAllocations();
    for (int i = 0; i < 50; ++i) {
        s.calcBasis(0.02 * i, -1.0 + 0.06 * i, b);
        sum += b.values(4, 0) + s.calcPoint(0.3, 0.02 * i).x() +
               s.calcDerivatives(0.01 * i, 0.5, moved).xuv.z();
    }
    EXPECT_EQ(test::getNumAllocations() - before, 0);
    EXPECT_TRUE(std::isfinite(sum));
    // The counter does see allocations (calcAll returns a std::vector).
    const long beforeAll = test::getNumAllocations();
    const std::vector<double> all = s.getBasisU().calcAll(0.3, 1);
    EXPECT_GT(test::getNumAllocations() - beforeAll, 0);
    EXPECT_EQ(static_cast<int>(all.size()), s.getNumU());
}

}  // namespace
}  // namespace shellmuscle
