// Generation of a surface muscle from the thoracoscapular subject model (shared data, skipped when
// absent) where the stepped release of the inflation pressure stalls: the anterior deltoid
// (DeltoideusClavicle_A) at 0 degrees of elevation, the setting of `shellmuscle-verify
// generation`, with the generation sheet at tautness 0.1 (at the default 0.5 this release goes
// through): a stalled release must be finished by the long solve to zero pressure. And the teres
// major, whose free side curls with the 0.5 mm sheet where no bone holds it, so that the
// generator's second try with the 1 mm sheet is kept.

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/opensim/OpenSimMuscleAttachments.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include "support/SharedData.h"
#include "support/ThoracoscapularTestModel.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace shellmuscle {
namespace {

// The generator's bones of the model in `file` at 0 degrees of elevation and one path spread
// into its definition by the attachment rule.
struct SpreadPath {
    std::vector<MuscleGeneratorBone> bones;
    MuscleSegmentDefinition definition;
};

SpreadPath spreadPath(const std::filesystem::path& file, const std::string& name,
                      const OpenSimAttachmentOptions& ruleOptions = {}) {
    const ShoulderModelDescription model = tsmtest::importAtZeroElevation(file);
    SpreadPath out{makeImportedMuscleGeneratorBones(model), {}};
    out.definition = OpenSimMuscleAttachmentRule(model, out.bones, ruleOptions)
                         .spreadPaths({name})
                         .front()
                         .definition;
    return out;
}

// The recovery from a stalled release: DeltoideusClavicle_A with its origin spread across the
// clavicle (the rule with step 5b off) at tautness 0.1 stalls in
// the stepped release and is settled from there. (With step 5b its release does not stall.)
TEST(ThoracoscapularGeneration, AnteriorDeltoidSettlesAfterAStalledRelease) {
    const std::filesystem::path file = tsmtest::getModelFile();
    SHELLMUSCLE_REQUIRE_SHARED_DATA(file);
    OpenSimAttachmentOptions across;
    across.originAlongBoneToVia = false;
    const SpreadPath path = spreadPath(file, "DeltoideusClavicle_A", across);
    const std::vector<MuscleGeneratorBone>& bones = path.bones;
    const MuscleSegmentDefinition& def = path.definition;
    MuscleGeneratorOptions options = DefaultMuscleOptions().generator;
    options.tautness = 0.1;
    const MuscleGenerator generator(bones, options);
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

TEST(ThoracoscapularGeneration, TeresMajorKeepsTheThickerSheetsSecondTry) {
    const std::filesystem::path file = tsmtest::getModelFile();
    SHELLMUSCLE_REQUIRE_SHARED_DATA(file);
    const SpreadPath path = spreadPath(file, "TeresMajor");
    const std::vector<MuscleGeneratorBone>& bones = path.bones;
    const MuscleSegmentDefinition& def = path.definition;
    const MuscleGeneratorOptions options = DefaultMuscleOptions().generator;
    MuscleGeneratorOptions firstOnly = options;
    firstOnly.retryCurvature_per_m = 0;
    const MuscleGenerator generator(bones, options), firstGenerator(bones, firstOnly);
    const GeneratedMuscle first = firstGenerator.generate(def);
    const GeneratedMuscle m = generator.generate(def);
    const MuscleGenerationMetrics q1 = generator.calcMetrics(first), q = generator.calcMetrics(m);
    std::printf(
        "TeresMajor: first try (%.1f mm sheet) curvature %.0f 1/m, penetration %.3f mm; kept "
        "(%.1f mm) %.0f 1/m, %.3f mm, %.1f s for both\n",
        1e3 * first.generationSheetThickness_m, q1.maxCurvature_per_m, 1e3 * q1.maxPenetration_m,
        1e3 * m.generationSheetThickness_m, q.maxCurvature_per_m, 1e3 * q.maxPenetration_m,
        m.totalTime_s);
    EXPECT_GT(q1.maxCurvature_per_m, options.retryCurvature_per_m);  // the retry is needed
    EXPECT_EQ(m.generationSheetThickness_m, options.retrySheetThickness_m);
    EXPECT_TRUE(m.mechanicsConverged) << m.mechanicsMessage;
    EXPECT_EQ(m.releasedLoadFactor, 0.0);
    EXPECT_LE(q.maxCurvature_per_m, 1000.0);
    EXPECT_LE(q.maxPenetration_m, 0.5e-3);
    EXPECT_GT(q.minNeighbourNormalCosine, 0.0);
    EXPECT_LE(q.maxAttachmentError_m, 0.1e-3);
}

}  // namespace
}  // namespace shellmuscle
