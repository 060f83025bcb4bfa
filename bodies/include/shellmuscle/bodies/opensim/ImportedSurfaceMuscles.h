#pragma once
/// @file
/// Surface muscles of an imported OpenSim shoulder model: the model imported, its bones for the
/// generator (closed 1 mm offset surfaces, the thorax stand-in; makeImportedMuscleGeneratorBones),
/// the named line-muscle paths spread into attachment curves by the documented rule
/// (OpenSimMuscleAttachments.h) and generated, each cached as <cachePrefix>_<muscle>-<key>.json
/// (key: a hash of its spread definition, the bone meshes and poses and the generator options).

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/bodies/opensim/OpenSimMuscleAttachments.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// The generated muscles of one import, and what went wrong per path.
struct ImportedSurfaceMuscles {
    ShoulderModelDescription model;
    std::vector<MuscleGeneratorBone> bones;
    std::vector<std::string> boneNotes;  ///< makeImportedMuscleGeneratorBones' notes
    OpenSimAttachmentOptions ruleOptions;
    /// Per generated muscle (same order): the rule's result and the generated muscle.
    std::vector<OpenSimMuscleAttachments> spread;
    std::vector<GeneratedMuscle> muscles;
    /// Paths the rule rejected or the generator threw on: (path, "spread" or "generate", message).
    struct Failure {
        std::string path, stage, message;
    };
    std::vector<Failure> failures;

    /// The definitions of `muscles` (spread[k].definition), in their order.
    std::vector<MuscleSegmentDefinition> getDefinitions() const;
    /// The muscles' contact surfaces by bone: the closed offset surfaces they were generated on
    /// (the open meshes give no signed distance), for SurfaceMuscleOptions' contact maps.
    std::map<std::string, std::shared_ptr<const ContactSurface>> getMuscleContactSurfaces() const;
};

/// The rotator cuff and deltoid elements of the thoracoscapular models (Seth et al. 2019): the
/// muscles of the reduced shoulder.
std::vector<std::string> getThoracoscapularCuffAndDeltoidPaths();

/// The line-muscle paths of the thoracoscapular models that reach the humerus: the rotator cuff
/// and deltoid elements, then teres major, coracobrachialis, pectoralis major and latissimus
/// dorsi.
std::vector<std::string> getThoracoscapularHumerusMusclePaths();

/// Imports `osimPath` with `importOptions`, spreads the paths `names` (in that order) and
/// generates them, from the cache when `options.useCache`. A path that fails is listed in
/// `failures`, not thrown.
/// @throws shellmuscle::Error when the file cannot be imported
ImportedSurfaceMuscles loadImportedSurfaceMuscles(const std::string& osimPath,
                                                  const OpenSimShoulderImportOptions& importOptions,
                                                  const std::vector<std::string>& names,
                                                  const DefaultMuscleOptions& options,
                                                  const std::string& cachePrefix);

}  // namespace shellmuscle
