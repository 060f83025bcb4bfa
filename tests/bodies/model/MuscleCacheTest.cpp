// The generated-muscle cache (generateMusclesCached): a second call with the same key reads the
// muscles back from the cache file instead of generating them, with every cached field as it was
// generated; another generator option is another key.

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/contact/SphereContactSurface.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <gtest/gtest.h>
#include <support/SphereArc.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

using namespace shellmuscle;
namespace fs = std::filesystem;

namespace {

constexpr double kRadius = 0.024;

// An arc of the sphere at longitude alpha around z, latitudes in [-beta, beta].
Eigen::Matrix3Xd makeArc(double alpha, double beta, int count) {
    return testsupport::makeSphereArc(kRadius, alpha, beta, count);
}

std::vector<MuscleSegmentDefinition> makeDefinitions() {
    MuscleSegmentDefinition def;
    def.name = "wrap";
    def.origin = {"head", makeArc(-1.75, 0.3, 5)};
    def.insertion = {"head", makeArc(1.75, 0.3, 5)};
    def.shape = MuscleShape::BroadToBroad;
    return {def};
}

std::vector<MuscleGeneratorBone> makeBones() {
    return {
        {"head", std::make_shared<SphereContactSurface>(kRadius), Eigen::Isometry3d::Identity()}};
}

}  // namespace

TEST(MuscleCache, ReadsBackWhatItGenerated) {
    const fs::path dir =
        fs::temp_directory_path() / ("shellmuscle-cache-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    DefaultMuscleOptions options;
    options.cacheDirectory = dir.string();
    int generated = 0;
    const auto definitions = [&] {
        ++generated;
        return makeDefinitions();
    };
    const std::vector<GeneratedMuscle> first =
        generateMusclesCached("wrap", "cache test", definitions, makeBones, options);
    const std::vector<GeneratedMuscle> second =
        generateMusclesCached("wrap", "cache test", definitions, makeBones, options);
    EXPECT_EQ(generated, 1) << "the second call should read the cache";
    ASSERT_EQ(first.size(), 1u);
    ASSERT_EQ(second.size(), 1u);
    const GeneratedMuscle &a = first.front(), &b = second.front();
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.shape, a.shape);
    EXPECT_EQ((b.restSurface->getControlPoints() - a.restSurface->getControlPoints())
                  .cwiseAbs()
                  .maxCoeff(),
              0.0);
    EXPECT_EQ(b.originBone, a.originBone);
    EXPECT_EQ(b.insertionControlPoints, a.insertionControlPoints);
    EXPECT_EQ((b.originCurve_G - a.originCurve_G).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(b.restFibreLength_m, a.restFibreLength_m);
    EXPECT_EQ(b.contactBones, a.contactBones);
    EXPECT_EQ(b.releasedLoadFactor, a.releasedLoadFactor);
    EXPECT_EQ(b.mechanicsConverged, a.mechanicsConverged);
    EXPECT_EQ(b.mechanicsMessage, a.mechanicsMessage);
    EXPECT_GT(a.generationSheetThickness_m, 0.0);
    EXPECT_EQ(b.generationSheetThickness_m, a.generationSheetThickness_m);
    EXPECT_EQ(b.totalTime_s, a.totalTime_s);
    ASSERT_TRUE(b.fibreField != nullptr);

    // another generator option: another key, generated again
    options.generator.retrySheetThickness_m *= 1.5;
    generateMusclesCached("wrap", "cache test", definitions, makeBones, options);
    EXPECT_EQ(generated, 2);
    fs::remove_all(dir);
}
