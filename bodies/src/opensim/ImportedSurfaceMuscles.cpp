#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/opensim/ImportedSurfaceMuscles.h>

#include <cstdint>
#include <sstream>

namespace shellmuscle {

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

std::map<std::string, std::shared_ptr<const ContactSurface>>
ImportedSurfaceMuscles::getMuscleContactSurfaces() const {
    std::map<std::string, std::shared_ptr<const ContactSurface>> surfaces;
    for (const MuscleGeneratorBone& b : bones)
        if (b.surface)
            surfaces[b.name] = b.contactSurface ? b.contactSurface : b.surface;
    return surfaces;
}

std::vector<MuscleSegmentDefinition> ImportedSurfaceMuscles::getDefinitions() const {
    std::vector<MuscleSegmentDefinition> out;
    for (const OpenSimMuscleAttachments& a : spread)
        out.push_back(a.definition);
    return out;
}

std::vector<std::string> getThoracoscapularCuffAndDeltoidPaths() {
    return {"Supraspinatus_A",      "Supraspinatus_P",     "Infraspinatus_S",    "Infraspinatus_I",
            "TeresMinor",           "Subscapularis_S",     "Subscapularis_M",    "Subscapularis_I",
            "DeltoideusClavicle_A", "DeltoideusScapula_M", "DeltoideusScapula_P"};
}

std::vector<std::string> getThoracoscapularHumerusMusclePaths() {
    std::vector<std::string> out = getThoracoscapularCuffAndDeltoidPaths();
    for (const char* path :
         {"TeresMajor", "Coracobrachialis", "PectoralisMajorClavicle_S", "PectoralisMajorThorax_I",
          "PectoralisMajorThorax_M", "LatissimusDorsi_S", "LatissimusDorsi_M", "LatissimusDorsi_I"})
        out.push_back(path);
    return out;
}

ImportedSurfaceMuscles loadImportedSurfaceMuscles(const std::string& osimPath,
                                                  const OpenSimShoulderImportOptions& importOptions,
                                                  const std::vector<std::string>& names,
                                                  const DefaultMuscleOptions& options,
                                                  const std::string& cachePrefix) {
    ImportedSurfaceMuscles out;
    out.model = OpenSimShoulderImporter(importOptions).importFile(osimPath);
    out.bones = makeImportedMuscleGeneratorBones(out.model, &out.boneNotes);
    const OpenSimMuscleAttachmentRule rule(out.model, out.bones);
    out.ruleOptions = rule.getOptions();
    std::vector<OpenSimMuscleAttachments> spread;
    for (const auto& name : names) {
        try {
            spread.push_back(rule.spreadPaths({name}).front());
        } catch (const std::exception& e) {
            out.failures.push_back({name, "spread", e.what()});
        }
    }
    // one cache file per muscle, so that a muscle that fails costs only its own entry
    for (const OpenSimMuscleAttachments& a : spread) {
        const MuscleSegmentDefinition& def = a.definition;
        try {
            out.muscles.push_back(
                generateMusclesCached(
                    cachePrefix + "_" + def.name, describeInputs(out.model, out.boneNotes, {def}),
                    [&] { return std::vector{def}; }, [&] { return out.bones; }, options)
                    .front());
            out.spread.push_back(a);
        } catch (const std::exception& e) {
            out.failures.push_back({def.name, "generate", e.what()});
        }
    }
    return out;
}

}  // namespace shellmuscle
