#include <shellmuscle/Error.h>
#include <shellmuscle/generation/MuscleSettling.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>

#include <gtest/gtest.h>

#include <memory>

using namespace shellmuscle;

namespace {

// A 2 cm x 1 cm plate clamped on both short edges, moved 1 mm out of its plane in the middle:
// it springs back flat at load factor 0.
std::unique_ptr<ShellNewtonSolver> makeSolver(const ShellNewtonOptions& options) {
    const BSplineSurface plate = makeRectangle(0.02, 0.01, 2, 2).refine(3, 2);
    ShellMaterialParameters params;
    params.thickness_m = 5e-4;
    ShellModelOptions modelOptions;
    modelOptions.bending = true;
    ShellModel model(plate, std::make_shared<NeoHookeanShellMaterial>(1e5, 2), params,
                     modelOptions);
    ShellDofMap dofs(model);
    for (int j = 0; j < plate.getNumV(); ++j) {
        dofs.fix(plate.index(0, j));
        dofs.fix(plate.index(plate.getNumU() - 1, j));
    }
    auto solver = std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs), options);
    Eigen::Matrix3Xd x = plate.getControlPoints();
    for (int j = 0; j < plate.getNumV(); ++j)
        for (int i = 1; i + 1 < plate.getNumU(); ++i)
            x(2, plate.index(i, j)) = 1e-3;
    solver->setPositions(x);
    return solver;
}

ShellNewtonOptions makeStepOptions() {
    ShellNewtonOptions options;
    options.numLoadSteps = 4;
    options.maxStepHalvings = 6;
    options.maxIterations = 1;
    return options;
}

}  // namespace

TEST(MuscleSettling, SettlesInOneLongSolveAndRestoresTheOptions) {
    const ShellNewtonOptions step = makeStepOptions();
    const auto solver = makeSolver(step);
    const MuscleSettling settling(step);
    const ShellNewtonReport report = settling.settle(*solver, 0.0);
    EXPECT_TRUE(report.converged);
    EXPECT_EQ(report.loadSteps, 1);
    EXPECT_EQ(report.stepHalvings, 0);
    // more iterations than a load step allows (one), at most those of the long solve
    EXPECT_GT(report.iterations, step.maxIterations);
    EXPECT_LE(report.iterations, MuscleSettling::kIterationFactor * step.maxIterations);
    EXPECT_LT(solver->getPositions().row(2).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(solver->getOptions().numLoadSteps, step.numLoadSteps);
    EXPECT_EQ(solver->getOptions().maxStepHalvings, step.maxStepHalvings);
    EXPECT_EQ(solver->getOptions().maxIterations, step.maxIterations);
}

TEST(MuscleSettling, RestoresTheOptionsWhenItFails) {
    ShellNewtonOptions step = makeStepOptions();
    step.maxIterations = 0;  // no iteration allowed: the solve cannot converge
    const auto solver = makeSolver(step);
    const Eigen::Matrix3Xd start = solver->getPositions();
    EXPECT_THROW(MuscleSettling(step).settle(*solver, 0.0), ConvergenceError);
    EXPECT_EQ(solver->getOptions().numLoadSteps, step.numLoadSteps);
    EXPECT_EQ(solver->getOptions().maxIterations, 0);
    EXPECT_EQ((solver->getPositions() - start).cwiseAbs().maxCoeff(), 0.0);
}
