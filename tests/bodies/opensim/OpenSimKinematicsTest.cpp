// Forward kinematics of OpenSim joints: the plain-Eigen OpenSimKinematics against Simbody's own
// mobilizers (OpenSimSimbodyTree), for every joint type on a synthetic model and for the shared
// shoulder models at default and random coordinates; constraint assembly and couplers.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimKinematics.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>
#include <shellmuscle/bodies/opensim/OpenSimSimbodyTree.h>

#include "support/SharedData.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

namespace shellmuscle {
namespace {

namespace fs = std::filesystem;
constexpr double kPoseTolerance = 1e-12;

// Largest difference of the pose matrices of every body, Eigen vs Simbody.
double comparePoses(const OpenSimModel& model, const OpenSimCoordinateValues& q) {
    const OpenSimKinematics kinematics(model);
    const OpenSimSimbodyTree tree(model);
    const auto poses = kinematics.calcBodyPosesInGround(q);
    const SimTK::State state = tree.calcState(q);
    double worst = 0;
    for (const auto& b : model.bodies) {
        const Eigen::Isometry3d mine = poses.at(b.path);
        const Eigen::Isometry3d simbody = tree.findBodyPoseInGround(state, b.path);
        worst = std::max(worst, (mine.matrix() - simbody.matrix()).cwiseAbs().maxCoeff());
    }
    return worst;
}

OpenSimCoordinateValues randomCoordinates(const OpenSimModel& model, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    OpenSimCoordinateValues q;
    for (const auto& c : model.coordinates)
        q[c.name] = c.defaultValue + 0.5 * u(rng);
    return q;
}

// One body per joint type, chained, with offsets and non-trivial axes.
const char* kAllJoints = R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000"><Model name="joints">
 <Ground name="ground"/>
 <BodySet><objects>
  <Body name="a"><mass>1</mass><mass_center>0.1 0 0</mass_center><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
  <Body name="b"><mass>1</mass><inertia>0.1 0.2 0.15 0.01 0 0</inertia></Body>
  <Body name="c"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
  <Body name="d"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
  <Body name="e"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
  <Body name="f"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
  <Body name="g"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
  <Body name="h"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
  <Body name="i"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
  <Body name="j"><mass>0.5</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
  <Body name="k"><mass>1</mass><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>
  <Body name="l"><mass>0</mass><inertia>0 0 0 0 0 0</inertia></Body>
 </objects></BodySet>
 <JointSet><objects>
  <FreeJoint name="ja"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>a_off</socket_child_frame>
   <coordinates><Coordinate name="ax"/><Coordinate name="ay"/><Coordinate name="az"/><Coordinate name="atx"/><Coordinate name="aty"/><Coordinate name="atz"/></coordinates>
   <frames><PhysicalOffsetFrame name="a_off"><socket_parent>/bodyset/a</socket_parent><translation>0.01 0.02 0.03</translation><orientation>0.1 0.2 0.3</orientation></PhysicalOffsetFrame></frames>
  </FreeJoint>
  <CustomJoint name="jb"><socket_parent_frame>p</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>
   <coordinates><Coordinate name="b1"/><Coordinate name="b2"/><Coordinate name="b3"/></coordinates>
   <frames><PhysicalOffsetFrame name="p"><socket_parent>/bodyset/a</socket_parent><translation>0.2 -0.1 0.05</translation><orientation>-0.4 0.3 1.2</orientation></PhysicalOffsetFrame></frames>
   <SpatialTransform>
    <TransformAxis name="rotation1"><coordinates>b1</coordinates><axis>0.0153 0.9893 -0.1451</axis><LinearFunction name="function"><coefficients>1 0</coefficients></LinearFunction></TransformAxis>
    <TransformAxis name="rotation2"><coordinates>b2</coordinates><axis>-0.9945 0 -0.105</axis><LinearFunction name="function"><coefficients>0.7 0.1</coefficients></LinearFunction></TransformAxis>
    <TransformAxis name="rotation3"><coordinates>b3</coordinates><axis>0 1 0.2</axis><SimmSpline name="function"><x>-2 -1 0 1 2</x><y>-1.5 -0.9 0.1 0.8 1.9</y></SimmSpline></TransformAxis>
    <TransformAxis name="translation1"><coordinates>b1</coordinates><axis>1 0 0</axis><MultiplierFunction name="function"><function><SimmSpline><x>-3 0 3</x><y>-0.01 0 0.03</y></SimmSpline></function><scale>1.2</scale></MultiplierFunction></TransformAxis>
    <TransformAxis name="translation2"><axis>0 1 0</axis><Constant name="function"><value>0.02</value></Constant></TransformAxis>
    <TransformAxis name="translation3"><coordinates>b2</coordinates><axis>0 0.3 1</axis><PiecewiseLinearFunction name="function"><x>-1 1</x><y>0.01 -0.02</y></PiecewiseLinearFunction></TransformAxis>
   </SpatialTransform>
  </CustomJoint>
  <PinJoint name="jc"><socket_parent_frame>pc</socket_parent_frame><socket_child_frame>cc</socket_child_frame>
   <coordinates><Coordinate name="c1"/></coordinates>
   <frames><PhysicalOffsetFrame name="pc"><socket_parent>/bodyset/b</socket_parent><translation>0 -0.3 0</translation><orientation>0.2 0 0.1</orientation></PhysicalOffsetFrame>
    <PhysicalOffsetFrame name="cc"><socket_parent>/bodyset/c</socket_parent><translation>0.01 0.1 0</translation><orientation>0 0.3 0</orientation></PhysicalOffsetFrame></frames>
  </PinJoint>
  <SliderJoint name="jd"><socket_parent_frame>/bodyset/c</socket_parent_frame><socket_child_frame>/bodyset/d</socket_child_frame><coordinates><Coordinate name="d1"/></coordinates></SliderJoint>
  <BallJoint name="je"><socket_parent_frame>/bodyset/d</socket_parent_frame><socket_child_frame>/bodyset/e</socket_child_frame><coordinates><Coordinate name="e1"/><Coordinate name="e2"/><Coordinate name="e3"/></coordinates></BallJoint>
  <GimbalJoint name="jf"><socket_parent_frame>/bodyset/e</socket_parent_frame><socket_child_frame>/bodyset/f</socket_child_frame><coordinates><Coordinate name="f1"/><Coordinate name="f2"/><Coordinate name="f3"/></coordinates></GimbalJoint>
  <UniversalJoint name="jg"><socket_parent_frame>/bodyset/f</socket_parent_frame><socket_child_frame>/bodyset/g</socket_child_frame><coordinates><Coordinate name="g1"/><Coordinate name="g2"/></coordinates></UniversalJoint>
  <PlanarJoint name="jh"><socket_parent_frame>/bodyset/g</socket_parent_frame><socket_child_frame>/bodyset/h</socket_child_frame><coordinates><Coordinate name="h1"/><Coordinate name="h2"/><Coordinate name="h3"/></coordinates></PlanarJoint>
  <EllipsoidJoint name="ji"><socket_parent_frame>/bodyset/h</socket_parent_frame><socket_child_frame>/bodyset/i</socket_child_frame><coordinates><Coordinate name="i1"/><Coordinate name="i2"/><Coordinate name="i3"/></coordinates><radii_x_y_z>0.07 0.15 0.09</radii_x_y_z></EllipsoidJoint>
  <ScapulothoracicJoint name="jj"><socket_parent_frame>pj</socket_parent_frame><socket_child_frame>cj</socket_child_frame>
   <coordinates><Coordinate name="abduction"/><Coordinate name="elevation"/><Coordinate name="upward"/><Coordinate name="winging"/></coordinates>
   <frames><PhysicalOffsetFrame name="pj"><socket_parent>/bodyset/i</socket_parent><translation>-0.03 -0.02 0.07</translation><orientation>0 -1.07 0</orientation></PhysicalOffsetFrame>
    <PhysicalOffsetFrame name="cj"><socket_parent>/bodyset/j</socket_parent><translation>-0.05 -0.04 -0.05</translation><orientation>-0.52 -1.14 -0.29</orientation></PhysicalOffsetFrame></frames>
   <thoracic_ellipsoid_radii_x_y_z>0.083 0.2 0.081</thoracic_ellipsoid_radii_x_y_z>
   <scapula_winging_axis_origin>0.01 -0.02</scapula_winging_axis_origin>
   <scapula_winging_axis_direction>0.3</scapula_winging_axis_direction>
  </ScapulothoracicJoint>
  <WeldJoint name="jk"><socket_parent_frame>pk</socket_parent_frame><socket_child_frame>/bodyset/k</socket_child_frame>
   <frames><PhysicalOffsetFrame name="pk"><socket_parent>/bodyset/j</socket_parent><translation>0 0.1 0</translation><orientation>0.5 0.5 0.5</orientation></PhysicalOffsetFrame></frames></WeldJoint>
  <CustomJoint name="jl"><socket_parent_frame>/bodyset/k</socket_parent_frame><socket_child_frame>/bodyset/l</socket_child_frame>
   <coordinates><Coordinate name="l1"><default_value>0.3</default_value></Coordinate></coordinates>
   <SpatialTransform>
    <TransformAxis name="rotation1"><axis>1 0 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
    <TransformAxis name="rotation2"><axis>1 0 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
    <TransformAxis name="rotation3"><coordinates>l1</coordinates><axis>1 0 0</axis><LinearFunction name="function"><coefficients>1 0</coefficients></LinearFunction></TransformAxis>
   </SpatialTransform></CustomJoint>
 </objects></JointSet>
</Model></OpenSimDocument>)";

TEST(OpenSimKinematics, EveryJointTypeMatchesSimbodyMobilizers) {
    const OpenSimModel model = parseOpenSimModel(kAllJoints, "joints.osim");
    ASSERT_EQ(model.bodies.size(), 12u);
    std::mt19937 rng(7);
    EXPECT_LT(comparePoses(model, OpenSimKinematics(model).calcDefaultCoordinateValues()),
              kPoseTolerance);
    for (int trial = 0; trial < 20; ++trial)
        EXPECT_LT(comparePoses(model, randomCoordinates(model, rng)), kPoseTolerance) << trial;
}

TEST(OpenSimKinematics, JointTransformsHaveTheirDefinitions) {
    const OpenSimModel model = parseOpenSimModel(kAllJoints, "joints.osim");
    const OpenSimKinematics k(model);
    // Pin about z, slider along x.
    const Eigen::Isometry3d pin = k.calcJointTransform(*model.findJoint("jc"), {{"c1", 0.4}});
    EXPECT_NEAR(pin.linear()(0, 0), std::cos(0.4), 1e-15);
    EXPECT_NEAR(pin.linear()(1, 0), std::sin(0.4), 1e-15);
    EXPECT_NEAR(pin.linear()(2, 2), 1.0, 1e-15);
    const Eigen::Isometry3d slide = k.calcJointTransform(*model.findJoint("jd"), {{"d1", 0.25}});
    EXPECT_TRUE(slide.translation().isApprox(Eigen::Vector3d(0.25, 0, 0)));
    // The ellipsoid joint keeps its origin on the ellipsoid.
    const Eigen::Isometry3d e =
        k.calcJointTransform(*model.findJoint("ji"), {{"i1", 0.3}, {"i2", -0.7}, {"i3", 1.1}});
    const Eigen::Vector3d p = e.translation().cwiseQuotient(Eigen::Vector3d(0.07, 0.15, 0.09));
    EXPECT_NEAR(p.squaredNorm(), 1.0, 1e-14);
    // The scapulothoracic joint (no winging) keeps the child frame origin on the ellipsoid in
    // the parent frame, with radii x/y as given in the file.
    const Eigen::Isometry3d st = k.calcJointTransform(
        *model.findJoint("jj"),
        {{"abduction", 0.4}, {"elevation", -0.3}, {"upward", 0.2}, {"winging", 0}});
    const Eigen::Vector3d s = st.translation().cwiseQuotient(Eigen::Vector3d(0.083, 0.2, 0.081));
    EXPECT_NEAR(s.squaredNorm(), 1.0, 1e-14);
    // Winging adds a rotation by its angle (whatever the axis).
    const Eigen::Isometry3d noWing = k.calcJointTransform(
        *model.findJoint("jj"),
        {{"abduction", 0.1}, {"elevation", 0.2}, {"upward", 0.3}, {"winging", 0}});
    const Eigen::Isometry3d wing = k.calcJointTransform(
        *model.findJoint("jj"),
        {{"abduction", 0.1}, {"elevation", 0.2}, {"upward", 0.3}, {"winging", 0.5}});
    EXPECT_NEAR((noWing.inverse() * wing).linear().trace(), 1 + 2 * std::cos(0.5), 1e-13);
    // The coupled colinear axes of jl: a pure rotation about x by the coordinate.
    const Eigen::Isometry3d l = k.calcJointTransform(*model.findJoint("jl"), {{"l1", 0.3}});
    EXPECT_NEAR(l.linear()(1, 1), std::cos(0.3), 1e-15);
    EXPECT_NEAR(l.linear()(2, 1), std::sin(0.3), 1e-15);
    Eigen::Vector3d axis;
    ASSERT_TRUE(k.findRotationAxisInParent(*model.findJoint("jl"), "l1", {}, axis));
    EXPECT_TRUE(axis.isApprox(Eigen::Vector3d::UnitX()));
}

TEST(OpenSimKinematics, TreeErrorsNameTheJoint) {
    std::string twoParents = kAllJoints;
    // Make joint jd's child body c (already the child of jc).
    twoParents.replace(twoParents.find("<socket_child_frame>/bodyset/d</socket_child_frame>"),
                       std::string("<socket_child_frame>/bodyset/d</socket_child_frame>").size(),
                       "<socket_child_frame>/bodyset/c</socket_child_frame>");
    twoParents.replace(twoParents.find("<socket_parent_frame>/bodyset/c</socket_parent_frame>"),
                       std::string("<socket_parent_frame>/bodyset/c</socket_parent_frame>").size(),
                       "<socket_parent_frame>/bodyset/b</socket_parent_frame>");
    const OpenSimModel model = parseOpenSimModel(twoParents, "two.osim");
    try {
        OpenSimKinematics k(model);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("two.osim:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("/bodyset/c"), std::string::npos) << e.what();
    }
}

// ---- the shared models ------------------------------------------------------------------

const fs::path kData = shellmuscle::test::getSharedDataDir();

struct SharedModel {
    const char* file;
    const char* geometry;
};
const SharedModel kModels[] = {
    {"thoracoscapular-seth2019/TSM_subject_noWeight.osim", ""},
    {"thoracoscapular-seth2019/TSM_subject_2kgWeight.osim", ""},
    {"opensim-core-thoracoscapular/ThoracoscapularShoulderModel.osim", ""},
    {"das3-arm-model/das4_v4.osim", ""}};

TEST(OpenSimKinematicsSharedData, ModelsMatchSimbodyAtDefaultAndRandomCoordinates) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    std::mt19937 rng(11);
    for (const auto& m : kModels) {
        SCOPED_TRACE(m.file);
        const OpenSimModel model = readOpenSimModel((kData / m.file).string());
        const OpenSimKinematics k(model);
        EXPECT_LT(comparePoses(model, k.calcDefaultCoordinateValues()), kPoseTolerance);
        for (int trial = 0; trial < 5; ++trial)
            EXPECT_LT(comparePoses(model, randomCoordinates(model, rng)), kPoseTolerance);
    }
}

TEST(OpenSimKinematicsSharedData, PointConstraintAssembly) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    // The generic model's defaults satisfy its AC PointConstraint (they were assembled by
    // OpenSim with the same ScapulothoracicJoint kinematics): a check of that joint's formula.
    const OpenSimModel generic = readOpenSimModel(
        (kData / "opensim-core-thoracoscapular/ThoracoscapularShoulderModel.osim").string());
    const OpenSimKinematics g(generic);
    EXPECT_LT(g.calcPointConstraintViolation(g.calcDefaultCoordinateValues()), 1e-9);

    // The scaled subject model's defaults do not (19 mm); assembly fixes that by small changes.
    const OpenSimModel subject =
        readOpenSimModel((kData / "thoracoscapular-seth2019/TSM_subject_noWeight.osim").string());
    const OpenSimKinematics k(subject);
    const auto q0 = k.calcDefaultCoordinateValues();
    const double before = k.calcPointConstraintViolation(q0);
    EXPECT_GT(before, 0.01);
    std::vector<std::string> notes;
    const auto q = k.calcAssembledCoordinateValues(q0, 1e-12, &notes);
    EXPECT_LT(k.calcPointConstraintViolation(q), 1e-12);
    ASSERT_EQ(notes.size(), 1u);
    // Only the shoulder-girdle coordinates move; those outside the loop stay.
    for (const auto* name :
         {"plane_elv", "shoulder_elv", "axial_rot", "elbow_flexion", "ground_thorax_rot_x"})
        EXPECT_NEAR(q.at(name), q0.at(name), 1e-9) << name;
    double moved = 0;
    for (const auto& [name, value] : q)
        moved = std::max(moved, std::abs(value - q0.at(name)));
    EXPECT_GT(moved, 1e-3);
    EXPECT_LT(moved, 0.3);
    // The assembled pose is also closed in Simbody's kinematics.
    const OpenSimSimbodyTree tree(subject);
    const SimTK::State state = tree.calcState(q);
    const auto& ac = subject.constraints.front();
    Eigen::Isometry3d X1, X2;
    const std::string b1 = k.findBaseFrame(ac.frame1, X1).path,
                      b2 = k.findBaseFrame(ac.frame2, X2).path;
    const Eigen::Vector3d p1 = tree.findBodyPoseInGround(state, b1) * (X1 * ac.location1_m);
    const Eigen::Vector3d p2 = tree.findBodyPoseInGround(state, b2) * (X2 * ac.location2_m);
    EXPECT_LT((p1 - p2).norm(), 1e-11);
}

TEST(OpenSimKinematicsSharedData, CouplersSetDependentDefaults) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    OpenSimModel das = readOpenSimModel((kData / "das3-arm-model/das4_v4.osim").string());
    // Change the independent default: the dependent one follows the coupler's spline.
    for (auto& c : das.coordinates)
        if (c.name == "deviation")
            c.defaultValue = 0.2;
    const OpenSimKinematics k(das);
    std::vector<std::string> notes;
    const auto q = k.calcDefaultCoordinateValues(&notes);
    const OpenSimConstraint* coupler = nullptr;
    for (const auto& c : das.constraints)
        if (c.dependentCoordinate == "proximal_distal_r1")
            coupler = &c;
    ASSERT_NE(coupler, nullptr);
    EXPECT_DOUBLE_EQ(q.at("proximal_distal_r1"), coupler->couplerFunction.calcValue(0.2));
    EXPECT_NE(q.at("proximal_distal_r1"), 0.0);
    EXPECT_EQ(notes.size(), 1u);
}

}  // namespace
}  // namespace shellmuscle
