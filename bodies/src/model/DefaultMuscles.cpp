#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <unistd.h>

namespace shellmuscle {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Part of every cache key: bumped when the file layout changes or when MuscleGenerator::generate
// can give another result for the same definition, bones and options (6: a stalled release is
// finished by one solve to zero pressure).
constexpr const char* kCacheFormat = "shellmuscle-muscle-cache-8";

std::string readText(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw Error("cannot read '" + path + "'");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::uint64_t fnv1a(const std::string& text) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string describeOptions(const MuscleGeneratorOptions& o) {
    char buffer[640];
    std::snprintf(buffer, sizeof(buffer),
                  "%d %.17g %d %.17g %.17g %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d %d %d "
                  "%.17g %d %.17g %d %.17g %d %d %d %d %.17g %.17g %.17g %d",
                  o.degree, o.pathClearance_m, o.pathIterations, o.pathSmoothing, o.narrowWidth_m,
                  o.runMechanics ? 1 : 0, o.sheetShearModulus_Pa, o.sheetThickness_m, o.tautness,
                  o.inflationPressureScale, o.contactStiffness_Pa_per_m, o.contactGap_m,
                  o.contactSmoothingWidth_m, o.numLoadSteps, o.contactCurvatureTangent ? 1 : 0,
                  o.backtracking ? 1 : 0, o.attachmentBand_m, o.attachmentBandIterations,
                  o.attachmentFitTolerance_m, o.maxControlAcross, o.fitFairing,
                  o.conservativeRelease ? 1 : 0, o.validStart ? 1 : 0, static_cast<int>(o.pathPush),
                  o.contactSidePoints, o.retryCurvature_per_m, o.retryPenetration_m,
                  o.retrySheetThickness_m, o.retryContactSidePoints);
    return buffer;
}

json toJson(const Eigen::Matrix3Xd& p) {
    json a = json::array();
    for (int k = 0; k < p.cols(); ++k)
        a.push_back({p(0, k), p(1, k), p(2, k)});
    return a;
}

Eigen::Matrix3Xd matrixFromJson(const json& a) {
    Eigen::Matrix3Xd p(3, a.size());
    for (size_t k = 0; k < a.size(); ++k)
        for (int i = 0; i < 3; ++i)
            p(i, k) = a[k][i].get<double>();
    return p;
}

json knotsToJson(const KnotVector& k) {
    return {{"degree", k.getDegree()}, {"knots", k.getKnots()}};
}

KnotVector knotsFromJson(const json& j) {
    return KnotVector(j["degree"].get<int>(), j["knots"].get<std::vector<double>>());
}

json muscleToJson(const GeneratedMuscle& m) {
    const BSplineSurface& s = *m.restSurface;
    return {{"name", m.name},
            {"shape", getMuscleShapeName(m.shape)},
            {"knotsU", knotsToJson(s.getKnotsU())},
            {"knotsV", knotsToJson(s.getKnotsV())},
            {"controlPoints_G_m", toJson(s.getControlPoints())},
            {"originBone", m.originBone},
            {"insertionBone", m.insertionBone},
            {"originControlPoints", m.originControlPoints},
            {"insertionControlPoints", m.insertionControlPoints},
            {"originCurve_G_m", toJson(m.originCurve_G)},
            {"insertionCurve_G_m", toJson(m.insertionCurve_G)},
            {"restFibreLength_m", m.restFibreLength_m},
            {"contactBones", m.contactBones},
            {"inflationIterations", m.inflationIterations},
            {"releaseIterations", m.releaseIterations},
            {"releasedLoadFactor", m.releasedLoadFactor},
            {"inflatedLoadFactor", m.inflatedLoadFactor},
            {"mechanicsConverged", m.mechanicsConverged},
            {"mechanicsMessage", m.mechanicsMessage},
            {"generationSheetThickness_m", m.generationSheetThickness_m},
            {"totalTime_s", m.totalTime_s}};
}

GeneratedMuscle muscleFromJson(const json& j) {
    GeneratedMuscle m;
    m.name = j["name"].get<std::string>();
    m.shape = parseMuscleShape(j["shape"].get<std::string>());
    auto surface = std::make_shared<const BSplineSurface>(knotsFromJson(j["knotsU"]),
                                                          knotsFromJson(j["knotsV"]),
                                                          matrixFromJson(j["controlPoints_G_m"]));
    m.restSurface = surface;
    m.originBone = j["originBone"].get<std::string>();
    m.insertionBone = j["insertionBone"].get<std::string>();
    m.originControlPoints = j["originControlPoints"].get<std::vector<int>>();
    m.insertionControlPoints = j["insertionControlPoints"].get<std::vector<int>>();
    m.originCurve_G = matrixFromJson(j["originCurve_G_m"]);
    m.insertionCurve_G = matrixFromJson(j["insertionCurve_G_m"]);
    m.restFibreLength_m = j["restFibreLength_m"].get<std::vector<double>>();
    m.contactBones = j["contactBones"].get<std::vector<std::string>>();
    m.inflationIterations = j["inflationIterations"].get<int>();
    m.releaseIterations = j["releaseIterations"].get<int>();
    m.releasedLoadFactor = j["releasedLoadFactor"].get<double>();
    m.inflatedLoadFactor = j.value("inflatedLoadFactor", 1.0);
    m.mechanicsConverged = j["mechanicsConverged"].get<bool>();
    m.mechanicsMessage = j["mechanicsMessage"].get<std::string>();
    m.generationSheetThickness_m = j["generationSheetThickness_m"].get<double>();
    m.totalTime_s = j["totalTime_s"].get<double>();
    m.fibreField =
        std::make_shared<const LaplaceFibreField>(*surface, ShellEdge::UMin, ShellEdge::UMax);
    return m;
}

}  // namespace

std::string findMuscleCacheDirectory() {
    if (const char* env = std::getenv("SHELLMUSCLE_CACHE_DIR"); env && *env)
        return env;
    if (const char* env = std::getenv("XDG_CACHE_HOME"); env && *env)
        return (fs::path(env) / "shellmuscle").string();
    if (const char* env = std::getenv("HOME"); env && *env)
        return (fs::path(env) / ".cache" / "shellmuscle").string();
    return (fs::temp_directory_path() / "shellmuscle").string();
}

std::string findDefaultMuscleDefinitionFile() {
    return (fs::path(findDefaultShoulderModelDirectory()) / "muscles.json").string();
}

std::vector<std::string> getDefaultCuffAndDeltoidMuscleNames() {
    return {"supraspinatus",    "infraspinatus",  "teres_minor",      "subscapularis",
            "deltoid_anterior", "deltoid_middle", "deltoid_posterior"};
}

DefaultMuscleOptions withDefaultMuscleNames(DefaultMuscleOptions options,
                                            const std::vector<std::string>& modelNames) {
    if (options.muscleNames.empty())
        options.muscleNames =
            modelNames.empty() ? getDefaultCuffAndDeltoidMuscleNames() : modelNames;
    return options;
}

std::vector<GeneratedMuscle> loadDefaultMuscles(const ShoulderModelDescription& model,
                                                const DefaultMuscleOptions& options) {
    const std::string folder = findDefaultShoulderModelDirectory();
    const std::string definitionPath = (fs::path(folder) / "muscles.json").string();
    const std::string definitions = readText(definitionPath);
    const std::string modelText = readText((fs::path(folder) / "model.json").string());
    // the whole file is validated (errors with their JSON path) before anything is generated,
    // and only once, however many muscles miss the cache
    std::optional<std::vector<MuscleSegmentDefinition>> parsed;
    std::optional<std::vector<MuscleGeneratorBone>> bones;
    auto getParsed = [&]() -> const std::vector<MuscleSegmentDefinition>& {
        if (!parsed)
            parsed = MuscleDefinitionFile::parse(definitions, definitionPath, model);
        return *parsed;
    };
    const json root = json::parse(definitions, nullptr, false);
    if (root.is_discarded() || !root.is_object() || !root.contains("muscles") ||
        !root["muscles"].is_array())
        getParsed();  // throws, naming what is wrong
    std::vector<std::string> available;
    std::map<std::string, std::string> entryText;
    for (const json& m : root["muscles"]) {
        if (!m.is_object() || !m.contains("name") || !m["name"].is_string())
            getParsed();
        available.push_back(m["name"].get<std::string>());
        entryText[available.back()] = m.dump();
    }
    const std::vector<std::string> names =
        options.muscleNames.empty() ? available : options.muscleNames;
    for (const std::string& name : names)
        if (!entryText.count(name)) {
            std::string list;
            for (const std::string& a : available)
                list += (list.empty() ? "" : ", ") + a;
            throw Error(definitionPath + ": no muscle named '" + name + "' (it defines " + list +
                        ")");
        }
    std::vector<GeneratedMuscle> out;
    for (const std::string& name : names) {
        std::vector<GeneratedMuscle> one = generateMusclesCached(
            "default_muscle-" + name, modelText + "\n" + entryText[name],
            [&] {
                for (const MuscleSegmentDefinition& d : getParsed())
                    if (d.name == name)
                        return std::vector<MuscleSegmentDefinition>{d};
                throw Error(definitionPath + ": no muscle named '" + name + "'");
            },
            [&] {
                if (!bones)
                    bones = makeMuscleGeneratorBones(model);
                return *bones;
            },
            options);
        out.push_back(std::move(one.front()));
    }
    return out;
}

std::vector<GeneratedMuscle> generateMusclesCached(
    const std::string& cacheStem, const std::string& keyText,
    const std::function<std::vector<MuscleSegmentDefinition>()>& makeDefinitions,
    const std::function<std::vector<MuscleGeneratorBone>()>& makeBones,
    const DefaultMuscleOptions& options) {
    const std::uint64_t key = fnv1a(std::string(kCacheFormat) + "\n" + keyText + "\n" +
                                    describeOptions(options.generator));
    char name[64];
    std::snprintf(name, sizeof(name), "-%016llx.json", static_cast<unsigned long long>(key));
    const fs::path cacheDir = options.cacheDirectory.empty() ? fs::path(findMuscleCacheDirectory())
                                                             : fs::path(options.cacheDirectory);
    const fs::path cacheFile = cacheDir / (cacheStem + name);
    if (options.useCache && fs::exists(cacheFile)) {
        try {
            const json root = json::parse(readText(cacheFile.string()));
            if (root.value("format", "") == kCacheFormat) {
                std::vector<GeneratedMuscle> out;
                for (const auto& m : root["muscles"])
                    out.push_back(muscleFromJson(m));
                return out;
            }
        } catch (const std::exception&) {
            // an unreadable cache is regenerated below
        }
    }
    const std::vector<MuscleSegmentDefinition> defs = makeDefinitions();
    const MuscleGenerator generator(makeBones(), options.generator);
    std::vector<GeneratedMuscle> out;
    for (const auto& d : defs)
        out.push_back(generator.generate(d));
    if (options.useCache) {
        json root = {{"format", kCacheFormat}, {"muscles", json::array()}};
        for (const auto& m : out)
            root["muscles"].push_back(muscleToJson(m));
        std::error_code ec;
        fs::create_directories(cacheDir, ec);
        // written to a per-process temporary name first, so a concurrent reader never sees half
        // a file and two processes filling the same cache do not write into one temporary
        const fs::path tmp = cacheFile.string() + "." + std::to_string(::getpid()) + ".tmp";
        std::ofstream f(tmp);
        if (f) {
            f << root.dump(1);
            f.close();
            fs::rename(tmp, cacheFile, ec);
        }
    }
    return out;
}

}  // namespace shellmuscle
