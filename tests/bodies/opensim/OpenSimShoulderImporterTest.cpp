// The OpenSim shoulder importer on the shared models: landmark distances equal the .osim ones,
// ISB frames are what Wu et al. (2005) define, bones sit in plausible places, merged mass
// properties, joint centres, glenoid, muscle paths and the list of unused elements.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimKinematics.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>

#include "support/SharedData.h"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {
namespace {

namespace fs = std::filesystem;
const fs::path kData = shellmuscle::test::getSharedDataDir();
const std::string kSubject =
    (kData / "thoracoscapular-seth2019/TSM_subject_noWeight.osim").string();
const std::string kSubject2kg =
    (kData / "thoracoscapular-seth2019/TSM_subject_2kgWeight.osim").string();
const std::string kGeneric =
    (kData / "opensim-core-thoracoscapular/ThoracoscapularShoulderModel.osim").string();
const std::string kDas = (kData / "das3-arm-model/das4_v4.osim").string();

OpenSimShoulderImportOptions withGenericGeometry() {
    OpenSimShoulderImportOptions options;
    options.readOptions.geometrySearchPaths.push_back(
        (kData / "thoracoscapular-seth2019").string());
    return options;
}

bool hasWarning(const ShoulderModelDescription& d, const std::string& fragment) {
    for (const auto& w : d.warnings)
        if (w.find(fragment) != std::string::npos)
            return true;
    return false;
}

Eigen::Vector3d inThorax(const ShoulderModelDescription& d, const std::string& bone,
                         const std::string& landmark) {
    const BoneDescription& b = d.getBone(bone);
    return b.X_TB * b.landmarks_B_m.at(landmark);
}

void expectRigidTransform(const Eigen::Isometry3d& X) {
    EXPECT_LT((X.linear().transpose() * X.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
}

// Every pair of markers on the same OpenSim body keeps its .osim distance in the description.
void expectMarkerDistancesKept(const std::string& file,
                               const OpenSimShoulderImportOptions& options) {
    const OpenSimModel model = readOpenSimModel(file, options.readOptions);
    const ShoulderModelDescription d = OpenSimShoulderImporter(options).importModel(model);
    const std::map<std::string, std::string> boneOf = {
        {"thorax", "thorax"},     {"clavicle", "clavicle"},   {"scapula", "scapula"},
        {"humerus", "humerus"},   {"clavicle_r", "clavicle"}, {"scapula_r", "scapula"},
        {"humerus_r", "humerus"}, {"ulna", "forearm"},        {"ulna_r", "forearm"},
        {"radius", "forearm"},    {"radius_r", "forearm"}};
    int pairs = 0;
    for (const auto& a : model.markers)
        for (const auto& b : model.markers) {
            if (a.name >= b.name || a.frame != b.frame)
                continue;
            const std::string body = model.getFrame(a.frame).name;
            if (!boneOf.count(body))
                continue;
            const BoneDescription& bone = d.getBone(boneOf.at(body));
            const double reference = (a.location_m - b.location_m).norm();
            const double imported =
                (bone.landmarks_B_m.at(a.name) - bone.landmarks_B_m.at(b.name)).norm();
            EXPECT_NEAR(imported, reference, 1e-12 * std::max(1.0, reference))
                << a.name << "-" << b.name;
            ++pairs;
        }
    EXPECT_GT(pairs, 10);
}

TEST(OpenSimShoulderImporter, MarkerDistancesOnABodyAreKept) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    expectMarkerDistancesKept(kSubject, {});
    expectMarkerDistancesKept(kGeneric, withGenericGeometry());
    expectMarkerDistancesKept(kDas, {});
}

TEST(OpenSimShoulderImporter, IsbFramesFollowTheirDefinitions) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    for (const std::string& file : {kSubject, kDas}) {
        SCOPED_TRACE(file);
        const ShoulderModelDescription d = OpenSimShoulderImporter().importFile(file);
        for (const auto& b : d.bones)
            expectRigidTransform(b.X_TB);
        const auto& thorax = d.getBone(bone::kThorax).landmarks_B_m;
        EXPECT_LT(thorax.at("IJ").norm(), 1e-12);
        EXPECT_TRUE(d.getBone(bone::kThorax).X_TB.isApprox(Eigen::Isometry3d::Identity(), 1e-12));
        // y along mid(PX,T8) -> mid(IJ,C7); z normal to the plane (IJ, C7, mid(PX,T8)).
        const Eigen::Vector3d up =
            0.5 * (thorax.at("IJ") + thorax.at("C7")) - 0.5 * (thorax.at("PX") + thorax.at("T8"));
        EXPECT_NEAR(up.normalized().y(), 1.0, 1e-12);
        EXPECT_NEAR(thorax.at("C7").z(), 0.0, 1e-12);
        EXPECT_NEAR((0.5 * (thorax.at("PX") + thorax.at("T8"))).z(), 0.0, 1e-12);
        EXPECT_LT(thorax.at("C7").x(), -0.05);  // posterior
        EXPECT_GT(thorax.at("PX").x(), 0.0);    // anterior
        EXPECT_LT(thorax.at("PX").y(), -0.1);   // below IJ
        // Clavicle: origin SC, z towards AC.
        const auto& clavicle = d.getBone(bone::kClavicle).landmarks_B_m;
        EXPECT_LT(clavicle.at("SC").norm(), 1e-12);
        EXPECT_LT(clavicle.at("AC").head<2>().norm(), 1e-12);
        EXPECT_GT(clavicle.at("AC").z(), 0.1);
        // Scapula: origin AA, TS on -z, AI in the y-z plane below.
        const auto& scapula = d.getBone(bone::kScapula).landmarks_B_m;
        EXPECT_LT(scapula.at("AA").norm(), 1e-12);
        EXPECT_LT(scapula.at("TS").head<2>().norm(), 1e-12);
        EXPECT_LT(scapula.at("TS").z(), -0.08);
        EXPECT_NEAR(scapula.at("AI").x(), 0.0, 1e-12);
        EXPECT_LT(scapula.at("AI").y(), -0.08);
        // Humerus: origin GH, EL and EM in the y-z plane, EL lateral (+z), both below.
        const auto& humerus = d.getBone(bone::kHumerus).landmarks_B_m;
        EXPECT_LT(humerus.at("GH").norm(), 1e-12);
        EXPECT_NEAR(humerus.at("EL").x(), 0.0, 1e-12);
        EXPECT_NEAR(humerus.at("EM").x(), 0.0, 1e-12);
        EXPECT_GT(humerus.at("EL").z(), 0.0);
        EXPECT_LT(humerus.at("EM").z(), 0.0);
        EXPECT_NEAR(humerus.at("EL").y(), humerus.at("EM").y(), 0.02);
        EXPECT_LT(humerus.at("EL").y(), -0.2);
    }
    // DAS3 has US and RS: the forearm has its ISB frame too.
    const ShoulderModelDescription das = OpenSimShoulderImporter().importFile(kDas);
    const auto& forearm = das.getBone(bone::kForearm).landmarks_B_m;
    EXPECT_LT(forearm.at("US").norm(), 1e-12);
    EXPECT_NEAR(forearm.at("RS").x(), 0.0, 1e-12);
    EXPECT_GT(forearm.at("RS").z(), 0.0);
}

TEST(OpenSimShoulderImporter, BonesAndLandmarksInPlausiblePlaces) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    using Landmarks = std::vector<std::pair<std::string, std::string>>;
    const Landmarks all = {{"thorax", "IJ"},  {"scapula", "AA"}, {"scapula", "TS"},
                           {"scapula", "AI"}, {"humerus", "EL"}, {"humerus", "EM"}};
    // DAS3's scapula landmarks (DSEM, Klein Breteler 1999) lie 3.5-4 cm off its scapula mesh and
    // its SC marker 3 cm from the SC joint: the data are inconsistent there, so those checks are
    // left out for DAS3.
    const Landmarks dasOk = {{"thorax", "IJ"}, {"humerus", "EL"}, {"humerus", "EM"}};
    const struct {
        std::string file;
        OpenSimShoulderImportOptions options;
        Landmarks onMesh;
        double scTolerance_m;
    } cases[] = {{kSubject, {}, all, 0.01},
                 {kGeneric, withGenericGeometry(), all, 0.01},
                 {kDas, {}, dasOk, 0.035}};
    for (const auto& c : cases) {
        const std::string& file = c.file;
        const OpenSimShoulderImportOptions& options = c.options;
        SCOPED_TRACE(file);
        const ShoulderModelDescription d = OpenSimShoulderImporter(options).importFile(file);
        ASSERT_EQ(d.bones.size(), 5u);
        for (const auto& b : d.bones) {
            EXPECT_GT(b.mass_kg, 0.1) << b.name;
            EXPECT_GT(b.mesh.getNumTriangles(), 300) << b.name;
            // Inertia about the centre of mass: symmetric, positive.
            EXPECT_LT((b.I_BCom_kgm2 - b.I_BCom_kgm2.transpose()).norm(), 1e-15);
            EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(b.I_BCom_kgm2)
                          .eigenvalues()
                          .minCoeff(),
                      0.0);
        }
        // Right shoulder in the thorax frame (x forward, y up, z right).
        const Eigen::Vector3d ac = inThorax(d, bone::kClavicle, "AC");
        const Eigen::Vector3d aa = inThorax(d, bone::kScapula, "AA");
        const Eigen::Vector3d gh = inThorax(d, bone::kHumerus, "GH");
        const Eigen::Vector3d el = inThorax(d, bone::kHumerus, "EL");
        const Eigen::Vector3d ts = inThorax(d, bone::kScapula, "TS");
        EXPECT_GT(ac.z(), 0.11);
        EXPECT_LT(ac.z(), 0.2);
        EXPECT_GT(aa.z(), ac.z());  // the acromial angle lies lateral of the AC joint
        EXPECT_LT(ts.x(), -0.1);    // the scapula lies on the back
        EXPECT_GT(gh.z(), 0.12);
        EXPECT_LT(gh.y(), ac.y());  // GH below the AC joint
        EXPECT_GT((el - gh).norm(), 0.22);
        EXPECT_LT((el - gh).norm(), 0.35);
        EXPECT_LT(el.y(), gh.y() - 0.15);  // arm hanging down
        // Meshes surround their landmarks: each bony landmark within 2 cm of its bone's mesh
        // (the thoracoscapular markers are skin markers).
        for (const auto& [bone, name] : c.onMesh) {
            const BoneDescription& b = d.getBone(bone);
            const Eigen::Vector3d p = b.landmarks_B_m.at(name);
            const double nearest = (b.mesh.vertices_m.colwise() - p).colwise().norm().minCoeff();
            EXPECT_LT(nearest, 0.02) << bone << " " << name;
        }
        // Joint centres: both sides coincide at rest.
        for (const auto* j : {&d.sternoclavicular, &d.acromioclavicular}) {
            const Eigen::Vector3d parent = d.getBone(j->parent).X_TB * j->p_ParentCentre_m;
            const Eigen::Vector3d child = d.getBone(j->child).X_TB * j->p_ChildCentre_m;
            EXPECT_LT((parent - child).norm(), 1e-12) << j->name;
        }
        EXPECT_LT((inThorax(d, bone::kClavicle, "SC") -
                   d.getBone(bone::kClavicle).X_TB * d.sternoclavicular.p_ChildCentre_m)
                      .norm(),
                  c.scTolerance_m);
        EXPECT_LT(
            (d.getBone(bone::kClavicle).X_TB * d.acromioclavicular.p_ParentCentre_m - ac).norm(),
            0.03);
        const Eigen::Vector3d elbowH = d.getBone(bone::kHumerus).X_TB * d.elbow.p_HCentre_m;
        const Eigen::Vector3d elbowF = d.getBone(bone::kForearm).X_TB * d.elbow.p_ForearmCentre_m;
        EXPECT_LT((elbowH - elbowF).norm(), 1e-12);
        EXPECT_LT((elbowH - 0.5 * (el + inThorax(d, bone::kHumerus, "EM"))).norm(), 0.03);
        EXPECT_NEAR(d.elbow.axis_H.norm(), 1.0, 1e-12);
        EXPECT_GT(std::abs(d.elbow.axis_H.z()), 0.9);  // about the epicondyle line
        const Eigen::Vector3d hand = d.getBone(bone::kForearm).X_TB * d.elbow.p_ForearmHand_m;
        EXPECT_LT(hand.y(), elbowH.y() - 0.2);
        // Glenoid and humeral head: the head sits on the glenoid.
        const Eigen::Vector3d ghSc = d.getBone(bone::kScapula).X_TB.inverse() * gh;
        const double gap = (ghSc - d.glenoid.p_ScCentre_m).norm();
        EXPECT_GT(gap, 0.5 * d.humeralHead.radius_m);
        EXPECT_LT(gap, 1.6 * d.humeralHead.radius_m);
        EXPECT_NEAR(d.glenoid.n_ScNormal.norm(), 1.0, 1e-12);
        EXPECT_NEAR(d.glenoid.e_ScSuperior.dot(d.glenoid.n_ScNormal), 0.0, 1e-12);
        EXPECT_GT(d.glenoid.n_ScNormal.z(), 0.8);     // facing laterally in the scapula frame
        EXPECT_GT(d.glenoid.e_ScSuperior.y(), 0.95);  // superior
        EXPECT_GT(d.humeralHead.radius_m, 0.018);
        EXPECT_LT(d.humeralHead.radius_m, 0.03);
        for (double r :
             {d.glenoid.rimRadiusSuperiorInferior_m, d.glenoid.rimRadiusAnteriorPosterior_m}) {
            EXPECT_GE(r, 0.008);
            EXPECT_LE(r, 0.03);
        }
        EXPECT_GT(d.glenoid.rimRadiusSuperiorInferior_m, d.glenoid.rimRadiusAnteriorPosterior_m);
        // Scapulothoracic contact points on the scapula, near the thorax.
        EXPECT_GE(d.scapulothoracic.p_ScPoints_m.size(), 10u);
        // Conoid and trapezoid from the rule: clavicle to scapula, a few centimetres long.
        ASSERT_EQ(d.ligaments.size(), 2u);
        for (const auto& l : d.ligaments) {
            EXPECT_EQ(l.origin.bone, bone::kClavicle);
            EXPECT_EQ(l.insertion.bone, bone::kScapula);
            EXPECT_GT(l.restLength_m, 0.005) << l.name;
            EXPECT_LT(l.restLength_m, 0.05) << l.name;
            EXPECT_GT(l.stiffness_Npm, 0.0);
        }
    }
}

TEST(OpenSimShoulderImporter, ForearmMassPropertiesMergeByParallelAxes) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    const OpenSimModel model = readOpenSimModel(kSubject);
    const ShoulderModelDescription d = OpenSimShoulderImporter().importModel(model);
    // Independent computation in ground with the assembled rest pose.
    const OpenSimKinematics k(model);
    const auto q = k.calcAssembledCoordinateValues(k.calcDefaultCoordinateValues(), 1e-12);
    const auto poses = k.calcBodyPosesInGround(q);
    double mass = 0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (const char* name : {"ulna", "radius", "hand"}) {
        const OpenSimBody& b = model.getBody(name);
        mass += b.mass_kg;
        moment += b.mass_kg * (poses.at(b.path) * b.massCenter_m);
    }
    const Eigen::Vector3d com_G = moment / mass;
    Eigen::Matrix3d I_G = Eigen::Matrix3d::Zero();
    for (const char* name : {"ulna", "radius", "hand"}) {
        const OpenSimBody& b = model.getBody(name);
        const Eigen::Matrix3d R = poses.at(b.path).linear();
        const Eigen::Vector3d r = poses.at(b.path) * b.massCenter_m - com_G;
        I_G += R * b.getInertiaMatrix() * R.transpose() +
               b.mass_kg * (r.dot(r) * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    const BoneDescription& forearm = d.getBone(bone::kForearm);
    EXPECT_NEAR(forearm.mass_kg, mass, 1e-12);
    // Ground and the description's frames differ by a rigid motion: compare invariants.
    const Eigen::Vector3d eigenDescription =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(forearm.I_BCom_kgm2).eigenvalues();
    const Eigen::Vector3d eigenReference =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I_G).eigenvalues();
    EXPECT_LT((eigenDescription - eigenReference).norm(), 1e-12);
    // The centre of mass relative to the elbow centre keeps its distance.
    const Eigen::Vector3d elbow_G = poses.at("/bodyset/ulna").translation();
    EXPECT_NEAR((forearm.p_BCom_m - d.elbow.p_ForearmCentre_m).norm(), (com_G - elbow_G).norm(),
                1e-12);
    EXPECT_TRUE(hasWarning(d, "merges 3 bodies"));

    // The 2 kg model: only the hand differs.
    const ShoulderModelDescription heavy = OpenSimShoulderImporter().importFile(kSubject2kg);
    EXPECT_NEAR(
        heavy.getBone(bone::kForearm).mass_kg - forearm.mass_kg,
        readOpenSimModel(kSubject2kg).getBody("hand").mass_kg - model.getBody("hand").mass_kg,
        1e-12);
    EXPECT_NEAR(heavy.getBone(bone::kScapula).mass_kg, d.getBone(bone::kScapula).mass_kg, 1e-15);
}

TEST(OpenSimShoulderImporter, MusclePathsFollowTheirBones) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    const OpenSimModel model = readOpenSimModel(kSubject);
    const ShoulderModelDescription d = OpenSimShoulderImporter().importModel(model);
    ASSERT_EQ(d.musclePaths.size(), 33u);
    std::map<std::string, const MusclePathDescription*> byName;
    for (const auto& m : d.musclePaths) {
        EXPECT_GE(m.pathPoints.size(), 2u) << m.name;
        EXPECT_GT(m.maxIsometricForce_N, 0) << m.name;
        for (const auto& p : m.pathPoints)
            EXPECT_TRUE(d.hasBone(p.bone)) << m.name;
        byName[m.name] = &m;
    }
    EXPECT_EQ(byName.at("DeltoideusScapula_M")->pathPoints.front().bone, bone::kScapula);
    EXPECT_EQ(byName.at("DeltoideusScapula_M")->pathPoints.back().bone, bone::kHumerus);
    EXPECT_EQ(byName.at("BIC_long")->pathPoints.back().bone, bone::kForearm);
    EXPECT_EQ(byName.at("TrapeziusClavicle_S")->pathPoints.front().bone, bone::kThorax);
    // Fixed path points keep their place: the same point through the .osim chain in ground and
    // through the description in the thorax frame, compared by distances to the thorax origin
    // and IJ (frame-independent).
    const OpenSimKinematics k(model);
    const auto q = k.calcAssembledCoordinateValues(k.calcDefaultCoordinateValues(), 1e-12);
    const auto poses = k.calcBodyPosesInGround(q);
    const Eigen::Vector3d ij_G = poses.at("/bodyset/thorax") * model.findMarker("ij")->location_m;
    const Eigen::Vector3d aa_G = poses.at("/bodyset/scapula") * model.findMarker("aa")->location_m;
    int checked = 0;
    for (const auto& a : model.pathActuators) {
        const MusclePathDescription& m = *byName.at(a.name);
        if (m.pathPoints.size() != a.pathPoints.size())
            continue;
        for (std::size_t i = 0; i < a.pathPoints.size(); ++i) {
            if (a.pathPoints[i].kind != OpenSimPathPoint::Kind::Fixed)
                continue;
            Eigen::Isometry3d X_BF;
            const std::string body = k.findBaseFrame(a.pathPoints[i].frame, X_BF).path;
            const Eigen::Vector3d p_G = poses.at(body) * (X_BF * a.pathPoints[i].location_m);
            const Eigen::Vector3d p_T =
                d.getBone(m.pathPoints[i].bone).X_TB * m.pathPoints[i].p_B_m;
            EXPECT_NEAR((p_T - inThorax(d, bone::kThorax, "IJ")).norm(), (p_G - ij_G).norm(),
                        1e-12);
            EXPECT_NEAR((p_T - inThorax(d, bone::kScapula, "AA")).norm(), (p_G - aa_G).norm(),
                        1e-12);
            ++checked;
        }
    }
    EXPECT_GT(checked, 60);
}

TEST(OpenSimShoulderImporter, UnusedElementsAreListed) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    const ShoulderModelDescription d = OpenSimShoulderImporter().importFile(kSubject);
    for (const char* fragment :
         {"ScapulothoracicJoint 'scapulothoracic'", "WrapEllipsoid 'Thorax'", "WrapCylinder",
          "PathWrap(s)", "CoordinateActuator 'elbow_actuator'", "MovingPathPoint",
          "assembled the PointConstraints",
          "PointConstraint 'AC' between clavicle and scapula gives the AC joint centre",
          "joint 'ground_thorax' (ground to thorax) not used", "conoid ligament added by rule",
          "the forearm keeps the frame", "humeral head radius 0.0253"})
        EXPECT_TRUE(hasWarning(d, fragment)) << fragment;
    const ShoulderModelDescription das = OpenSimShoulderImporter().importFile(kDas);
    for (const char* fragment :
         {"CoordinateCouplerConstraint 'proximal_distal_r1_con'", "ground_spine.vtp",
          "merges 20 bodies", "massless bodies between the bones not used",
          "Umberger2010MuscleMetabolicsProbe", "WrapTorus",
          "landmark AC on the clavicle is the scapula's AC"})
        EXPECT_TRUE(hasWarning(das, fragment)) << fragment;
    EXPECT_EQ(das.musclePaths.size(), 164u);
}

TEST(OpenSimShoulderImporter, InertiasAreMadeAcceptableToSimbody) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    const OpenSimModel model = readOpenSimModel(kSubject);
    const auto principal = [](const Eigen::Matrix3d& I) {
        return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues().eval();
    };
    // The thoracoscapular scapula's principal moments violate the triangle inequality.
    const Eigen::Vector3d original = principal(model.getBody("scapula").getInertiaMatrix());
    ASSERT_LT(original(0) + original(1), original(2));
    const ShoulderModelDescription d = OpenSimShoulderImporter().importModel(model);
    for (const auto& b : d.bones) {
        const Eigen::Vector3d m = principal(b.I_BCom_kgm2);
        EXPECT_GE(m(0) + m(1), m(2) * (1 - 1e-12)) << b.name;
        EXPECT_GE(m(0), 0.0) << b.name;
    }
    // Only the smallest moment moves (to the difference of the other two), which may reorder them.
    const Eigen::Vector3d repaired = principal(d.getBone(bone::kScapula).I_BCom_kgm2);
    std::vector<double> expected = {original(2) - original(1), original(1), original(2)};
    std::sort(expected.begin(), expected.end());
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(repaired(i), expected[i], 1e-15) << i;
    EXPECT_TRUE(hasWarning(d, "the scapula's inertia had principal moments"));
    OpenSimShoulderImportOptions asGiven;
    asGiven.repairInertias = false;
    const Eigen::Vector3d kept = principal(
        OpenSimShoulderImporter(asGiven).importModel(model).getBone(bone::kScapula).I_BCom_kgm2);
    EXPECT_LT((kept - original).norm(), 1e-15);
    // Gravity in the thorax frame: the thoracoscapular thorax is tilted at rest.
    EXPECT_NEAR(d.gravity_T_mps2.norm(), model.gravity_G.norm(), 1e-12);
    EXPECT_GT(d.gravity_T_mps2.head<1>().norm(), 0.1);
}

TEST(OpenSimShoulderImporter, OpenSimFramesOptionKeepsTheBodyFrames) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    OpenSimShoulderImportOptions options;
    options.useIsbFrames = false;
    const OpenSimModel model = readOpenSimModel(kSubject);
    const ShoulderModelDescription d = OpenSimShoulderImporter(options).importModel(model);
    for (const auto& marker : model.markers) {
        const std::string body = model.getFrame(marker.frame).name;
        if (body == "thorax" || body == "scapula" || body == "humerus" || body == "clavicle")
            EXPECT_TRUE(
                d.getBone(body).landmarks_B_m.at(marker.name).isApprox(marker.location_m, 1e-14))
                << marker.name;
    }
    EXPECT_TRUE(d.getBone(bone::kThorax).X_TB.isApprox(Eigen::Isometry3d::Identity()));
    EXPECT_TRUE(
        d.getBone(bone::kScapula).p_BCom_m.isApprox(model.getBody("scapula").massCenter_m, 1e-14));
    // The same pose either way: distances between bones agree.
    const ShoulderModelDescription isb = OpenSimShoulderImporter().importModel(model);
    EXPECT_NEAR((inThorax(d, bone::kScapula, "AA") - inThorax(d, bone::kHumerus, "EL")).norm(),
                (inThorax(isb, bone::kScapula, "AA") - inThorax(isb, bone::kHumerus, "EL")).norm(),
                1e-12);
}

TEST(OpenSimShoulderImporter, ErrorsAndMissingData) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kData);
    OpenSimModel model = readOpenSimModel(kSubject);
    OpenSimShoulderImportOptions noScapula;
    noScapula.scapulaBodies = {"omoplate"};
    try {
        OpenSimShoulderImporter(noScapula).importModel(model);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(kSubject), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("no body for the scapula (tried omoplate"),
                  std::string::npos)
            << e.what();
    }
    OpenSimShoulderImportOptions badOverride;
    badOverride.coordinateOverrides["shoulder_flexion"] = 0.3;
    EXPECT_THROW(OpenSimShoulderImporter(badOverride).importModel(model), Error);
    // Without meshes: no crash, defaults and warnings.
    OpenSimShoulderImportOptions noMeshes;
    noMeshes.loadMeshes = false;
    const ShoulderModelDescription d = OpenSimShoulderImporter(noMeshes).importModel(model);
    EXPECT_TRUE(d.ligaments.empty());
    EXPECT_TRUE(hasWarning(d, "conoid and trapezoid ligaments not added"));
    EXPECT_EQ(d.getBone(bone::kScapula).mesh.getNumVertices(), 0);
    EXPECT_EQ(d.scapulothoracic.p_ScPoints_m.size(), 7u);
    // An override moves the rest pose: elbow flexed by 90 degrees.
    OpenSimShoulderImportOptions flexed;
    flexed.coordinateOverrides["elbow_flexion"] = M_PI / 2;
    const ShoulderModelDescription f = OpenSimShoulderImporter(flexed).importModel(model);
    EXPECT_NEAR(f.elbow.flexion_rad, M_PI / 2, 1e-15);
    const Eigen::Vector3d handStraight = d.getBone(bone::kForearm).X_TB * d.elbow.p_ForearmHand_m;
    const Eigen::Vector3d handFlexed = f.getBone(bone::kForearm).X_TB * f.elbow.p_ForearmHand_m;
    EXPECT_GT(handFlexed.y() - handStraight.y(), 0.1);
}

}  // namespace
}  // namespace shellmuscle
