#include <shellmuscle/Error.h>
#include <shellmuscle/contact/SphereContactSurface.h>
#include <shellmuscle/generation/MuscleInitialPath.h>

#include <gtest/gtest.h>

#include <memory>

using namespace shellmuscle;

namespace {

constexpr double kRadius_m = 0.02;

MuscleBoneSet makeBall() {
    return MuscleBoneSet({{"ball", std::make_shared<SphereContactSurface>(kRadius_m)}});
}

// Attachment lines across y at x = -/+ 4 cm, at height z_m over the ball's centre.
MuscleSegmentDefinition makeAcross(double z_m, Eigen::Matrix3Xd& origin,
                                   Eigen::Matrix3Xd& insertion) {
    origin.resize(3, 2);
    origin << -0.04, -0.04, -0.01, 0.01, z_m, z_m;
    insertion.resize(3, 2);
    insertion << 0.04, 0.04, -0.01, 0.01, z_m, z_m;
    MuscleSegmentDefinition def;
    def.name = "across";
    def.origin = {"ball", origin};
    def.insertion = {"ball", insertion};
    return def;
}

}  // namespace

TEST(MuscleInitialPath, LinesClearOfTheBonesStayStraight) {
    const MuscleBoneSet bones = makeBall();
    MuscleGeneratorOptions options;
    options.pathPush = MusclePathPush::Gradient;
    Eigen::Matrix3Xd origin, insertion;
    const MuscleSegmentDefinition def = makeAcross(0.05, origin, insertion);
    const MuscleInitialPath path(bones, options, def, origin, insertion, 9, 5, {"ball"});
    ASSERT_EQ(path.getGrid_G().cols(), 45);
    const Eigen::Matrix3Xd lines = MuscleInitialPath::makeGuidedLines(
        path.getOrigin_G(), Eigen::Matrix3Xd(3, 0), path.getInsertion_G(), 9);
    EXPECT_LT((path.getGrid_G() - lines).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(path.getPush(), MusclePathPush::Gradient);
    EXPECT_TRUE(path.getGuideIndex().empty());
}

TEST(MuscleInitialPath, PathsThroughABoneArePushedToTheClearance) {
    const MuscleBoneSet bones = makeBall();
    MuscleGeneratorOptions options;
    for (const MusclePathPush push :
         {MusclePathPush::Gradient, MusclePathPush::LoweredFromOutside}) {
        options.pathPush = push;
        Eigen::Matrix3Xd origin, insertion;
        const MuscleSegmentDefinition def = makeAcross(0.005, origin, insertion);
        const MuscleInitialPath path(bones, options, def, origin, insertion, 15, 5, {"ball"});
        EXPECT_EQ(path.getPush(), push);
        const int nA = path.getNumAlong();
        double minDistance = 1e300;
        for (int b = 0; b < path.getNumAcross(); ++b)
            for (int a = 1; a + 1 < nA; ++a)
                minDistance = std::min(
                    minDistance, bones.findSignedDistance(path.getGrid_G().col(a + nA * b), {}));
        EXPECT_GT(minDistance, options.pathClearance_m - 1e-12) << static_cast<int>(push);
    }
}

TEST(MuscleInitialPath, GuidedLinesRunThroughTheGuide) {
    Eigen::Matrix3Xd origin(3, 2), guide(3, 2), insertion(3, 2);
    origin << 0, 0, 0, 1, 0, 0;
    insertion << 1, 1, 0, 1, 0, 0;
    guide << 0.3, 0.3, 0, 1, 0.5, 0.5;
    std::vector<int> guideIndex;
    const int nA = 11;
    const Eigen::Matrix3Xd lines =
        MuscleInitialPath::makeGuidedLines(origin, guide, insertion, nA, &guideIndex);
    ASSERT_EQ(guideIndex, (std::vector<int>{3, 3}));
    for (int b = 0; b < 2; ++b) {
        EXPECT_EQ(lines.col(nA * b), origin.col(b));
        EXPECT_NEAR((lines.col(3 + nA * b) - guide.col(b)).norm(), 0.0, 1e-15);
        EXPECT_NEAR((lines.col(nA - 1 + nA * b) - insertion.col(b)).norm(), 0.0, 1e-15);
    }
    EXPECT_THROW(MuscleInitialPath::makeGuidedLines(origin, guide, insertion, 2), Error);
    EXPECT_THROW(MuscleInitialPath::makeGuidedLines(origin, guide.leftCols<1>(), insertion, nA),
                 Error);
}
