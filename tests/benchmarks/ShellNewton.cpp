// Speed of the shell Newton solver: one Newton iteration (assembly + factorisation + solve) for
// quadratic neo-Hookean membrane patches of 8x4, 16x8 and 32x16 control points, its parts, and a
// warm-started re-solve after a small motion of a clamped edge (full and modified Newton).
// Run: build/bin/bench_ShellNewton [--benchmark_filter=...]

#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

namespace {

using namespace shellmuscle;

// A muscle-sized curved membrane (15 cm x 6 cm, a dome of 1 cm), quadratic, numU x numV control
// points, whose boundary control points are prescribed: stretched 10 % along x and 5 % along y
// so that the membrane is in biaxial tension and its tangent positive definite (a membrane in
// compression has no stiffness against wrinkling). The
// "clamped edge" that moves in the warm re-solve is the u = end edge.
struct MembraneCase {
    std::unique_ptr<ShellNewtonSolver> solver;
    std::vector<int> movingEdge;
    Eigen::Matrix3Xd reference;
};

MembraneCase makeMembrane(int numU, int numV) {
    const double length = 0.15, width = 0.06;
    BSplineSurface surface = makeRectangle(length, width, 2, 2).refine(numU - 2, numV - 2);
    Eigen::Matrix3Xd P = surface.getControlPoints();
    for (int k = 0; k < P.cols(); ++k)
        P(2, k) = 0.01 * std::sin(M_PI * P(0, k) / length) * std::sin(M_PI * P(1, k) / width);
    surface.setControlPoints(P);
    ShellMaterialParameters params;
    params.thickness_m = 0.005;
    ShellModelOptions options;
    options.bending = false;
    ShellModel model(surface, std::make_shared<NeoHookeanShellMaterial>(2e4), params, options);
    ShellDofMap dofs(model);
    MembraneCase c;
    c.movingEdge = model.getEdgeControlPoints(ShellEdge::UMax, 0);
    c.reference = model.getReferenceControlPoints();
    for (ShellEdge edge : {ShellEdge::UMin, ShellEdge::UMax, ShellEdge::VMin, ShellEdge::VMax})
        for (int k : model.getEdgeControlPoints(edge, 0)) {
            Eigen::Vector3d p = c.reference.col(k);
            p[0] *= 1.10;
            p[1] *= 1.05;
            dofs.setPrescribedPosition(k, p);
        }
    c.solver = std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs));
    c.solver->solve(1.0);
    return c;
}

void setCounters(benchmark::State& state, const MembraneCase& c) {
    state.counters["dofs"] = c.solver->getNumFreeDofs();
    state.counters["qpoints"] = c.solver->getModel().getNumQuadraturePoints();
}

void BM_NewtonIteration(benchmark::State& state) {
    MembraneCase c =
        makeMembrane(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    Eigen::VectorXd dq;
    for (auto _ : state) {
        const bool ok = c.solver->calcNewtonIncrement(dq);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(dq.data());
    }
    setCounters(state, c);
}

void BM_Assembly(benchmark::State& state) {
    MembraneCase c =
        makeMembrane(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    for (auto _ : state) {
        const ShellAssemblyResult r = c.solver->assemble(true);
        benchmark::DoNotOptimize(r.energy);
    }
    setCounters(state, c);
}

void BM_ResidualOnly(benchmark::State& state) {
    MembraneCase c =
        makeMembrane(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    for (auto _ : state) {
        const ShellAssemblyResult r = c.solver->assemble(false);
        benchmark::DoNotOptimize(r.energy);
    }
    setCounters(state, c);
}

// Warm-started re-solve after the clamped end moved by 0.1 mm (alternating back and forth), as
// one Simbody force evaluation would do after a small bone motion.
void BM_WarmResolve(benchmark::State& state) {
    MembraneCase c =
        makeMembrane(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    c.solver->updOptions().reuseTangent = state.range(2) != 0;
    double iterations = 0, factorizations = 0, solves = 0;
    int sign = 1;
    for (auto _ : state) {
        const double offset = 0.015 + (sign > 0 ? 1e-4 : 0.0);
        sign = -sign;
        for (int k : c.movingEdge) {
            Eigen::Vector3d p = c.reference.col(k);
            p[0] += offset;
            p[1] *= 1.05;
            c.solver->updDofMap().setPrescribedPosition(k, p);
        }
        const ShellNewtonReport report = c.solver->solve(1.0);
        iterations += report.iterations;
        factorizations += report.factorizations;
        solves += 1;
    }
    state.counters["newton_per_solve"] = iterations / solves;
    state.counters["factorizations_per_solve"] = factorizations / solves;
    setCounters(state, c);
}

}  // namespace

BENCHMARK(BM_NewtonIteration)
    ->Args({8, 4})
    ->Args({16, 8})
    ->Args({32, 16})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Assembly)->Args({8, 4})->Args({16, 8})->Args({32, 16})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ResidualOnly)
    ->Args({8, 4})
    ->Args({16, 8})
    ->Args({32, 16})
    ->Unit(benchmark::kMicrosecond);
// Third argument: 1 = modified Newton (tangent reused across solves).
BENCHMARK(BM_WarmResolve)
    ->Args({8, 4, 0})
    ->Args({16, 8, 0})
    ->Args({32, 16, 0})
    ->Args({8, 4, 1})
    ->Args({16, 8, 1})
    ->Args({32, 16, 1})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
