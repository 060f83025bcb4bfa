#pragma once
// Rows of the generation suite shared by the default muscles (GenerationChecks.cpp) and the
// muscles generated from an imported OpenSim model (GenerationOpenSimChecks.cpp): the same
// requirements of a generated muscle for every one of them.

#include "VerifyRegistry.h"

#include <shellmuscle/generation/MuscleGenerator.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace shellmuscle::verify {

/// A row requiring computed > bound.
inline Row lowerBound(const std::string& check, double bound, double computed) {
    Row row;
    row.check = check;
    row.reference = bound;
    row.computed = computed;
    row.tolerance = 0;
    row.relError = computed > bound ? 0.0 : bound - computed;
    row.passed = std::isfinite(computed) && computed > bound;
    row.status = row.passed ? "pass" : "FAIL";
    return row;
}

/// Where a muscle that should wrap the humeral head is checked against it (frame G).
struct HumeralHeadCheck {
    std::string bone;  ///< the humerus' bone name
    Eigen::Vector3d centre_G = Eigen::Vector3d::Zero();
    double radius_m = 0;
};

/// The rows of one generated muscle, named `prefix` + check (see GenerationChecks.cpp for the
/// list); `head` non-null adds the humeral-head gap and straight-line rows. `metrics` are
/// generator.calcMetrics(muscle).
inline void appendGeneratedMuscleRows(const std::string& prefix, const MuscleGenerator& generator,
                                      const GeneratedMuscle& m, const MuscleGenerationMetrics& q,
                                      const HumeralHeadCheck* head, std::vector<Row>& rows) {
    rows.push_back(bound(prefix + "attachment_error_m", 1e-4, q.maxAttachmentError_m));
    rows.push_back(
        bound(prefix + "attachment_curve_on_bone_m", 1e-4, q.maxAttachmentCurveDistance_m));
    rows.push_back(bound(prefix + "penetration_m", 5e-4, q.maxPenetration_m));
    rows.push_back(lowerBound(prefix + "min_jacobian_ratio", 0.0, q.minJacobianRatio));
    rows.push_back(lowerBound(prefix + "min_normal_cosine", 0.0, q.minNeighbourNormalCosine));
    rows.push_back(bound(prefix + "max_curvature_per_m", 1000.0, q.maxCurvature_per_m));
    rows.push_back(
        match(prefix + "mechanics_converged", 1.0, m.mechanicsConverged ? 1.0 : 0.0, 0.0));
    rows.push_back(match(prefix + "released_load_factor", 0.0, m.releasedLoadFactor, 0.0, 1.0));
    if (head) {
        const double gap =
            generator.calcMinDistanceNear(m, head->bone, head->centre_G, 1.3 * head->radius_m);
        rows.push_back(bound(prefix + "humeral_head_gap_m", 1e-3, std::max(0.0, gap)));
        // the deepest of the straight lines between matching attachment points: a line model
        // with one line per point across (the mid line alone is in the stderr table)
        rows.push_back(lowerBound(prefix + "straight_line_depth_m", 0.0, q.straightLineMaxDepth_m));
    }
    rows.push_back(bound(prefix + "time_s", 120.0, m.totalTime_s));
}

/// Determinism row: `definition` generated twice by `bones` and `generatorOptions` (without the
/// mechanical steps when `quick`); the largest control-point difference (m) must be <= 1e-12.
inline Row determinismRow(const std::string& prefix, const std::vector<MuscleGeneratorBone>& bones,
                          MuscleGeneratorOptions generatorOptions,
                          const MuscleSegmentDefinition& definition, bool quick) {
    if (quick)
        generatorOptions.runMechanics = false;
    const MuscleGenerator generator(bones, generatorOptions);
    const GeneratedMuscle a = generator.generate(definition);
    const GeneratedMuscle b = generator.generate(definition);
    return bound(prefix + definition.name + ".determinism_m", 1e-12,
                 (a.restSurface->getControlPoints() - b.restSurface->getControlPoints())
                     .cwiseAbs()
                     .maxCoeff());
}

}  // namespace shellmuscle::verify
