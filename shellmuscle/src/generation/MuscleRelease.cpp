#include <shellmuscle/generation/MuscleRelease.h>
#include <shellmuscle/generation/MuscleSettling.h>
#include <shellmuscle/shell/ShellDeadLoad.h>

#include "GenerationTrace.h"

#include <memory>
#include <string>

namespace shellmuscle {

const std::vector<double>& MuscleRelease::getLoadFactors() {
    static const std::vector<double> factors = {0.5, 0.25, 0.1, 0.05, 0.02, 0.01, 0.0};
    return factors;
}

MuscleRelease::MuscleRelease(const MuscleGeneratorOptions& options, const MuscleRetryPolicy& retry)
    : m_options(options), m_retry(retry) {}

Eigen::Matrix3Xd MuscleRelease::release(MuscleGenerationSheet& sheet,
                                        const std::vector<double>& stagesLeft,
                                        GeneratedMuscle& muscle) const {
    muscle.releasedLoadFactor = muscle.inflatedLoadFactor;
    ShellNewtonSolver& solver = sheet.updSolver();
    if (!m_options.conservativeRelease) {
        releaseInSteps(solver, nullptr, muscle);
        return solver.getPositions();
    }
    // the follower pressure frozen at the inflated state
    const Eigen::Matrix3Xd forces =
        sheet.getPressureLoad()->calcControlPointForces(solver.getModel(), solver.getPositions());
    auto dead = std::make_shared<ShellDeadLoad>();
    for (int k = 0; k < forces.cols(); ++k)
        dead->addControlPointForce(k, forces.col(k));
    ShellNewtonOptions releaseOptions = sheet.getNewtonOptions();
    releaseOptions.lineSearch = ShellLineSearch::Backtracking;
    releaseOptions.modifyIndefiniteTangent = true;
    ShellNewtonSolver releaseSolver(solver.getModel(), solver.getDofMap(), releaseOptions);
    releaseSolver.addTerm(sheet.getContact());
    releaseSolver.addTerm(dead);
    releaseSolver.setPositions(solver.getPositions());
    releaseSolver.setLoadFactor(solver.getLoadFactor());
    const MuscleSettling settling(sheet.getNewtonOptions());
    settling.settleAtContactStages(sheet, releaseSolver, stagesLeft, muscle);
    if (!stagesLeft.empty())
        muscle.mechanicsMessage = "MuscleGenerator: muscle '" + muscle.name +
                                  "': the inflation failed; settled from the load factor " +
                                  std::to_string(muscle.inflatedLoadFactor) + " reached";
    releaseInSteps(releaseSolver, &settling, muscle);
    return releaseSolver.getPositions();
}

void MuscleRelease::releaseInSteps(ShellNewtonSolver& solver, const MuscleSettling* settling,
                                   GeneratedMuscle& muscle) const {
    const GenerationTrace trace(muscle.name);
    for (const double factor : getLoadFactors()) {
        if (factor >= muscle.inflatedLoadFactor)
            continue;  // a partial inflation starts the release lower
        try {
            const ShellNewtonReport report = solver.solve(factor);
            muscle.releaseIterations += report.iterations;
            muscle.releasedLoadFactor = factor;
            trace.report("release to " + std::to_string(factor), report);
        } catch (const ConvergenceError& e) {
            trace.failure("release to " + std::to_string(factor), e);
            if (settling && m_retry.settleStalledRelease(solver, *settling, muscle))
                break;
            if (muscle.releasedLoadFactor == muscle.inflatedLoadFactor)
                throw;  // not even the first release step: the mechanics failed
            break;
        }
    }
}

}  // namespace shellmuscle
