// Verification of automatic muscle generation (suite "generation"): every muscle of the default
// model (assets/default_model/muscles.json) generated on the default bones, measured against the
// requirements of a generated muscle. Rows per muscle:
//   attachment_error_m     edges of the surface on their attachment curves (<= 0.1 mm)
//   attachment_curve_on_bone_m  the attachment curves' points on their bone meshes (<= 0.1 mm;
//                          the curves are smoothed along the bone normal within 0.08 mm)
//   penetration_m          deepest point of the rest surface inside any bone (<= 0.5 mm)
//   min_jacobian_ratio     smallest |a1 x a2| / mean over the samples (> 0)
//   min_normal_cosine      smallest cosine between neighbouring sample normals (> 0: no fold)
//   max_curvature_per_m    largest principal curvature (<= 1000 1/m, radius >= 1 mm)
//   mechanics_converged    inflation and release converged (1)
//   released_load_factor   pressure left on the rest state (0)
//   humeral_head_gap_m     (cuff except teres minor, deltoid) smallest gap to the humerus among
//                          points within 1.3 head radii of the head centre (<= 1 mm)
//   straight_line_depth_m  deepest point inside bone of the 15 straight lines between matching
//                          points of the resampled curves (> 0: a line-segment model of the
//                          muscle, one line per point across, would cut through bone)
//   time_s                 generation time (reported; bound 120 s)
// plus the determinism row (same input, same control points to 1e-12 m).
// With --quick the muscles come from the cache (generated once per cache folder) and the
// determinism row regenerates one muscle without the mechanical steps.

#include "GenerationRows.h"
#include "VerifyRegistry.h"

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <algorithm>
#include <cstdlib>
#include <set>

namespace shellmuscle::verify {
namespace {

std::vector<Row> checkDefaultMuscles(const Options& options) {
    std::vector<Row> rows;
    // a run filtered to some thoracoscapular paths (GenerationOpenSimChecks.cpp) skips these
    if (const char* only = std::getenv("SHELLMUSCLE_TSM_MUSCLES"); only && *only)
        return rows;
    const ShoulderModelDescription model = loadDefaultShoulderModel();
    DefaultMuscleOptions muscleOptions;
    muscleOptions.useCache = options.quick;
    const std::vector<GeneratedMuscle> muscles = loadDefaultMuscles(model, muscleOptions);
    const MuscleGenerator generator(makeMuscleGeneratorBones(model), muscleOptions.generator);
    const Eigen::Isometry3d& X_TH = model.getBone(bone::kHumerus).X_TB;
    const Eigen::Vector3d head_G = X_TH * model.humeralHead.p_HCentre_m;
    const double headRadius = model.humeralHead.radius_m;
    const std::set<std::string> touchHead = {"supraspinatus",  "infraspinatus",
                                             "subscapularis",  "deltoid_anterior",
                                             "deltoid_middle", "deltoid_posterior"};
    const HumeralHeadCheck head{bone::kHumerus, head_G, headRadius};
    for (const auto& m : muscles)
        appendGeneratedMuscleRows("default." + m.name + ".", generator, m, generator.calcMetrics(m),
                                  touchHead.count(m.name) ? &head : nullptr, rows);
    // determinism: the same definition generated twice
    const std::vector<MuscleSegmentDefinition> defs =
        MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), model);
    const auto it = std::find_if(defs.begin(), defs.end(),
                                 [](const auto& d) { return d.name == "infraspinatus"; });
    rows.push_back(determinismRow("default.", makeMuscleGeneratorBones(model),
                                  muscleOptions.generator, it != defs.end() ? *it : defs.front(),
                                  options.quick));
    return rows;
}

}  // namespace

SHELLMUSCLE_VERIFY_CHECK("generation", "default_muscles", checkDefaultMuscles);

}  // namespace shellmuscle::verify
