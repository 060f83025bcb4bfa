#pragma once
/// @file
/// Surface-muscle definitions of a shoulder model (e.g. assets/default_model/muscles.json): the
/// attachment curves of each muscle, defined relative to the bones' landmarks and projected onto
/// the bone meshes, ready for MuscleGenerator.

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/generation/MuscleGenerator.h>

#include <string>
#include <vector>

namespace shellmuscle {

/// Reads muscle definition files.
///
/// Format (`"format": "shellmuscle-muscle-definitions"`, formatVersion 1): `muscles` is a list of
/// objects with `name`, `shape` (broadToBroad, broadToNarrow, narrowToNarrow), optional
/// `thickness_m` (default 5e-3), optional `pcsa_m2` (physiological cross-section area, > 0) and
/// `tendonFraction` (in [0, 0.8], default 0.2; MuscleSegmentDefinition), optional
/// `contactBones` (bone names; default all), and `origin`
/// and `insertion`, each `{"bone": name, "points": [...]}`. A point is
///   p = sum_i w_i L_i + offset_m + R offset_headRadii + L offset_humerusLengths
/// (all in the bone frame), with `landmarks` {name: weight} of that bone (weights summing to 1),
/// R the humeral-head radius and L the distance from the humerus' GH to the midpoint of EL and
/// EM, so that definitions follow the bones when they are resized. Each point is projected onto
/// the bone mesh (closest point); the Catmull-Rom curve through the projected points is sampled
/// (16 points per span) and every sample is projected again, which gives a smooth polyline on
/// the bone surface. An optional `guide` in the same format (points in the frame of its bone,
/// ordered across like the origin) is not projected: the generator's initial path passes
/// through it (MuscleSegmentDefinition::guide).
class MuscleDefinitionFile {
public:
    /// @throws shellmuscle::Error naming the file and JSON path of a malformed field, an unknown
    ///         bone or landmark, a bone without mesh, weights that do not sum to 1, or a name
    ///         that an earlier muscle of the file has
    static std::vector<MuscleSegmentDefinition> read(const std::string& path,
                                                     const ShoulderModelDescription& model);
    static std::vector<MuscleSegmentDefinition> parse(const std::string& text,
                                                      const std::string& sourceName,
                                                      const ShoulderModelDescription& model);
};

/// The bones of a model with a mesh, as MuscleGenerator bones: a 1 mm SignedDistanceGrid (C1)
/// for generation, the exact mesh signed distance (MeshSignedDistance) for the metrics, pose in
/// the thorax frame of the rest posture (G = T).
/// @throws shellmuscle::Error as MeshSignedDistance for a mesh that is not closed
std::vector<MuscleGeneratorBone> makeMuscleGeneratorBones(const ShoulderModelDescription& model);

}  // namespace shellmuscle
