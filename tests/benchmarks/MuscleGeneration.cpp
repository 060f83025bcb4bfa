// Time per generated muscle (MuscleGenerator) for default muscles of the three shape
// categories (deltoid_middle: fan, teres_minor: strap, subscapularis: broad sheet) on the default
// bones, without the cache, split into the generator's stages: initial path, least-squares fit
// and the mechanical steps (inflation and release together, as GeneratedMuscle reports them),
// with the Newton iterations of each. Also the one-time set-up of the bones (1 mm signed-distance
// grids). A muscle takes seconds, so each runs once. contactView generates one muscle in one
// process twice: with the bones' contact view (OutsideBoundedGridView, the default) and with the
// full grids (an exact mesh search for every point far outside); full_over_view is the speed-up.
// Both give the same rest state (test ContactViewGivesTheRestStateOfTheFullGrid).
// Run: build/bin/bench_MuscleGeneration

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace shellmuscle;

struct Setup {
    ShoulderModelDescription model;
    std::vector<MuscleSegmentDefinition> definitions;
    std::unique_ptr<MuscleGenerator> generator;
};

const Setup& getSetup() {
    static const Setup setup = [] {
        Setup s;
        s.model = loadDefaultShoulderModel();
        s.definitions = MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), s.model);
        s.generator = std::make_unique<MuscleGenerator>(makeMuscleGeneratorBones(s.model));
        return s;
    }();
    return setup;
}

void boneSetup(benchmark::State& st) {
    const ShoulderModelDescription model = loadDefaultShoulderModel();
    for (auto _ : st) {
        std::vector<MuscleGeneratorBone> bones = makeMuscleGeneratorBones(model);
        benchmark::DoNotOptimize(bones.data());
    }
}

// The default muscle `name`, or null after marking the benchmark as skipped.
const MuscleSegmentDefinition* findDefinition(benchmark::State& st, const std::string& name) {
    const Setup& s = getSetup();
    const auto it = std::find_if(s.definitions.begin(), s.definitions.end(),
                                 [&](const auto& d) { return d.name == name; });
    if (it != s.definitions.end())
        return &*it;
    st.SkipWithError(("no default muscle '" + name + "'").c_str());
    return nullptr;
}

void generateMuscle(benchmark::State& st, const std::string& name) {
    const Setup& s = getSetup();
    const MuscleSegmentDefinition* it = findDefinition(st, name);
    if (!it)
        return;
    double path_s = 0, fit_s = 0, mechanics_s = 0, inflation = 0, release = 0, converged = 0;
    for (auto _ : st) {
        const GeneratedMuscle m = s.generator->generate(*it);
        path_s += m.pathTime_s;
        fit_s += m.fitTime_s;
        mechanics_s += m.mechanicsTime_s;
        inflation += m.inflationIterations;
        release += m.releaseIterations;
        converged += m.mechanicsConverged ? 1 : 0;
    }
    const double n = static_cast<double>(st.iterations());
    st.counters["path_s"] = path_s / n;
    st.counters["fit_s"] = fit_s / n;
    st.counters["mechanics_s"] = mechanics_s / n;
    st.counters["inflation_iterations"] = inflation / n;
    st.counters["release_iterations"] = release / n;
    st.counters["mechanics_converged"] = converged / n;
}

void contactView(benchmark::State& st, const std::string& name) {
    const Setup& s = getSetup();
    const MuscleSegmentDefinition* it = findDefinition(st, name);
    if (!it)
        return;
    std::vector<MuscleGeneratorBone> full = makeMuscleGeneratorBones(s.model);
    for (auto& b : full)
        b.contactSurface.reset();
    const MuscleGenerator fullGenerator(full);
    double view_s = 0, full_s = 0;
    for (auto _ : st) {
        view_s += s.generator->generate(*it).totalTime_s;
        full_s += fullGenerator.generate(*it).totalTime_s;
    }
    const double n = static_cast<double>(st.iterations());
    st.counters["view_s"] = view_s / n;
    st.counters["full_grid_s"] = full_s / n;
    st.counters["full_over_view"] = full_s / view_s;
}

}  // namespace

BENCHMARK(boneSetup)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(generateMuscle, deltoid_middle_fan, std::string("deltoid_middle"))
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(generateMuscle, teres_minor_strap, std::string("teres_minor"))
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(generateMuscle, subscapularis_broad, std::string("subscapularis"))
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

BENCHMARK_CAPTURE(contactView, deltoid_anterior, std::string("deltoid_anterior"))
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
