// The generated-muscle cache (generateMusclesCached): a second call with the same key reads the
// muscles back from the cache file instead of generating them, with every cached field as it was
// generated; another generator option is another key. loadDefaultMuscles generates and caches
// only the muscles it is asked for, one cache file each.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/contact/SphereContactSurface.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <gtest/gtest.h>
#include <support/SphereArc.h>

#include <unistd.h>

#include <algorithm>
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

// An empty folder of this process for a test's cache.
fs::path makeEmptyCacheDirectory(const std::string& stem) {
    const fs::path dir = fs::temp_directory_path() /
                         ("shellmuscle-cache-" + stem + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    return dir;
}

}  // namespace

TEST(MuscleCache, ReadsBackWhatItGenerated) {
    const fs::path dir = makeEmptyCacheDirectory("test");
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

// Two of the default muscles by name (fit only, no mechanics, to keep it fast): they come back in
// the order asked, and the cache holds one file for each and none for the others.
TEST(MuscleCache, DefaultMusclesGeneratesOnlyTheNamedOnes) {
    const fs::path dir = makeEmptyCacheDirectory("named");
    DefaultMuscleOptions options;
    options.cacheDirectory = dir.string();
    options.generator.runMechanics = false;
    options.muscleNames = {"coracobrachialis", "teres_minor"};
    const ShoulderModelDescription model = loadDefaultShoulderModel();
    const std::vector<GeneratedMuscle> muscles = loadDefaultMuscles(model, options);
    ASSERT_EQ(muscles.size(), 2u);
    EXPECT_EQ(muscles[0].name, "coracobrachialis");
    EXPECT_EQ(muscles[1].name, "teres_minor");
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(dir))
        files.push_back(entry.path().filename().string());
    std::sort(files.begin(), files.end());
    ASSERT_EQ(files.size(), 2u);
    EXPECT_EQ(files[0].rfind("default_muscle-coracobrachialis-", 0), 0u) << files[0];
    EXPECT_EQ(files[1].rfind("default_muscle-teres_minor-", 0), 0u) << files[1];
    // read back from those files: the same surfaces
    const std::vector<GeneratedMuscle> again = loadDefaultMuscles(model, options);
    ASSERT_EQ(again.size(), 2u);
    EXPECT_EQ(
        (again[1].restSurface->getControlPoints() - muscles[1].restSurface->getControlPoints())
            .cwiseAbs()
            .maxCoeff(),
        0.0);
    fs::remove_all(dir);
}

// A name muscles.json does not define is an error naming the file, the name and what it defines.
TEST(MuscleCache, UnknownDefaultMuscleNameIsAnError) {
    DefaultMuscleOptions options;
    options.useCache = false;
    options.muscleNames = {"deltoid"};
    try {
        loadDefaultMuscles(loadDefaultShoulderModel(), options);
        FAIL() << "no error for an unknown muscle";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("muscles.json: no muscle named 'deltoid'"), std::string::npos)
            << message;
        EXPECT_NE(message.find("deltoid_anterior"), std::string::npos) << message;
    }
}
