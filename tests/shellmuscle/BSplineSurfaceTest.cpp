#include <shellmuscle/BSplineSurface.h>
#include <shellmuscle/Error.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace shellmuscle {
namespace {

constexpr double kExact = 1e-12;

// A wavy rational surface of degree (3, 2) with non-uniform knots and a double interior knot,
// so that every code path (rational quotient rule, repeated knots) is exercised.
BSplineSurface makeWavyRationalSurface() {
    KnotVector ku(3, {0, 0, 0, 0, 0.3, 0.5, 0.5, 1, 1, 1, 1});
    KnotVector kv(2, {-1, -1, -1, 0.2, 1.5, 2, 2, 2});
    const int nu = ku.getNumBasis(), nv = kv.getNumBasis();
    Eigen::Matrix3Xd P(3, nu * nv);
    Eigen::VectorXd w(nu * nv);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const int k = i + nu * j;
            P.col(k) << 0.3 * i + 0.05 * j * j, 0.4 * j - 0.02 * i * j,
                0.2 * std::sin(1.3 * i + 0.7 * j);
            w[k] = 1.0 + 0.4 * std::cos(0.9 * i - 1.7 * j);
        }
    return BSplineSurface(ku, kv, P, w);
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
    EXPECT_THROW(s.evaluate(std::nan(""), 0.5), Error);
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
            s.evaluateBasis(u, v, b);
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
        s.evaluateBasis(u, v, b);
        s.evaluateBasis(u + h, v, bu1);
        s.evaluateBasis(u - h, v, bu0);
        s.evaluateBasis(u, v + h, bv1);
        s.evaluateBasis(u, v - h, bv0);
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
    RecordProperty("maxFiniteDifferenceError", std::to_string(maxError));
}

TEST(BSplineSurface, EvaluateDerivativesMatchFiniteDifferences) {
    const BSplineSurface s = makeWavyRationalSurface();
    const double h = 1e-6;
    for (auto [u, v] : std::vector<std::pair<double, double>>{{0.15, -0.3}, {0.7, 1.7}}) {
        const SurfaceDerivatives d = s.evaluateDerivatives(u, v);
        EXPECT_LT((d.x - s.evaluate(u, v)).norm(), kExact);
        const SurfaceDerivatives u1 = s.evaluateDerivatives(u + h, v);
        const SurfaceDerivatives u0 = s.evaluateDerivatives(u - h, v);
        const SurfaceDerivatives v1 = s.evaluateDerivatives(u, v + h);
        const SurfaceDerivatives v0 = s.evaluateDerivatives(u, v - h);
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
    const SurfaceDerivatives a = s.evaluateDerivatives(0.3, 0.4);
    const SurfaceDerivatives b = s.evaluateDerivatives(0.3, 0.4, moved);
    EXPECT_LT((b.x - (2.0 * a.x + Eigen::Vector3d::UnitZ())).norm(), kExact);
    EXPECT_LT((b.xu - 2.0 * a.xu).norm(), kExact);
    EXPECT_LT((b.xuv - 2.0 * a.xuv).norm(), 1e-11);
    EXPECT_THROW(s.evaluateDerivatives(0.3, 0.4, Eigen::Matrix3Xd::Zero(3, 5)), Error);
}

}  // namespace
}  // namespace shellmuscle
