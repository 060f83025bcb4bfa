// Speed of shell-bone contact: one warm-started equilibrium re-solve of a quadratic membrane strip
// wrapped 30 degrees over a body after the body moved by 0.1 mm (alternating up and down), as one
// force evaluation of the muscle subsystem does after a small bone motion. Bodies: an exact
// cylinder, and a SignedDistanceGrid (0.5 mm spacing) of an icosphere mesh. Strips of 16 x 8
// control points (14 x 6 elements) and 16 x 8 elements (18 x 10 control points).
// Run: build/bin/bench_ShellContact [--benchmark_filter=...]

#include "support/WrappingScenarios.h"

#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>
#include <shellmuscle/contact/CylinderContactSurface.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

namespace {

using namespace shellmuscle;
using wrapping::StripSetup;
using wrapping::WrappedStrip;

std::shared_ptr<const ContactSurface> makeBody(bool grid, double radius_m) {
    if (!grid)
        return std::make_shared<CylinderContactSurface>(radius_m);
    SignedDistanceGridOptions options;
    options.spacing_m = 5e-4;
    options.bandWidth_m = 3e-3;
    // Far queries (the broad phase's element tests) get a cheap lower bound, not the exact mesh.
    options.exactOutsideBand = false;
    static std::shared_ptr<const ContactSurface> sphere =
        std::make_shared<SignedDistanceGrid>(MeshPrimitives::makeIcosphere(radius_m, 5), options);
    return sphere;
}

// Arguments: elements along u, along v, body (0 = cylinder, 1 = grid of a sphere mesh), body
// motion (um), modified Newton (1 = tangent reused across solves; with the grid it diverged in the
// warm-up sweep at 25 degrees, so only the cylinder runs it), penalty stiffness (MPa/m).
void BM_ContactWarmResolve(benchmark::State& state) {
    StripSetup setup;
    setup.elementsU = static_cast<int>(state.range(0));
    setup.elementsV = static_cast<int>(state.range(1));
    const bool grid = state.range(2) != 0;
    // A smoothing width near the working penetration (p / k = 1.5 kPa / 1e9 Pa/m) keeps the
    // stiffness of points entering contact continuous enough for coarse meshes; the default
    // Newton tolerance (1e-8 of the force scale) is what a force evaluation needs.
    setup.smoothingWidth_m = 1e-5;
    setup.residualTolerance = 1e-8;
    if (grid) {
        setup.bodyRadius_m = 0.03;
        setup.length_m = 0.2;
    }
    const double motion_m = 1e-6 * static_cast<double>(state.range(3));
    setup.stiffness_Pa_per_m = 1e6 * static_cast<double>(state.range(5));
    WrappedStrip strip(setup, makeBody(grid, setup.bodyRadius_m));
    strip.getSolver().updOptions().reuseTangent = state.range(4) != 0;
    // A body that moves into the strip starts Newton from a penetrated state with large penalty
    // forces: full Newton steps overshoot, an energy line search does not.
    strip.getSolver().updOptions().lineSearch = ShellLineSearch::Backtracking;
    for (int deg = 5; deg <= 30; deg += 5) {
        try {
            strip.solve(deg * M_PI / 180);
        } catch (const std::exception& e) {
            state.SkipWithError((std::to_string(deg) + " deg: " + e.what()).c_str());
            return;
        }
    }
    double iterations = 0, factorizations = 0, solves = 0;
    int sign = 1;
    for (auto _ : state) {
        strip.getContact().setBodyPose(0, Eigen::Matrix3d::Identity(),
                                       Eigen::Vector3d(0, sign > 0 ? motion_m : 0.0, 0));
        sign = -sign;
        ShellNewtonReport report;
        try {
            report = strip.getSolver().solve(1.0);
        } catch (const std::exception& e) {
            state.SkipWithError(e.what());
            return;
        }
        iterations += report.iterations;
        factorizations += report.factorizations;
        solves += 1;
    }
    state.counters["newton_per_solve"] = iterations / solves;
    state.counters["factorizations_per_solve"] = factorizations / solves;
    state.counters["control_points"] = strip.getSolver().getModel().getNumControlPoints();
    state.counters["qpoints"] = strip.getSolver().getModel().getNumQuadraturePoints();
    state.counters["active_points"] = strip.getContact().getNumActivePoints();
    state.counters["penetration_um"] = 1e6 * strip.getContact().getMaxPenetration_m();
}

// One assembly (residual and tangent) of the wrapped strip with and without its contact term:
// the cost contact adds to a Newton iteration. Arguments: elements u, v, body, contact on (1).
void BM_ContactAssembly(benchmark::State& state) {
    StripSetup setup;
    setup.elementsU = static_cast<int>(state.range(0));
    setup.elementsV = static_cast<int>(state.range(1));
    const bool grid = state.range(2) != 0;
    if (grid) {
        setup.bodyRadius_m = 0.03;
        setup.length_m = 0.2;
    }
    setup.smoothingWidth_m = 1e-5;
    setup.residualTolerance = 1e-8;
    WrappedStrip strip(setup, makeBody(grid, setup.bodyRadius_m));
    strip.getSolver().updOptions().lineSearch = ShellLineSearch::Backtracking;
    for (int deg = 5; deg <= 30; deg += 5)
        strip.solve(deg * M_PI / 180);
    strip.getContact().setBodyEnabled(0, state.range(3) != 0);
    for (auto _ : state) {
        const ShellAssemblyResult r = strip.getSolver().assemble(true);
        benchmark::DoNotOptimize(r.energy);
    }
    state.counters["qpoints"] = strip.getSolver().getModel().getNumQuadraturePoints();
}

}  // namespace

BENCHMARK(BM_ContactAssembly)
    ->Args({14, 6, 0, 0})
    ->Args({14, 6, 0, 1})
    ->Args({14, 6, 1, 1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ContactWarmResolve)
    ->Args({14, 6, 0, 100, 0, 1000})
    ->Args({14, 6, 0, 10, 0, 1000})
    ->Args({14, 6, 0, 10, 1, 1000})
    ->Args({14, 6, 0, 10, 0, 100})
    ->Args({14, 6, 1, 100, 0, 1000})
    ->Args({14, 6, 1, 10, 0, 1000})
    ->Args({14, 6, 1, 10, 0, 100})
    ->Args({16, 8, 0, 10, 0, 1000})
    ->Args({16, 8, 1, 10, 0, 1000})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
