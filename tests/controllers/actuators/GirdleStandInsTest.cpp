// Line muscles of the shoulder girdle on a FullShoulderModel: the default model's stand-ins and a
// description's own muscle paths (addDescriptionPathLines, e.g. an imported model's).

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultGirdleMusclePaths.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MeshContactSurfaces.h>
#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/actuators/GirdleStandIns.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <gtest/gtest.h>

#include <string>

namespace shellmuscle {
namespace {

// The default description with the girdle stand-ins as its own muscle paths, no surface muscles.
std::unique_ptr<FullShoulderModel> makeModelWithPaths() {
    ShoulderModelDescription d = loadDefaultShoulderModel();
    d.musclePaths = makeDefaultGirdleMusclePaths(d, 1);
    ShoulderModel::ContactSurfaceMap surfaces = makeSkeletonContactSurfaces(d);
    FullShoulderOptions options;
    options.surfaceMuscles = false;
    return std::make_unique<FullShoulderModel>(std::move(d), std::move(surfaces),
                                               std::vector<GeneratedMuscle>{},
                                               std::vector<MuscleSegmentDefinition>{}, options);
}

TEST(GirdleStandIns, DescriptionPathsBecomeLinesBetweenTheirEnds) {
    auto model = makeModelWithPaths();
    LineMuscleActuatorModel lines(model->getMatterSubsystem(),
                                  model->updSkeleton().updForceSubsystem());
    addDescriptionPathLines(*model, lines, {"levator_scapulae", "pectoralis_minor"}, 2.0);
    ASSERT_EQ(lines.getNumActuators(), 2);
    const std::vector<MusclePathDescription>& paths = model->getDescription().musclePaths;
    for (int i = 0; i < 2; ++i) {
        const LineMuscle& m = lines.getMuscle(i);
        const auto it =
            std::find_if(paths.begin(), paths.end(),
                         [&](const MusclePathDescription& p) { return p.name == m.name; });
        ASSERT_NE(it, paths.end()) << m.name;
        EXPECT_EQ(m.originBody, model->getBodyIndex(it->pathPoints.front().bone));
        EXPECT_EQ(m.insertionBody, model->getBodyIndex(it->pathPoints.back().bone));
        EXPECT_LT((toEigen(m.p_AO_m) - it->pathPoints.front().p_B_m).norm(), 1e-15);
        EXPECT_LT((toEigen(m.p_BI_m) - it->pathPoints.back().p_B_m).norm(), 1e-15);
        EXPECT_DOUBLE_EQ(m.maxForce_N, 2.0 * it->maxIsometricForce_N);
    }
}

TEST(GirdleStandIns, AnUnknownPathIsNamedWithTheKnownOnes) {
    auto model = makeModelWithPaths();
    LineMuscleActuatorModel lines(model->getMatterSubsystem(),
                                  model->updSkeleton().updForceSubsystem());
    try {
        addDescriptionPathLines(*model, lines, {"LevatorScapulae"});
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("'LevatorScapulae'"), std::string::npos) << what;
        EXPECT_NE(what.find("levator_scapulae"), std::string::npos) << what;
    }
    EXPECT_THROW(addDescriptionPathLines(*model, lines, {"levator_scapulae"}, -1), Error);
    EXPECT_EQ(lines.getNumActuators(), 0);
}

}  // namespace
}  // namespace shellmuscle
