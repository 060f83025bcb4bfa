#pragma once
/// @file
/// Straight-line stand-ins for the default model's scapulothoracic muscles, so that its free
/// clavicle and scapula can be held and moved under control while those muscles have no
/// generated surfaces.

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>

#include <vector>

namespace shellmuscle {

/// Eight origin-insertion paths of the default model (right side): trapezius descending,
/// transverse and ascending parts, rhomboids, levator scapulae, serratus anterior upper and lower
/// parts and pectoralis minor. Each is a MusclePathDescription with two points (origin on the
/// thorax, insertion on the clavicle or scapula; the muscles from the neck have their origin on the
/// thorax body above its mesh, the neck being part of the trunk here) placed on the default
/// model's bones after the descriptions of standard anatomy texts, and a maximum force of the
/// order a PCSA of a few square centimetres gives at 1 MPa. They pass through bone where the real
/// muscle wraps (serratus anterior under the scapula): their force directions at rest are those of
/// the muscles' mean fibres, not their paths. Stand-ins, not a muscle model: the controllers treat
/// them as line muscles (tension = activation times maximum force).
///
/// With linesPerMuscle > 1 each muscle becomes a fan of that many paths named `<muscle>_1` ...
/// `<muscle>_N`, spread evenly over its origin and insertion areas (first line from one end of
/// the origin to the matching end of the insertion), each with 1/N of the muscle's force and its
/// own excitation, so that a controller can pull the scapula with the parts of a muscle in the
/// way the real muscle's fibres pull it: the upper and lower rhomboid fibres, or the ribs'
/// digitations of the serratus, turn the scapula differently. One line is the area's centre, the
/// paths above.
/// @throws shellmuscle::Error if the description has no thorax, clavicle or scapula, or
///         linesPerMuscle is outside [1, 16]
std::vector<MusclePathDescription> makeDefaultGirdleMusclePaths(
    const ShoulderModelDescription& model, int linesPerMuscle = 1);

}  // namespace shellmuscle
