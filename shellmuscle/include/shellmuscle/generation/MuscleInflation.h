#pragma once
/// @file
/// Step 4 of MuscleGenerator: inflation of the sheet off the bones with contact on.

#include <shellmuscle/generation/GeneratedMuscle.h>
#include <shellmuscle/generation/MuscleGenerationSheet.h>
#include <shellmuscle/generation/MuscleGeneratorOptions.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <vector>

namespace shellmuscle {

/// The follower pressure of a MuscleGenerationSheet pushes the sheet off the bones, with the
/// attachment rows fixed and contact on. The fit may cut into bone by millimetres, so contact
/// stiffens in stages (getContactStages(), a continuation) and the first solves need not resolve
/// a large penetration against a stiff penalty at once. At each stage the sheet is inflated as
/// far as a converging solve goes (inflatePartially()). When a stage fails even so, the
/// conservative release (MuscleGeneratorOptions::conservativeRelease) settles the sheet at the
/// remaining stages from the load reached (MuscleRelease); otherwise the failure is thrown.
class MuscleInflation {
public:
    /// Times inflatePartially() halves its target before it gives up.
    static constexpr int kMaxHalvings = 3;
    /// Contact stiffness of the continuation stages, as fractions of
    /// MuscleGeneratorOptions::contactStiffness_Pa_per_m, softest first.
    static const std::vector<double>& getContactStages();

    explicit MuscleInflation(const MuscleGeneratorOptions& options);

    /// Inflates `sheet` from its start; the Newton iterations and the load factor reached are
    /// recorded in `muscle` (inflationIterations, inflatedLoadFactor, which starts at 1). Returns
    /// the contact stages left when a stage failed (from the failed one on; empty when every
    /// stage converged).
    /// @throws shellmuscle::ConvergenceError if a stage fails and conservativeRelease is off
    std::vector<double> inflate(MuscleGenerationSheet& sheet, GeneratedMuscle& muscle) const;

    /// Inflation of `solver` to `loadFactor` (in/out). A narrow strap under a follower pressure
    /// can reach a limit point (it curls, Newton stalls) before the full pressure; the sheet is
    /// then inflated as far as it goes instead: the target is halved (at most kMaxHalvings
    /// times) until a solve converges, and `loadFactor` is lowered to it so that later stages
    /// and the release start from there. The pressure only lifts the sheet off the bones before
    /// it settles, so a lower one changes the path the release takes, not what is asked of the
    /// rest state. Returns the Newton iterations.
    /// @throws shellmuscle::ConvergenceError when even the smallest target fails
    static int inflatePartially(ShellNewtonSolver& solver, double& loadFactor);

private:
    bool m_settlesFailedStages = true;
};

}  // namespace shellmuscle
