#pragma once
/// @file
/// The default model's scapulothoracic stand-ins (makeDefaultGirdleMusclePaths) as line muscles
/// of a FullShoulderModel.

#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>

#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

/// Adds each path of makeDefaultGirdleMusclePaths(model's description, linesPerMuscle) to
/// `lines` as a LineMuscle between its first and last point, with strengthScale times the path's
/// maximum isometric force (N). Names as the paths'. The stand-ins named in `omitted` (the
/// muscle's name, e.g. "rhomboids", for all its lines) are left out: those whose muscle the model
/// has as surface sheets (getDefaultGirdleSheetsReplacing()).
/// @throws shellmuscle::Error as makeDefaultGirdleMusclePaths, for strengthScale not finite
/// and >= 0, or a name in `omitted` that is no stand-in
void addDefaultGirdleStandIns(const FullShoulderModel& model, LineMuscleActuatorModel& lines,
                              int linesPerMuscle = 1, double strengthScale = 1,
                              const std::vector<std::string>& omitted = {});

/// Adds the model description's muscle paths named `names` (ShoulderModelDescription::
/// musclePaths, e.g. an imported OpenSim model's) to `lines`, each a LineMuscle between its
/// first and last point with strengthScale times its maximum isometric force (N).
/// @throws shellmuscle::Error for a name that is no path of the description (listing them), a
/// path on a bone without a body, or strengthScale not finite and >= 0
void addDescriptionPathLines(const FullShoulderModel& model, LineMuscleActuatorModel& lines,
                             const std::vector<std::string>& names, double strengthScale = 1);

/// The default model's scapulothoracic surface muscles (muscles.json) that stand for a girdle
/// stand-in of makeDefaultGirdleMusclePaths: serratus_anterior_superior and _middle for
/// "serratus_anterior_upper", serratus_anterior_inferior for "serratus_anterior_lower",
/// rhomboid_minor and rhomboid_major for "rhomboids", pectoralis_minor for "pectoralis_minor",
/// trapezius_ascending for "trapezius_ascending". The trapezius' transverse and descending parts
/// and the levator scapulae have no sheets yet.
std::vector<std::pair<std::string, std::vector<std::string>>> getDefaultGirdleSheetsReplacing();

/// The sheets of getDefaultGirdleSheetsReplacing() for the stand-ins named in `standIns`, in that
/// list's order.
/// @throws shellmuscle::Error for a name that is not a stand-in with sheets, naming those that are
std::vector<std::string> getDefaultGirdleSheetsFor(const std::vector<std::string>& standIns);

}  // namespace shellmuscle
