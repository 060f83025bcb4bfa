#pragma once
/// @file
/// Settling of MuscleGenerator's sheet at a fixed load in one long Newton solve.

#include <shellmuscle/generation/GeneratedMuscle.h>
#include <shellmuscle/generation/MuscleGenerationSheet.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <vector>

namespace shellmuscle {

/// Settling of the generation sheet onto the bones at a fixed load factor: one load step, no step
/// halvings, ten times the Newton iterations of a load step. At a fixed load a halved step would
/// repeat the same Newton iterations from the same state, so the settling gets one longer
/// attempt instead; under line-search cuts it converges only linearly. It settles the sheet at
/// the contact stages an inflation did not reach (MuscleRelease) and removes the rest of the
/// pressure at once after a stalled release (MuscleRetryPolicy::settleStalledRelease()).
class MuscleSettling {
public:
    /// Newton iterations of the long solve per iteration allowed in a load step.
    static constexpr int kIterationFactor = 10;

    /// Settling with solvers whose load steps use `stepOptions` (the sheet's Newton options).
    explicit MuscleSettling(const ShellNewtonOptions& stepOptions);

    /// Solves `solver` to `loadFactor` in one long solve; its options are restored afterwards
    /// (also when the solve fails).
    /// @throws shellmuscle::ConvergenceError if the solve fails (state unchanged)
    ShellNewtonReport settle(ShellNewtonSolver& solver, double loadFactor) const;

    /// Settles `solver` at its current load factor at each of `stages` in turn (contact
    /// stiffness as fractions of MuscleGeneratorOptions::contactStiffness_Pa_per_m, set on
    /// `sheet`'s contact term, which `solver` must hold); the Newton iterations are counted as
    /// the muscle's inflationIterations.
    /// @throws shellmuscle::ConvergenceError if a stage fails
    void settleAtContactStages(MuscleGenerationSheet& sheet, ShellNewtonSolver& solver,
                               const std::vector<double>& stages, GeneratedMuscle& muscle) const;

private:
    int m_maxIterations = 0;
};

}  // namespace shellmuscle
