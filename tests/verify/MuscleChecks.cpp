// Verification of the generated muscles as muscles (suite "muscles"): strength, lines of action
// and contact in motion, on the default model and on the thoracoscapular subject model (needs
// ../shared/data). The rig (support/MuscleSweep.h): girdle welded at rest, humerus on a ball about
// the GH centre, each muscle re-solved quasi-statically with its bone contact.
// Rows per model (prefix default. or tsm.):
//   <muscle>.max_isometric_force_N   insertion tension at activation 1 in the rest posture
//                                    against the reference (the imported model's
//                                    max_isometric_force; the default definitions' PCSA times
//                                    the sheets' sigma_max), within 10 %
//   <muscle>.penetration_m           deepest point of the solved sheet in any bone over every
//                                    pose of the sweeps (<= 1 mm)
//   <muscle>.failed_solves           solves without equilibrium in the sweeps (0)
//   moment-arm rows (activation 0.5, elevation 0-120 deg in 10 deg steps in the coronal and
//   scapular planes and in flexion; axial rotation at 0 and 90 deg of coronal abduction), each
//   the extreme value over its range against 0:
//   <deltoid part>.elevator_<plane>_min_m          > 0 over 0-120 deg (coronal, scapular)
//   <supraspinatus>.elevator_below_30_min_m        > 0 over 0-30 deg (coronal, scapular)
//   <pectoralis major, latissimus dorsi, teres major>.depressor_above_30_max_m  < 0 over
//                                                  40-120 deg of coronal abduction
//   <infraspinatus, teres minor>.external_rotator_<0|90>_m  > 0
//   <subscapularis>.internal_rotator_<0|90>_m      < 0
// The full moment-arm tables go to stderr.

#include "GenerationRows.h"
#include "ThoracoscapularMuscles.h"
#include "VerifyRegistry.h"
#include "support/MuscleSweep.h"

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace shellmuscle::verify {
namespace {

using test::ElevationPlane;
using test::MuscleElevationSweep;
using test::MusclePoseResult;
using test::MuscleSweepRig;

constexpr double kStrengthTolerance = 0.10;
constexpr double kMaxPenetration_m = 1e-3;

// A row requiring computed < bound.
Row upperBoundStrict(const std::string& check, double bound, double computed) {
    Row row;
    row.check = check;
    row.reference = bound;
    row.computed = computed;
    row.relError = computed < bound ? 0.0 : computed - bound;
    row.passed = std::isfinite(computed) && computed < bound;
    row.status = row.passed ? "pass" : "FAIL";
    return row;
}

enum class Role { Deltoid, Supraspinatus, Depressor, ExternalRotator, InternalRotator, Other };

// What a muscle is checked for, by the name of the model's segment.
Role findRole(const std::string& name) {
    const auto has = [&](const char* part) {
        std::string lower = name;
        std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
        return lower.find(part) != std::string::npos;
    };
    if (has("deltoid"))
        return Role::Deltoid;
    if (has("supraspinatus"))
        return Role::Supraspinatus;
    if (has("pectoralismajor") || has("latissimus") || has("teresmajor") || has("teres_major") ||
        has("pectoralis_major"))
        return Role::Depressor;
    if (has("infraspinatus") || has("teresminor") || has("teres_minor"))
        return Role::ExternalRotator;
    if (has("subscapularis"))
        return Role::InternalRotator;
    return Role::Other;
}

struct ModelMuscles {
    std::string prefix;  // "default." or "tsm."
    ShoulderModelDescription model;
    std::vector<GeneratedMuscle> muscles;
    std::vector<MuscleSegmentDefinition> definitions;
    std::vector<test::MuscleSweepBone> bones;
    std::map<std::string, double> referenceForce_N;  // by muscle; absent = none
    // contact surfaces replacing grids of the meshes (ReducedShoulderOptions::contactSurfaces)
    std::map<std::string, std::shared_ptr<const ContactSurface>> contactSurfaces;
};

double extreme(const MuscleElevationSweep& s, double from_deg, double to_deg, bool wantMin,
               const Eigen::Vector3d* axis = nullptr) {
    double value = wantMin ? 1e300 : -1e300;
    for (size_t k = 0; k < s.poses.size(); ++k) {
        if (s.angles_deg[k] < from_deg - 1e-9 || s.angles_deg[k] > to_deg + 1e-9)
            continue;
        const MusclePoseResult& p = s.poses[k];
        const double r = p.calcMomentArm_m(axis ? *axis : p.elevationAxis_G);
        if (!std::isfinite(r))
            return std::numeric_limits<double>::quiet_NaN();
        value = wantMin ? std::min(value, r) : std::max(value, r);
    }
    return value;
}

std::vector<Row> checkModel(const ModelMuscles& m, bool strength, bool motion) {
    std::vector<Row> rows;
    test::MuscleSweepOptions options;
    options.model.contactSurfaces = m.contactSurfaces;
    const MuscleSweepRig rig(m.model, m.muscles, m.definitions, m.bones, options);
    for (const std::string& note : rig.getNotes())
        std::fprintf(stderr, "%snote: %s\n", m.prefix.c_str(), note.c_str());
    std::fprintf(stderr, "%smoment arms (mm) at activation %.2f about the elevation axis, angles",
                 m.prefix.c_str(), options.activation);
    for (double a : options.angles_deg)
        std::fprintf(stderr, " %g", a);
    std::fprintf(stderr, " deg\n");
    for (int k = 0; k < static_cast<int>(m.muscles.size()); ++k) {
        const GeneratedMuscle& g = m.muscles[k];
        const std::string p = m.prefix + g.name + ".";
        if (strength) {
            const MusclePoseResult full = rig.calcRestPose(k, 1.0);
            const auto ref = m.referenceForce_N.find(g.name);
            std::fprintf(
                stderr,
                "%s%-26s strength: %8.1f N at activation 1 (reference %s N; bone contact %.1f "
                "N)%s\n",
                m.prefix.c_str(), g.name.c_str(), full.solved ? full.tension_N : NAN,
                ref != m.referenceForce_N.end() ? std::to_string(ref->second).c_str() : "-",
                full.contactForce_N, full.solved ? "" : (" not solved: " + full.failure).c_str());
            if (ref != m.referenceForce_N.end())
                rows.push_back(match(p + "max_isometric_force_N", ref->second,
                                     full.solved ? full.tension_N : NAN, kStrengthTolerance));
        }
        if (!motion || !rig.crossesGlenohumeral(k))
            continue;
        // the straight lines between the attachment curves (fibre i from origin sample i to
        // insertion sample i, the curves resampled to the same count), for telling the
        // attachments' share of a moment arm from the sheet's path
        {
            const int n = 9;
            const auto sample = [](const Eigen::Matrix3Xd& c, double t) {
                const double x = t * (c.cols() - 1);
                const int i = std::min(static_cast<int>(x), static_cast<int>(c.cols()) - 2);
                return Eigen::Vector3d((1 - (x - i)) * c.col(i) + (x - i) * c.col(i + 1));
            };
            std::fprintf(stderr, "%s%-26s straight lines at rest (mm):", m.prefix.c_str(),
                         g.name.c_str());
            for (const ElevationPlane plane :
                 {ElevationPlane::Coronal, ElevationPlane::Scapular, ElevationPlane::Flexion}) {
                const Eigen::Vector3d axis = rig.getElevationAxis(plane);
                double sum = 0;
                for (int i = 0; i < n; ++i) {
                    const double t = static_cast<double>(i) / (n - 1);
                    const bool originOnArm = g.originBone == "humerus" || g.originBone == "forearm";
                    const Eigen::Vector3d arm =
                        sample(originOnArm ? g.originCurve_G : g.insertionCurve_G, t);
                    const Eigen::Vector3d other =
                        sample(originOnArm ? g.insertionCurve_G : g.originCurve_G, t);
                    sum += (arm - rig.getCentre_G()).cross((other - arm).normalized()).dot(axis);
                }
                std::fprintf(stderr, " %s %.1f", test::getElevationPlaneName(plane), 1e3 * sum / n);
            }
            std::fprintf(stderr, "\n");
            // where each straight line passes the GH centre (mm, G): closest point - centre
            std::fprintf(stderr, "%s%-26s lines' closest approach to GH (mm, G x y z | d):",
                         m.prefix.c_str(), g.name.c_str());
            for (int i = 0; i < n; i += 2) {
                const double t = static_cast<double>(i) / (n - 1);
                const Eigen::Vector3d a = sample(g.originCurve_G, t);
                const Eigen::Vector3d b = sample(g.insertionCurve_G, t);
                const Eigen::Vector3d c = rig.getCentre_G();
                const double s01 = std::clamp((c - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
                const Eigen::Vector3d q = a + s01 * (b - a) - c;
                std::fprintf(stderr, "  %.0f %.0f %.0f | %.1f", 1e3 * q.x(), 1e3 * q.y(),
                             1e3 * q.z(), 1e3 * q.norm());
            }
            const Eigen::Vector3d o = g.originCurve_G.rowwise().mean() - rig.getCentre_G();
            const Eigen::Vector3d e = g.insertionCurve_G.rowwise().mean() - rig.getCentre_G();
            std::fprintf(stderr, "; origin mid %.0f %.0f %.0f, insertion mid %.0f %.0f %.0f\n",
                         1e3 * o.x(), 1e3 * o.y(), 1e3 * o.z(), 1e3 * e.x(), 1e3 * e.y(),
                         1e3 * e.z());
        }
        const std::vector<MuscleElevationSweep> sweeps = rig.calcSweeps(k);
        int failed = 0;
        double depth = 0;
        std::string deepest;
        for (const MuscleElevationSweep& s : sweeps) {
            std::fprintf(stderr, "%s%-26s %-9s", m.prefix.c_str(), g.name.c_str(),
                         test::getElevationPlaneName(s.plane));
            for (size_t a = 0; a < s.poses.size(); ++a) {
                const MusclePoseResult& r = s.poses[a];
                failed += r.solved ? 0 : 1;
                if (r.penetration_m > depth) {
                    depth = r.penetration_m;
                    deepest = r.penetrationBone + " at " + test::getElevationPlaneName(s.plane) +
                              " " + std::to_string(static_cast<int>(s.angles_deg[a])) + " (u " +
                              std::to_string(r.penetrationU).substr(0, 4) + ", v " +
                              std::to_string(r.penetrationV).substr(0, 4) + ")";
                }
                std::fprintf(stderr, " %6.1f", 1e3 * r.calcMomentArm_m(r.elevationAxis_G));
            }
            std::fprintf(stderr, "\n%s%-26s %-9s", m.prefix.c_str(), "  deepest / bone overlap",
                         "(mm)");
            for (const MusclePoseResult& r : s.poses)
                std::fprintf(stderr, " %4.1f/%-4.1f", 1e3 * r.penetration_m,
                             1e3 * r.humerusInScapula_m);
            std::fprintf(stderr, "\n");
        }
        const MuscleElevationSweep* coronal = nullptr;
        for (const auto& s : sweeps)
            if (s.plane == ElevationPlane::Coronal)
                coronal = &s;
        // axial rotation at 0 and 90 degrees of coronal abduction
        double axial0 = NAN, axial90 = NAN;
        if (coronal)
            for (size_t a = 0; a < coronal->poses.size(); ++a) {
                const MusclePoseResult& r = coronal->poses[a];
                if (coronal->angles_deg[a] == 0)
                    axial0 = r.calcMomentArm_m(r.axialAxis_G);
                if (coronal->angles_deg[a] == 90)
                    axial90 = r.calcMomentArm_m(r.axialAxis_G);
            }
        std::fprintf(stderr,
                     "%s%-26s axial rotation %.1f / %.1f mm at 0 / 90 deg; deepest %.2f mm (%s); "
                     "%d failed solves\n",
                     m.prefix.c_str(), g.name.c_str(), 1e3 * axial0, 1e3 * axial90, 1e3 * depth,
                     deepest.c_str(), failed);
        rows.push_back(bound(p + "penetration_m", kMaxPenetration_m, depth));
        rows.push_back(match(p + "failed_solves", 0.0, failed, 0.0, 1.0));
        switch (findRole(g.name)) {
            case Role::Deltoid:
                for (const auto& s : sweeps)
                    if (s.plane != ElevationPlane::Flexion)
                        rows.push_back(lowerBound(
                            p + "elevator_" + test::getElevationPlaneName(s.plane) + "_min_m", 0.0,
                            extreme(s, 0, 120, true)));
                break;
            case Role::Supraspinatus:
                for (const auto& s : sweeps)
                    if (s.plane != ElevationPlane::Flexion)
                        rows.push_back(lowerBound(p + "elevator_below_30_" +
                                                      test::getElevationPlaneName(s.plane) +
                                                      "_min_m",
                                                  0.0, extreme(s, 0, 30, true)));
                break;
            case Role::Depressor:
                if (coronal)
                    rows.push_back(upperBoundStrict(p + "depressor_above_30_max_m", 0.0,
                                                    extreme(*coronal, 40, 120, false)));
                break;
            case Role::ExternalRotator:
                rows.push_back(lowerBound(p + "external_rotator_0_m", 0.0, axial0));
                rows.push_back(lowerBound(p + "external_rotator_90_m", 0.0, axial90));
                break;
            case Role::InternalRotator:
                rows.push_back(upperBoundStrict(p + "internal_rotator_0_m", 0.0, axial0));
                rows.push_back(upperBoundStrict(p + "internal_rotator_90_m", 0.0, axial90));
                break;
            case Role::Other:
                break;
        }
    }
    return rows;
}

std::vector<Row> checkDefaultModel(bool strength, bool motion) {
    ModelMuscles m;
    m.prefix = "default.";
    m.model = loadDefaultShoulderModel();
    DefaultMuscleOptions muscleOptions;
    muscleOptions.useCache = true;
    m.muscles = loadDefaultMuscles(m.model, muscleOptions);
    m.definitions = MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), m.model);
    // the definition's PCSA at the sheets' sigma_max
    const double sigmaMax_Pa = test::MuscleSweepOptions().model.sigmaMax_Pa;
    for (const MuscleSegmentDefinition& d : m.definitions)
        if (d.pcsa_m2 > 0)
            m.referenceForce_N[d.name] = d.pcsa_m2 * sigmaMax_Pa;
    for (const MuscleGeneratorBone& b : makeMuscleGeneratorBones(m.model))
        m.bones.push_back({b.name, b.exactSurface ? b.exactSurface : b.surface});
    return checkModel(m, strength, motion);
}

std::vector<Row> checkThoracoscapularModel(bool strength, bool motion) {
    if (std::vector<Row> missing; !hasSharedData(getThoracoscapularModelFile(),
                                                 "thoracoscapular model: muscle rows", missing))
        return missing;
    const std::vector<std::string> names = {
        "Supraspinatus_A", "Supraspinatus_P", "Infraspinatus_S", "Infraspinatus_I", "TeresMinor",
        "Subscapularis_S", "Subscapularis_M", "Subscapularis_I", "DeltoideusClavicle_A",
        "DeltoideusScapula_M", "DeltoideusScapula_P", "TeresMajor", "Coracobrachialis",
        "PectoralisMajorClavicle_S", "PectoralisMajorThorax_I", "PectoralisMajorThorax_M",
        "LatissimusDorsi_S", "LatissimusDorsi_M", "LatissimusDorsi_I",
        // scapulothoracic
        "TrapeziusScapula_S", "TrapeziusScapula_M", "TrapeziusScapula_I", "TrapeziusClavicle_S",
        "SerratusAnterior_S", "SerratusAnterior_M", "SerratusAnterior_I", "Rhomboideus_S",
        "Rhomboideus_I", "LevatorScapulae", "PectoralisMinor",
        // biarticular
        "TRIlong", "BIC_long", "BIC_brevis"};
    DefaultMuscleOptions muscleOptions;
    muscleOptions.useCache = true;
    ThoracoscapularMuscles tsm = loadThoracoscapularMuscles(names, muscleOptions);
    std::vector<Row> rows;
    for (const auto& f : tsm.failures) {
        Row row;
        row.check = "tsm." + f.path + "." + f.stage;
        row.status = "ERROR: " + f.message;
        rows.push_back(row);
    }
    ModelMuscles m;
    m.prefix = "tsm.";
    m.model = tsm.model;
    m.muscles = tsm.muscles;
    for (const auto& a : tsm.spread)
        m.definitions.push_back(a.definition);
    for (const auto& path : tsm.model.musclePaths)
        m.referenceForce_N[path.name] = path.maxIsometricForce_N;
    for (const MuscleGeneratorBone& b : tsm.bones)
        m.bones.push_back({b.name, b.exactSurface ? b.exactSurface : b.surface});
    // the muscles touch what they were generated on (the meshes are open)
    for (const MuscleGeneratorBone& b : tsm.bones)
        if (b.surface)
            m.contactSurfaces[b.name] = b.contactSurface ? b.contactSurface : b.surface;
    const std::vector<Row> more = checkModel(m, strength, motion);
    rows.insert(rows.end(), more.begin(), more.end());
    return rows;
}

}  // namespace

SHELLMUSCLE_VERIFY_CHECK("muscles", "default_strength",
                         [](const Options&) { return checkDefaultModel(true, false); });
SHELLMUSCLE_VERIFY_CHECK("muscles", "default_motion",
                         [](const Options&) { return checkDefaultModel(false, true); });
SHELLMUSCLE_VERIFY_CHECK("muscles", "thoracoscapular_strength",
                         [](const Options&) { return checkThoracoscapularModel(true, false); });
SHELLMUSCLE_VERIFY_CHECK("muscles", "thoracoscapular_motion",
                         [](const Options&) { return checkThoracoscapularModel(false, true); });

}  // namespace shellmuscle::verify
