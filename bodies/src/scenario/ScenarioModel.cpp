#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/scenario/ScenarioModel.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <set>
#include <sstream>

namespace shellmuscle {

namespace {

std::string format(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.17g", x);
    return buffer;
}

std::string describe(const Scenario& s, const ScenarioInputs& in) {
    return "scenario '" + s.getName() + "' on model '" + in.modelName + "'";
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw Error("cannot read '" + path + "'");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : ", ") + n;
    return out;
}

// A rectangle of the texture square with its activation scale.
struct ParalysedRegion {
    double s0, s1, t0, t1, scale;
};

Texture makeActivationScaleTexture(const std::string& muscle,
                                   const std::vector<ParalysedRegion>& regions) {
    return Texture::fromFunction(
        1,
        [regions](double s, double t, double* value) {
            double scale = 1;
            for (const ParalysedRegion& r : regions)
                if (s >= r.s0 && s <= r.s1 && t >= r.t0 && t <= r.t1)
                    scale *= r.scale;
            value[0] = scale;
        },
        "paralysis of " + muscle);
}

// The state of the modifications while they are applied.
// mean of a generated muscle's rest fibre lengths across its width (m); 0 if it has none
// a length in mm with 0.1 mm resolution, for notes
std::string formatMm(double x_m) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(1) << 1e3 * x_m;
    return out.str();
}

double calcMeanRestFibreLength_m(const GeneratedMuscle& g) {
    double sum = 0;
    for (double l : g.restFibreLength_m)
        sum += l;
    return g.restFibreLength_m.empty() ? 0.0 : sum / g.restFibreLength_m.size();
}

struct Application {
    const Scenario& scenario;
    const ScenarioInputs& inputs;
    const ScenarioOptions& options;
    ScenarioModel& out;
    std::vector<std::string> names;  // kept muscles, input order
    std::set<std::string> changedDefinitions;
    std::set<std::string> movedBones;
    std::map<std::string, std::vector<ParalysedRegion>> paralysis;
    std::string geometryKey;

    std::vector<std::string> findRole(MuscleRole role, const std::vector<std::string>& among) {
        const std::vector<std::string> found = findMusclesOfRole(role, among);
        if (found.empty()) {
            const std::string message = describe(scenario, inputs) + ": the model has no " +
                                        getMuscleRoleAbbreviation(role) +
                                        " muscle (muscles: " + join(among) + ")";
            if (!options.allowMissingMuscles)
                throw Error(message);
            out.notes.push_back(message + "; skipped");
        }
        return found;
    }

    MuscleSegmentDefinition& updDefinition(const std::string& name) {
        for (MuscleSegmentDefinition& d : out.definitions)
            if (d.name == name)
                return d;
        throw Error(describe(scenario, inputs) + ": no definition of muscle '" + name + "'");
    }

    void operator()(const MuscleParalysis& p) {
        if (!(p.activationScale >= 0 && p.activationScale <= 1) || !(p.s0 <= p.s1) ||
            !(p.t0 <= p.t1))
            throw Error(describe(scenario, inputs) +
                        ": paralysis needs an activation scale in [0, 1] and s0 <= s1, t0 <= t1");
        std::vector<std::string> muscles;
        if (!p.muscle.empty()) {
            if (std::find(names.begin(), names.end(), p.muscle) == names.end())
                throw Error(describe(scenario, inputs) + ": no muscle named '" + p.muscle +
                            "' to paralyse (muscles: " + join(names) + ")");
            muscles = {p.muscle};
        } else {
            muscles = findRole(p.role, names);
        }
        for (const std::string& m : muscles) {
            paralysis[m].push_back({p.s0, p.s1, p.t0, p.t1, p.activationScale});
            if (std::find(out.paralysedMuscles.begin(), out.paralysedMuscles.end(), m) ==
                out.paralysedMuscles.end())
                out.paralysedMuscles.push_back(m);
        }
    }

    void operator()(const TendonTear& t) {
        for (MuscleRole role : t.roles)
            for (const std::string& m : findRole(role, names)) {
                names.erase(std::find(names.begin(), names.end(), m));
                out.removedMuscles.push_back(m);
            }
    }

    void operator()(const ReverseArthroplasty& r) {
        if (out.reverseArthroplasty)
            throw Error(describe(scenario, inputs) + ": a second reverse arthroplasty");
        if (!(r.glenosphereRadius_m > 0) || !(r.humerusMedialOffset_m >= 0) ||
            !(r.humerusInferiorOffset_m >= 0))
            throw Error(describe(scenario, inputs) +
                        ": reverse arthroplasty needs a glenosphere radius > 0 and humerus "
                        "offsets >= 0");
        ShoulderModelDescription& d = out.description;
        const BoneDescription& scapula = d.getBone(bone::kScapula);
        const Eigen::Matrix3d& R_TSc = scapula.X_TB.linear();
        const Eigen::Vector3d n_T = R_TSc * d.glenoid.n_ScNormal;
        const Eigen::Vector3d s_T = R_TSc * d.glenoid.e_ScSuperior;
        const Eigen::Vector3d face_T = scapula.X_TB * d.glenoid.p_ScCentre_m;
        BoneDescription& humerus = d.updBone(bone::kHumerus);
        const Eigen::Vector3d centre_T = humerus.X_TB * d.humeralHead.p_HCentre_m;
        // Grammont's COR on the glenoid face, the glenosphere flush with the inferior rim
        const double medial =
            r.centreMedialOffset_m >= 0 ? r.centreMedialOffset_m : n_T.dot(centre_T - face_T);
        const double inferior = r.centreInferiorOffset_m >= 0
                                    ? r.centreInferiorOffset_m
                                    : d.glenoid.rimRadiusSuperiorInferior_m -
                                          r.glenosphereRadius_m + s_T.dot(centre_T - face_T);
        if (!(medial >= 0) || !(inferior >= -r.glenosphereRadius_m))
            throw Error(describe(scenario, inputs) + ": the glenosphere's centre would lie " +
                        format(1e3 * medial) + " mm medial and " + format(1e3 * inferior) +
                        " mm inferior of the native head centre");
        out.centreShift_T_m = -medial * n_T - inferior * s_T;
        out.humerusShift_T_m = -r.humerusMedialOffset_m * n_T - r.humerusInferiorOffset_m * s_T;
        humerus.X_TB.pretranslate(out.humerusShift_T_m);
        d.updBone(bone::kForearm).X_TB.pretranslate(out.humerusShift_T_m);
        d.humeralHead.p_HCentre_m = humerus.X_TB.inverse() * (centre_T + out.centreShift_T_m);
        d.humeralHead.radius_m = r.glenosphereRadius_m;
        d.glenoid.rimRadiusSuperiorInferior_m = r.glenosphereRadius_m;
        d.glenoid.rimRadiusAnteriorPosterior_m = r.glenosphereRadius_m;
        movedBones.insert(bone::kHumerus);
        movedBones.insert(bone::kForearm);
        out.reverseArthroplasty = true;
        out.notes.push_back(
            "reverse arthroplasty: COR " + formatMm(medial) + " mm medial, " + formatMm(inferior) +
            " mm inferior of the native head centre; humerus " + formatMm(r.humerusMedialOffset_m) +
            " mm medial, " + formatMm(r.humerusInferiorOffset_m) +
            " mm lower; bone meshes not resected (the head mesh moves with the humerus)");
        geometryKey += "rsa " + format(medial) + " " + format(inferior) + " " +
                       format(r.humerusMedialOffset_m) + " " + format(r.humerusInferiorOffset_m) +
                       " " + format(r.glenosphereRadius_m) + "\n";
    }

    void operator()(const PectoralisMajorTransfer& t) {
        std::vector<std::string> all;
        for (const MuscleSegmentDefinition& d : inputs.definitions)
            all.push_back(d.name);
        std::vector<std::string> parts;
        if (t.part != PectoralisMajorTransfer::Part::Sternal)
            for (const std::string& m : findRole(MuscleRole::PectoralisMajorClavicular, names))
                parts.push_back(m);
        if (t.part != PectoralisMajorTransfer::Part::Clavicular)
            for (const std::string& m : findRole(MuscleRole::PectoralisMajorSternal, names))
                parts.push_back(m);
        const std::vector<std::string> ssc = findRole(MuscleRole::Subscapularis, all);
        if (parts.empty() || ssc.empty())
            return;
        // the footprint from the healthy definitions, so that it survives an SSC tear
        MuscleAttachmentCurve footprint;
        for (const std::string& name : ssc)
            for (const MuscleSegmentDefinition& d : inputs.definitions)
                if (d.name == name) {
                    if (!footprint.bone.empty() && footprint.bone != d.insertion.bone)
                        throw Error(describe(scenario, inputs) +
                                    ": subscapularis segments "
                                    "insert on different bones");
                    footprint.bone = d.insertion.bone;
                    Eigen::Matrix3Xd p(3, footprint.p_B_m.cols() + d.insertion.p_B_m.cols());
                    p << footprint.p_B_m, d.insertion.p_B_m;
                    footprint.p_B_m = p;
                }
        for (const std::string& m : parts) {
            MuscleSegmentDefinition& d = updDefinition(m);
            d.insertion = footprint;
            if (std::find(d.contactBones.begin(), d.contactBones.end(), footprint.bone) ==
                    d.contactBones.end() &&
                !d.contactBones.empty())
                d.contactBones.push_back(footprint.bone);
            changedDefinitions.insert(m);
            out.transferredMuscles.push_back(m);
        }
    }
};

}  // namespace

std::string describeMuscleDefinition(const MuscleSegmentDefinition& d) {
    std::ostringstream out;
    auto curve = [&](const char* what, const MuscleAttachmentCurve& c) {
        out << what << " " << c.bone;
        for (int k = 0; k < c.p_B_m.cols(); ++k)
            out << " " << format(c.p_B_m(0, k)) << " " << format(c.p_B_m(1, k)) << " "
                << format(c.p_B_m(2, k));
        out << "\n";
    };
    out << d.name << " " << getMuscleShapeName(d.shape) << " " << format(d.thickness_m) << "\n";
    curve("origin", d.origin);
    curve("insertion", d.insertion);
    curve("guide", d.guide);
    out << "contact";
    for (const std::string& b : d.contactBones)
        out << " " << b;
    out << "\n";
    return out.str();
}

ScenarioModel applyScenario(const Scenario& scenario, const ScenarioInputs& inputs,
                            const ScenarioOptions& options) {
    ScenarioModel out;
    out.scenarioName = scenario.getName();
    out.description = inputs.description;
    out.definitions = inputs.definitions;
    Application a{scenario, inputs, options, out, {}, {}, {}, {}, {}};
    for (const GeneratedMuscle& g : inputs.muscles) {
        if (std::none_of(inputs.definitions.begin(), inputs.definitions.end(),
                         [&](const MuscleSegmentDefinition& d) { return d.name == g.name; }))
            throw Error(describe(scenario, inputs) + ": muscle '" + g.name + "' has no definition");
        a.names.push_back(g.name);
    }
    for (const ScenarioModification& m : scenario.getModifications())
        std::visit(a, m);
    for (const auto& [muscle, regions] : a.paralysis)
        if (std::find(a.names.begin(), a.names.end(), muscle) != a.names.end())
            out.activationScaleTextures.insert_or_assign(
                muscle, makeActivationScaleTexture(muscle, regions));

    // the kept muscles, regenerated where their definition or one of their bones changed
    std::vector<MuscleSegmentDefinition> kept;
    std::shared_ptr<std::vector<MuscleGeneratorBone>> bones;
    for (const GeneratedMuscle& g : inputs.muscles) {
        if (std::find(a.names.begin(), a.names.end(), g.name) == a.names.end())
            continue;
        const MuscleSegmentDefinition& definition = a.updDefinition(g.name);
        kept.push_back(definition);
        bool regenerate = a.changedDefinitions.count(g.name) > 0 ||
                          a.movedBones.count(g.originBone) > 0 ||
                          a.movedBones.count(g.insertionBone) > 0;
        for (const std::string& b : g.contactBones)
            regenerate = regenerate || a.movedBones.count(b) > 0;
        if (!regenerate || !options.regenerate) {
            if (regenerate)
                out.staleMuscles.push_back(g.name);
            out.muscles.push_back(g);
            continue;
        }
        const std::vector<GeneratedMuscle> generated = generateMusclesCached(
            "scenario_" + inputs.modelName + "_" + g.name,
            inputs.keyText + "\n" + a.geometryKey + describeMuscleDefinition(definition),
            [&] { return std::vector<MuscleSegmentDefinition>{definition}; },
            [&] {
                // the bones' distance grids once for all the muscles of this scenario
                if (!bones)
                    bones = std::make_shared<std::vector<MuscleGeneratorBone>>(
                        makeMuscleGeneratorBones(out.description));
                return *bones;
            },
            options.muscles);
        out.muscles.push_back(generated.at(0));
        out.regeneratedMuscles.push_back(g.name);
        if (options.keepFibreLengths && a.changedDefinitions.count(g.name) == 0) {
            const double healthy_m = calcMeanRestFibreLength_m(g);
            const double now_m = calcMeanRestFibreLength_m(generated.at(0));
            if (healthy_m > 0 && now_m > 0) {
                out.optimalFibreStretch[g.name] = healthy_m / now_m;
                std::ostringstream stretch;
                stretch << std::setprecision(3) << healthy_m / now_m;
                out.notes.push_back(
                    "muscle '" + g.name + "' " + (now_m >= healthy_m ? "lengthened" : "shortened") +
                    " by " + formatMm(std::abs(now_m - healthy_m)) + " mm (mean rest fibre " +
                    formatMm(healthy_m) + " -> " + formatMm(now_m) +
                    " mm): optimal fibre stretch " + stretch.str());
            }
        }
        if (!generated.at(0).mechanicsConverged)
            out.notes.push_back("regenerated muscle '" + g.name +
                                "' did not settle: " + generated.at(0).mechanicsMessage);
    }
    out.definitions = kept;
    return out;
}

ScenarioInputs makeDefaultScenarioInputs(const DefaultMuscleOptions& muscles) {
    namespace fs = std::filesystem;
    ScenarioInputs in;
    in.modelName = "default";
    in.description = loadDefaultShoulderModel();
    const std::string folder = findDefaultShoulderModelDirectory();
    in.keyText = readText((fs::path(folder) / "model.json").string()) + "\n" +
                 readText(findDefaultMuscleDefinitionFile());
    in.definitions = MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), in.description);
    // the reduced shoulder's muscles unless told (the others of muscles.json are not generated)
    in.muscles = loadDefaultMuscles(in.description, withDefaultMuscleNames(muscles));
    return in;
}

}  // namespace shellmuscle
