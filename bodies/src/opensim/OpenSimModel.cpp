#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimModel.h>

namespace shellmuscle {

Eigen::Isometry3d OpenSimFrame::calcTransformInParent() const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    if (kind != Kind::Offset)
        return X;
    // OpenSim orientations are body-fixed X-Y-Z sequences: R = Rx(a) Ry(b) Rz(c).
    X.linear() = (Eigen::AngleAxisd(orientation_rad.x(), Eigen::Vector3d::UnitX()) *
                  Eigen::AngleAxisd(orientation_rad.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(orientation_rad.z(), Eigen::Vector3d::UnitZ()))
                     .toRotationMatrix();
    X.translation() = translation_m;
    return X;
}

Eigen::Matrix3d OpenSimBody::getInertiaMatrix() const {
    const auto& I = inertia_kgm2;
    Eigen::Matrix3d M;
    M << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
    return M;
}

namespace {
template <class Items>
auto findByName(const Items& items, const std::string& name) -> decltype(&items.front()) {
    for (const auto& item : items)
        if (item.name == name)
            return &item;
    return nullptr;
}
}  // namespace

const OpenSimFrame* OpenSimModel::findFrame(const std::string& path) const {
    for (const auto& f : frames)
        if (f.path == path)
            return &f;
    return nullptr;
}

const OpenSimBody* OpenSimModel::findBody(const std::string& bodyName) const {
    return findByName(bodies, bodyName);
}

const OpenSimJoint* OpenSimModel::findJoint(const std::string& jointName) const {
    return findByName(joints, jointName);
}

const OpenSimCoordinate* OpenSimModel::findCoordinate(const std::string& coordinateName) const {
    return findByName(coordinates, coordinateName);
}

const OpenSimMarker* OpenSimModel::findMarker(const std::string& markerName) const {
    return findByName(markers, markerName);
}

const OpenSimFrame& OpenSimModel::getFrame(const std::string& path) const {
    if (const auto* f = findFrame(path))
        return *f;
    throw Error(sourcePath + ": the OpenSim model '" + name + "' has no frame '" + path + "'");
}

const OpenSimBody& OpenSimModel::getBody(const std::string& bodyName) const {
    if (const auto* b = findBody(bodyName))
        return *b;
    throw Error(sourcePath + ": the OpenSim model '" + name + "' has no body '" + bodyName + "'");
}

std::string OpenSimModel::where(int line) const {
    return line > 0 ? sourcePath + ":" + std::to_string(line) : sourcePath;
}

}  // namespace shellmuscle
