#include <shellmuscle/generation/MuscleGenerationMetrics.h>
#include <shellmuscle/generation/MuscleRetryPolicy.h>

#include "GenerationTrace.h"

#include <algorithm>
#include <string>

namespace shellmuscle {

MuscleRetryPolicy::MuscleRetryPolicy(const MuscleBoneSet& bones,
                                     const MuscleGeneratorOptions& options)
    : m_bones(bones), m_options(options) {}

bool MuscleRetryPolicy::triesThickerSheet() const {
    return m_options.retryCurvature_per_m > 0 && m_options.runMechanics;
}

bool MuscleRetryPolicy::triesLoweredPath() const {
    return m_options.pathPush == MusclePathPush::GradientThenLowered;
}

GeneratedMuscle MuscleRetryPolicy::generateWithThickerSheet(const Generate& generate) const {
    MuscleGeneratorOptions options = m_options;
    options.retryCurvature_per_m = 0;
    GeneratedMuscle thin = generate(options);
    const bool same = m_options.retrySheetThickness_m == m_options.sheetThickness_m &&
                      m_options.retryContactSidePoints == m_options.contactSidePoints;
    const MuscleGenerationMetrics q = MuscleGenerationMetrics::calc(thin, m_bones);
    if (same || (q.maxCurvature_per_m <= m_options.retryCurvature_per_m &&
                 q.maxPenetration_m <= m_options.retryPenetration_m))
        return thin;
    options.sheetThickness_m = m_options.retrySheetThickness_m;
    options.contactSidePoints = m_options.retryContactSidePoints;
    GeneratedMuscle thick = generate(options);
    const double both = thin.totalTime_s + thick.totalTime_s;
    GeneratedMuscle& kept = calcBadness(thick) < calcBadness(thin) ? thick : thin;
    kept.totalTime_s = both;  // the time to generate it includes the other candidate
    return std::move(kept);
}

GeneratedMuscle MuscleRetryPolicy::generateWithLoweredPath(const MuscleSegmentDefinition& def,
                                                           const Generate& generate) const {
    MuscleGeneratorOptions options = m_options;
    options.pathPush = MusclePathPush::Gradient;
    GeneratedMuscle gradient = generate(options);
    if (def.guide.p_B_m.cols() > 0 ||
        MuscleGenerationMetrics::calcIrregularity(*gradient.fittedSurface) <=
            1.0 / m_options.pathClearance_m)
        return gradient;
    options.pathPush = MusclePathPush::LoweredFromOutside;
    GeneratedMuscle lowered = generate(options);
    const double both = gradient.totalTime_s + lowered.totalTime_s;
    GeneratedMuscle& kept = calcBadness(lowered) < calcBadness(gradient) ? lowered : gradient;
    kept.totalTime_s = both;  // the time to generate it includes the other candidate
    return std::move(kept);
}

std::pair<int, double> MuscleRetryPolicy::calcBadness(const GeneratedMuscle& m) const {
    const MuscleGenerationMetrics q = MuscleGenerationMetrics::calc(m, m_bones);
    const double shape =
        q.minNeighbourNormalCosine > 0 ? q.maxCurvature_per_m * m_options.pathClearance_m : 1e300;
    return {m.mechanicsConverged && m.releasedLoadFactor == 0 ? 0 : 1,
            std::max(q.maxPenetration_m / m_options.contactGap_m, shape)};
}

bool MuscleRetryPolicy::settleStalledRelease(ShellNewtonSolver& stalled,
                                             const MuscleSettling& settling,
                                             GeneratedMuscle& muscle) const {
    const GenerationTrace trace(muscle.name);
    try {
        const double stalledAt = muscle.releasedLoadFactor;
        const ShellNewtonReport report = settling.settle(stalled, 0.0);
        muscle.releaseIterations += report.iterations;
        muscle.releasedLoadFactor = 0.0;
        muscle.releaseStalledAt = stalledAt;
        trace.report("settling without the pressure", report);
        if (!muscle.mechanicsMessage.empty())
            muscle.mechanicsMessage += "; ";
        else
            muscle.mechanicsMessage = "MuscleGenerator: muscle '" + muscle.name + "': ";
        muscle.mechanicsMessage += "the release stalled below the load factor " +
                                   std::to_string(stalledAt) +
                                   "; the rest of the pressure was removed at once";
        return true;
    } catch (const ConvergenceError& e) {
        trace.failure("settling without the pressure", e);
        return false;
    }
}

}  // namespace shellmuscle
