#include "OpenSimImportState.h"

#include <shellmuscle/Error.h>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace shellmuscle {

OpenSimImportState::OpenSimImportState(const OpenSimModel& model,
                                       const OpenSimShoulderImportOptions& options)
    : model(model), options(options), kinematics(model) {}

void OpenSimImportState::fail(const std::string& message) const {
    throw Error(model.sourcePath + ": " + message);
}

void OpenSimImportState::warn(const std::string& message) {
    out.warnings.push_back(model.sourcePath + ": " + message);
}

void OpenSimImportState::warnAt(int line, const std::string& message) {
    out.warnings.push_back(model.where(line) + ": " + message);
}

const OpenSimBody* OpenSimImportState::findBodyNamed(const std::vector<std::string>& names) const {
    for (const auto& n : names)
        for (const auto& b : model.bodies)
            if (sameName(b.name, n))
                return &b;
    return nullptr;
}

bool OpenSimImportState::locateFrame(const std::string& framePath, std::string& bone,
                                     Eigen::Isometry3d& X_SF, std::string* body) const {
    Eigen::Isometry3d X_BodyF;
    const OpenSimFrame& base = kinematics.findBaseFrame(framePath, X_BodyF);
    if (body)
        *body = base.path;
    const auto it = boneOfBody.find(base.path);
    if (it == boneOfBody.end())
        return false;
    bone = it->second;
    X_SF = bones.at(bone).X_GS.inverse() * poses.at(base.path) * X_BodyF;
    return true;
}

Eigen::Vector3d OpenSimImportState::transferPoint(const std::string& from, const std::string& to,
                                                  const Eigen::Vector3d& p_SFrom) const {
    return bones.at(to).X_GS.inverse() * (bones.at(from).X_GS * p_SFrom);
}

bool OpenSimImportState::getLandmark(const std::string& bone, const std::string& name,
                                     Eigen::Vector3d& p_S) const {
    const auto b = bones.find(bone);
    if (b == bones.end())
        return false;
    const auto it = b->second.landmarks_S.find(name);
    if (it == b->second.landmarks_S.end())
        return false;
    p_S = it->second;
    return true;
}

std::string OpenSimImportState::toLower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool OpenSimImportState::sameName(const std::string& a, const std::string& b) {
    return toLower(a) == toLower(b);
}

std::string OpenSimImportState::formatVector(const Eigen::Vector3d& v) {
    std::ostringstream os;
    os.precision(4);
    os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
    return os.str();
}

std::string OpenSimImportState::joinNames(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names)
        s += (s.empty() ? "" : ", ") + n;
    return s;
}

std::vector<Eigen::Vector3d> OpenSimImportState::getVertices(const BoneDescription& b) {
    std::vector<Eigen::Vector3d> v;
    for (int i = 0; i < b.mesh.getNumVertices(); ++i)
        v.push_back(b.mesh.vertices_m.col(i));
    return v;
}

}  // namespace shellmuscle
