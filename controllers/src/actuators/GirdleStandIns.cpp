#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultGirdleMusclePaths.h>
#include <shellmuscle/controllers/actuators/GirdleStandIns.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shellmuscle {

std::vector<std::pair<std::string, std::vector<std::string>>> getDefaultGirdleSheetsReplacing() {
    return {{"serratus_anterior_upper", {"serratus_anterior_superior", "serratus_anterior_middle"}},
            {"serratus_anterior_lower", {"serratus_anterior_inferior"}},
            {"rhomboids", {"rhomboid_minor", "rhomboid_major"}},
            {"pectoralis_minor", {"pectoralis_minor"}},
            {"trapezius_ascending", {"trapezius_ascending"}}};
}

std::vector<std::string> getDefaultGirdleSheetsFor(const std::vector<std::string>& standIns) {
    const auto replacing = getDefaultGirdleSheetsReplacing();
    for (const std::string& name : standIns)
        if (std::none_of(replacing.begin(), replacing.end(),
                         [&](const auto& r) { return r.first == name; })) {
            std::string known;
            for (const auto& r : replacing)
                known += (known.empty() ? "" : ", ") + r.first;
            throw Error("no girdle stand-in with surface sheets named '" + name + "' (they are " +
                        known + ")");
        }
    std::vector<std::string> sheets;
    for (const auto& [standIn, names] : replacing)
        if (std::find(standIns.begin(), standIns.end(), standIn) != standIns.end())
            sheets.insert(sheets.end(), names.begin(), names.end());
    return sheets;
}

void addDefaultGirdleStandIns(const FullShoulderModel& model, LineMuscleActuatorModel& lines,
                              int linesPerMuscle, double strengthScale,
                              const std::vector<std::string>& omitted) {
    if (!std::isfinite(strengthScale) || !(strengthScale >= 0))
        throw Error("addDefaultGirdleStandIns: the strength scale must be finite and >= 0, got " +
                    std::to_string(strengthScale));
    const std::vector<MusclePathDescription> paths =
        makeDefaultGirdleMusclePaths(model.getDescription(), linesPerMuscle);
    // a path's muscle: its name, or its name without the "_<k>" of a fan
    const auto isOf = [linesPerMuscle](const std::string& path, const std::string& muscle) {
        return linesPerMuscle == 1 ? path == muscle : path.rfind(muscle + "_", 0) == 0;
    };
    for (const std::string& name : omitted)
        if (std::none_of(paths.begin(), paths.end(),
                         [&](const MusclePathDescription& p) { return isOf(p.name, name); }))
            throw Error("addDefaultGirdleStandIns: no stand-in named '" + name + "'");
    for (const MusclePathDescription& path : paths) {
        if (std::any_of(omitted.begin(), omitted.end(),
                        [&](const std::string& name) { return isOf(path.name, name); }))
            continue;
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

void addDescriptionPathLines(const FullShoulderModel& model, LineMuscleActuatorModel& lines,
                             const std::vector<std::string>& names, double strengthScale) {
    if (!std::isfinite(strengthScale) || !(strengthScale >= 0))
        throw Error("addDescriptionPathLines: the strength scale must be finite and >= 0, got " +
                    std::to_string(strengthScale));
    const std::vector<MusclePathDescription>& paths = model.getDescription().musclePaths;
    for (const std::string& name : names) {
        const auto it =
            std::find_if(paths.begin(), paths.end(),
                         [&](const MusclePathDescription& p) { return p.name == name; });
        if (it == paths.end() || it->pathPoints.size() < 2) {
            std::string known;
            for (const MusclePathDescription& p : paths)
                known += (known.empty() ? "" : " ") + p.name;
            throw Error("addDescriptionPathLines: model '" + model.getDescription().name +
                        "' has no muscle path '" + name +
                        "' of two or more points (paths: " + known + ")");
        }
        LineMuscle m;
        m.name = name;
        m.originBody = model.getBodyIndex(it->pathPoints.front().bone);
        m.p_AO_m = toVec3(it->pathPoints.front().p_B_m);
        m.insertionBody = model.getBodyIndex(it->pathPoints.back().bone);
        m.p_BI_m = toVec3(it->pathPoints.back().p_B_m);
        m.maxForce_N = strengthScale * it->maxIsometricForce_N;
        lines.addMuscle(m);
    }
}

}  // namespace shellmuscle
