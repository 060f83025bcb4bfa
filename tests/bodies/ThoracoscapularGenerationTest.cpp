// Generation of a surface muscle from the thoracoscapular subject model (shared data, skipped when
// absent) where the stepped release of the inflation pressure stalls: the anterior deltoid
// (DeltoideusClavicle_A) at 0 degrees of elevation, the setting of `shellmuscle-verify
// generation`. Before the release settled at once after a stall, this sheet kept a quarter of the
// pressure (released_load_factor 0.25) and lay 6.6 mm inside the thorax surface.

#include <shellmuscle/MuscleGenerator.h>
#include <shellmuscle/bodies/DefaultMuscles.h>
#include <shellmuscle/bodies/OpenSimMuscleAttachments.h>

#include "ThoracoscapularTestModel.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace shellmuscle {
namespace {

TEST(ThoracoscapularGeneration, AnteriorDeltoidSettlesAfterAStalledRelease) {
    const std::filesystem::path file = tsmtest::getModelFile();
    if (!std::filesystem::exists(file))
        GTEST_SKIP() << file << " absent: skipping";
    const ShoulderModelDescription model = tsmtest::importAtZeroElevation(file);
    const std::vector<MuscleGeneratorBone> bones = makeImportedMuscleGeneratorBones(model);
    const OpenSimMuscleAttachmentRule rule(model, bones);
    const MuscleSegmentDefinition def =
        rule.spreadPaths({"DeltoideusClavicle_A"}).front().definition;
    const MuscleGenerator generator(bones, DefaultMuscleOptions().generator);
    const GeneratedMuscle m = generator.generate(def);
    const MuscleGenerationMetrics q = generator.calcMetrics(m);
    std::printf(
        "DeltoideusClavicle_A: release stalled at %g, released to %g, penetration %.3f mm, "
        "curvature %.0f 1/m, normal cosine %.3f, %.1f s\n%s\n",
        m.releaseStalledAt, m.releasedLoadFactor, 1e3 * q.maxPenetration_m, q.maxCurvature_per_m,
        q.minNeighbourNormalCosine, m.totalTime_s, m.mechanicsMessage.c_str());
    EXPECT_TRUE(m.mechanicsConverged);
    EXPECT_GT(m.releaseStalledAt, 0.0);  // the stepped release did stall
    EXPECT_EQ(m.releasedLoadFactor, 0.0);
    EXPECT_NE(m.mechanicsMessage.find("release stalled"), std::string::npos);
    EXPECT_LE(q.maxPenetration_m, 0.5e-3);
    EXPECT_LE(q.maxCurvature_per_m, 1000.0);
    EXPECT_GT(q.minNeighbourNormalCosine, 0.0);
    EXPECT_LE(q.maxAttachmentError_m, 0.1e-3);
}

}  // namespace
}  // namespace shellmuscle
