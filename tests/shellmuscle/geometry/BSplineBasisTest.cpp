#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplineBasis.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

namespace shellmuscle {
namespace {

// Measured errors are recorded in the test XML output (--gtest_output=xml).
std::string formatNumber(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3e", x);
    return buffer;
}

// Open uniform, non-uniform (with a repeated interior knot where the degree allows) and
// unclamped uniform vectors of the given degree.
std::vector<KnotVector> makeKnotVectors(int p) {
    std::vector<KnotVector> vectors;
    vectors.push_back(KnotVector::openUniform(p, 4, -0.5, 2.0));
    std::vector<double> t(p + 1, 0.0);
    t.insert(t.end(), {0.1, 0.35});
    if (p >= 2)
        t.push_back(0.35);
    t.push_back(0.8);
    if (p >= 3)
        t.insert(t.end(), 2, 0.8);  // multiplicity p at p = 3: a C0 knot
    t.insert(t.end(), p + 1, 1.0);
    vectors.emplace_back(p, t);
    vectors.push_back(KnotVector::uniform(p, p + 5));
    return vectors;
}

std::vector<double> samples(const KnotVector& k, int count) {
    std::vector<double> u;
    for (int i = 0; i <= count; ++i)
        u.push_back(k.getDomainStart() + (k.getDomainEnd() - k.getDomainStart()) * i / count);
    for (double knot : k.getBreakpoints())
        u.push_back(knot);
    return u;
}

TEST(BSplineBasis, PartitionOfUnityNonNegativityAndLinearPrecision) {
    for (int p = 1; p <= 5; ++p)
        for (const KnotVector& k : makeKnotVectors(p)) {
            const BSplineBasis basis(k);
            const std::vector<double> g = k.getGrevilleAbscissae();
            for (double u : samples(k, 97)) {
                int span = 0;
                BasisDerivatives d;
                basis.calcNonZero(u, 2, span, d);
                ASSERT_EQ(d.cols(), p + 1);
                ASSERT_EQ(d.rows(), 3);
                EXPECT_NEAR(d.row(0).sum(), 1.0, 1e-14) << k.toString() << " u=" << u;
                EXPECT_GE(d.row(0).minCoeff(), 0.0) << k.toString() << " u=" << u;
                // Derivatives of a constant vanish.
                const double scale = d.row(1).cwiseAbs().maxCoeff() + 1.0;
                EXPECT_NEAR(d.row(1).sum(), 0.0, 1e-12 * scale) << k.toString();
                EXPECT_NEAR(d.row(2).sum(), 0.0, 1e-12 * scale * scale) << k.toString();
                // sum g_i N_i(u) = u (Greville points reproduce the identity).
                double x = 0.0, dx = 0.0;
                for (int j = 0; j <= p; ++j) {
                    x += g[span - p + j] * d(0, j);
                    dx += g[span - p + j] * d(1, j);
                }
                EXPECT_NEAR(x, u, 1e-14 * (1.0 + std::abs(u))) << k.toString();
                EXPECT_NEAR(dx, 1.0, 1e-12) << k.toString();
            }
        }
}

TEST(BSplineBasis, DerivativesMatchCentralDifferences) {
    const double h = 1e-6;
    double maxError1 = 0.0, maxError2 = 0.0;
    for (int p = 1; p <= 5; ++p)
        for (const KnotVector& k : makeKnotVectors(p)) {
            const BSplineBasis basis(k);
            const std::vector<double> breaks = k.getBreakpoints();
            // Points inside each element, away from the knots where derivatives jump.
            for (size_t e = 0; e + 1 < breaks.size(); ++e)
                for (double s : {0.13, 0.5, 0.91}) {
                    const double u = breaks[e] + s * (breaks[e + 1] - breaks[e]);
                    const std::vector<double> n1 = basis.calcAll(u, 1);
                    const std::vector<double> n2 = basis.calcAll(u, 2);
                    const std::vector<double> f1 = basis.calcAll(u + h, 0);
                    const std::vector<double> f0 = basis.calcAll(u - h, 0);
                    const std::vector<double> d1 = basis.calcAll(u + h, 1);
                    const std::vector<double> d0 = basis.calcAll(u - h, 1);
                    for (int i = 0; i < basis.getNumBasis(); ++i) {
                        const double fd1 = (f1[i] - f0[i]) / (2 * h);
                        const double fd2 = (d1[i] - d0[i]) / (2 * h);
                        const double scale1 = 1.0 + std::abs(n1[i]);
                        const double scale2 = 1.0 + std::abs(n2[i]);
                        EXPECT_NEAR(n1[i], fd1, 1e-6 * scale1) << k.toString() << " i=" << i;
                        EXPECT_NEAR(n2[i], fd2, 1e-6 * scale2) << k.toString() << " i=" << i;
                        maxError1 = std::max(maxError1, std::abs(n1[i] - fd1) / scale1);
                        maxError2 = std::max(maxError2, std::abs(n2[i] - fd2) / scale2);
                    }
                }
        }
    RecordProperty("maxRelativeErrorFirst", formatNumber(maxError1));
    RecordProperty("maxRelativeErrorSecond", formatNumber(maxError2));
}

TEST(BSplineBasis, DerivativesAboveTheDegreeVanish) {
    const BSplineBasis linear(KnotVector::openUniform(1, 3));
    int span = 0;
    BasisDerivatives d;
    linear.calcNonZero(0.4, 2, span, d);
    EXPECT_EQ(span, 2);
    EXPECT_EQ(d.row(2).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_DOUBLE_EQ(d(1, 0), -3.0);
    EXPECT_DOUBLE_EQ(d(1, 1), 3.0);
    // Only the requested rows are filled.
    linear.calcNonZero(0.4, 0, span, d);
    EXPECT_EQ(d.rows(), 1);
    EXPECT_THROW(linear.calcAll(0.4, 3), Error);
}

TEST(BSplineBasis, OpenVectorsInterpolateTheEnds) {
    const BSplineBasis basis(KnotVector::openUniform(4, 3));
    const std::vector<double> start = basis.calcAll(0.0, 0);
    const std::vector<double> end = basis.calcAll(1.0, 0);
    EXPECT_DOUBLE_EQ(start.front(), 1.0);
    EXPECT_DOUBLE_EQ(end.back(), 1.0);
    EXPECT_DOUBLE_EQ(std::accumulate(start.begin(), start.end(), 0.0), 1.0);
    EXPECT_DOUBLE_EQ(std::accumulate(end.begin(), end.end(), 0.0), 1.0);
}

}  // namespace
}  // namespace shellmuscle
