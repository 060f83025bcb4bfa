#include "ThoracoscapularMuscles.h"

#include "support/SharedData.h"

#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <set>
#include <sstream>

namespace shellmuscle::verify {
namespace {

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

}  // namespace

std::filesystem::path getThoracoscapularModelFile() {
    return test::getSharedDataPath("thoracoscapular-seth2019/TSM_subject_noWeight.osim");
}

ThoracoscapularMuscles loadThoracoscapularMuscles(const std::vector<std::string>& requested,
                                                  const DefaultMuscleOptions& options) {
    ThoracoscapularMuscles out;
    // the rest pose of the generation: 0 degrees of elevation (the file's default is 18
    // degrees); the other coordinates keep their defaults
    OpenSimShoulderImportOptions importOptions;
    importOptions.coordinateOverrides["shoulder_elv"] = 0.0;
    out.model =
        OpenSimShoulderImporter(importOptions).importFile(getThoracoscapularModelFile().string());
    out.bones = makeImportedMuscleGeneratorBones(out.model, &out.boneNotes);
    const OpenSimMuscleAttachmentRule rule(out.model, out.bones);
    out.ruleOptions = rule.getOptions();
    std::vector<std::string> names = requested;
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
    std::vector<OpenSimMuscleAttachments> spread;
    for (const auto& name : names) {
        try {
            spread.push_back(rule.spreadPaths({name}).front());
        } catch (const std::exception& e) {
            out.failures.push_back({name, "spread", e.what()});
        }
    }
    // one cache file per muscle, so that a muscle that fails costs only its own row
    for (const OpenSimMuscleAttachments& a : spread) {
        const MuscleSegmentDefinition& def = a.definition;
        try {
            out.muscles.push_back(
                generateMusclesCached(
                    "thoracoscapular_" + def.name, describeInputs(out.model, out.boneNotes, {def}),
                    [&] { return std::vector{def}; }, [&] { return out.bones; }, options)
                    .front());
            out.spread.push_back(a);
        } catch (const std::exception& e) {
            out.failures.push_back({def.name, "generate", e.what()});
        }
    }
    return out;
}

}  // namespace shellmuscle::verify
