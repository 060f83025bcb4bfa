#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultGirdleMusclePaths.h>
#include <shellmuscle/controllers/actuators/GirdleStandIns.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <cmath>
#include <string>

namespace shellmuscle {

void addDefaultGirdleStandIns(const FullShoulderModel& model, LineMuscleActuatorModel& lines,
                              int linesPerMuscle, double strengthScale) {
    if (!std::isfinite(strengthScale) || !(strengthScale >= 0))
        throw Error("addDefaultGirdleStandIns: the strength scale must be finite and >= 0, got " +
                    std::to_string(strengthScale));
    for (const MusclePathDescription& path :
         makeDefaultGirdleMusclePaths(model.getDescription(), linesPerMuscle)) {
        LineMuscle m;
        m.name = path.name;
        m.originBody = model.getBodyIndex(path.pathPoints.front().bone);
        m.p_AO_m = toVec3(path.pathPoints.front().p_B_m);
        m.insertionBody = model.getBodyIndex(path.pathPoints.back().bone);
        m.p_BI_m = toVec3(path.pathPoints.back().p_B_m);
        m.maxForce_N = strengthScale * path.maxIsometricForce_N;
        lines.addMuscle(m);
    }
}

}  // namespace shellmuscle
