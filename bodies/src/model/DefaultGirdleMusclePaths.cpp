#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultGirdleMusclePaths.h>

#include <string>

namespace shellmuscle {

namespace {

struct StandIn {
    const char* name;
    const char* insertionBone;
    // centres of the origin on the thorax and of the insertion, in the thorax frame at rest (mm)
    double origin_T_mm[3];
    double insertion_T_mm[3];
    double maxForce_N;
    // half extents of the attachment areas (mm): a fan of lines runs from origin_T_mm - t * o to
    // insertion_T_mm - t * i for t from -1 to 1, the first line from the origin's first end to
    // the insertion's first end, so that neighbouring fibres stay neighbours (the descending
    // trapezius' highest fibres reach the clavicle furthest medially)
    double originHalfExtent_T_mm[3];
    double insertionHalfExtent_T_mm[3];
};

// Thorax frame: origin IJ, x anterior, y superior, z to the right. The insertions are on the
// default model's bones at rest: clavicle lateral third, acromion and scapular spine, spine root
// (near TS), medial border (TS to AI), superior angle (AS), inferior angle (AI), coracoid (PC).
// Attachment areas after Gray's Anatomy (41st ed., ch. 46): descending trapezius from the
// ligamentum nuchae to the lateral third of the clavicle; transverse part from C7-T3 to the
// acromion and the spine's upper lip; ascending part from T4-T12 to the tubercle at the spine's
// root; rhomboids from C7-T5 to the medial border between the spine's root and the inferior
// angle; levator scapulae from the upper cervical transverse processes to the medial border above
// the spine; serratus anterior's upper digitations (ribs 1-2) to the superior angle and its lower
// ones (ribs 5-9) to the inferior angle; pectoralis minor from ribs 3-5 to the coracoid.
constexpr StandIn kStandIns[] = {
    {"trapezius_descending",
     "clavicle",
     {-110, 140, 30},
     {-40, 22, 140},
     300,
     {15, 35, 0},
     {-5, -3, -18}},
    {"trapezius_transverse",
     "scapula",
     {-150, 20, 10},
     {-92, 20, 150},
     300,
     {5, 30, 0},
     {25, 2, 28}},
    {"trapezius_ascending", "scapula", {-165, -200, 10}, {-130, 4, 96}, 250, {3, 60, 0}, {4, 5, 4}},
    {"rhomboids", "scapula", {-155, -20, 10}, {-144, -50, 90}, 300, {10, 60, 0}, {10, 57, 3}},
    {"levator_scapulae", "scapula", {-90, 130, 40}, {-113, 52, 81}, 200, {10, 25, 0}, {7, 15, 2}},
    {"serratus_anterior_upper",
     "scapula",
     {-40, -20, 122},
     {-112, 45, 84},
     250,
     {10, 15, 10},
     {8, 15, 2}},
    {"serratus_anterior_lower",
     "scapula",
     {-40, -150, 148},
     {-150, -100, 96},
     500,
     {25, 35, 5},
     {3, 12, 2}},
    {"pectoralis_minor", "scapula", {15, -100, 70}, {-3, -25, 142}, 200, {5, 30, 10}, {4, 3, 4}},
};

Eigen::Vector3d toMetres(const double (&p_mm)[3]) {
    return 1e-3 * Eigen::Vector3d(p_mm[0], p_mm[1], p_mm[2]);
}

}  // namespace

std::vector<MusclePathDescription> makeDefaultGirdleMusclePaths(
    const ShoulderModelDescription& model, int linesPerMuscle) {
    if (linesPerMuscle < 1 || linesPerMuscle > 16)
        throw Error("makeDefaultGirdleMusclePaths: linesPerMuscle " +
                    std::to_string(linesPerMuscle) + " must lie in [1, 16]");
    const BoneDescription& thorax = model.getBone("thorax");
    std::vector<MusclePathDescription> paths;
    for (const StandIn& s : kStandIns) {
        const BoneDescription& insertion = model.getBone(s.insertionBone);
        for (int k = 0; k < linesPerMuscle; ++k) {
            // lines at the centres of equal parts of the attachment areas: one line is the centre
            const double t = linesPerMuscle == 1 ? 0 : -1 + (2.0 * k + 1) / linesPerMuscle;
            MusclePathDescription path;
            path.name = linesPerMuscle == 1 ? std::string(s.name)
                                            : std::string(s.name) + "_" + std::to_string(k + 1);
            const Eigen::Vector3d origin_T =
                toMetres(s.origin_T_mm) + t * toMetres(s.originHalfExtent_T_mm);
            const Eigen::Vector3d insertion_T =
                toMetres(s.insertion_T_mm) + t * toMetres(s.insertionHalfExtent_T_mm);
            path.pathPoints.push_back({"thorax", thorax.X_TB.inverse() * origin_T});
            path.pathPoints.push_back({s.insertionBone, insertion.X_TB.inverse() * insertion_T});
            path.maxIsometricForce_N = s.maxForce_N / linesPerMuscle;
            paths.push_back(path);
        }
    }
    return paths;
}

}  // namespace shellmuscle
