// Generation of single default muscles (assets/default_model/muscles.json) on the default bones:
// the cases that once needed a change of the generator, kept so that they stay fixed.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace shellmuscle;

namespace {

MuscleSegmentDefinition findDefinition(const ShoulderModelDescription& model,
                                       const std::string& name) {
    const auto defs = MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), model);
    const auto it =
        std::find_if(defs.begin(), defs.end(), [&](const auto& d) { return d.name == name; });
    if (it == defs.end())
        throw Error("no default muscle '" + name + "'");
    return *it;
}

}  // namespace

// The teres minor, a narrow strap, becomes unstable under the full inflation pressure (Newton
// stalls part of the way). The generator then inflates it as far as a solve converges and
// releases from there: the mechanics must converge all the way down to no pressure and leave
// the sheet on the bones.
TEST(DefaultMuscleGeneration, TeresMinorSettlesAfterAPartialInflation) {
    const ShoulderModelDescription model = loadDefaultShoulderModel();
    const MuscleGenerator generator(makeMuscleGeneratorBones(model));
    const GeneratedMuscle m = generator.generate(findDefinition(model, "teres_minor"));
    EXPECT_TRUE(m.mechanicsConverged) << m.mechanicsMessage;
    EXPECT_EQ(m.releasedLoadFactor, 0.0);
    EXPECT_GT(m.inflatedLoadFactor, 0.0);
    EXPECT_LE(m.inflatedLoadFactor, 1.0);
    const MuscleGenerationMetrics q = generator.calcMetrics(m);
    EXPECT_LT(q.maxPenetration_m, 5e-4) << q.deepestBone;
    EXPECT_LT(q.maxCurvature_per_m, 1000.0);
    EXPECT_GT(q.minJacobianRatio, 0.0);
    std::printf("teres minor: inflated to %.3f, penetration %.3f mm, curvature %.0f 1/m, %.1f s\n",
                m.inflatedLoadFactor, 1e3 * q.maxPenetration_m, q.maxCurvature_per_m,
                m.totalTime_s);
}

// The straight lines from the subscapularis' origin in the subscapular fossa to its insertion
// on the lesser tuberosity run through the coracoid root of the default scapula; pushed out of
// the bone along the distance gradient, the upper paths end over the root and the lower ones
// below it, and the fit between them cuts into the bone. Its guide curve (in front of the
// glenoid neck, below the coracoid) starts every path below the root: the fit (before any
// mechanics) is then within 1 mm of the bone surface.
TEST(DefaultMuscleGeneration, SubscapularisGuideLeadsThePathBelowTheCoracoid) {
    const ShoulderModelDescription model = loadDefaultShoulderModel();
    MuscleGeneratorOptions fitOnly;
    fitOnly.runMechanics = false;
    const MuscleGenerator generator(makeMuscleGeneratorBones(model), fitOnly);
    MuscleSegmentDefinition def = findDefinition(model, "subscapularis");
    ASSERT_GE(def.guide.p_B_m.cols(), 2);
    EXPECT_EQ(def.guide.bone, "scapula");
    const MuscleGenerationMetrics guided = generator.calcMetrics(generator.generate(def));
    def.guide = MuscleAttachmentCurve();
    const MuscleGenerationMetrics unguided = generator.calcMetrics(generator.generate(def));
    EXPECT_LT(guided.maxPenetration_m, 1e-3) << guided.deepestBone;
    EXPECT_GT(unguided.maxPenetration_m, 5e-3);
    EXPECT_GT(guided.minNeighbourNormalCosine, 0.0);
    EXPECT_LE(guided.maxAttachmentError_m, 1e-4);
    std::printf("subscapularis fit: penetration %.2f mm with the guide, %.2f mm without\n",
                1e3 * guided.maxPenetration_m, 1e3 * unguided.maxPenetration_m);
}

// The default bones give the contact solves a view of their grids that only bounds the distance
// of points far outside (OutsideBoundedGridView), which saves the mesh searches for the inflated
// sheet. Contact acts only near and inside the bones, so the rest state must equal, bit for bit,
// the one generated against the full grids.
TEST(DefaultMuscleGeneration, ContactViewGivesTheRestStateOfTheFullGrid) {
    const ShoulderModelDescription model = loadDefaultShoulderModel();
    const std::vector<MuscleGeneratorBone> viewed = makeMuscleGeneratorBones(model);
    std::vector<MuscleGeneratorBone> full = viewed;
    for (auto& b : full) {
        EXPECT_NE(b.contactSurface, nullptr) << b.name;
        EXPECT_NE(b.getContactSurface(), b.surface.get()) << b.name;
        b.contactSurface.reset();
        EXPECT_EQ(b.getContactSurface(), b.surface.get()) << b.name;
    }
    const MuscleSegmentDefinition def = findDefinition(model, "teres_minor");
    const GeneratedMuscle a = MuscleGenerator(viewed).generate(def);
    const GeneratedMuscle b = MuscleGenerator(full).generate(def);
    ASSERT_TRUE(a.mechanicsConverged) << a.mechanicsMessage;
    ASSERT_TRUE(b.mechanicsConverged) << b.mechanicsMessage;
    EXPECT_EQ(a.inflationIterations, b.inflationIterations);
    EXPECT_EQ(a.releaseIterations, b.releaseIterations);
    EXPECT_EQ(a.restSurface->getControlPoints(), b.restSurface->getControlPoints());
    std::printf("teres minor: %.2f s with the contact view, %.2f s with the full grids\n",
                a.totalTime_s, b.totalTime_s);
}
