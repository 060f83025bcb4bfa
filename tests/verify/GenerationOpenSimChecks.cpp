// Verification of automatic muscle generation on an imported OpenSim model (suite
// "generation"): the thoracoscapular subject model (Seth et al. 2019, ../shared/data), its
// muscle paths that cross the glenohumeral joint spread into attachment curves by the documented
// rule (OpenSimMuscleAttachments.h) and generated on its bones at 0 degrees of humeral elevation
// (shoulder_elv = 0, other coordinates at the file's defaults). The rows per muscle are those of
// the default muscles (GenerationRows.h, named "tsm.<path>.<check>"): attachment error,
// penetration, Jacobian, normal cosine, curvature, mechanics, humeral-head gap and straight-line
// depth (cuff except teres minor, deltoid parts), time; plus the determinism row. A path the rule
// rejects gives one ERROR row. A per-muscle table (widths, contact bones, control points,
// times) goes to stderr. Without the data folder the rows are skipped with a note, as in the
// skeleton suite. With --quick the muscles come from the cache (one file per muscle,
// thoracoscapular_<muscle>-<key>.json, keyed by a hash of its spread definition, the bone meshes
// and poses and the generator options). The model's meshes are open: the bones are their closed
// 1 mm offset surfaces and the thorax the ThoraxEllipsoidStandIn
// (makeImportedMuscleGeneratorBones), for contact and for the penetration measure.

#include "GenerationRows.h"
#include "ThoracoscapularMuscles.h"
#include "VerifyRegistry.h"
#include "support/SharedData.h"

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>
#include <shellmuscle/bodies/opensim/OpenSimMuscleAttachments.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

namespace shellmuscle::verify {
namespace {

Row errorRow(const std::string& check, const std::string& message) {
    Row row;
    row.check = check;
    row.passed = false;
    row.status = "ERROR: " + message;
    return row;
}

std::vector<Row> checkThoracoscapularMuscles(const Options& options) {
    if (std::vector<Row> missing; !hasSharedData(getThoracoscapularModelFile(),
                                                 "thoracoscapular model: generation rows", missing))
        return missing;
    // the rotator cuff and deltoid elements (humeral-head rows), then the other paths from the
    // girdle or the thorax to the humerus
    const std::vector<std::string> names = getThoracoscapularHumerusMusclePaths();
    DefaultMuscleOptions muscleOptions;
    muscleOptions.useCache = options.quick;
    const ThoracoscapularMuscles tsm = loadThoracoscapularMuscles(names, muscleOptions);
    for (const auto& n : tsm.boneNotes)
        std::cerr << "shellmuscle-verify: note: thoracoscapular muscles: " << n << "\n";
    const std::set<std::string> touchHead = {
        "Supraspinatus_A",     "Supraspinatus_P",    "Infraspinatus_S", "Infraspinatus_I",
        "Subscapularis_S",     "Subscapularis_M",    "Subscapularis_I", "DeltoideusClavicle_A",
        "DeltoideusScapula_M", "DeltoideusScapula_P"};

    std::vector<Row> rows;
    for (const auto& f : tsm.failures)
        rows.push_back(errorRow("tsm." + f.path + "." + f.stage, f.message));
    const ShoulderModelDescription& model = tsm.model;
    const std::vector<MuscleGeneratorBone>& bones = tsm.bones;
    const std::vector<GeneratedMuscle>& muscles = tsm.muscles;
    const std::vector<OpenSimMuscleAttachments>& generated = tsm.spread;
    const MuscleGenerator generator(bones, muscleOptions.generator);
    const HumeralHeadCheck head{bone::kHumerus,
                                model.getBone(bone::kHumerus).X_TB * model.humeralHead.p_HCentre_m,
                                model.humeralHead.radius_m};

    std::fprintf(stderr,
                 "thoracoscapular muscles (rule: OpenSimMuscleAttachments.h)\n"
                 "%-22s %-14s %6s %6s %8s %9s %9s %9s %8s %4s %6s %7s %8s %7s %13s  %s\n",
                 "muscle", "shape", "wO_mm", "wI_mm", "Fmax_N", "attach_mm", "penet_mm", "curv_1/m",
                 "minJac", "mech", "load", "ctrlPts", "sheet_mm", "time_s", "line_mid/max",
                 "contact bones");
    for (size_t k = 0; k < muscles.size(); ++k) {
        const GeneratedMuscle& m = muscles[k];
        const OpenSimMuscleAttachments& a = generated[k];
        const MuscleGenerationMetrics q = generator.calcMetrics(m);
        appendGeneratedMuscleRows("tsm." + m.name + ".", generator, m, q,
                                  touchHead.count(m.name) ? &head : nullptr, rows);
        std::string contact;
        for (const auto& b : m.contactBones)
            contact += (contact.empty() ? "" : ",") + b;
        const BSplineSurface& s = *m.restSurface;
        std::fprintf(stderr,
                     "%-22s %-14s %6.1f %6.1f %8.1f %9.3f %9.3f %9.0f %8.3f %4d %6.2f %3dx%-3d "
                     "%8.1f %7.1f %6.2f/%6.2f  %s%s%s\n",
                     m.name.c_str(), getMuscleShapeName(m.shape), a.originWidth_m * 1e3,
                     a.insertionWidth_m * 1e3, a.pcsa_m2 * tsm.ruleOptions.specificTension_Pa,
                     q.maxAttachmentError_m * 1e3, q.maxPenetration_m * 1e3, q.maxCurvature_per_m,
                     q.minJacobianRatio, m.mechanicsConverged ? 1 : 0, m.releasedLoadFactor,
                     s.getNumU(), s.getNumV(), m.generationSheetThickness_m * 1e3, m.totalTime_s,
                     q.straightLineMidDepth_m * 1e3, q.straightLineMaxDepth_m * 1e3,
                     contact.c_str(), a.widthClamped ? " (width bounded)" : "",
                     a.originAlongBone ? " (origin along its bone, step 5b)" : "");
    }

    // determinism: the first definition generated twice (without the mechanics in --quick)
    if (!generated.empty())
        rows.push_back(determinismRow("tsm.", bones, muscleOptions.generator,
                                      generated.front().definition, options.quick));
    return rows;
}

}  // namespace

SHELLMUSCLE_VERIFY_CHECK("generation", "thoracoscapular_muscles", checkThoracoscapularMuscles);

}  // namespace shellmuscle::verify
