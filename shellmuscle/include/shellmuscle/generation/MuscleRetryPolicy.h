#pragma once
/// @file
/// What MuscleGenerator tries again, and how, when a try falls short.

#include <shellmuscle/generation/GeneratedMuscle.h>
#include <shellmuscle/generation/MuscleBoneSet.h>
#include <shellmuscle/generation/MuscleGeneratorOptions.h>
#include <shellmuscle/generation/MuscleSegmentDefinition.h>
#include <shellmuscle/generation/MuscleSettling.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <functional>
#include <utility>

namespace shellmuscle {

/// The retry policy of the generation:
/// - a stepped release that stalls (the load path has a limit point, no step past it
///   converges) is finished by removing the rest of the pressure at once in one long solve
///   (settleStalledRelease(), with the conservative release only);
/// - a rest state curled tighter than MuscleGeneratorOptions::retryCurvature_per_m or deeper in a
///   bone than retryPenetration_m is generated again with the thicker sheet and the side
///   contact points of the second try (generateWithThickerSheet());
/// - a gradient path whose fit folds is generated lowered from outside too
///   (generateWithLoweredPath(), MusclePathPush::GradientThenLowered);
/// - of two candidates the one with the smaller calcBadness() is kept, and its totalTime_s
///   counts both.
///
/// Holds references to the bones and options, which must outlive it.
class MuscleRetryPolicy {
public:
    /// One try of the generation with the given options (the caller's segment and resolution).
    using Generate = std::function<GeneratedMuscle(const MuscleGeneratorOptions& options)>;

    MuscleRetryPolicy(const MuscleBoneSet& bones, const MuscleGeneratorOptions& options);

    /// Whether a generation runs through generateWithThickerSheet(): retryCurvature_per_m > 0
    /// and the mechanics on.
    bool triesThickerSheet() const;
    /// Whether a generation runs through generateWithLoweredPath(): pathPush is
    /// GradientThenLowered.
    bool triesLoweredPath() const;

    /// The thin sheet first (the options with retryCurvature_per_m = 0); if its rest state is
    /// curled or deep as above (and the second try differs from the first), the thicker sheet
    /// too (sheetThickness_m = retrySheetThickness_m, contactSidePoints =
    /// retryContactSidePoints), and the better kept.
    GeneratedMuscle generateWithThickerSheet(const Generate& generate) const;
    /// The gradient path first (pathPush = Gradient); unless `def` has a guide curve or the fit
    /// is regular (MuscleGenerationMetrics::calcIrregularity() <= 1 / pathClearance_m), the
    /// lowered path too (pathPush = LoweredFromOutside), and the better kept.
    GeneratedMuscle generateWithLoweredPath(const MuscleSegmentDefinition& def,
                                            const Generate& generate) const;

    /// Ranking of a candidate rest state (smaller is better): 0 if settled and released all the
    /// way (else 1), then max(penetration / contactGap_m, curvature x pathClearance_m), a fold
    /// counting as unbounded.
    std::pair<int, double> calcBadness(const GeneratedMuscle& muscle) const;

    /// After a failed step of the stepped release of `stalled` (at muscle.releasedLoadFactor),
    /// settles it without the pressure in one long solve. On success records the release in
    /// `muscle` (releaseIterations, releasedLoadFactor = 0, releaseStalledAt, a note in
    /// mechanicsMessage) and returns true; on failure returns false with `stalled` unchanged.
    bool settleStalledRelease(ShellNewtonSolver& stalled, const MuscleSettling& settling,
                              GeneratedMuscle& muscle) const;

private:
    const MuscleBoneSet& m_bones;
    const MuscleGeneratorOptions& m_options;
};

}  // namespace shellmuscle
