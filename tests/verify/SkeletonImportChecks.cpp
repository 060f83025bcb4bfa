// Verification rows of the OpenSim import (suite "skeleton"): distances between landmarks of
// the imported description (bones posed by X_TB) against the same distances computed
// independently from the .osim file: its marker locations placed by the body poses of a Simbody
// tree built from the model's joints (OpenSimSimbodyTree, Simbody's own mobilizers), at the same
// rest coordinates. Rows are produced only when the shared data folder is present.

#include "VerifyRegistry.h"
#include "support/SharedData.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimKinematics.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>
#include <shellmuscle/bodies/opensim/OpenSimSimbodyTree.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using shellmuscle::verify::Options;
using shellmuscle::verify::Row;

constexpr double kDistanceTolerance = 1e-6;  // relative
constexpr double kClosureBound_m = 1e-9;

const fs::path kData = shellmuscle::test::getSharedDataDir();

struct ModelCase {
    std::string label;
    std::string file;
    std::vector<std::string> geometryPaths;
    /// Marker pairs (names as in the .osim file).
    std::vector<std::pair<std::string, std::string>> pairs;
};

// Bone of each OpenSim body of the shared models (the importer's default name map).
std::string boneOf(const std::string& body) {
    static const std::map<std::string, std::string> bones = {
        {"thorax", "thorax"},     {"clavicle", "clavicle"},   {"scapula", "scapula"},
        {"humerus", "humerus"},   {"clavicle_r", "clavicle"}, {"scapula_r", "scapula"},
        {"humerus_r", "humerus"}, {"ulna", "forearm"},        {"radius", "forearm"},
        {"hand", "forearm"},      {"ulna_r", "forearm"},      {"radius_r", "forearm"}};
    const auto it = bones.find(body);
    return it == bones.end() ? std::string() : it->second;
}

std::vector<Row> runCase(const ModelCase& c) {
    if (std::vector<Row> missing; !shellmuscle::verify::hasSharedData(
            kData / c.file, c.label + ": skeleton import rows", missing))
        return missing;
    shellmuscle::OpenSimShoulderImportOptions options;
    for (const auto& g : c.geometryPaths)
        options.readOptions.geometrySearchPaths.push_back((kData / g).string());
    const shellmuscle::OpenSimModel model =
        shellmuscle::readOpenSimModel((kData / c.file).string(), options.readOptions);
    const shellmuscle::ShoulderModelDescription description =
        shellmuscle::OpenSimShoulderImporter(options).importModel(model);

    // The independent reference: Simbody's kinematics of the .osim tree at the rest
    // coordinates (defaults, couplers, assembled constraints: what OpenSim initialises to).
    const shellmuscle::OpenSimKinematics kinematics(model);
    const shellmuscle::OpenSimCoordinateValues q =
        kinematics.calcAssembledCoordinateValues(kinematics.calcDefaultCoordinateValues(), 1e-12);
    const shellmuscle::OpenSimSimbodyTree tree(model);
    const SimTK::State state = tree.calcState(q);
    const auto markerInGround = [&](const std::string& name) {
        const shellmuscle::OpenSimMarker* m = model.findMarker(name);
        if (!m)
            throw shellmuscle::Error(model.sourcePath + ": no marker '" + name + "'");
        Eigen::Isometry3d X_BodyFrame;
        const std::string body = kinematics.findBaseFrame(m->frame, X_BodyFrame).path;
        return Eigen::Vector3d(tree.findBodyPoseInGround(state, body) *
                               (X_BodyFrame * m->location_m));
    };
    const auto landmarkInThorax = [&](const std::string& name, std::string& bone) {
        const shellmuscle::OpenSimMarker* m = model.findMarker(name);
        bone = boneOf(model.getFrame(m->frame).name);
        const shellmuscle::BoneDescription& b = description.getBone(bone);
        return Eigen::Vector3d(b.X_TB * b.landmarks_B_m.at(name));
    };

    std::vector<Row> rows;
    for (const auto& [a, b] : c.pairs) {
        std::string boneA, boneB;
        const double reference = (markerInGround(a) - markerInGround(b)).norm();
        const double computed = (landmarkInThorax(a, boneA) - landmarkInThorax(b, boneB)).norm();
        const std::string where = boneA == boneB ? boneA : boneA + "-" + boneB;
        rows.push_back(
            shellmuscle::verify::match(c.label + ": distance " + a + "-" + b + " (" + where + ") m",
                                       reference, computed, kDistanceTolerance));
    }
    // The rest pose closes the model's PointConstraints in Simbody's kinematics too.
    for (const auto& constraint : model.constraints) {
        if (constraint.type != "PointConstraint" || !constraint.isEnforced)
            continue;
        Eigen::Isometry3d X1, X2;
        const std::string b1 = kinematics.findBaseFrame(constraint.frame1, X1).path;
        const std::string b2 = kinematics.findBaseFrame(constraint.frame2, X2).path;
        const double gap = (tree.findBodyPoseInGround(state, b1) * (X1 * constraint.location1_m) -
                            tree.findBodyPoseInGround(state, b2) * (X2 * constraint.location2_m))
                               .norm();
        rows.push_back(shellmuscle::verify::bound(
            c.label + ": PointConstraint " + constraint.name + " gap at the rest pose (m)",
            kClosureBound_m, gap));
    }
    // The two sides of each ball joint meet at the rest pose.
    for (const auto* joint : {&description.sternoclavicular, &description.acromioclavicular}) {
        const double gap = (description.getBone(joint->parent).X_TB * joint->p_ParentCentre_m -
                            description.getBone(joint->child).X_TB * joint->p_ChildCentre_m)
                               .norm();
        rows.push_back(shellmuscle::verify::bound(
            c.label + ": " + joint->parent + "-" + joint->child + " joint centres apart (m)",
            kClosureBound_m, gap));
    }
    return rows;
}

const ModelCase kSubject{"thoracoscapular subject",
                         "thoracoscapular-seth2019/TSM_subject_noWeight.osim",
                         {},
                         {{"aa", "ts"},
                          {"ai", "ts"},
                          {"aa", "ai"},
                          {"ij", "c7"},
                          {"px", "t8"},
                          {"sc", "acc"},
                          {"HumHead_Center", "EpM"},
                          {"EpL", "EpM"},
                          // across bones at the rest pose
                          {"ij", "aa"},
                          {"c7", "ts"},
                          {"acc", "aa"},
                          {"sc", "ai"},
                          {"aa", "EpM"},
                          {"Glenoid_Center", "EpM"},
                          {"ts", "EpL"},
                          {"ij", "EpL"}}};

const ModelCase kGeneric{"thoracoscapular generic",
                         "opensim-core-thoracoscapular/ThoracoscapularShoulderModel.osim",
                         {"thoracoscapular-seth2019"},
                         {{"aa", "ts"},
                          {"ai", "ts"},
                          {"gu", "EpM"},
                          {"ij", "aa"},
                          {"acc", "aa"},
                          {"aa", "EpM"},
                          {"ij", "EpL"}}};

const ModelCase kDas{"DAS3",
                     "das3-arm-model/das4_v4.osim",
                     {},
                     {{"AA", "TS"},
                      {"AI", "TS"},
                      {"GH", "EM"},
                      {"IJ", "AA"},
                      {"SC", "AC"},
                      {"AA", "EM"},
                      {"IJ", "EL"},
                      {"EL", "US"},
                      {"IJ", "RS"}}};

SHELLMUSCLE_VERIFY_CHECK("skeleton", "OpenSim import: thoracoscapular subject model",
                         [](const Options&) { return runCase(kSubject); });
SHELLMUSCLE_VERIFY_CHECK("skeleton", "OpenSim import: thoracoscapular generic model",
                         [](const Options&) { return runCase(kGeneric); });
SHELLMUSCLE_VERIFY_CHECK("skeleton", "OpenSim import: DAS3",
                         [](const Options&) { return runCase(kDas); });

}  // namespace
