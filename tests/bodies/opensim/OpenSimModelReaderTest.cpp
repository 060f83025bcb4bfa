// The .osim reader: frame path resolution, OpenSim 3 forms, defaults, path points, constraints,
// errors with file and line, and the shared models.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>

#include "support/SharedData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace shellmuscle {
namespace {

namespace fs = std::filesystem;

const char* kSmall = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
<Model name="small">
  <defaults>
    <Thelen2003Muscle name="default"><pennation_angle_at_optimal>0.1</pennation_angle_at_optimal></Thelen2003Muscle>
  </defaults>
  <Ground name="ground">
    <attached_geometry><Mesh name="floor"><socket_frame>..</socket_frame><mesh_file>floor.vtp</mesh_file></Mesh></attached_geometry>
  </Ground>
  <gravity>0 -9.8 0</gravity>
  <BodySet name="bodyset"><objects>
    <Body name="thorax">
      <components>
        <PhysicalOffsetFrame name="geom_frame">
          <attached_geometry><Mesh name="ribs"><socket_frame>..</socket_frame><scale_factors>1 2 3</scale_factors><mesh_file>ribs.vtp</mesh_file></Mesh></attached_geometry>
          <socket_parent>..</socket_parent><translation>0.1 0 0</translation><orientation>0 1.57 0</orientation>
        </PhysicalOffsetFrame>
      </components>
      <WrapObjectSet><objects><WrapEllipsoid name="chest"><translation>0 -0.1 0</translation><dimensions>0.1 0.2 0.1</dimensions></WrapEllipsoid></objects></WrapObjectSet>
      <mass>20</mass><mass_center>-0.06 -0.15 0</mass_center><inertia>1.0 0.4 1.0 0 0 0</inertia>
    </Body>
    <Body name="scapula">
      <WrapObjectSet><objects><WrapSphere name="hhead"><radius>0.025</radius></WrapSphere></objects></WrapObjectSet>
      <mass>0.5</mass><mass_center>0 0 0</mass_center><inertia>0.001 0.001 0.001 0 0 0</inertia>
    </Body>
  </objects></BodySet>
  <JointSet name="jointset"><objects>
    <WeldJoint name="ground_thorax">
      <socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>thorax_offset</socket_child_frame>
      <frames><PhysicalOffsetFrame name="thorax_offset"><socket_parent>/bodyset/thorax</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame></frames>
    </WeldJoint>
    <CustomJoint name="st">
      <socket_parent_frame>thorax_offset</socket_parent_frame><socket_child_frame>scapula_offset</socket_child_frame>
      <coordinates>
        <Coordinate name="elev"><default_value>0.2</default_value><range>-1 1</range><locked>false</locked><clamped>true</clamped></Coordinate>
      </coordinates>
      <frames>
        <PhysicalOffsetFrame name="thorax_offset"><socket_parent>/bodyset/thorax</socket_parent><translation>0.01 0.02 0.03</translation></PhysicalOffsetFrame>
        <PhysicalOffsetFrame name="scapula_offset"><socket_parent>../../../bodyset/scapula</socket_parent></PhysicalOffsetFrame>
      </frames>
      <SpatialTransform>
        <TransformAxis name="rotation1"><coordinates>elev</coordinates><axis>0 0 2</axis></TransformAxis>
        <TransformAxis name="translation2"><axis>0 1 0</axis><function><Constant><value>0.05</value></Constant></function></TransformAxis>
      </SpatialTransform>
    </CustomJoint>
  </objects></JointSet>
  <ConstraintSet><objects>
    <PointConstraint name="AC"><socket_body_1>/bodyset/thorax</socket_body_1><socket_body_2>/bodyset/scapula</socket_body_2>
      <location_body_1>0 0.1 0.1</location_body_1><location_body_2>0 0.05 0</location_body_2></PointConstraint>
    <CoordinateCouplerConstraint name="couple"><coupled_coordinates_function><LinearFunction><coefficients>2 0</coefficients></LinearFunction></coupled_coordinates_function>
      <independent_coordinate_names>elev</independent_coordinate_names><dependent_coordinate_name>elev</dependent_coordinate_name></CoordinateCouplerConstraint>
  </objects></ConstraintSet>
  <ForceSet><objects>
    <Thelen2003Muscle name="m1">
      <GeometryPath name="geometrypath"><PathPointSet><objects>
        <PathPoint name="p1"><socket_parent_frame>/bodyset/thorax</socket_parent_frame><location>0.1 0.2 0.3</location></PathPoint>
        <ConditionalPathPoint name="p2"><socket_parent_frame>/jointset/st/thorax_offset</socket_parent_frame><location>0 0 0.1</location>
          <socket_coordinate>/jointset/st/elev</socket_coordinate><range>-0.5 0.5</range></ConditionalPathPoint>
        <MovingPathPoint name="p3"><socket_parent_frame>../../../../bodyset/scapula</socket_parent_frame>
          <socket_x_coordinate>/jointset/st/elev</socket_x_coordinate>
          <x_location><SimmSpline><x>0 1</x><y>0.01 0.03</y></SimmSpline></x_location>
          <y_location><Constant><value>0.02</value></Constant></y_location>
          <z_location><MultiplierFunction><function><Constant><value>0.1</value></Constant></function><scale>0.5</scale></MultiplierFunction></z_location>
        </MovingPathPoint>
      </objects></PathPointSet>
      <PathWrapSet><objects><PathWrap name="w"><wrap_object>chest</wrap_object></PathWrap></objects></PathWrapSet></GeometryPath>
      <max_isometric_force>300</max_isometric_force><optimal_fiber_length>0.1</optimal_fiber_length><tendon_slack_length>0.05</tendon_slack_length>
    </Thelen2003Muscle>
    <CoordinateActuator name="act"><coordinate>elev</coordinate></CoordinateActuator>
  </objects></ForceSet>
  <MarkerSet><objects>
    <Marker name="IJ"><socket_parent_frame>/bodyset/thorax</socket_parent_frame><location>0 0 0</location></Marker>
    <Marker name="AA"><socket_parent_frame>scapula</socket_parent_frame><location>0.01 0.02 0.03</location></Marker>
  </objects></MarkerSet>
  <ProbeSet><objects><Umberger2010MuscleMetabolicsProbe name="metabolics"/></objects></ProbeSet>
</Model>
</OpenSimDocument>
)";

TEST(OpenSimModelReader, ResolvesFramesAndReadsEverything) {
    const OpenSimModel m = parseOpenSimModel(kSmall, "/nowhere/small.osim");
    EXPECT_EQ(m.name, "small");
    EXPECT_EQ(m.fileVersion, 40000);
    EXPECT_TRUE(m.gravity_G.isApprox(Eigen::Vector3d(0, -9.8, 0)));
    ASSERT_EQ(m.bodies.size(), 2u);
    EXPECT_EQ(m.getBody("thorax").mass_kg, 20);
    EXPECT_TRUE(m.getBody("thorax").massCenter_m.isApprox(Eigen::Vector3d(-0.06, -0.15, 0)));
    EXPECT_EQ(m.getBody("thorax").getInertiaMatrix()(1, 1), 0.4);

    // Frames: ground, 2 bodies, 1 body component, 3 joint frames.
    EXPECT_EQ(m.frames.size(), 7u);
    EXPECT_EQ(m.getFrame("/bodyset/thorax/geom_frame").parent, "/bodyset/thorax");
    EXPECT_EQ(m.getFrame("/jointset/st/scapula_offset").parent, "/bodyset/scapula");
    const OpenSimJoint& st = *m.findJoint("st");
    EXPECT_EQ(st.parentFrame, "/jointset/st/thorax_offset");
    EXPECT_EQ(st.childFrame, "/jointset/st/scapula_offset");
    EXPECT_EQ(m.findJoint("ground_thorax")->childFrame, "/jointset/ground_thorax/thorax_offset");
    ASSERT_EQ(st.spatialTransform.size(), 6u);
    EXPECT_TRUE(st.spatialTransform[0].axis.isApprox(Eigen::Vector3d::UnitZ()));  // normalised
    EXPECT_EQ(st.spatialTransform[0].function.getType(), OpenSimFunction::Type::Linear);  // default
    EXPECT_EQ(st.spatialTransform[4].function.calcValue(0), 0.05);  // OpenSim 3 <function> holder
    EXPECT_TRUE(st.spatialTransform[5].function.isConstant());
    const OpenSimCoordinate& elev = *m.findCoordinate("elev");
    EXPECT_EQ(elev.defaultValue, 0.2);
    EXPECT_EQ(elev.rangeMax, 1.0);
    EXPECT_TRUE(elev.clamped);
    EXPECT_EQ(elev.joint, "st");

    // Meshes: missing files are warnings, frames resolved through "..".
    ASSERT_EQ(m.meshes.size(), 2u);
    EXPECT_EQ(m.meshes[0].frame, "/ground");
    EXPECT_EQ(m.meshes[1].frame, "/bodyset/thorax/geom_frame");
    EXPECT_TRUE(m.meshes[1].scaleFactors.isApprox(Eigen::Vector3d(1, 2, 3)));
    EXPECT_TRUE(m.meshes[1].resolvedPath.empty());
    int meshWarnings = 0;
    for (const auto& w : m.warnings)
        meshWarnings +=
            w.find("ribs.vtp") != std::string::npos || w.find("floor.vtp") != std::string::npos;
    EXPECT_EQ(meshWarnings, 2);

    // Markers, including a bare body name.
    ASSERT_EQ(m.markers.size(), 2u);
    EXPECT_EQ(m.findMarker("AA")->frame, "/bodyset/scapula");

    // Path actuators with the three kinds of points and a default from <defaults>.
    ASSERT_EQ(m.pathActuators.size(), 1u);
    const OpenSimPathActuator& m1 = m.pathActuators[0];
    EXPECT_EQ(m1.maxIsometricForce_N, 300);
    EXPECT_EQ(m1.pennationAngleAtOptimal_rad, 0.1);
    ASSERT_EQ(m1.pathPoints.size(), 3u);
    EXPECT_EQ(m1.pathPoints[1].kind, OpenSimPathPoint::Kind::Conditional);
    EXPECT_EQ(m1.pathPoints[1].frame, "/jointset/st/thorax_offset");
    EXPECT_EQ(m1.pathPoints[1].conditionCoordinate, "elev");
    EXPECT_EQ(m1.pathPoints[2].kind, OpenSimPathPoint::Kind::Moving);
    EXPECT_EQ(m1.pathPoints[2].frame, "/bodyset/scapula");
    EXPECT_EQ(m1.pathPoints[2].locationCoordinates[0], "elev");
    EXPECT_DOUBLE_EQ(m1.pathPoints[2].locationFunctions[0].calcValue(0.5), 0.02);
    EXPECT_DOUBLE_EQ(m1.pathPoints[2].locationFunctions[2].calcValue(0.5), 0.05);
    ASSERT_EQ(m1.wrapObjects.size(), 1u);
    EXPECT_EQ(m1.wrapObjects[0], "chest");

    // Wrap objects, constraints and other components.
    ASSERT_EQ(m.wrapObjects.size(), 2u);
    EXPECT_EQ(m.wrapObjects[1].radius_m, 0.025);
    EXPECT_TRUE(m.wrapObjects[0].dimensions_m.isApprox(Eigen::Vector3d(0.1, 0.2, 0.1)));
    ASSERT_EQ(m.constraints.size(), 2u);
    EXPECT_EQ(m.constraints[0].frame2, "/bodyset/scapula");
    EXPECT_TRUE(m.constraints[0].location1_m.isApprox(Eigen::Vector3d(0, 0.1, 0.1)));
    EXPECT_EQ(m.constraints[1].couplerFunction.calcValue(0.5), 1.0);
    ASSERT_EQ(m.otherComponents.size(), 2u);
    EXPECT_EQ(m.otherComponents[0].type, "CoordinateActuator");
    EXPECT_EQ(m.otherComponents[1].set, "ProbeSet");
}

const char* kOpenSim3 = R"(<?xml version="1.0"?>
<OpenSimDocument Version="30000"><Model name="old">
 <BodySet><objects>
  <Body name="ground"><mass>0</mass></Body>
  <Body name="humerus"><mass>2</mass><mass_center>0 -0.1 0</mass_center>
   <inertia_xx>0.01</inertia_xx><inertia_yy>0.002</inertia_yy><inertia_zz>0.01</inertia_zz>
   <inertia_xy>0</inertia_xy><inertia_xz>0</inertia_xz><inertia_yz>0</inertia_yz>
   <Joint><CustomJoint name="shoulder"><parent_body>ground</parent_body>
    <location_in_parent>0 1 0</location_in_parent><orientation_in_parent>0 0 0</orientation_in_parent>
    <location>0 0.02 0</location><orientation>0 0 0.5</orientation>
    <CoordinateSet><objects><Coordinate name="elv"><default_value>0.3</default_value></Coordinate></objects></CoordinateSet>
    <SpatialTransform><TransformAxis name="rotation1"><coordinates>elv</coordinates><axis>1 0 0</axis>
      <function><LinearFunction><coefficients>1 0</coefficients></LinearFunction></function></TransformAxis></SpatialTransform>
   </CustomJoint></Joint>
   <VisibleObject><geometry_files>humerus.vtp</geometry_files><scale_factors>1 1 1</scale_factors></VisibleObject>
  </Body>
 </objects></BodySet>
 <ForceSet><objects><Thelen2003Muscle name="delt"><GeometryPath><PathPointSet><objects>
   <PathPoint name="a"><location>0 0.9 0</location><body>ground</body></PathPoint>
   <PathPoint name="b"><location>0 -0.1 0</location><body>humerus</body></PathPoint>
 </objects></PathPointSet></GeometryPath><max_isometric_force>1000</max_isometric_force></Thelen2003Muscle></objects></ForceSet>
 <MarkerSet><objects><Marker name="EL"><body>humerus</body><location>0.02 -0.3 0</location></Marker></objects></MarkerSet>
</Model></OpenSimDocument>)";

TEST(OpenSimModelReader, ReadsOpenSim3Forms) {
    const OpenSimModel m = parseOpenSimModel(kOpenSim3, "old.osim");
    ASSERT_EQ(m.bodies.size(), 1u);  // ground is not a body
    EXPECT_EQ(m.getBody("humerus").inertia_kgm2[1], 0.002);
    ASSERT_EQ(m.joints.size(), 1u);
    const OpenSimJoint& j = m.joints[0];
    EXPECT_EQ(m.getFrame(j.parentFrame).parent, "/ground");
    EXPECT_EQ(m.getFrame(j.childFrame).parent, "/bodyset/humerus");
    EXPECT_TRUE(m.getFrame(j.parentFrame).translation_m.isApprox(Eigen::Vector3d(0, 1, 0)));
    EXPECT_EQ(m.getFrame(j.childFrame).orientation_rad.z(), 0.5);
    EXPECT_EQ(m.findCoordinate("elv")->defaultValue, 0.3);
    EXPECT_EQ(m.pathActuators.at(0).pathPoints.at(0).frame, "/ground");
    EXPECT_EQ(m.pathActuators.at(0).pathPoints.at(1).frame, "/bodyset/humerus");
    EXPECT_EQ(m.findMarker("EL")->frame, "/bodyset/humerus");
    ASSERT_EQ(m.meshes.size(), 1u);
    EXPECT_EQ(m.meshes[0].frame, "/bodyset/humerus");
}

// Expects an Error whose message contains every fragment.
void expectError(const std::string& xml, const std::vector<std::string>& fragments) {
    try {
        parseOpenSimModel(xml, "bad.osim");
        ADD_FAILURE() << "no error; expected '" << fragments.back() << "'";
    } catch (const Error& e) {
        for (const auto& f : fragments)
            EXPECT_NE(std::string(e.what()).find(f), std::string::npos)
                << e.what() << " lacks " << f;
    }
}

std::string replaced(const std::string& from, const std::string& to) {
    std::string s = kSmall;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

// "bad.osim:<line>:" of the first line of kSmall holding `fragment`.
std::string lineOf(const std::string& fragment) {
    const std::string s = kSmall;
    const std::size_t at = s.find(fragment);
    EXPECT_NE(at, std::string::npos) << fragment;
    return "bad.osim:" + std::to_string(1 + std::count(s.begin(), s.begin() + at, '\n')) + ":";
}

TEST(OpenSimModelReader, MalformedModelsGiveFileAndLine) {
    expectError(replaced("</BodySet>", "</BodySetX>"), {"bad.osim:", "not valid XML"});
    // A joint naming a body that is not there: the line of the offset frame referring to it.
    expectError(replaced("<socket_parent>../../../bodyset/scapula</socket_parent>",
                         "<socket_parent>/bodyset/scapulaX</socket_parent>"),
                {lineOf("<PhysicalOffsetFrame name=\"scapula_offset\">"),
                 "frame '/bodyset/scapulaX', which is not in the model"});
    expectError(replaced("<socket_child_frame>scapula_offset</socket_child_frame>",
                         "<socket_child_frame>humerus_offset</socket_child_frame>"),
                {lineOf("<CustomJoint name=\"st\">"),
                 "socket_child_frame refers to frame 'humerus_offset'"});
    expectError(replaced("<mass>20</mass>", "<mass>twenty</mass>"),
                {lineOf("<mass>20</mass>"), "<mass> must hold one number"});
    expectError(replaced("<mass>20</mass>", "<mass>-20</mass>"),
                {lineOf("<mass>20</mass>"), "negative mass"});
    expectError(replaced("<location>0.1 0.2 0.3</location>", "<location>0.1 0.2</location>"),
                {"bad.osim:", "<location> must hold 3 numbers, has 2"});
    expectError(replaced("<Body name=\"scapula\">", "<Body name=\"thorax\">"),
                {lineOf("<Body name=\"scapula\">"), "two bodies are named 'thorax'"});
    expectError(replaced("<socket_coordinate>/jointset/st/elev</socket_coordinate>",
                         "<socket_coordinate>/jointset/st/flex</socket_coordinate>"),
                {"bad.osim:", "coordinate '/jointset/st/flex'"});
    expectError(replaced("<coordinates>elev</coordinates>", "<coordinates>flex</coordinates>"),
                {"bad.osim:", "uses coordinate 'flex'"});
    expectError("<?xml version=\"1.0\"?><OpenSimDocument/>", {"bad.osim:1:", "no <Model>"});
    EXPECT_THROW(readOpenSimModel("/nonexistent/dir/model.osim"), Error);
}

// ---- the shared models ------------------------------------------------------------------

const fs::path kData = shellmuscle::test::getSharedDataDir();

struct Expected {
    const char* file;
    std::size_t bodies, joints, markers, muscles, meshesFound;
};

TEST(OpenSimModelReaderSharedData, ShoulderModelsLoad) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    const Expected models[] = {
        {"thoracoscapular-seth2019/TSM_subject_noWeight.osim", 7, 7, 24, 33, 7},
        {"thoracoscapular-seth2019/TSM_subject_2kgWeight.osim", 7, 7, 24, 33, 7},
        {"opensim-core-thoracoscapular/ThoracoscapularShoulderModel.osim", 7, 7, 21, 33, 7},
        {"das3-arm-model/das4_v4.osim", 30, 30, 15, 164, 6}};
    for (const auto& e : models) {
        SCOPED_TRACE(e.file);
        OpenSimReadOptions options;
        // The generic model's meshes live with the subject model.
        options.geometrySearchPaths.push_back((kData / "thoracoscapular-seth2019").string());
        const OpenSimModel m = readOpenSimModel((kData / e.file).string(), options);
        EXPECT_EQ(m.bodies.size(), e.bodies);
        EXPECT_EQ(m.joints.size(), e.joints);
        EXPECT_EQ(m.markers.size(), e.markers);
        EXPECT_EQ(m.pathActuators.size(), e.muscles);
        std::size_t found = 0;
        for (const auto& mesh : m.meshes)
            found += !mesh.resolvedPath.empty();
        EXPECT_EQ(found, e.meshesFound);
        // Missing mesh files are listed, one warning each.
        EXPECT_EQ(m.warnings.size(), m.meshes.size() - found);
        for (const auto& b : m.bodies)
            EXPECT_GE(b.mass_kg, 0.0) << b.name;
        for (const char* bone : {"thorax", "clavicle", "scapula", "humerus"}) {
            const OpenSimBody* b = m.findBody(bone);
            if (!b)
                b = m.findBody(std::string(bone) + "_r");
            ASSERT_NE(b, nullptr) << bone;
            EXPECT_GT(b->mass_kg, 0.0) << bone;
        }
        for (const auto& a : m.pathActuators) {
            EXPECT_GE(a.pathPoints.size(), 2u) << a.name;
            EXPECT_GT(a.maxIsometricForce_N, 0.0) << a.name;
            EXPECT_GT(a.optimalFiberLength_m, 0.0) << a.name;
            for (const auto& p : a.pathPoints)
                EXPECT_NE(m.findFrame(p.frame), nullptr) << a.name << " " << p.name;
        }
        for (const auto& marker : m.markers)
            EXPECT_NE(m.findFrame(marker.frame), nullptr) << marker.name;
    }
}

TEST(OpenSimModelReaderSharedData, ThoracoscapularDetails) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    const OpenSimModel m =
        readOpenSimModel((kData / "thoracoscapular-seth2019/TSM_subject_noWeight.osim").string());
    const OpenSimJoint* st = m.findJoint("scapulothoracic");
    ASSERT_NE(st, nullptr);
    EXPECT_EQ(st->type, "ScapulothoracicJoint");
    EXPECT_EQ(st->coordinates.size(), 4u);
    EXPECT_GT(st->ellipsoidRadii_m.minCoeff(), 0.05);
    EXPECT_EQ(m.findCoordinate("scapula_winging")->joint, "scapulothoracic");
    int moving = 0;
    for (const auto& a : m.pathActuators)
        for (const auto& p : a.pathPoints)
            moving += p.kind == OpenSimPathPoint::Kind::Moving;
    EXPECT_EQ(moving, 5);
    ASSERT_EQ(m.constraints.size(), 1u);
    EXPECT_EQ(m.constraints[0].type, "PointConstraint");
    EXPECT_EQ(m.otherComponents.size(), 17u);  // the coordinate actuators of the RMR version
    const OpenSimModel w =
        readOpenSimModel((kData / "thoracoscapular-seth2019/TSM_subject_2kgWeight.osim").string());
    EXPECT_GT(w.getBody("hand").mass_kg, m.getBody("hand").mass_kg + 1.5);
}

}  // namespace
}  // namespace shellmuscle
