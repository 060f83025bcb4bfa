#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/KnotVector.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace shellmuscle {
namespace {

// Expects construction to throw an Error whose message contains `expected`.
void expectInvalid(int degree, std::vector<double> knots, const std::string& expected) {
    try {
        KnotVector k(degree, knots);
        ADD_FAILURE() << "accepted invalid knot vector " << k.toString();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
            << "message \"" << e.what() << "\" does not mention \"" << expected << "\"";
    }
}

TEST(KnotVector, RejectsInvalidVectors) {
    expectInvalid(2, {0, 0, 0, 1, 1}, "needs at least 6 knots");
    expectInvalid(2, {0, 0, 0, 0.6, 0.4, 1, 1, 1}, "knot 4 decreases");
    expectInvalid(2, {0, 0, 0, std::nan(""), 1, 1, 1}, "knot 3 is not finite");
    expectInvalid(1, {0, 0, std::numeric_limits<double>::infinity(), 1}, "not finite");
    expectInvalid(2, {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}, "repeated 3 times");
    expectInvalid(0, {0, 1}, "degree must be at least 1");
    expectInvalid(-1, {0, 0, 1, 1}, "degree must be at least 1");
    expectInvalid(9, std::vector<double>(20, 0.0), "degrees above 8");
    expectInvalid(1, {0, 1, 1, 1}, "domain is empty");
    // The message shows the offending vector.
    expectInvalid(2, {0, 0, 0, 0.6, 0.4, 1, 1, 1}, "[0 0 0 0.6 0.4 1 1 1]");
    EXPECT_THROW(KnotVector::openUniform(2, 0), Error);
    EXPECT_THROW(KnotVector::openUniform(2, 3, 1.0, 1.0), Error);
    EXPECT_THROW(KnotVector::uniform(3, 3), Error);
}

TEST(KnotVector, AcceptsMaximalInteriorMultiplicity) {
    const KnotVector k(2, {0, 0, 0, 0.5, 0.5, 1, 1, 1});
    EXPECT_EQ(k.getNumBasis(), 5);
    EXPECT_EQ(k.getMultiplicity(0.5), 2);
    EXPECT_EQ(k.getMultiplicity(0.0), 3);
    EXPECT_EQ(k.getMultiplicity(0.3), 0);
    EXPECT_EQ(k.getNumElements(), 2);
    EXPECT_TRUE(k.isOpen());
    EXPECT_EQ(k.toString(), "degree 2 [0 0 0 0.5 0.5 1 1 1]");
}

TEST(KnotVector, OpenUniformAndUniform) {
    const KnotVector open = KnotVector::openUniform(3, 4, -1.0, 3.0);
    EXPECT_EQ(open.size(), 4 + 1 + 2 * 3);
    EXPECT_EQ(open.getNumBasis(), 7);
    EXPECT_EQ(open.getDomainStart(), -1.0);
    EXPECT_EQ(open.getDomainEnd(), 3.0);
    EXPECT_TRUE(open.isOpen());
    const std::vector<double> breaks = open.getBreakpoints();
    ASSERT_EQ(breaks.size(), 5u);
    for (int e = 0; e <= 4; ++e)
        EXPECT_DOUBLE_EQ(breaks[e], -1.0 + e);

    const KnotVector unclamped = KnotVector::uniform(2, 6);
    EXPECT_EQ(unclamped.getNumBasis(), 6);
    EXPECT_FALSE(unclamped.isOpen());
    EXPECT_DOUBLE_EQ(unclamped.getDomainStart(), 0.0);
    EXPECT_DOUBLE_EQ(unclamped.getDomainEnd(), 1.0);
    EXPECT_EQ(unclamped.getNumElements(), 4);
}

TEST(KnotVector, FindSpanAtEndsAndRepeatedKnots) {
    const KnotVector k(2, {0, 0, 0, 0.25, 0.5, 0.5, 1, 1, 1});  // n = 6
    EXPECT_EQ(k.findSpan(0.0), 2);
    EXPECT_EQ(k.findSpan(0.1), 2);
    EXPECT_EQ(k.findSpan(0.25), 3);
    EXPECT_EQ(k.findSpan(0.3), 3);
    // At the double knot the span is the one that starts there: t[5] <= 0.5 < t[6].
    EXPECT_EQ(k.findSpan(0.5), 5);
    EXPECT_EQ(k.findSpan(std::nextafter(0.5, 0.0)), 3);
    // The domain end belongs to the last non-empty span; values outside are clamped.
    EXPECT_EQ(k.findSpan(1.0), 5);
    EXPECT_EQ(k.findSpan(7.0), 5);
    EXPECT_EQ(k.findSpan(-3.0), 2);
    for (double u : {0.0, 0.1, 0.25, 0.49, 0.5, 0.7, 1.0}) {
        const int span = k.findSpan(u);
        EXPECT_LE(k[span], u);
        EXPECT_LT(k[span], k[span + 1]);  // never an empty span
        if (u < 1.0)
            EXPECT_LT(u, k[span + 1]);
    }
    // Unclamped vectors: spans stay inside [p, n).
    const KnotVector u = KnotVector::uniform(3, 7);
    EXPECT_EQ(u.findSpan(u.getDomainStart()), 3);
    EXPECT_EQ(u.findSpan(u.getDomainEnd()), 6);
}

TEST(KnotVector, GrevilleAbscissae) {
    const KnotVector k(2, {0, 0, 0, 0.5, 1, 1, 1});
    const std::vector<double> g = k.getGrevilleAbscissae();
    ASSERT_EQ(g.size(), 4u);
    EXPECT_DOUBLE_EQ(g[0], 0.0);
    EXPECT_DOUBLE_EQ(g[1], 0.25);
    EXPECT_DOUBLE_EQ(g[2], 0.75);
    EXPECT_DOUBLE_EQ(g[3], 1.0);
    const KnotVector c(3, {0, 0, 0, 0, 0.2, 0.5, 0.5, 0.5, 1, 1, 1, 1});
    const std::vector<double> gc = c.getGrevilleAbscissae();
    ASSERT_EQ(gc.size(), 8u);
    EXPECT_DOUBLE_EQ(gc[1], 0.2 / 3.0);
    EXPECT_DOUBLE_EQ(gc[4], 0.5);  // the C0 knot of multiplicity p is its own Greville point
    for (size_t i = 1; i < gc.size(); ++i)
        EXPECT_GT(gc[i], gc[i - 1]);
}

}  // namespace
}  // namespace shellmuscle
