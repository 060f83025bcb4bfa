#include <shellmuscle/generation/MuscleInflation.h>

#include "GenerationTrace.h"

#include <string>

namespace shellmuscle {

const std::vector<double>& MuscleInflation::getContactStages() {
    static const std::vector<double> stages = {1e-3, 1e-2, 1e-1, 1.0};
    return stages;
}

MuscleInflation::MuscleInflation(const MuscleGeneratorOptions& options)
    : m_settlesFailedStages(options.conservativeRelease) {}

std::vector<double> MuscleInflation::inflate(MuscleGenerationSheet& sheet,
                                             GeneratedMuscle& muscle) const {
    const GenerationTrace trace(muscle.name);
    ShellNewtonSolver& solver = sheet.updSolver();
    const std::vector<double>& stages = getContactStages();
    std::vector<double> stagesLeft;
    for (size_t st = 0; st < stages.size(); ++st) {
        sheet.setContactStage(stages[st]);
        try {
            muscle.inflationIterations += inflatePartially(solver, muscle.inflatedLoadFactor);
        } catch (const ConvergenceError& e) {
            trace.failure("inflation at contact stage " + std::to_string(stages[st]), e);
            if (!m_settlesFailedStages)
                throw;
            stagesLeft.assign(stages.begin() + st, stages.end());
            muscle.inflatedLoadFactor = solver.getLoadFactor();
            break;
        }
        trace.note(" inflated to %g at contact stage %g", muscle.inflatedLoadFactor, stages[st]);
    }
    return stagesLeft;
}

int MuscleInflation::inflatePartially(ShellNewtonSolver& solver, double& loadFactor) {
    int iterations = 0;
    for (int halving = 0;; ++halving) {
        try {
            iterations += solver.solve(loadFactor).iterations;
            return iterations;
        } catch (const ConvergenceError& e) {
            iterations += e.getIterations();
            const double start = solver.getLoadFactor();  // the state the solve returned to
            if (halving == kMaxHalvings || !(loadFactor > start))
                throw;
            loadFactor = start + 0.5 * (loadFactor - start);
        }
    }
}

}  // namespace shellmuscle
