#include <shellmuscle/contact/PlaneContactSurface.h>
#include <shellmuscle/generation/MuscleRetryPolicy.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>

#include <gtest/gtest.h>

#include <memory>
#include <vector>

using namespace shellmuscle;

namespace {

// A flat 4 cm x 2 cm sheet at height z_m over the plane z = 0 (the bone "plate"), settled and
// released as asked.
GeneratedMuscle makeFlatMuscle(double z_m, bool released) {
    BSplineSurface s = makeRectangle(0.04, 0.02, 2, 2).refine(2, 2);
    Eigen::Matrix3Xd P = s.getControlPoints();
    P.row(2).setConstant(z_m);
    s.setControlPoints(P);
    GeneratedMuscle m;
    m.name = "flat";
    m.restSurface = std::make_shared<const BSplineSurface>(s);
    m.fittedSurface = m.restSurface;
    m.originBone = m.insertionBone = "plate";
    m.originCurve_G.resize(3, 2);
    m.originCurve_G << 0, 0, 0, 0.02, z_m, z_m;
    m.insertionCurve_G.resize(3, 2);
    m.insertionCurve_G << 0.04, 0.04, 0, 0.02, z_m, z_m;
    m.mechanicsConverged = released;
    m.releasedLoadFactor = released ? 0.0 : 0.5;
    m.totalTime_s = 1.0;
    return m;
}

MuscleBoneSet makePlate() {
    return MuscleBoneSet({{"plate", std::make_shared<PlaneContactSurface>()}});
}

}  // namespace

TEST(MuscleRetryPolicy, SaysWhichTriesItMakes) {
    const MuscleBoneSet bones = makePlate();
    MuscleGeneratorOptions options;
    EXPECT_TRUE(MuscleRetryPolicy(bones, options).triesThickerSheet());
    EXPECT_TRUE(MuscleRetryPolicy(bones, options).triesLoweredPath());
    options.runMechanics = false;
    EXPECT_FALSE(MuscleRetryPolicy(bones, options).triesThickerSheet());
    options.runMechanics = true;
    options.retryCurvature_per_m = 0;
    options.pathPush = MusclePathPush::Gradient;
    EXPECT_FALSE(MuscleRetryPolicy(bones, options).triesThickerSheet());
    EXPECT_FALSE(MuscleRetryPolicy(bones, options).triesLoweredPath());
}

TEST(MuscleRetryPolicy, RanksReleasedFirstThenPenetration) {
    const MuscleBoneSet bones = makePlate();
    const MuscleGeneratorOptions options;
    const MuscleRetryPolicy policy(bones, options);
    const auto clear = policy.calcBadness(makeFlatMuscle(1e-3, true));
    const auto deep = policy.calcBadness(makeFlatMuscle(-1e-3, true));
    const auto unreleased = policy.calcBadness(makeFlatMuscle(1e-3, false));
    EXPECT_EQ(clear.first, 0);
    EXPECT_EQ(unreleased.first, 1);
    // a flat sheet has no curvature: its badness is its penetration per contact gap
    EXPECT_NEAR(clear.second, 0.0, 1e-12);
    EXPECT_NEAR(deep.second, 1e-3 / options.contactGap_m, 1e-9);
    EXPECT_LT(clear, deep);
    EXPECT_LT(deep, unreleased);
}

TEST(MuscleRetryPolicy, TriesTheThickerSheetOnlyForAPoorRestState) {
    const MuscleBoneSet bones = makePlate();
    const MuscleGeneratorOptions options;
    const MuscleRetryPolicy policy(bones, options);
    std::vector<MuscleGeneratorOptions> tries;
    // the thin sheet lies 1 mm deep in the plate, the thick one on it
    const MuscleRetryPolicy::Generate generate = [&](const MuscleGeneratorOptions& o) {
        tries.push_back(o);
        GeneratedMuscle m =
            makeFlatMuscle(o.sheetThickness_m == options.sheetThickness_m ? -1e-3 : 1e-3, true);
        m.generationSheetThickness_m = o.sheetThickness_m;
        return m;
    };
    const GeneratedMuscle kept = policy.generateWithThickerSheet(generate);
    ASSERT_EQ(tries.size(), 2u);
    EXPECT_EQ(tries[0].retryCurvature_per_m, 0.0);
    EXPECT_EQ(tries[0].sheetThickness_m, options.sheetThickness_m);
    EXPECT_EQ(tries[1].sheetThickness_m, options.retrySheetThickness_m);
    EXPECT_EQ(tries[1].contactSidePoints, options.retryContactSidePoints);
    EXPECT_EQ(kept.generationSheetThickness_m, options.retrySheetThickness_m);
    EXPECT_EQ(kept.totalTime_s, 2.0);  // both tries

    // a rest state on the bone is kept after the first try
    tries.clear();
    const MuscleRetryPolicy::Generate good = [&](const MuscleGeneratorOptions& o) {
        tries.push_back(o);
        return makeFlatMuscle(1e-3, true);
    };
    EXPECT_EQ(policy.generateWithThickerSheet(good).totalTime_s, 1.0);
    EXPECT_EQ(tries.size(), 1u);
}
