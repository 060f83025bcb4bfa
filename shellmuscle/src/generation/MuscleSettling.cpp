#include <shellmuscle/generation/MuscleSettling.h>

#include "GenerationTrace.h"

#include <string>

namespace shellmuscle {

MuscleSettling::MuscleSettling(const ShellNewtonOptions& stepOptions)
    : m_maxIterations(kIterationFactor * stepOptions.maxIterations) {}

ShellNewtonReport MuscleSettling::settle(ShellNewtonSolver& solver, double loadFactor) const {
    const ShellNewtonOptions stepped = solver.getOptions();
    solver.updOptions().numLoadSteps = 1;
    solver.updOptions().maxStepHalvings = 0;
    solver.updOptions().maxIterations = m_maxIterations;
    try {
        const ShellNewtonReport report = solver.solve(loadFactor);
        solver.updOptions() = stepped;
        return report;
    } catch (const ConvergenceError&) {
        solver.updOptions() = stepped;
        throw;
    }
}

void MuscleSettling::settleAtContactStages(MuscleGenerationSheet& sheet, ShellNewtonSolver& solver,
                                           const std::vector<double>& stages,
                                           GeneratedMuscle& muscle) const {
    const GenerationTrace trace(muscle.name);
    for (const double stage : stages) {
        sheet.setContactStage(stage);
        try {
            const ShellNewtonReport report = settle(solver, solver.getLoadFactor());
            muscle.inflationIterations += report.iterations;
            trace.report("settling at contact stage " + std::to_string(stage), report);
        } catch (const ConvergenceError& e) {
            trace.failure("settling at contact stage " + std::to_string(stage), e);
            throw;
        }
    }
}

}  // namespace shellmuscle
