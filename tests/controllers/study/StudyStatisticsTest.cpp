// The statistics of the scenario tables against values computed by hand.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/study/StudyStatistics.h>

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-12;

TEST(StudyStatistics, MeanSdMaxOfASeries) {
    const MeanSdMax m = calcMeanSdMax({1, 2, 3, 4, 10});
    EXPECT_NEAR(m.mean, 4, kTolerance);
    EXPECT_NEAR(m.sd, std::sqrt((9 + 4 + 1 + 0 + 36) / 4.0), kTolerance);
    EXPECT_EQ(m.max, 10);
    EXPECT_EQ(m.count, 5);
    EXPECT_EQ(calcMeanSdMax({3}).sd, 0);
    EXPECT_TRUE(std::isnan(calcMeanSdMax({}).mean));
}

TEST(StudyStatistics, SpearmanOfMonotoneAndTiedSeries) {
    // any increasing map of x has rho 1, a decreasing one -1
    EXPECT_NEAR(calcSpearmanCorrelation({1, 2, 3, 4}, {1, 8, 27, 64}), 1, kTolerance);
    EXPECT_NEAR(calcSpearmanCorrelation({1, 2, 3, 4}, {9, 4, 1, 0}), -1, kTolerance);
    // ties: x ranks 1, 2.5, 2.5, 4; y ranks 1, 2, 3, 4 -> Pearson of the ranks
    const double rx[] = {1, 2.5, 2.5, 4}, ry[] = {1, 2, 3, 4};
    double sxy = 0, sxx = 0, syy = 0;
    for (int i = 0; i < 4; ++i) {
        sxy += (rx[i] - 2.5) * (ry[i] - 2.5);
        sxx += (rx[i] - 2.5) * (rx[i] - 2.5);
        syy += (ry[i] - 2.5) * (ry[i] - 2.5);
    }
    EXPECT_NEAR(calcSpearmanCorrelation({0, 5, 5, 7}, {1, 2, 3, 4}), sxy / std::sqrt(sxx * syy),
                kTolerance);
    // a muscle that never changes has no correlation
    EXPECT_TRUE(std::isnan(calcSpearmanCorrelation({0.01, 0.01, 0.01}, {1, 2, 3})));
    EXPECT_THROW(calcSpearmanCorrelation({1, 2}, {1, 2, 3}), Error);
}

TEST(StudyStatistics, CoactivationShareCountsTheReferencesActiveSamples) {
    const std::vector<double> reference = {0.0, 0.02, 0.5, 0.3, 0.005};
    const std::vector<double> signal = {0.5, 0.5, 0.0, 0.02, 0.5};
    // the reference is active at samples 1, 2, 3; the signal too at 1 and 3
    EXPECT_NEAR(calcCoactivationShare(signal, reference, 0.01), 100.0 * 2 / 3, kTolerance);
    EXPECT_TRUE(std::isnan(calcCoactivationShare(signal, {0, 0, 0, 0, 0}, 0.01)));
    EXPECT_THROW(calcCoactivationShare({1}, {1, 2}, 0.01), Error);
}

}  // namespace
}  // namespace shellmuscle
