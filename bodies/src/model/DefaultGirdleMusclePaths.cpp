#include <shellmuscle/bodies/model/DefaultGirdleMusclePaths.h>

namespace shellmuscle {

namespace {

struct StandIn {
    const char* name;
    const char* insertionBone;
    // origin on the thorax and insertion, both in the thorax frame at rest (mm)
    double origin_T_mm[3];
    double insertion_T_mm[3];
    double maxForce_N;
};

// Thorax frame: origin IJ, x anterior, y superior, z to the right. The insertions are on the
// default model's bones at rest: clavicle lateral third, acromion and scapular spine, spine root
// (near TS), medial border (TS to AI), superior angle (AS), inferior angle (AI), coracoid (PC).
constexpr StandIn kStandIns[] = {
    {"trapezius_descending", "clavicle", {-110, 140, 30}, {-40, 22, 140}, 300},
    {"trapezius_transverse", "scapula", {-150, 20, 10}, {-92, 20, 150}, 300},
    {"trapezius_ascending", "scapula", {-165, -200, 10}, {-130, 4, 96}, 250},
    {"rhomboids", "scapula", {-155, -20, 10}, {-144, -50, 90}, 300},
    {"levator_scapulae", "scapula", {-90, 130, 40}, {-113, 52, 81}, 200},
    {"serratus_anterior_upper", "scapula", {-40, -20, 122}, {-112, 45, 84}, 250},
    {"serratus_anterior_lower", "scapula", {-40, -150, 148}, {-150, -100, 96}, 500},
    {"pectoralis_minor", "scapula", {15, -100, 70}, {-3, -25, 142}, 200},
};

Eigen::Vector3d toMetres(const double (&p_mm)[3]) {
    return 1e-3 * Eigen::Vector3d(p_mm[0], p_mm[1], p_mm[2]);
}

}  // namespace

std::vector<MusclePathDescription> makeDefaultGirdleMusclePaths(
    const ShoulderModelDescription& model) {
    const BoneDescription& thorax = model.getBone("thorax");
    std::vector<MusclePathDescription> paths;
    for (const StandIn& s : kStandIns) {
        const BoneDescription& insertion = model.getBone(s.insertionBone);
        MusclePathDescription path;
        path.name = s.name;
        path.pathPoints.push_back({"thorax", thorax.X_TB.inverse() * toMetres(s.origin_T_mm)});
        path.pathPoints.push_back(
            {s.insertionBone, insertion.X_TB.inverse() * toMetres(s.insertion_T_mm)});
        path.maxIsometricForce_N = s.maxForce_N;
        paths.push_back(path);
    }
    return paths;
}

}  // namespace shellmuscle
