#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/ShoulderLandmarks.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <map>

namespace shellmuscle {

std::vector<Landmark> makeShoulderLandmarks(const ShoulderModel& model) {
    // a name on several bones (AC is on clavicle and scapula) is qualified by its bone
    std::map<std::string, int> count;
    for (const BoneDescription& bone : model.getDescription().bones) {
        for (const auto& entry : bone.landmarks_B_m) {
            ++count[entry.first];
        }
    }
    std::vector<Landmark> landmarks;
    for (const BoneDescription& bone : model.getDescription().bones) {
        for (const auto& [name, p_B] : bone.landmarks_B_m) {
            const std::string qualified = count[name] > 1 ? bone.name + "/" + name : name;
            landmarks.push_back(Landmark{qualified, model.getBodyIndex(bone.name), toVec3(p_B)});
        }
    }
    return landmarks;
}

std::vector<Eigen::Vector3d> findLandmarkLocations(const ShoulderModel& model,
                                                   const SimTK::State& state,
                                                   const std::vector<Landmark>& landmarks,
                                                   const std::vector<std::string>& names) {
    std::vector<Eigen::Vector3d> positions;
    for (const std::string& name : names) {
        const Landmark* found = &findLandmark(landmarks, name, "findLandmarkLocations");
        const SimTK::Vec3 p = model.getMatterSubsystem()
                                  .getMobilizedBody(found->body)
                                  .findStationLocationInGround(state, found->p_BL_m);
        positions.push_back(toEigen(p));
    }
    return positions;
}

}  // namespace shellmuscle
