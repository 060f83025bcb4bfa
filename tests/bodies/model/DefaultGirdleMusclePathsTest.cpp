// DefaultGirdleMusclePaths: the eight scapulothoracic stand-ins of the default model, as single
// lines or as fans over their attachment areas. A fan keeps each muscle's force (the parts sum to
// it), its middle line is the single line for an odd count, its lines are symmetric about that
// line, it keeps the fibres' order from one end of the areas to the other, and a count outside
// [1, 16] is refused.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultGirdleMusclePaths.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace shellmuscle {
namespace {

// a path's point in the thorax frame
Eigen::Vector3d inThorax(const ShoulderModelDescription& model, const PointOnBone& point) {
    return model.getBone(point.bone).X_TB * point.p_B_m;
}

class DefaultGirdleMusclePaths : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_model = new ShoulderModelDescription(loadDefaultShoulderModel());
    }
    static void TearDownTestSuite() {
        delete s_model;
        s_model = nullptr;
    }
    static ShoulderModelDescription* s_model;
};
ShoulderModelDescription* DefaultGirdleMusclePaths::s_model = nullptr;

TEST_F(DefaultGirdleMusclePaths, SingleLinesRunFromTheThoraxToTheGirdle) {
    const std::vector<MusclePathDescription> paths = makeDefaultGirdleMusclePaths(*s_model);
    ASSERT_EQ(paths.size(), 8u);
    for (const MusclePathDescription& p : paths) {
        ASSERT_EQ(p.pathPoints.size(), 2u) << p.name;
        EXPECT_EQ(p.pathPoints.front().bone, "thorax") << p.name;
        EXPECT_TRUE(p.pathPoints.back().bone == "scapula" || p.pathPoints.back().bone == "clavicle")
            << p.name;
        EXPECT_GT(p.maxIsometricForce_N, 0) << p.name;
        const double length_m =
            (inThorax(*s_model, p.pathPoints.back()) - inThorax(*s_model, p.pathPoints.front()))
                .norm();
        EXPECT_GT(length_m, 0.03) << p.name;
        EXPECT_LT(length_m, 0.30) << p.name;
    }
}

TEST_F(DefaultGirdleMusclePaths, FansKeepEachMusclesForceAndCentreLine) {
    const std::vector<MusclePathDescription> single = makeDefaultGirdleMusclePaths(*s_model);
    for (int n : {2, 3, 5}) {
        const std::vector<MusclePathDescription> fan = makeDefaultGirdleMusclePaths(*s_model, n);
        ASSERT_EQ(fan.size(), single.size() * n) << n;
        for (size_t m = 0; m < single.size(); ++m) {
            double force_N = 0;
            Eigen::Vector3d originSum_T = Eigen::Vector3d::Zero();
            Eigen::Vector3d insertionSum_T = Eigen::Vector3d::Zero();
            for (int k = 0; k < n; ++k) {
                const MusclePathDescription& p = fan[m * n + k];
                EXPECT_EQ(p.name, single[m].name + "_" + std::to_string(k + 1));
                EXPECT_EQ(p.pathPoints.back().bone, single[m].pathPoints.back().bone);
                force_N += p.maxIsometricForce_N;
                originSum_T += inThorax(*s_model, p.pathPoints.front());
                insertionSum_T += inThorax(*s_model, p.pathPoints.back());
            }
            EXPECT_NEAR(force_N, single[m].maxIsometricForce_N, 1e-9) << single[m].name;
            // symmetric about the single line: the mean of the lines' ends is its ends
            EXPECT_LT((originSum_T / n - inThorax(*s_model, single[m].pathPoints.front())).norm(),
                      1e-12)
                << single[m].name;
            EXPECT_LT((insertionSum_T / n - inThorax(*s_model, single[m].pathPoints.back())).norm(),
                      1e-12)
                << single[m].name;
            if (n % 2 == 1) {
                const MusclePathDescription& middle = fan[m * n + n / 2];
                EXPECT_LT((inThorax(*s_model, middle.pathPoints.front()) -
                           inThorax(*s_model, single[m].pathPoints.front()))
                              .norm(),
                          1e-12);
            }
        }
    }
}

TEST_F(DefaultGirdleMusclePaths, FanLinesKeepTheFibresOrder) {
    // the lines' origins and insertions advance in one direction each, evenly: neighbouring
    // fibres stay neighbours and no two lines cross at their ends
    const int n = 4;
    const std::vector<MusclePathDescription> fan = makeDefaultGirdleMusclePaths(*s_model, n);
    for (size_t m = 0; m < fan.size() / n; ++m) {
        const Eigen::Vector3d o0 = inThorax(*s_model, fan[m * n].pathPoints.front());
        const Eigen::Vector3d o1 = inThorax(*s_model, fan[m * n + 1].pathPoints.front());
        const Eigen::Vector3d i0 = inThorax(*s_model, fan[m * n].pathPoints.back());
        const Eigen::Vector3d i1 = inThorax(*s_model, fan[m * n + 1].pathPoints.back());
        for (int k = 1; k < n; ++k) {
            const Eigen::Vector3d dO = inThorax(*s_model, fan[m * n + k].pathPoints.front()) -
                                       inThorax(*s_model, fan[m * n + k - 1].pathPoints.front());
            const Eigen::Vector3d dI = inThorax(*s_model, fan[m * n + k].pathPoints.back()) -
                                       inThorax(*s_model, fan[m * n + k - 1].pathPoints.back());
            EXPECT_LT((dO - (o1 - o0)).norm(), 1e-12) << fan[m * n].name;
            EXPECT_LT((dI - (i1 - i0)).norm(), 1e-12) << fan[m * n].name;
        }
        // the areas are spread: the fan's outer lines start at least 5 mm apart
        EXPECT_GT((n - 1) * (o1 - o0).norm(), 0.005) << fan[m * n].name;
    }
}

TEST_F(DefaultGirdleMusclePaths, LineCountOutsideItsRangeIsRefused) {
    for (int n : {0, -1, 17}) {
        try {
            makeDefaultGirdleMusclePaths(*s_model, n);
            ADD_FAILURE() << n << " lines accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("linesPerMuscle"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace shellmuscle
