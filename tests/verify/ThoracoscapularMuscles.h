#pragma once
// The thoracoscapular subject model's surface muscles as the verification suites use them: the
// model imported at 0 degrees of elevation (shoulder_elv = 0, the other coordinates at the
// file's defaults), its bones for the generator (closed 1 mm offset surfaces, the thorax
// stand-in; makeImportedMuscleGeneratorBones), its muscle paths spread by the documented rule
// (OpenSimMuscleAttachments.h) and generated, each cached as thoracoscapular_<muscle>-<key>.json
// (key: a hash of its spread definition, the bone meshes and poses and the generator options).

#include <shellmuscle/bodies/opensim/ImportedSurfaceMuscles.h>

#include <filesystem>
#include <string>
#include <vector>

namespace shellmuscle::verify {

/// The subject model without hand weight (in ../shared/data; check that it exists).
std::filesystem::path getThoracoscapularModelFile();

/// The generated muscles of one import, and what went wrong per path.
using ThoracoscapularMuscles = ImportedSurfaceMuscles;

/// Imports the model, spreads the paths `names` (in that order) and generates them, from the
/// cache when `options.useCache`. SHELLMUSCLE_TSM_MUSCLES=A,B,... (environment) keeps only those
/// of `names`.
ThoracoscapularMuscles loadThoracoscapularMuscles(const std::vector<std::string>& names,
                                                  const DefaultMuscleOptions& options);

}  // namespace shellmuscle::verify
