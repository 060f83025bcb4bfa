#include <shellmuscle/Error.h>
#include <shellmuscle/generation/Polyline.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace shellmuscle;

namespace {
constexpr double kTolerance = 1e-12;
}

TEST(Polyline, ResamplesAtEqualArcLength) {
    // an L of legs 1 and 2: 7 points 0.5 apart along the arc
    Eigen::Matrix3Xd line(3, 3);
    line << 0, 1, 1, 0, 0, 2, 0, 0, 0;
    const Eigen::Matrix3Xd r = Polyline::resample(line, 7);
    ASSERT_EQ(r.cols(), 7);
    for (int k = 0; k + 1 < 7; ++k)
        EXPECT_NEAR((r.col(k + 1) - r.col(k)).norm(), 0.5, kTolerance) << k;
    EXPECT_EQ(r.col(0), line.col(0));
    EXPECT_EQ(r.col(6), line.col(2));
    // a single point is repeated
    const Eigen::Matrix3Xd one = Polyline::resample(line.leftCols<1>(), 3);
    EXPECT_EQ((one.colwise() - line.col(0)).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_THROW(Polyline::resample(Eigen::Matrix3Xd(3, 0), 3), Error);
    EXPECT_THROW(Polyline::resample(line, 0), Error);
}

TEST(Polyline, DistanceIsToTheNearestSegment) {
    Eigen::Matrix3Xd line(3, 3);
    line << 0, 1, 1, 0, 0, 2, 0, 0, 0;
    EXPECT_NEAR(Polyline::calcDistance(Eigen::Vector3d(0.5, -0.3, 0), line), 0.3, kTolerance);
    EXPECT_NEAR(Polyline::calcDistance(Eigen::Vector3d(1.4, 1, 0), line), 0.4, kTolerance);
    // beyond the end: the distance to the end point
    EXPECT_NEAR(Polyline::calcDistance(Eigen::Vector3d(1, 3, 0), line), 1.0, kTolerance);
    EXPECT_EQ(Polyline::calcDistance(Eigen::Vector3d::Zero(), Eigen::Matrix3Xd(3, 0)), 1e300);
}

TEST(Polyline, SmoothCurvePassesThroughThePoints) {
    // 8 points on a quarter of the unit circle: the curve runs through every point and stays
    // near the circle between them
    const int n = 8;
    Eigen::Matrix3Xd p(3, n);
    for (int k = 0; k < n; ++k) {
        const double a = 0.5 * M_PI * k / (n - 1);
        p.col(k) = Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    }
    const int perSegment = 10;
    const Eigen::Matrix3Xd c = Polyline::calcSmoothCurveThrough(p, perSegment);
    ASSERT_EQ(c.cols(), (n - 1) * perSegment + 1);
    for (int k = 0; k < n; ++k)
        EXPECT_NEAR((c.col(k * perSegment) - p.col(k)).norm(), 0.0, kTolerance) << k;
    // between interior points it follows the circle closely; the end segments, whose tangents
    // come from reflected ghost points, less so
    for (int k = 0; k < c.cols(); ++k) {
        const bool endSegment = k < perSegment || k > (n - 2) * perSegment;
        EXPECT_NEAR(c.col(k).norm(), 1.0, endSegment ? 5e-3 : 1e-3) << k;
    }
    // fewer than 3 points are returned as they are
    EXPECT_EQ(Polyline::calcSmoothCurveThrough(p.leftCols(2), perSegment).cols(), 2);
}
