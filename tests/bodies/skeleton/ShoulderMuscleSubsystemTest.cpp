// A surface muscle added to the shoulder skeleton through ShoulderModel::updSystem(): it acts on
// the bones it is attached to and creates no momentum.

#include <shellmuscle/bodies/model/PrimitiveShoulderDescription.h>
#include <shellmuscle/bodies/skeleton/ShoulderModel.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/simbody/ShellMuscleSubsystem.h>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace shellmuscle {
namespace {

SimTK::Transform toTransform(const SimTK::MobilizedBody& body, const SimTK::State& state) {
    return body.getBodyTransform(state);
}

TEST(ShoulderMuscleSubsystem, StripFromAcromionToHumerusPullsTheArm) {
    ShoulderModel model(makePrimitiveShoulderDescription(), makePrimitiveShoulderContactSurfaces());
    ShellMuscleSubsystem muscles(model.updSystem());
    SimTK::State rest = model.initializeState();
    const Eigen::Vector3d p0 = model.findLandmarkLocationInGround(rest, bone::kScapula, "AA");
    const Eigen::Vector3d p1 = model.findLandmarkLocationInGround(rest, bone::kHumerus, "EL");
    // a flat strip from p0 to p1, 1 cm wide, its width horizontal-ish
    const Eigen::Vector3d axis = (p1 - p0).normalized();
    Eigen::Vector3d across = axis.cross(Eigen::Vector3d::UnitY());
    if (across.norm() < 1e-6)
        across = axis.cross(Eigen::Vector3d::UnitX());
    across.normalize();
    const double length = (p1 - p0).norm(), width = 0.01;
    BSplineSurface strip = makeRectangle(length, width, 2, 2).refine(10, 1);
    Eigen::Matrix3Xd P = strip.getControlPoints();
    for (int k = 0; k < P.cols(); ++k)
        P.col(k) = p0 + P(0, k) * axis + (P(1, k) - 0.5 * width) * across;
    strip.setControlPoints(P);
    MuscleFields fields;
    fields.setThickness_m(2e-3);
    ShellMuscle muscle("deltoid strip", strip, std::make_shared<MuscleShellMaterial>(), fields);
    const SimTK::MobilizedBody& scapula = model.getMobilizedBody(bone::kScapula);
    const SimTK::MobilizedBody& humerus = model.getMobilizedBody(bone::kHumerus);
    muscle.attachEdge(ShellEdge::UMin, 1, scapula.getMobilizedBodyIndex(),
                      toTransform(scapula, rest));
    muscle.attachEdge(ShellEdge::UMax, 1, humerus.getMobilizedBodyIndex(),
                      toTransform(humerus, rest));
    muscles.addMuscle(muscle);

    SimTK::State state = model.initializeState();  // topology changed: a new default state
    muscles.setActivation(state, 0, 0.5);
    model.getSystem().realize(state, SimTK::Stage::Dynamics);
    const ShellMuscleBodyLoad& insertion = muscles.getInsertionLoad(state, 0);
    const ShellMuscleBodyLoad& origin = muscles.getOriginLoad(state, 0);
    // at rest length the active strip pulls with sigma_max a t w = 3e5 * 0.5 * 2e-3 * 0.01 = 3 N
    EXPECT_NEAR(insertion.force_G_N.norm(), 3.0, 0.05 * 3.0);
    const SimTK::Vec3 towardsOrigin(-axis[0], -axis[1], -axis[2]);
    EXPECT_GT(~insertion.force_G_N * towardsOrigin, 0.99 * insertion.force_G_N.norm());
    EXPECT_LT((insertion.force_G_N + origin.force_G_N).norm(), 1e-9 * insertion.force_G_N.norm());
    // it loads the shoulder's generalized coordinates
    EXPECT_GT(muscles.calcGeneralizedForces(state, 0).normRMS(), 1e-3);
    // moment arms exist for every mobility of the model
    EXPECT_EQ(muscles.calcMomentArms(state, 0).size(), state.getNU());
}

}  // namespace
}  // namespace shellmuscle
