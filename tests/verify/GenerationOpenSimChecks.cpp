// Verification of automatic muscle generation on an imported OpenSim model (suite
// "generation"): the thoracoscapular subject model (Seth et al. 2019, ../shared/data), its
// muscle paths that cross the glenohumeral joint spread into attachment curves by the documented
// rule (OpenSimMuscleAttachments.h) and generated on its bones at 0 degrees of humeral elevation
// (shoulder_elv = 0, other coordinates at the file's defaults). The rows per muscle are those of
// the default muscles (GenerationRows.h, named "tsm.<path>.<check>"): attachment error,
// penetration, Jacobian, normal cosine, curvature, mechanics, humeral-head gap and straight-line
// depth (cuff except teres minor, deltoid parts), time; plus the determinism row. A path the rule
// rejects gives one ERROR row. A per-muscle table (widths, contact bones, control points,
// times) goes to stderr. Without the data folder the rows are skipped with a note, as in the
// skeleton suite. With --quick the muscles come from the cache (one file per muscle,
// thoracoscapular_<muscle>-<key>.json, keyed by a hash of its spread definition, the bone meshes
// and poses and the generator options). The model's meshes are open: the bones are their closed
// 1 mm offset surfaces and the thorax the ThoraxEllipsoidStandIn
// (makeImportedMuscleGeneratorBones), for contact and for the penetration measure.

#include "GenerationRows.h"
#include "VerifyRegistry.h"
#include "support/SharedData.h"

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>
#include <shellmuscle/bodies/opensim/OpenSimMuscleAttachments.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

namespace shellmuscle::verify {
namespace {

namespace fs = std::filesystem;

const fs::path kModelFile =
    test::getSharedDataPath("thoracoscapular-seth2019/TSM_subject_noWeight.osim");

// The thoracoscapular paths generated: the rotator cuff and deltoid elements (humeral-head rows)
// and the other paths that end on the humerus.
const std::vector<std::string> kCuff = {"Supraspinatus_A", "Supraspinatus_P", "Infraspinatus_S",
                                        "Infraspinatus_I", "TeresMinor",      "Subscapularis_S",
                                        "Subscapularis_M", "Subscapularis_I"};
const std::vector<std::string> kDeltoid = {"DeltoideusClavicle_A", "DeltoideusScapula_M",
                                           "DeltoideusScapula_P"};
// the other paths from the girdle or the thorax to the humerus (no humeral-head rows)
const std::vector<std::string> kOthers = {"TeresMajor",
                                          "Coracobrachialis",
                                          "PectoralisMajorClavicle_S",
                                          "PectoralisMajorThorax_I",
                                          "PectoralisMajorThorax_M",
                                          "LatissimusDorsi_S",
                                          "LatissimusDorsi_M",
                                          "LatissimusDorsi_I"};

void hashBytes(std::uint64_t& h, const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t k = 0; k < size; ++k) {
        h ^= bytes[k];
        h *= 1099511628211ull;
    }
}

// Text that changes whenever an input of the generation changes: bone meshes and poses (as a
// hash of their bytes), the notes of makeImportedMuscleGeneratorBones (they give the offset
// surfaces' sizes and the thorax stand-in's scale and shift) and every number of the definitions.
std::string describeInputs(const ShoulderModelDescription& model,
                           const std::vector<std::string>& boneNotes,
                           const std::vector<MuscleSegmentDefinition>& defs) {
    std::uint64_t h = 1469598103934665603ull;
    for (const auto& b : model.bones) {
        hashBytes(h, b.name.data(), b.name.size());
        hashBytes(h, b.mesh.vertices_m.data(), sizeof(double) * b.mesh.vertices_m.size());
        hashBytes(h, b.mesh.triangles.data(), sizeof(int) * b.mesh.triangles.size());
        hashBytes(h, b.X_TB.matrix().data(), sizeof(double) * 16);
    }
    std::ostringstream s;
    s.precision(17);
    s << "bones " << h << "\n";
    for (const auto& n : boneNotes)
        s << n << "\n";
    for (const auto& d : defs) {
        s << d.name << " " << getMuscleShapeName(d.shape) << " " << d.thickness_m;
        for (const auto* c : {&d.origin, &d.insertion}) {
            s << " " << c->bone;
            for (int k = 0; k < c->p_B_m.cols(); ++k)
                s << " " << c->p_B_m(0, k) << " " << c->p_B_m(1, k) << " " << c->p_B_m(2, k);
        }
        for (const auto& b : d.contactBones)
            s << " " << b;
        s << "\n";
    }
    return s.str();
}

Row errorRow(const std::string& check, const std::string& message) {
    Row row;
    row.check = check;
    row.passed = false;
    row.status = "ERROR: " + message;
    return row;
}

std::vector<Row> checkThoracoscapularMuscles(const Options& options) {
    if (std::vector<Row> missing;
        !hasSharedData(kModelFile, "thoracoscapular model: generation rows", missing))
        return missing;
    // the rest pose of the requirement: 0 degrees of elevation (the file's default is 18
    // degrees); the other coordinates keep their defaults
    OpenSimShoulderImportOptions importOptions;
    importOptions.coordinateOverrides["shoulder_elv"] = 0.0;
    const ShoulderModelDescription model =
        OpenSimShoulderImporter(importOptions).importFile(kModelFile.string());
    std::vector<std::string> notes;
    const std::vector<MuscleGeneratorBone> bones = makeImportedMuscleGeneratorBones(model, &notes);
    for (const auto& n : notes)
        std::cerr << "shellmuscle-verify: note: thoracoscapular muscles: " << n << "\n";
    const OpenSimMuscleAttachmentRule rule(model, bones);
    std::vector<std::string> names = kCuff;
    names.insert(names.end(), kDeltoid.begin(), kDeltoid.end());
    names.insert(names.end(), kOthers.begin(), kOthers.end());
    // SHELLMUSCLE_TSM_MUSCLES=A,B,... generates only those paths (to iterate on a few; the rows
    // of the others are then absent, so a filtered run is no full verification)
    if (const char* only = std::getenv("SHELLMUSCLE_TSM_MUSCLES"); only && *only) {
        std::set<std::string> wanted;
        std::stringstream list(only);
        for (std::string item; std::getline(list, item, ',');)
            wanted.insert(item);
        names.erase(std::remove_if(names.begin(), names.end(),
                                   [&](const std::string& n) { return !wanted.count(n); }),
                    names.end());
        std::cerr << "shellmuscle-verify: note: SHELLMUSCLE_TSM_MUSCLES: only " << names.size()
                  << " thoracoscapular paths\n";
    }
    const std::set<std::string> touchHead = {
        "Supraspinatus_A",     "Supraspinatus_P",    "Infraspinatus_S", "Infraspinatus_I",
        "Subscapularis_S",     "Subscapularis_M",    "Subscapularis_I", "DeltoideusClavicle_A",
        "DeltoideusScapula_M", "DeltoideusScapula_P"};

    std::vector<Row> rows;
    std::vector<OpenSimMuscleAttachments> spread;
    for (const auto& name : names) {
        try {
            spread.push_back(rule.spreadPaths({name}).front());
        } catch (const std::exception& e) {
            rows.push_back(errorRow("tsm." + name + ".spread", e.what()));
        }
    }
    std::vector<MuscleSegmentDefinition> defs;
    for (const auto& a : spread)
        defs.push_back(a.definition);

    DefaultMuscleOptions muscleOptions;
    muscleOptions.useCache = options.quick;
    // one cache file per muscle, so that a muscle that fails costs only its own row
    std::vector<GeneratedMuscle> muscles;
    std::vector<OpenSimMuscleAttachments> generated;
    for (size_t k = 0; k < defs.size(); ++k) {
        try {
            muscles.push_back(
                generateMusclesCached(
                    "thoracoscapular_" + defs[k].name, describeInputs(model, notes, {defs[k]}),
                    [&] { return std::vector{defs[k]}; }, [&] { return bones; }, muscleOptions)
                    .front());
            generated.push_back(spread[k]);
        } catch (const std::exception& e) {
            rows.push_back(errorRow("tsm." + defs[k].name + ".generate", e.what()));
        }
    }
    const MuscleGenerator generator(bones, muscleOptions.generator);
    const HumeralHeadCheck head{bone::kHumerus,
                                model.getBone(bone::kHumerus).X_TB * model.humeralHead.p_HCentre_m,
                                model.humeralHead.radius_m};

    std::fprintf(stderr,
                 "thoracoscapular muscles (rule: OpenSimMuscleAttachments.h)\n"
                 "%-22s %-14s %6s %6s %8s %9s %9s %9s %8s %4s %6s %7s %8s %7s %13s  %s\n",
                 "muscle", "shape", "wO_mm", "wI_mm", "Fmax_N", "attach_mm", "penet_mm", "curv_1/m",
                 "minJac", "mech", "load", "ctrlPts", "sheet_mm", "time_s", "line_mid/max",
                 "contact bones");
    for (size_t k = 0; k < muscles.size(); ++k) {
        const GeneratedMuscle& m = muscles[k];
        const OpenSimMuscleAttachments& a = generated[k];
        const MuscleGenerationMetrics q = generator.calcMetrics(m);
        appendGeneratedMuscleRows("tsm." + m.name + ".", generator, m, q,
                                  touchHead.count(m.name) ? &head : nullptr, rows);
        std::string contact;
        for (const auto& b : m.contactBones)
            contact += (contact.empty() ? "" : ",") + b;
        const BSplineSurface& s = *m.restSurface;
        std::fprintf(stderr,
                     "%-22s %-14s %6.1f %6.1f %8.1f %9.3f %9.3f %9.0f %8.3f %4d %6.2f %3dx%-3d "
                     "%8.1f %7.1f %6.2f/%6.2f  %s%s%s\n",
                     m.name.c_str(), getMuscleShapeName(m.shape), a.originWidth_m * 1e3,
                     a.insertionWidth_m * 1e3, a.pcsa_m2 * rule.getOptions().specificTension_Pa,
                     q.maxAttachmentError_m * 1e3, q.maxPenetration_m * 1e3, q.maxCurvature_per_m,
                     q.minJacobianRatio, m.mechanicsConverged ? 1 : 0, m.releasedLoadFactor,
                     s.getNumU(), s.getNumV(), m.generationSheetThickness_m * 1e3, m.totalTime_s,
                     q.straightLineMidDepth_m * 1e3, q.straightLineMaxDepth_m * 1e3,
                     contact.c_str(), a.widthClamped ? " (width bounded)" : "",
                     a.originAlongBone ? " (origin along its bone, step 5b)" : "");
    }

    // determinism: the first definition generated twice (without the mechanics in --quick)
    if (!defs.empty())
        rows.push_back(
            determinismRow("tsm.", bones, muscleOptions.generator, defs.front(), options.quick));
    return rows;
}

}  // namespace

SHELLMUSCLE_VERIFY_CHECK("generation", "thoracoscapular_muscles", checkThoracoscapularMuscles);

}  // namespace shellmuscle::verify
