#include "OpenSimImportMusclePaths.h"

#include <shellmuscle/Error.h>

#include <string>
#include <vector>

namespace shellmuscle {

void OpenSimImportMusclePaths::describe(OpenSimImportState& state) {
    int moving = 0, conditionalIn = 0, conditionalOut = 0;
    for (const auto& actuator : state.model.pathActuators) {
        MusclePathDescription path;
        path.name = actuator.name;
        path.maxIsometricForce_N = actuator.maxIsometricForce_N;
        path.optimalFiberLength_m = actuator.optimalFiberLength_m;
        path.tendonSlackLength_m = actuator.tendonSlackLength_m;
        path.pennationAngle_rad = actuator.pennationAngleAtOptimal_rad;
        std::vector<std::string> dropped;
        for (const auto& point : actuator.pathPoints) {
            Eigen::Vector3d location = point.location_m;
            if (point.kind == OpenSimPathPoint::Kind::Conditional) {
                const double v = state.q.at(point.conditionCoordinate);
                if (v < point.rangeMin || v > point.rangeMax) {
                    ++conditionalOut;
                    continue;
                }
                ++conditionalIn;
            } else if (point.kind == OpenSimPathPoint::Kind::Moving) {
                try {
                    for (int k = 0; k < 3; ++k)
                        location[k] = point.locationFunctions[k].calcValue(
                            point.locationCoordinates[k].empty()
                                ? 0.0
                                : state.q.at(point.locationCoordinates[k]));
                } catch (const Error& e) {
                    state.warnAt(point.line, std::string("moving path point dropped: ") + e.what());
                    continue;
                }
                ++moving;
            }
            std::string bone, body;
            Eigen::Isometry3d X_SF;
            if (!state.locateFrame(point.frame, bone, X_SF, &body)) {
                dropped.push_back(point.name + " (on " + body + ")");
                continue;
            }
            path.pathPoints.push_back({bone, state.toB(bone, X_SF * location)});
        }
        if (!dropped.empty()) {
            std::string list;
            for (const auto& d : dropped)
                list += (list.empty() ? "" : ", ") + d;
            state.warnAt(actuator.line,
                         "path of '" + actuator.name + "': points not on a bone dropped: " + list);
        }
        if (path.pathPoints.size() < 2) {
            state.warnAt(actuator.line, actuator.type + " '" + actuator.name +
                                            "' skipped: " + std::to_string(path.pathPoints.size()) +
                                            " path point(s) on bones at the rest pose");
            continue;
        }
        state.out.musclePaths.push_back(path);
    }
    if (moving > 0)
        state.warn(std::to_string(moving) +
                   " MovingPathPoint(s) fixed at their location for the rest coordinates");
    if (conditionalIn + conditionalOut > 0)
        state.warn(std::to_string(conditionalIn) + " ConditionalPathPoint(s) active and " +
                   std::to_string(conditionalOut) +
                   " inactive at the rest pose (kept or dropped accordingly)");
}

}  // namespace shellmuscle
