#pragma once
/// @file
/// The default model's surface muscles (assets/default_model/muscles.json), generated on first
/// use and cached.

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <functional>
#include <string>
#include <vector>

namespace shellmuscle {

/// Where generated muscles are cached: `$SHELLMUSCLE_CACHE_DIR` if set, else
/// `$XDG_CACHE_HOME/shellmuscle`, else `$HOME/.cache/shellmuscle`, else the system's temporary
/// folder + `/shellmuscle`.
std::string findMuscleCacheDirectory();

/// Options of loadDefaultMuscles.
struct DefaultMuscleOptions {
    /// Read and write the cache (false: always generate, write nothing).
    bool useCache = true;
    /// Cache folder; empty = findMuscleCacheDirectory().
    std::string cacheDirectory;
    MuscleGeneratorOptions generator;
};

/// Generates (or reads from the cache) every muscle of muscles.json in the default model's
/// folder against the default model's bones in the rest posture (frame G = thorax T).
///
/// The cache file is `default_muscles-<key>.json` in the cache folder, key = FNV-1a hash of the
/// text of model.json, muscles.json, the generator options and a format version, so that any
/// change of the bones, the definitions or the options regenerates. It holds the rest control
/// points, knots, attachment curves, fixed control points and rest fibre lengths; a muscle read
/// from it has no fittedSurface or initial path (they are not cached) and its fibre field is
/// solved again.
/// @throws shellmuscle::Error as ModelJson, MuscleDefinitionFile and MuscleGenerator do
std::vector<GeneratedMuscle> loadDefaultMuscles(const ShoulderModelDescription& model,
                                                const DefaultMuscleOptions& options = {});

/// Generates the muscles of `makeDefinitions()` against `makeBones()`, or reads them from the cache
/// file `<cacheStem>-<key>.json` (see loadDefaultMuscles for the folder and what is kept), key =
/// FNV-1a hash of `keyText`, the generator options and the cache format. keyText must describe
/// every input of the generation (bones, their poses, the definitions): loadDefaultMuscles uses
/// the text of model.json and muscles.json. makeDefinitions and makeBones are only called on a
/// cache miss.
/// @throws shellmuscle::Error as makeDefinitions and MuscleGenerator do
std::vector<GeneratedMuscle> generateMusclesCached(
    const std::string& cacheStem, const std::string& keyText,
    const std::function<std::vector<MuscleSegmentDefinition>()>& makeDefinitions,
    const std::function<std::vector<MuscleGeneratorBone>()>& makeBones,
    const DefaultMuscleOptions& options = {});

/// Path of the default model's muscles.json.
std::string findDefaultMuscleDefinitionFile();

}  // namespace shellmuscle
