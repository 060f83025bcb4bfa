// The spreading rule of imported muscle paths (OpenSimMuscleAttachments.h) on a synthetic model:
// a flat box "scapula", a sphere "humerus", a small box "clavicle" beside the straight path, a
// far "thorax" and a "forearm" without mesh.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>
#include <shellmuscle/bodies/model/ThoraxEllipsoidStandIn.h>
#include <shellmuscle/bodies/opensim/OpenSimMuscleAttachments.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>

#include "support/SharedData.h"
#include "support/ThoracoscapularTestModel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

namespace shellmuscle {
namespace {

constexpr double kTension = 0.35e6;  // the rule's default specific tension (Pa)

BoneDescription makeBone(const std::string& name, TriangleMesh mesh, const Eigen::Vector3d& p_T) {
    BoneDescription b;
    b.name = name;
    b.mesh = std::move(mesh);
    b.X_TB = Eigen::Isometry3d::Identity();
    b.X_TB.translation() = p_T;
    return b;
}

// Scapula: box of half extents 50 x 30 x 10 mm at the origin (top face z = 10 mm). Humerus:
// sphere of radius 20 mm centred at (80, 0, 30) mm, rotated so that its frame differs from T.
// Clavicle: 8 mm cube centred at (20, 0, 28) mm, 4 mm above the straight origin-insertion line.
ShoulderModelDescription makeModel() {
    ShoulderModelDescription model;
    model.name = "synthetic";
    model.bones.push_back(
        makeBone("thorax", MeshPrimitives::makeBox({0.05, 0.05, 0.05}), {0, 0, -0.3}));
    model.bones.push_back(
        makeBone("clavicle", MeshPrimitives::makeBox({0.004, 0.004, 0.004}), {0.02, 0, 0.028}));
    model.bones.push_back(makeBone("scapula", MeshPrimitives::makeBox({0.05, 0.03, 0.01}, 4),
                                   Eigen::Vector3d::Zero()));
    BoneDescription humerus =
        makeBone("humerus", MeshPrimitives::makeIcosphere(0.02, 4), {0.08, 0, 0.03});
    humerus.X_TB.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
    model.bones.push_back(humerus);
    model.bones.push_back(makeBone("forearm", TriangleMesh(), {0.2, 0, 0}));
    return model;
}

// The generator bones of the model with the exact mesh distance as both surfaces (no grids:
// the rule only measures); the forearm has no mesh and is left out.
std::vector<MuscleGeneratorBone> makeBones(const ShoulderModelDescription& model) {
    std::vector<MuscleGeneratorBone> bones;
    for (const auto& b : model.bones) {
        if (b.mesh.getNumTriangles() == 0)
            continue;
        auto exact = std::make_shared<const MeshSignedDistance>(b.mesh);
        bones.push_back({b.name, exact, b.X_TB, exact});
    }
    return bones;
}

OpenSimMuscleAttachmentRule makeRule(const ShoulderModelDescription& model,
                                     const OpenSimAttachmentOptions& options = {}) {
    return OpenSimMuscleAttachmentRule(model, makeBones(model), options);
}

const BoneDescription& boneOf(const ShoulderModelDescription& m, const std::string& name) {
    return m.getBone(name);
}

// A path from the scapula's top face at (-20, 0, 10) mm to the humeral point facing it.
MusclePathDescription makePath(const ShoulderModelDescription& model, double force_N) {
    MusclePathDescription path;
    path.name = "synthetic_muscle";
    path.maxIsometricForce_N = force_N;
    const Eigen::Vector3d insertion_T(0.06, 0, 0.03);
    path.pathPoints.push_back({"scapula", Eigen::Vector3d(-0.02, 0, 0.01)});
    path.pathPoints.push_back({"humerus", boneOf(model, "humerus").X_TB.inverse() * insertion_T});
    return path;
}

double polylineLength(const Eigen::Matrix3Xd& p) {
    double length = 0;
    for (int k = 0; k + 1 < p.cols(); ++k)
        length += (p.col(k + 1) - p.col(k)).norm();
    return length;
}

TEST(OpenSimMuscleAttachments, OriginCurveLiesOnTheFlatBoneWithThePcsaWidthAcrossTheLine) {
    const ShoulderModelDescription model = makeModel();
    const OpenSimMuscleAttachmentRule rule = makeRule(model);
    const double width = 0.03;  // sqrt(PCSA) with PCSA = 9 cm^2
    const OpenSimMuscleAttachments a = rule.spread(makePath(model, width * width * kTension));
    EXPECT_NEAR(a.pcsa_m2, width * width, 1e-15);
    EXPECT_NEAR(a.definition.pcsa_m2, width * width, 1e-15);
    EXPECT_NEAR(a.originWidth_m, width, 1e-12);
    EXPECT_FALSE(a.widthClamped);
    const Eigen::Matrix3Xd& c = a.definition.origin.p_B_m;
    ASSERT_EQ(c.cols(), rule.getOptions().numCurvePoints);
    const int mid = static_cast<int>(c.cols()) / 2, last = static_cast<int>(c.cols()) - 1;
    EXPECT_EQ(a.definition.origin.bone, "scapula");
    for (int k = 0; k < c.cols(); ++k)
        EXPECT_NEAR(c(2, k), 0.01, 1e-12) << "point " << k << " off the top face";
    // centred on the path point, straight across the line of action, as wide as the rule says
    EXPECT_LT((c.col(mid) - Eigen::Vector3d(-0.02, 0, 0.01)).norm(), 1e-12);
    EXPECT_NEAR(polylineLength(c), width, 1e-9);
    EXPECT_NEAR((c.col(last) - c.col(0)).norm(), width, 1e-9);
    const Eigen::Vector3d across = (c.col(last) - c.col(0)).normalized();
    EXPECT_LT(std::abs(across.dot(a.originDirection_G)), 1e-9);
    EXPECT_LT(std::abs(across.z()), 1e-9);  // tangent to the face
    const Eigen::Vector3d line = Eigen::Vector3d(0.08, 0, 0.02).normalized();
    EXPECT_LT((a.originDirection_G - line).norm(), 1e-12);
    EXPECT_LT((a.insertionDirection_G + line).norm(), 1e-12);
    EXPECT_NEAR(a.originProjection_m, 0.0, 1e-12);
}

TEST(OpenSimMuscleAttachments, StrengthIsThePcsaAndTheTendonShareOfTheLength) {
    const ShoulderModelDescription model = makeModel();
    const OpenSimMuscleAttachmentRule rule = makeRule(model);
    MusclePathDescription path = makePath(model, 0.03 * 0.03 * kTension);
    // no fibre length: the definition's default tendon fraction
    EXPECT_DOUBLE_EQ(rule.spread(path).definition.tendonFraction, 0.2);
    // L_ts / (L_ts + L_opt cos alpha) = 0.05 / (0.05 + 0.2 cos 60 deg) = 1/3
    path.tendonSlackLength_m = 0.05;
    path.optimalFiberLength_m = 0.2;
    path.pennationAngle_rad = M_PI / 3;
    const MuscleSegmentDefinition d = rule.spread(path).definition;
    EXPECT_NEAR(d.tendonFraction, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(d.pcsa_m2, 0.03 * 0.03, 1e-15);
    // a long tendon is bounded by maxTendonFraction
    path.tendonSlackLength_m = 2.0;
    EXPECT_DOUBLE_EQ(rule.spread(path).definition.tendonFraction,
                     rule.getOptions().maxTendonFraction);
    OpenSimAttachmentOptions wrong;
    wrong.maxTendonFraction = 0.9;
    EXPECT_THROW(makeRule(model, wrong), Error);
}

TEST(OpenSimMuscleAttachments, InsertionCurveFollowsTheCurvedBone) {
    const ShoulderModelDescription model = makeModel();
    const OpenSimMuscleAttachmentRule rule = makeRule(model);
    const double width = 0.03;
    const OpenSimMuscleAttachments a = rule.spread(makePath(model, width * width * kTension));
    EXPECT_NEAR(a.insertionWidth_m, 0.4 * width, 1e-12);
    const BoneDescription& humerus = boneOf(model, "humerus");
    const MeshSignedDistance surface(humerus.mesh);
    const Eigen::Matrix3Xd& c = a.definition.insertion.p_B_m;
    EXPECT_EQ(a.definition.insertion.bone, "humerus");
    for (int k = 0; k < c.cols(); ++k)
        EXPECT_LT(std::abs(surface.findSignedDistance(c.col(k)).distance_m), 1e-9) << k;
    // arc length within 2 % of the width (steps are projected chords on a faceted sphere)
    EXPECT_NEAR(polylineLength(c), a.insertionWidth_m, 0.02 * a.insertionWidth_m);
    // across the line of action, in T
    const int mid = static_cast<int>(c.cols()) / 2, last = static_cast<int>(c.cols()) - 1;
    const Eigen::Vector3d across_T = humerus.X_TB.linear() * (c.col(last) - c.col(0)).normalized();
    EXPECT_LT(std::abs(across_T.dot(a.insertionDirection_G)), 0.02);
    // centred on the path point, which lies on the sphere up to its faceting, up to the
    // smoothing of step 7 (50 um allowed)
    const Eigen::Vector3d p_B = humerus.X_TB.inverse() * Eigen::Vector3d(0.06, 0, 0.03);
    EXPECT_LT((c.col(mid) - p_B).norm(), a.insertionProjection_m + 5e-5);
    EXPECT_LT(a.insertionProjection_m, 2e-4);
    EXPECT_EQ(a.definition.shape, MuscleShape::BroadToNarrow);
}

TEST(OpenSimMuscleAttachments, ContactBonesAreThePathBonesAndTheBonesNearTheStraightPath) {
    const ShoulderModelDescription model = makeModel();
    const OpenSimMuscleAttachments a = makeRule(model).spread(makePath(model, 300));
    const std::vector<std::string> expected{"clavicle", "scapula", "humerus"};
    EXPECT_EQ(a.definition.contactBones, expected);
    OpenSimAttachmentOptions tight;
    tight.contactMargin_m = 2e-3;  // the clavicle is 4 mm from the line
    const OpenSimMuscleAttachments b = makeRule(model, tight).spread(makePath(model, 300));
    EXPECT_EQ(b.definition.contactBones, (std::vector<std::string>{"scapula", "humerus"}));
}

TEST(OpenSimMuscleAttachments, ViaPointSetsTheLineOfAction) {
    const ShoulderModelDescription model = makeModel();
    MusclePathDescription path = makePath(model, 300);
    // a via point straight above the origin: the origin's line of action is +z, so the curve
    // runs across it on the face, perpendicular to the direction to the insertion (x-z plane)
    path.pathPoints.insert(path.pathPoints.begin() + 1,
                           {"scapula", Eigen::Vector3d(-0.02, 0, 0.04)});
    const OpenSimMuscleAttachments a = makeRule(model).spread(path);
    EXPECT_LT((a.originDirection_G - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
    const Eigen::Matrix3Xd& c = a.definition.origin.p_B_m;
    const Eigen::Vector3d across = (c.col(8) - c.col(0)).normalized();
    EXPECT_NEAR(std::abs(across.y()), 1.0, 1e-9);
    // the insertion's line of action points back to the via point
    const Eigen::Vector3d back = (Eigen::Vector3d(-0.02, 0, 0.04) - Eigen::Vector3d(0.06, 0, 0.03));
    EXPECT_LT((a.insertionDirection_G - back.normalized()).norm(), 1e-12);
}

TEST(OpenSimMuscleAttachments, WidthsAreBoundedAndTheShapeFollowsThem) {
    const ShoulderModelDescription model = makeModel();
    const OpenSimMuscleAttachmentRule rule = makeRule(model);
    const OpenSimMuscleAttachments wide = rule.spread(makePath(model, 1e5));
    EXPECT_TRUE(wide.widthClamped);
    EXPECT_DOUBLE_EQ(wide.originWidth_m, rule.getOptions().maxWidth_m);
    EXPECT_NEAR(polylineLength(wide.definition.origin.p_B_m), rule.getOptions().maxWidth_m, 1e-9);
    EXPECT_EQ(wide.definition.shape, MuscleShape::BroadToBroad);  // 50 and 20 mm
    const OpenSimMuscleAttachments thin = rule.spread(makePath(model, 1.0));
    EXPECT_TRUE(thin.widthClamped);
    EXPECT_DOUBLE_EQ(thin.originWidth_m, rule.getOptions().minWidth_m);
    EXPECT_DOUBLE_EQ(thin.insertionWidth_m, rule.getOptions().minWidth_m);
    EXPECT_EQ(thin.definition.shape, MuscleShape::NarrowToNarrow);
}

// Largest angle (rad) between consecutive segments of a polyline.
double maxTurning(const Eigen::Matrix3Xd& p) {
    double largest = 0;
    for (int k = 1; k + 1 < p.cols(); ++k) {
        const Eigen::Vector3d a = (p.col(k) - p.col(k - 1)).normalized();
        const Eigen::Vector3d b = (p.col(k + 1) - p.col(k)).normalized();
        largest = std::max(largest, std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
    }
    return largest;
}

// On a coarse icosphere (facets about 6 mm across) the marched insertion curve turns at every
// facet edge it crosses; smoothing on the bone (step 7) spreads those corners, and the curve
// stays on the mesh and keeps its ends.
TEST(OpenSimMuscleAttachments, CurvesAreSmoothedOnTheBone) {
    ShoulderModelDescription model = makeModel();
    for (auto& b : model.bones)
        if (b.name == "humerus")
            b.mesh = MeshPrimitives::makeIcosphere(0.02, 2);
    const MusclePathDescription path = makePath(model, 0.03 * 0.03 * kTension);
    OpenSimAttachmentOptions rough;
    rough.curveSmoothingWidth_m = 0;
    const Eigen::Matrix3Xd marched = makeRule(model, rough).spread(path).definition.insertion.p_B_m;
    const Eigen::Matrix3Xd smoothed = makeRule(model).spread(path).definition.insertion.p_B_m;
    ASSERT_EQ(marched.cols(), smoothed.cols());
    const MeshSignedDistance surface(boneOf(model, "humerus").mesh);
    for (int k = 0; k < smoothed.cols(); ++k)
        EXPECT_LT(std::abs(surface.findSignedDistance(smoothed.col(k)).distance_m), 1e-9) << k;
    EXPECT_EQ((smoothed.col(0) - marched.col(0)).norm(), 0.0);
    EXPECT_EQ((smoothed.rightCols<1>() - marched.rightCols<1>()).norm(), 0.0);
    std::printf("largest turning between segments: marched %.4f rad, smoothed %.4f rad\n",
                maxTurning(marched), maxTurning(smoothed));
    EXPECT_GT(maxTurning(marched), 0.05);  // the facets are there to be smoothed
    EXPECT_LT(maxTurning(smoothed), 0.3 * maxTurning(marched));  // the corners are gone
    OpenSimAttachmentOptions negative;
    negative.curveSmoothingWidth_m = -1e-3;
    EXPECT_THROW(makeRule(model, negative), Error);
}

// A 50 mm insertion on top of the 20 mm humeral sphere, its line of action tangent to it (to a
// via point on the clavicle level with the top): spread across it, the curve would run 72
// degrees around the sphere each side; it is narrowed to where the normal has turned 60 degrees
// (arc 2 x 20.9 mm). The flat origin is not; without the limit (180 degrees) the full width is
// spread. (The origin is spread across its line of action here, step 5b off: the via point on
// the clavicle would otherwise lay it along the scapula, see OriginRunsAlongItsBoneToAViaPoint.)
TEST(OpenSimMuscleAttachments, CurvesAreNarrowedWhereTheBoneTurnsAway) {
    const ShoulderModelDescription model = makeModel();
    OpenSimAttachmentOptions options;
    options.originAlongBoneToVia = false;
    options.insertionWidthRatio = 1.0;
    MusclePathDescription path = makePath(model, 1e5);
    path.pathPoints.back().p_B_m =
        boneOf(model, "humerus").X_TB.inverse() * Eigen::Vector3d(0.08, 0, 0.05);
    path.pathPoints.insert(
        path.pathPoints.begin() + 1,
        {"clavicle", boneOf(model, "clavicle").X_TB.inverse() * Eigen::Vector3d(0.0, 0, 0.05)});
    const OpenSimMuscleAttachments a = makeRule(model, options).spread(path);
    EXPECT_FALSE(a.originNarrowed);
    EXPECT_DOUBLE_EQ(a.originWidth_m, options.maxWidth_m);
    EXPECT_TRUE(a.insertionNarrowed);
    const double arc = 2 * (M_PI / 3) * 0.02;
    EXPECT_NEAR(a.insertionWidth_m, arc, 1.5e-3);
    const MeshSignedDistance surface(boneOf(model, "humerus").mesh);
    const Eigen::Matrix3Xd& c = a.definition.insertion.p_B_m;
    const Eigen::Vector3d middle = surface.findSignedDistance(c.col(c.cols() / 2)).n_B;
    for (int k = 0; k < c.cols(); ++k)
        EXPECT_GT(surface.findSignedDistance(c.col(k)).n_B.dot(middle), std::cos(M_PI / 3) - 0.03)
            << "point " << k;
    // chords of the march steps, projected onto the faceted sphere
    EXPECT_NEAR(polylineLength(c), a.insertionWidth_m, 0.03 * a.insertionWidth_m);
    options.maxNormalTurn_rad = M_PI;
    const OpenSimMuscleAttachments full = makeRule(model, options).spread(path);
    EXPECT_FALSE(full.insertionNarrowed);
    EXPECT_DOUBLE_EQ(full.insertionWidth_m, options.maxWidth_m);
    options.maxNormalTurn_rad = 0;
    EXPECT_THROW(makeRule(model, options), Error);
}

// Step 5b on a rod: a "clavicle" box 60 x 10 x 10 mm (x from -30 to 30 mm), a "scapula" box
// beyond its +x end and a humeral sphere below. The origin sits on the rod's top face at
// x = -10 mm, the next point is a via point above the scapula, 6 mm over the rod's top. The origin
// curve runs along the top face from the origin point to the rod's end (40 mm) when the PCSA
// width allows it, else for the PCSA width; with step 5b off, with the via point straight above
// the origin, or with the via point on the origin's own bone, it is spread across the line of
// action as before.
TEST(OpenSimMuscleAttachments, OriginRunsAlongItsBoneToAViaPoint) {
    ShoulderModelDescription model;
    model.name = "rod";
    model.bones.push_back(
        makeBone("clavicle", MeshPrimitives::makeBox({0.03, 0.005, 0.005}, 4), {0, 0, 0}));
    model.bones.push_back(
        makeBone("scapula", MeshPrimitives::makeBox({0.01, 0.02, 0.01}), {0.045, 0, -0.01}));
    model.bones.push_back(
        makeBone("humerus", MeshPrimitives::makeIcosphere(0.02, 4), {0.05, 0, -0.06}));
    MusclePathDescription path;
    path.name = "rod_muscle";
    path.pathPoints.push_back({"clavicle", Eigen::Vector3d(-0.01, 0, 0.005)});
    path.pathPoints.push_back({"scapula", Eigen::Vector3d(0.0, 0, 0.021)});  // (45, 0, 11) mm
    path.pathPoints.push_back({"humerus", Eigen::Vector3d(0.0, 0, -0.02)});
    const auto spreadWith = [&](double width_m, bool along) {
        OpenSimAttachmentOptions options;
        options.originAlongBoneToVia = along;
        MusclePathDescription p = path;
        p.maxIsometricForce_N = width_m * width_m * options.specificTension_Pa;
        return makeRule(model, options).spread(p);
    };
    const OpenSimMuscleAttachments a = spreadWith(0.045, true);
    EXPECT_TRUE(a.originAlongBone);
    EXPECT_FALSE(a.originNarrowed);
    const Eigen::Matrix3Xd& c = a.definition.origin.p_B_m;
    ASSERT_EQ(c.cols(), 33);
    for (int k = 0; k < c.cols(); ++k) {
        EXPECT_NEAR(c(2, k), 0.005, 1e-12) << "point " << k << " off the top face";
        EXPECT_NEAR(c(1, k), 0.0, 1e-12) << "point " << k << " off the segment's course";
        if (k > 0)
            EXPECT_GT(c(0, k), c(0, k - 1)) << "point " << k;
    }
    EXPECT_LT((c.col(0) - Eigen::Vector3d(-0.01, 0, 0.005)).norm(), 1e-12);
    EXPECT_NEAR(c(0, 32), 0.03, 1e-9);  // the rod's end
    EXPECT_NEAR(a.originWidth_m, 0.04, 1e-9);
    EXPECT_NEAR(polylineLength(c), 0.04, 1e-9);
    EXPECT_EQ(a.definition.shape, MuscleShape::BroadToBroad);  // 40 mm and 0.4 x 45 = 18 mm

    const OpenSimMuscleAttachments shorter = spreadWith(0.025, true);
    EXPECT_TRUE(shorter.originAlongBone);
    EXPECT_NEAR(shorter.originWidth_m, 0.025, 1e-9);
    EXPECT_NEAR(shorter.definition.origin.p_B_m(0, 32), 0.015, 1e-9);

    const OpenSimMuscleAttachments across = spreadWith(0.045, false);
    EXPECT_FALSE(across.originAlongBone);
    const Eigen::Matrix3Xd& d = across.definition.origin.p_B_m;
    EXPECT_NEAR(std::abs(d(1, 32) - d(1, 0)), 0.01, 1e-9);  // across the 10 mm top face
    EXPECT_LT(std::abs(d(0, 32) - d(0, 0)), 1e-9);

    // a via point on the scapula straight above the origin: the projected segment does not
    // advance (shorter than minWidth_m), so the origin is spread across the line as in step 5
    path.pathPoints[1] = {"scapula", Eigen::Vector3d(-0.055, 0, 0.035)};  // (-10, 0, 25) mm
    const OpenSimMuscleAttachments above = spreadWith(0.045, true);
    EXPECT_FALSE(above.originAlongBone);
    EXPECT_LT(std::abs(above.definition.origin.p_B_m(2, 32) - 0.005), 1e-12);

    path.pathPoints[1] = {"clavicle", Eigen::Vector3d(0.02, 0, 0.011)};
    const OpenSimMuscleAttachments sameBone = spreadWith(0.045, true);
    EXPECT_FALSE(sameBone.originAlongBone);
    EXPECT_LT(
        std::abs(sameBone.definition.origin.p_B_m(0, 32) - sameBone.definition.origin.p_B_m(0, 0)),
        1e-9);
}

TEST(OpenSimMuscleAttachments, SpreadingIsDeterministic) {
    const ShoulderModelDescription model = makeModel();
    const OpenSimMuscleAttachments a = makeRule(model).spread(makePath(model, 500));
    const OpenSimMuscleAttachments b = makeRule(model).spread(makePath(model, 500));
    EXPECT_EQ(a.definition.origin.p_B_m, b.definition.origin.p_B_m);
    EXPECT_EQ(a.definition.insertion.p_B_m, b.definition.insertion.p_B_m);
}

void expectError(const OpenSimMuscleAttachmentRule& rule, const MusclePathDescription& path,
                 const std::string& fragment) {
    try {
        rule.spread(path);
        ADD_FAILURE() << "no error, expected one containing '" << fragment << "'";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(path.name), std::string::npos) << e.what();
    }
}

TEST(OpenSimMuscleAttachments, BadPathsGiveClearErrors) {
    const ShoulderModelDescription model = makeModel();
    const OpenSimMuscleAttachmentRule rule = makeRule(model);
    MusclePathDescription unknown = makePath(model, 300);
    unknown.pathPoints[1].bone = "femur";
    expectError(rule, unknown, "unknown bone 'femur'");
    MusclePathDescription single = makePath(model, 300);
    single.pathPoints.pop_back();
    expectError(rule, single, "has 1 point(s)");
    MusclePathDescription far = makePath(model, 300);
    far.pathPoints[0].p_B_m = Eigen::Vector3d(-0.02, 0, 0.05);  // 40 mm above the face
    expectError(rule, far, "40.0 mm from the bone surface");
    MusclePathDescription noMesh = makePath(model, 300);
    noMesh.pathPoints[1] = {"forearm", Eigen::Vector3d::Zero()};
    expectError(rule, noMesh, "'forearm', which has no surface");
    MusclePathDescription coincident = makePath(model, 300);
    coincident.pathPoints[1] = {"scapula", Eigen::Vector3d(-0.0205, 0, 0.01)};
    expectError(rule, coincident, "coincide");
    EXPECT_THROW(rule.spreadPaths({"absent"}), Error);
    OpenSimAttachmentOptions even;
    even.numCurvePoints = 8;
    EXPECT_THROW(makeRule(model, even), Error);
    OpenSimAttachmentOptions noTension;
    noTension.specificTension_Pa = 0;
    EXPECT_THROW(makeRule(model, noTension), Error);
}

TEST(OpenSimMuscleAttachments, SpreadPathsUsesTheModelsPathsByName) {
    ShoulderModelDescription model = makeModel();
    model.musclePaths.push_back(makePath(model, 300));
    const OpenSimMuscleAttachmentRule rule = makeRule(model);
    const auto all = rule.spreadPaths();
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(all[0].definition.name, "synthetic_muscle");
    EXPECT_EQ(rule.spreadPaths({"synthetic_muscle"}).size(), 1u);
}

// The thoracoscapular subject model (shared data, skipped when absent): its meshes are all open,
// so the bones are closed offset surfaces (thorax: the ellipsoid stand-in); the cuff and deltoid
// paths spread into curves on them.
TEST(OpenSimMuscleAttachments, ThoracoscapularPathsToTheHumerusSpreadOntoTheBones) {
    const std::filesystem::path file = tsmtest::getModelFile();
    SHELLMUSCLE_REQUIRE_SHARED_DATA(file);
    const ShoulderModelDescription model = OpenSimShoulderImporter().importFile(file.string());
    std::vector<std::string> notes;
    const std::vector<MuscleGeneratorBone> bones = makeImportedMuscleGeneratorBones(model, &notes);
    for (const auto& n : notes)
        std::printf("note: %s\n", n.c_str());
    // every mesh is open: offset surfaces for clavicle, scapula and humerus (the forearm's two
    // bones give two components and are left out), the ellipsoid for the thorax
    for (const char* name : {"clavicle", "scapula", "humerus"})
        EXPECT_TRUE(std::any_of(bones.begin(), bones.end(), [&](const auto& b) {
            return b.name == name;
        })) << name;
    EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
        return n.find("ThoraxEllipsoidStandIn") != std::string::npos;
    }));
    const OpenSimMuscleAttachmentRule rule(model, bones);
    const auto surfaceOf = [&](const std::string& name) {
        for (const auto& b : bones)
            if (b.name == name)
                return b.getMeasureSurface();
        return static_cast<const ContactSurface*>(nullptr);
    };
    // the rotator cuff and deltoid elements (the generation suite's set)
    const std::set<std::string> names = {
        "Supraspinatus_A",      "Supraspinatus_P",     "Infraspinatus_S",    "Infraspinatus_I",
        "TeresMinor",           "Subscapularis_S",     "Subscapularis_M",    "Subscapularis_I",
        "DeltoideusClavicle_A", "DeltoideusScapula_M", "DeltoideusScapula_P"};
    int count = 0;
    for (const auto& path : model.musclePaths) {
        if (!names.count(path.name))
            continue;
        ++count;
        EXPECT_EQ(path.pathPoints.back().bone, "humerus") << path.name;
        const OpenSimMuscleAttachments a = rule.spread(path);
        for (const auto* curve : {&a.definition.origin, &a.definition.insertion}) {
            const ContactSurface* surface = surfaceOf(curve->bone);
            ASSERT_NE(surface, nullptr) << curve->bone;
            for (int k = 0; k < curve->p_B_m.cols(); ++k)
                EXPECT_LT(std::abs(surface->findSignedDistance(curve->p_B_m.col(k)).distance_m),
                          1e-9)
                    << path.name << " " << curve->bone << " point " << k;
        }
        EXPECT_GE(a.definition.contactBones.size(), 2u) << path.name;
        // step 5b: only the clavicular deltoid has a via point on another bone than its origin
        // (in front of the acromion); its origin runs along the clavicle to its lateral end
        EXPECT_EQ(a.originAlongBone, path.name == "DeltoideusClavicle_A") << path.name;
        std::string contact;
        for (const auto& b : a.definition.contactBones)
            contact += " " + b;
        std::printf(
            "%-26s F %7.1f N  widths %4.1f / %4.1f mm  projection %4.1f / %4.1f mm  %s"
            "  contact%s\n",
            path.name.c_str(), path.maxIsometricForce_N, a.originWidth_m * 1e3,
            a.insertionWidth_m * 1e3, a.originProjection_m * 1e3, a.insertionProjection_m * 1e3,
            getMuscleShapeName(a.definition.shape), contact.c_str());
    }
    EXPECT_EQ(count, 11);  // cuff (8 elements) and deltoid (3)
}

// The thorax the thoracoscapular muscles touch (shared data, skipped when absent; the rest pose
// of the generation suite, 0 degrees of elevation): the plain stand-in ellipsoid holds most of
// the clavicle and lies 20-26 mm in front of the upper sternum; the muscle surface (the
// ellipsoid cut by its lowered copy) leaves the clavicle and the scapula outside, follows the
// sternum, and the sternal head of the pectoralis major spreads onto it.
TEST(OpenSimMuscleAttachments, ThoracoscapularThoraxLeavesTheGirdleOutsideAndFitsTheSternum) {
    const std::filesystem::path file = tsmtest::getModelFile();
    SHELLMUSCLE_REQUIRE_SHARED_DATA(file);
    const ShoulderModelDescription model = tsmtest::importAtZeroElevation(file);
    const ThoraxEllipsoidStandIn standIn = ThoraxEllipsoidStandIn::calcFromDescription(model);
    EXPECT_GT(standIn.muscleShift_m, 0.05);
    EXPECT_LT(standIn.muscleShift_m, 0.1);
    // clavicle and scapula: inside the plain ellipsoid, >= 2 mm outside the muscle surface
    int insideEllipsoid = 0;
    for (const char* name : {bone::kClavicle, bone::kScapula}) {
        const BoneDescription& b = model.getBone(name);
        for (int k = 0; k < b.mesh.vertices_m.cols(); ++k) {
            const Eigen::Vector3d p = b.X_TB * Eigen::Vector3d(b.mesh.vertices_m.col(k));
            insideEllipsoid += standIn.surface->findSignedDistance(p).distance_m < 0;
            EXPECT_GE(standIn.muscleSurface->findSignedDistance(p).distance_m, 2e-3 - 1e-12)
                << name << " vertex " << k;
        }
    }
    EXPECT_GT(insideEllipsoid, 100);
    // the front of the sternum (the most anterior thorax vertex within 15 mm of the midline,
    // every 20 mm from 20 to 180 mm below the thorax origin) within 3 mm of the muscle surface
    const TriangleMesh& thorax = model.getBone(bone::kThorax).mesh;
    double worstEllipsoid = 0;
    for (int level = 1; level <= 9; ++level) {
        const double y = -0.02 * level;
        Eigen::Vector3d front(-1, 0, 0);
        for (int k = 0; k < thorax.vertices_m.cols(); ++k) {
            const Eigen::Vector3d v = thorax.vertices_m.col(k);
            if (std::abs(v.y() - y) < 0.01 && std::abs(v.z()) < 0.015 && v.x() > front.x())
                front = v;
        }
        ASSERT_GT(front.x(), -1) << "no sternum vertex at y = " << y;
        EXPECT_LT(std::abs(standIn.muscleSurface->findSignedDistance(front).distance_m), 3e-3)
            << "y = " << y;
        worstEllipsoid = std::max(worstEllipsoid,
                                  std::abs(standIn.surface->findSignedDistance(front).distance_m));
    }
    EXPECT_GT(worstEllipsoid, 0.02);
    // the generator's thorax is the muscle surface; the sternal head spreads (its sternum point
    // lies deeper inside the plain ellipsoid than the projection limit) and the clavicular heads'
    // curves lie outside the thorax
    const std::vector<MuscleGeneratorBone> bones = makeImportedMuscleGeneratorBones(model);
    const auto thoraxBone = std::find_if(bones.begin(), bones.end(),
                                         [](const auto& b) { return b.name == bone::kThorax; });
    ASSERT_NE(thoraxBone, bones.end());
    const Eigen::Vector3d probe(0.05, -0.05, 0.02);
    EXPECT_EQ(thoraxBone->getMeasureSurface()->findSignedDistance(probe).distance_m,
              standIn.muscleSurface->findSignedDistance(probe).distance_m);
    const OpenSimMuscleAttachmentRule rule(model, bones);
    const OpenSimMuscleAttachments sternal = rule.spreadPaths({"PectoralisMajorThorax_M"}).front();
    EXPECT_LT(sternal.originProjection_m, 0.01);
    for (const char* name : {"PectoralisMajorClavicle_S", "DeltoideusClavicle_A"}) {
        const OpenSimMuscleAttachments a = rule.spreadPaths({name}).front();
        ASSERT_EQ(a.definition.origin.bone, bone::kClavicle) << name;
        const Eigen::Isometry3d& X_TC = model.getBone(bone::kClavicle).X_TB;
        for (int k = 0; k < a.definition.origin.p_B_m.cols(); ++k)
            EXPECT_GT(
                standIn.muscleSurface
                    ->findSignedDistance(X_TC * Eigen::Vector3d(a.definition.origin.p_B_m.col(k)))
                    .distance_m,
                0)
                << name << " origin point " << k;
    }
}

}  // namespace
}  // namespace shellmuscle
