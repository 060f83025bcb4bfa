// Signed-distance queries per second: exact BVH query vs precomputed grid, on a sphere mesh and
// on the default model's scapula, humerus and thorax (assets/default_model), for points
// within 3 mm of the surface (the contact band), and for far points (6-40 mm) the exact query
// against the grid's cheap bound. Prints the BVH/grid CPU-time ratio and the grid's accuracy at
// the end. Run: build/bin/bench_SignedDistance [--benchmark_filter=...]

#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/mesh/MeshLoader.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace shellmuscle;

struct Case {
    std::string name;
    std::string skipReason;  // non-empty: the mesh is not available
    std::shared_ptr<const MeshSignedDistance> exact;
    std::unique_ptr<SignedDistanceGrid> grid;
    std::unique_ptr<SignedDistanceGrid> boundedGrid;  // exactOutsideBand = false
    std::vector<Eigen::Vector3d> points;              // query points within 3 mm of the surface
    std::vector<Eigen::Vector3d> farPoints;  // 6 to 40 mm from the surface (outside the band)
    double buildBvh_s = 0, buildGrid_s = 0;
};

constexpr double kSpacing = 1e-3;  // grid spacing (m)
constexpr double kBand = 5e-3;     // band half width (m); query points lie within 3 mm
constexpr int kNumPoints = 4096;

// Finds a mesh of the default model whose file name contains `bone`.
std::string findAsset(const std::string& bone) {
    const std::filesystem::path dir =
        std::filesystem::path(SHELLMUSCLE_SOURCE_DIR) / "assets" / "default_model";
    if (!std::filesystem::exists(dir))
        return "";
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
        const std::string file = entry.path().filename().string();
        const std::string ext = entry.path().extension().string();
        if (file.find(bone) != std::string::npos &&
            (ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".vtp"))
            return entry.path().string();
    }
    return "";
}

Case& getCase(const std::string& name) {
    static std::map<std::string, std::unique_ptr<Case>> cases;
    auto& slot = cases[name];
    if (slot)
        return *slot;
    slot = std::make_unique<Case>();
    Case& c = *slot;
    c.name = name;
    TriangleMesh mesh;
    try {
        if (name == "sphere") {
            mesh = MeshPrimitives::makeIcosphere(0.024, 5);  // 20480 triangles, humeral-head size
        } else if (name.rfind("das3-", 0) == 0) {
            // Third-party OpenSim meshes, read in place (needs the .vtp reader of the importer).
            const std::string path = std::string(SHELLMUSCLE_SHARED_DATA_DIR) +
                                     "/das3-arm-model/Geometry/r" + name.substr(5) + ".vtp";
            if (!std::filesystem::exists(path)) {
                c.skipReason = "shared data absent: " + path;
                return c;
            }
            mesh = MeshLoader::load(path);
        } else {
            const std::string path = findAsset(name);
            if (path.empty()) {
                c.skipReason = "no " + name + " mesh under assets/default_model";
                return c;
            }
            mesh = MeshLoader::load(path);
        }
        auto t0 = std::chrono::steady_clock::now();
        c.exact = std::make_shared<const MeshSignedDistance>(mesh);
        auto t1 = std::chrono::steady_clock::now();
        SignedDistanceGridOptions options;
        options.spacing_m = kSpacing;
        options.bandWidth_m = kBand;
        c.grid = std::make_unique<SignedDistanceGrid>(c.exact, options);
        auto t2 = std::chrono::steady_clock::now();
        options.exactOutsideBand = false;
        c.boundedGrid = std::make_unique<SignedDistanceGrid>(c.exact, options);
        c.buildBvh_s = std::chrono::duration<double>(t1 - t0).count();
        c.buildGrid_s = std::chrono::duration<double>(t2 - t1).count();
    } catch (const std::exception& e) {
        c.skipReason = e.what();
        return c;
    }
    // Points within 3 mm of the surface: vertices pushed along a random direction.
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> vertex(0, mesh.getNumVertices() - 1);
    std::normal_distribution<double> g(0, 1);
    std::uniform_real_distribution<double> r(0, 3e-3);
    while (static_cast<int>(c.points.size()) < kNumPoints) {
        const Eigen::Vector3d p = mesh.vertices_m.col(vertex(rng)) +
                                  r(rng) * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        if (std::abs(c.exact->findSignedDistance(p).distance_m) <= 3e-3)
            c.points.push_back(p);
    }
    std::uniform_real_distribution<double> far(6e-3, 40e-3);
    while (static_cast<int>(c.farPoints.size()) < kNumPoints) {
        const Eigen::Vector3d p = mesh.vertices_m.col(vertex(rng)) +
                                  far(rng) * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        if (std::abs(c.exact->findSignedDistance(p).distance_m) > kBand)
            c.farPoints.push_back(p);
    }
    return c;
}

template <class Query>
void runQueries(benchmark::State& state, const std::string& name, const Query& query,
                bool farPoints = false) {
    Case& c = getCase(name);
    if (!c.skipReason.empty()) {
        state.SkipWithError(c.skipReason.c_str());
        return;
    }
    const std::vector<Eigen::Vector3d>& points = farPoints ? c.farPoints : c.points;
    size_t i = 0;
    for (auto _ : state) {
        const ContactQuery q = query(c, points[i]);
        benchmark::DoNotOptimize(q);
        i = (i + 1) % points.size();
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_Bvh(benchmark::State& state, const std::string& name) {
    runQueries(state, name, [](const Case& c, const Eigen::Vector3d& p) {
        return c.exact->findSignedDistance(p);
    });
}

void BM_BvhWarm(benchmark::State& state, const std::string& name) {
    // Warm start from the previous answer at the same point (a Newton iteration moves points a
    // little): the hint of each point is kept between its queries.
    Case& c = getCase(name);
    if (!c.skipReason.empty()) {
        state.SkipWithError(c.skipReason.c_str());
        return;
    }
    std::vector<int> hints(c.points.size(), -1);
    for (size_t i = 0; i < c.points.size(); ++i)
        c.exact->findSignedDistance(c.points[i], hints[i]);
    size_t i = 0;
    for (auto _ : state) {
        const ContactQuery q = c.exact->findSignedDistance(c.points[i], hints[i]);
        benchmark::DoNotOptimize(q);
        i = (i + 1) % c.points.size();
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_Grid(benchmark::State& state, const std::string& name) {
    runQueries(state, name, [](const Case& c, const Eigen::Vector3d& p) {
        return c.grid->findSignedDistance(p);
    });
}

void BM_BvhFar(benchmark::State& state, const std::string& name) {
    runQueries(
        state, name,
        [](const Case& c, const Eigen::Vector3d& p) { return c.exact->findSignedDistance(p); },
        true);
}

void BM_GridBoundFar(benchmark::State& state, const std::string& name) {
    runQueries(
        state, name,
        [](const Case& c, const Eigen::Vector3d& p) {
            return c.boundedGrid->findSignedDistance(p);
        },
        true);
}

// Collects the per-query times to print the ratios after the table.
class RatioReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const auto& run : runs) {
            if (!run.error_occurred && run.iterations > 0)
                times[run.benchmark_name()] = run.GetAdjustedCPUTime();
        }
    }
    std::map<std::string, double> times;  // CPU ns per query (robust on a shared machine)
};

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> meshes = {"sphere", "scapula",      "humerus",
                                             "thorax", "das3-scapula", "das3-humerus"};
    for (const auto& m : meshes) {
        benchmark::RegisterBenchmark(("Bvh/" + m).c_str(), BM_Bvh, m);
        benchmark::RegisterBenchmark(("BvhWarm/" + m).c_str(), BM_BvhWarm, m);
        benchmark::RegisterBenchmark(("Grid/" + m).c_str(), BM_Grid, m);
        benchmark::RegisterBenchmark(("BvhFar/" + m).c_str(), BM_BvhFar, m);
        benchmark::RegisterBenchmark(("GridBoundFar/" + m).c_str(), BM_GridBoundFar, m);
    }
    benchmark::Initialize(&argc, argv);
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    std::printf(
        "\nmesh      triangles  BVH build (s)  grid build (s)  grid MB  BVH/grid time"
        "  max |grid - exact| / h\n");
    for (const auto& m : meshes) {
        Case& c = getCase(m);
        if (!c.skipReason.empty()) {
            std::printf("%-12s skipped: %s\n", m.c_str(), c.skipReason.c_str());
            continue;
        }
        double worst = 0;
        for (const auto& p : c.points)
            worst = std::max(worst, std::abs(c.grid->findSignedDistance(p).distance_m -
                                             c.exact->findSignedDistance(p).distance_m));
        const auto bvh = reporter.times.find("Bvh/" + m), grid = reporter.times.find("Grid/" + m);
        const double ratio = (bvh != reporter.times.end() && grid != reporter.times.end())
                                 ? bvh->second / grid->second
                                 : 0.0;
        std::printf("%-12s %9d  %13.3f  %14.3f  %7.1f  %13.1f  %.4f\n", m.c_str(),
                    c.exact->getNumTriangles(), c.buildBvh_s, c.buildGrid_s,
                    c.grid->calcMemoryBytes() / 1e6, ratio, worst / kSpacing);
    }
    benchmark::Shutdown();
    return 0;
}
