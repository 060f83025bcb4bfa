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
    /// Muscles to load, by name, in this order; empty = every muscle of muscles.json in the
    /// file's order.
    std::vector<std::string> muscleNames;
    MuscleGeneratorOptions generator;
};

/// The seven muscles of the default model that ReducedShoulderModel and FullShoulderModel use
/// unless told otherwise: supraspinatus, infraspinatus, teres_minor, subscapularis and the
/// deltoid's anterior, middle and posterior parts.
std::vector<std::string> getDefaultCuffAndDeltoidMuscleNames();

/// `options` with its muscleNames filled when they are empty: with `modelNames` if those are not
/// empty, else with getDefaultCuffAndDeltoidMuscleNames() (the muscles a default model builds).
DefaultMuscleOptions withDefaultMuscleNames(DefaultMuscleOptions options,
                                            const std::vector<std::string>& modelNames = {});

/// Generates (or reads from the cache) the muscles of muscles.json in the default model's
/// folder (all, or options.muscleNames) against the default model's bones in the rest posture
/// (frame G = thorax T). Each muscle is generated on its own, so that loading some of them does
/// not generate the others.
///
/// Each muscle has its own cache file, `default_muscle-<name>-<key>.json` in the cache folder,
/// key = FNV-1a hash of the text of model.json, the muscle's entry in muscles.json, the
/// generator options and a format version, so that any change of the bones, that definition or
/// the options regenerates it. It holds the rest control
/// points, knots, attachment curves, fixed control points and rest fibre lengths; a muscle read
/// from it has no fittedSurface or initial path (they are not cached) and its fibre field is
/// solved again.
/// @throws shellmuscle::Error as ModelJson, MuscleDefinitionFile and MuscleGenerator do, and for
///         a name in options.muscleNames that muscles.json does not define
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
