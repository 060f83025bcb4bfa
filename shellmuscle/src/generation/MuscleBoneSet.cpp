#include <shellmuscle/Error.h>
#include <shellmuscle/generation/MuscleBoneSet.h>

#include <algorithm>
#include <set>

namespace shellmuscle {

MuscleBoneSet::MuscleBoneSet(std::vector<MuscleGeneratorBone> bones) : m_bones(std::move(bones)) {
    std::set<std::string> names;
    for (const auto& b : m_bones)
        if (!names.insert(b.name).second)
            throw Error("MuscleGenerator: bone '" + b.name + "' given twice");
}

const MuscleGeneratorBone& MuscleBoneSet::getBone(const std::string& name) const {
    if (const MuscleGeneratorBone* bone = findBone(name))
        return *bone;
    throw Error("MuscleGenerator: no bone '" + name + "'");
}

const MuscleGeneratorBone* MuscleBoneSet::findBone(const std::string& name) const {
    for (const auto& b : m_bones)
        if (b.name == name)
            return &b;
    return nullptr;
}

std::vector<std::string> MuscleBoneSet::findContactBones(
    const std::vector<std::string>& requested) const {
    std::vector<std::string> names;
    for (const auto& b : m_bones)
        if (b.surface && (requested.empty() ||
                          std::find(requested.begin(), requested.end(), b.name) != requested.end()))
            names.push_back(b.name);
    for (const auto& name : requested)
        getBone(name);
    return names;
}

double MuscleBoneSet::findSignedDistance(const Eigen::Vector3d& p_G,
                                         const std::vector<std::string>& bones,
                                         Eigen::Vector3d* n_G) const {
    double best = 1e300;
    for (const auto& b : m_bones) {
        if (!b.surface)
            continue;
        if (!bones.empty() && std::find(bones.begin(), bones.end(), b.name) == bones.end())
            continue;
        const ContactQuery q = b.surface->findSignedDistance(b.X_GB.inverse() * p_G);
        if (q.distance_m < best) {
            best = q.distance_m;
            if (n_G)
                *n_G = b.X_GB.linear() * q.n_B;
        }
    }
    return best;
}

}  // namespace shellmuscle
