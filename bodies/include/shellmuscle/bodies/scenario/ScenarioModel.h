#pragma once
/// @file
/// A Scenario applied to a model description and its muscles: the changed description, the
/// muscles kept, regenerated or removed and the activation-scale textures, ready for
/// ReducedShoulderModel or any skeleton that builds its muscles with addSurfaceMuscles.

#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/bodies/scenario/Scenario.h>
#include <shellmuscle/fields/Texture.h>
#include <shellmuscle/generation/GeneratedMuscle.h>
#include <shellmuscle/generation/MuscleSegmentDefinition.h>

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace shellmuscle {

/// The healthy model a scenario starts from.
struct ScenarioInputs {
    ShoulderModelDescription description;
    std::vector<MuscleSegmentDefinition> definitions;
    /// The muscles generated for `description` from `definitions` (same names).
    std::vector<GeneratedMuscle> muscles;
    /// Text that identifies the description and the definitions (e.g. the text of model.json and
    /// muscles.json): part of the cache key of every regenerated muscle, with the scenario's
    /// geometry and the muscle's changed definition.
    std::string keyText;
    /// Short name of the model, for messages and cache file names ("default").
    std::string modelName = "model";
};

/// Settings of applyScenario.
struct ScenarioOptions {
    /// Cache and generator settings of the regenerated muscles (cache files
    /// "scenario_<model>_<muscle>-<key>.json" in the same folder as the default muscles').
    DefaultMuscleOptions muscles;
    /// True: a role the scenario needs and the muscle set lacks is a note, the modification is
    /// skipped. False (default): it is an error.
    bool allowMissingMuscles = false;
    /// False: the muscles that would be regenerated keep their healthy rest state (listed in
    /// ScenarioModel::staleMuscles), for a quick look at the changed description and definitions.
    bool regenerate = true;
    /// True (default): a muscle regenerated because a bone it attaches to moved keeps its healthy
    /// fibre length as its optimal length (ScenarioModel::optimalFibreStretch), so that the
    /// surgery stretches or slackens it. False: every regenerated muscle peaks at its new rest
    /// length, as if the tissue had remodelled to the new geometry.
    bool keepFibreLengths = true;
};

/// The result of applyScenario.
struct ScenarioModel {
    std::string scenarioName;
    ShoulderModelDescription description;
    /// Definitions and generated muscles of the muscles kept, in the input order.
    std::vector<MuscleSegmentDefinition> definitions;
    std::vector<GeneratedMuscle> muscles;
    /// Activation-scale textures by muscle name (SurfaceMuscleOptions::activationScaleTextures).
    std::map<std::string, Texture> activationScaleTextures;
    /// Optimal fibre stretch by muscle name (SurfaceMuscleOptions::optimalFibreStretch): for a
    /// muscle regenerated because a bone moved, its healthy mean rest fibre length over the
    /// regenerated one (< 1 for a muscle the surgery lengthened, so that at its new rest length
    /// it works beyond its optimum and carries passive tension). Muscles whose definition
    /// changed (transfers, which the surgeon tensions at the new site) are not listed.
    std::map<std::string, double> optimalFibreStretch;
    std::vector<std::string> paralysedMuscles, removedMuscles, regeneratedMuscles,
        transferredMuscles, staleMuscles;
    /// Reverse arthroplasty: the COR's and the humerus' translations in the thorax frame (m),
    /// zero otherwise.
    bool reverseArthroplasty = false;
    Eigen::Vector3d centreShift_T_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d humerusShift_T_m = Eigen::Vector3d::Zero();
    /// What was skipped or changed beyond the modifications, one line each.
    std::vector<std::string> notes;
};

/// Applies `scenario`'s modifications in order to the healthy model:
/// - MuscleParalysis: an activation-scale texture on each muscle of the role (regions of several
///   paralyses of one muscle multiply);
/// - TendonTear: the muscles of the roles removed (see TendonTear);
/// - ReverseArthroplasty: the humerus and forearm translated, the head centre (the ball's COR)
///   and radius and the glenoid rim set to the glenosphere, see ReverseArthroplasty;
/// - PectoralisMajorTransfer: the parts' insertion curves replaced by the subscapularis
///   footprint (from the input definitions, so also after an SSC tear).
/// Then every kept muscle whose definition changed or that is attached to or touches a moved
/// bone is regenerated against the changed bones (MuscleGenerator, cached per muscle under a key
/// of keyText, the scenario's geometry and the definition). A muscle regenerated only because a
/// bone moved keeps its healthy fibre length as its optimal length (options.keepFibreLengths).
/// @throws shellmuscle::Error naming the scenario, the model and the role for a role without
///         muscles (unless options.allowMissingMuscles), invalid parameters, or a muscle of the
///         inputs without a definition
ScenarioModel applyScenario(const Scenario& scenario, const ScenarioInputs& inputs,
                            const ScenarioOptions& options = {});

/// The default model, its muscle definitions and its generated muscles (loadDefaultMuscles,
/// cached as `muscles` says; muscles.muscleNames, else the rotator cuff and deltoid of
/// getDefaultCuffAndDeltoidMuscleNames(); the transfers need the pectoralis major's parts named
/// too), keyed by the text of model.json and muscles.json.
ScenarioInputs makeDefaultScenarioInputs(const DefaultMuscleOptions& muscles = {});

/// The text of a muscle definition (names, bones, every point with 17 digits), for cache keys.
std::string describeMuscleDefinition(const MuscleSegmentDefinition& definition);

}  // namespace shellmuscle
