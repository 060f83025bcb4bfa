#include "OpenSimImportLandmarks.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace shellmuscle {

using State = OpenSimImportState;

void OpenSimImportLandmarks::collect(OpenSimImportState& state) {
    std::map<std::string, std::vector<std::string>> markersOfBone;
    for (const auto& marker : state.model.markers) {
        std::string bone, body;
        Eigen::Isometry3d X_SF;
        if (!state.locateFrame(marker.frame, bone, X_SF, &body)) {
            state.warnAt(marker.line, "marker '" + marker.name + "' is on '" + body +
                                          "', which is not part of a bone: not used");
            continue;
        }
        state.bones[bone].landmarks_S[marker.name] = X_SF * marker.location_m;
        markersOfBone[bone].push_back(marker.name);
    }
    // ISB names: for each, the first listed marker present on the bone.
    for (auto& [bone, names] : markersOfBone) {
        auto& landmarks = state.bones[bone].landmarks_S;
        std::set<std::string> assigned;
        for (const auto& [markerName, isbName] : state.options.markerLandmarks) {
            if (assigned.count(isbName))
                continue;
            for (const auto& n : names)
                if (State::sameName(n, markerName)) {
                    landmarks[isbName] = landmarks.at(n);
                    assigned.insert(isbName);
                    break;
                }
        }
    }
}

}  // namespace shellmuscle
