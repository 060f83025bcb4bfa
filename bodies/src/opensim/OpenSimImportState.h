#pragma once
// The working data of one OpenSimShoulderImporter::importModel() run, shared by its stages
// (OpenSimImport*.h): the model and options, the rest pose, the bones being built (each in its
// reference frame S, an OpenSim body frame, until the bone descriptions are filled), the joint
// centres, and the description under construction with its warnings. Private to the opensim
// layer.

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/bodies/opensim/OpenSimKinematics.h>
#include <shellmuscle/bodies/opensim/OpenSimModel.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace shellmuscle {

class OpenSimImportState {
public:
    // Working data of one bone, in its reference frame S (an OpenSim body frame) until the end.
    struct Bone {
        std::string name;
        std::vector<std::string> bodies;  // OpenSim body paths, reference first
        Eigen::Isometry3d X_GS = Eigen::Isometry3d::Identity();
        Eigen::Isometry3d X_SB = Eigen::Isometry3d::Identity();    // final frame B in S
        Eigen::Isometry3d X_SIsb = Eigen::Isometry3d::Identity();  // ISB frame in S (if any)
        bool hasIsb = false;
        std::map<std::string, Eigen::Vector3d> landmarks_S;
        std::vector<Eigen::Vector3d> vertices_S;
        std::vector<Eigen::Vector3i> triangles;
        std::vector<std::string> meshSources;
    };

    // A joint centre between two bones, in the child bone's S frame.
    struct JointCentre {
        bool found = false;
        std::string name;
        Eigen::Vector3d p_ChildS = Eigen::Vector3d::Zero();
        const OpenSimJoint* lastJoint = nullptr;
        const OpenSimJoint* firstJoint = nullptr;
    };

    OpenSimImportState(const OpenSimModel& model, const OpenSimShoulderImportOptions& options);

    // Throws an Error naming the model file.
    [[noreturn]] void fail(const std::string& message) const;
    // A warning naming the model file, or the file and line.
    void warn(const std::string& message);
    void warnAt(int line, const std::string& message);

    bool hasBone(const std::string& bone) const { return bones.count(bone) > 0; }
    // The first body of the model with one of `names` (in the order of the names), or null.
    const OpenSimBody* findBodyNamed(const std::vector<std::string>& names) const;
    // The bone and pose in its reference frame S of an OpenSim frame; false if not on a bone.
    bool locateFrame(const std::string& framePath, std::string& bone, Eigen::Isometry3d& X_SF,
                     std::string* body = nullptr) const;
    // A point given in one bone's S frame, at rest, in another bone's S frame.
    Eigen::Vector3d transferPoint(const std::string& from, const std::string& to,
                                  const Eigen::Vector3d& p_SFrom) const;
    // A landmark of a bone in its S frame; false if the bone or the landmark is absent.
    bool getLandmark(const std::string& bone, const std::string& name, Eigen::Vector3d& p_S) const;
    // A point in a bone's S frame in its final frame B.
    Eigen::Vector3d toB(const std::string& bone, const Eigen::Vector3d& p_S) const {
        return bones.at(bone).X_SB.inverse() * p_S;
    }
    BoneDescription& updBone(const std::string& name) { return out.updBone(name); }

    static std::string toLower(std::string s);
    // Names compared without regard to case.
    static bool sameName(const std::string& a, const std::string& b);
    // "(x, y, z)" with 4 significant digits.
    static std::string formatVector(const Eigen::Vector3d& v);
    // "a, b, c".
    static std::string joinNames(const std::vector<std::string>& names);
    // The mesh vertices of a bone description (in its frame B).
    static std::vector<Eigen::Vector3d> getVertices(const BoneDescription& b);

    const OpenSimModel& model;
    const OpenSimShoulderImportOptions& options;
    OpenSimKinematics kinematics;
    ShoulderModelDescription out;
    OpenSimCoordinateValues q;
    std::map<std::string, Eigen::Isometry3d> poses;
    std::map<std::string, Bone> bones;
    std::vector<std::string> boneOrder;
    std::map<std::string, std::string> boneOfBody;
    Eigen::Isometry3d X_GT = Eigen::Isometry3d::Identity();
    JointCentre sc, ac, gh, elbow;
    std::set<const OpenSimConstraint*> usedConstraints;
    std::set<const OpenSimWrapObject*> usedWraps;
};

}  // namespace shellmuscle
