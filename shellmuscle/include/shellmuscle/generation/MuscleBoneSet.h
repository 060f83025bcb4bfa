#pragma once
/// @file
/// The bones MuscleGenerator generates against, each seen only as a ContactSurface at a fixed
/// pose in the generation frame G.

#include <shellmuscle/contact/ContactSurface.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// A bone the generator knows: its signed-distance query (may be null for a bone that carries an
/// attachment but is never touched) and its pose in the generation frame G.
struct MuscleGeneratorBone {
    std::string name;
    std::shared_ptr<const ContactSurface> surface;
    Eigen::Isometry3d X_GB = Eigen::Isometry3d::Identity();
    /// Optional exact query of the same bone, used by the metrics (calcMetrics,
    /// calcMinDistanceNear) when `surface` is an approximation such as an interpolated grid;
    /// null = measure against `surface`.
    std::shared_ptr<const ContactSurface> exactSurface;
    /// Optional view of `surface` for the contact solves (null = `surface`): the same answers
    /// inside the bone and near it, and only a lower bound of the distance for points far
    /// outside, where contact exerts no force (e.g. OutsideBoundedGridView). The initial path,
    /// which must climb out of deep inside, and the metrics do not use it.
    std::shared_ptr<const ContactSurface> contactSurface;
    const ContactSurface* getMeasureSurface() const {
        return exactSurface ? exactSurface.get() : surface.get();
    }
    const ContactSurface* getContactSurface() const {
        return contactSurface ? contactSurface.get() : surface.get();
    }
};

/// The bones of a generation, looked up by name, and the signed distance to several of them.
class MuscleBoneSet {
public:
    /// @throws shellmuscle::Error on a bone name used twice
    explicit MuscleBoneSet(std::vector<MuscleGeneratorBone> bones);

    const std::vector<MuscleGeneratorBone>& getBones() const { return m_bones; }
    /// @throws shellmuscle::Error if absent
    const MuscleGeneratorBone& getBone(const std::string& name) const;
    /// The bone of that name, or null.
    const MuscleGeneratorBone* findBone(const std::string& name) const;

    /// The bones contact is enforced against for a segment that names `requested` (empty =
    /// all): those with a surface, in the order of the set.
    /// @throws shellmuscle::Error if `requested` names a bone that is absent
    std::vector<std::string> findContactBones(const std::vector<std::string>& requested) const;

    /// The smallest signed distance (m) of p_G to the named bones (all bones with a surface if
    /// the list is empty; 1e300 if none has one), and the outward normal in G there.
    double findSignedDistance(const Eigen::Vector3d& p_G, const std::vector<std::string>& bones,
                              Eigen::Vector3d* n_G = nullptr) const;

private:
    std::vector<MuscleGeneratorBone> m_bones;
};

}  // namespace shellmuscle
