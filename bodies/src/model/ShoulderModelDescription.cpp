#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>

namespace shellmuscle {

namespace {
template <class Bones>
auto findBone(Bones& bones, const std::string& name) -> decltype(&bones.front()) {
    for (auto& b : bones)
        if (b.name == name)
            return &b;
    return nullptr;
}
}  // namespace

const BoneDescription& ShoulderModelDescription::getBone(const std::string& boneName) const {
    if (const auto* b = findBone(bones, boneName))
        return *b;
    throw Error("Model '" + name + "' (" + source + ") has no bone named '" + boneName + "'");
}

BoneDescription& ShoulderModelDescription::updBone(const std::string& boneName) {
    if (auto* b = findBone(bones, boneName))
        return *b;
    throw Error("Model '" + name + "' (" + source + ") has no bone named '" + boneName + "'");
}

bool ShoulderModelDescription::hasBone(const std::string& boneName) const {
    return findBone(bones, boneName) != nullptr;
}

}  // namespace shellmuscle
