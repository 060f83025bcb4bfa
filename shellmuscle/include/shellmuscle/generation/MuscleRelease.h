#pragma once
/// @file
/// Step 5 of MuscleGenerator: release of the inflation pressure, the sheet settling onto the
/// bones by contact.

#include <shellmuscle/generation/GeneratedMuscle.h>
#include <shellmuscle/generation/MuscleGenerationSheet.h>
#include <shellmuscle/generation/MuscleGeneratorOptions.h>
#include <shellmuscle/generation/MuscleRetryPolicy.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <Eigen/Core>

#include <vector>

namespace shellmuscle {

/// The pressure of an inflated MuscleGenerationSheet is removed in load steps (getLoadFactors())
/// and the sheet settles onto the bones by contact.
///
/// With MuscleGeneratorOptions::conservativeRelease the follower pressure's forces at the
/// inflated state are frozen into a dead load (the same forces there, so the release starts in
/// equilibrium, but with a potential), released by a solver of the same sheet that modifies an
/// indefinite tangent and backtracks on the energy. That solver first settles the sheet at the
/// contact stages the inflation did not reach (MuscleSettling), from the pressure reached: a
/// sheet whose inflation failed is settled from its start without being lifted off first. A
/// stepped release that stalls is finished by MuscleRetryPolicy::settleStalledRelease(). If
/// that fails too, the last converged state is kept and the pressure left on it is reported
/// (GeneratedMuscle::releasedLoadFactor).
/// Without it the follower pressure itself is released by the inflation's solver.
class MuscleRelease {
public:
    /// Load factors of the stepped release, from the inflation down to 0; those at or above the
    /// inflated load factor are skipped.
    static const std::vector<double>& getLoadFactors();

    /// Holds references to the options and the policy, which must outlive it.
    MuscleRelease(const MuscleGeneratorOptions& options, const MuscleRetryPolicy& retry);

    /// Releases `sheet` after MuscleInflation::inflate() left `stagesLeft`; records in `muscle`
    /// releaseIterations, releasedLoadFactor (the last load factor reached), releaseStalledAt,
    /// the Newton iterations of the settling at the stages left (inflationIterations) and a
    /// note in mechanicsMessage where the inflation failed or the release stalled. Returns the
    /// released control points (G, m; the layout of the fitted surface).
    /// @throws shellmuscle::ConvergenceError if not even the first release step converged or
    ///         the settling at a contact stage failed
    Eigen::Matrix3Xd release(MuscleGenerationSheet& sheet, const std::vector<double>& stagesLeft,
                             GeneratedMuscle& muscle) const;

private:
    // The stepped release of `solver`; a stalled step is finished by the retry policy if
    // `settling` is given.
    void releaseInSteps(ShellNewtonSolver& solver, const MuscleSettling* settling,
                        GeneratedMuscle& muscle) const;

    const MuscleGeneratorOptions& m_options;
    const MuscleRetryPolicy& m_retry;
};

}  // namespace shellmuscle
