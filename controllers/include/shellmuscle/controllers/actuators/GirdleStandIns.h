#pragma once
/// @file
/// The default model's scapulothoracic stand-ins (makeDefaultGirdleMusclePaths) as line muscles
/// of a FullShoulderModel.

#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>

namespace shellmuscle {

/// Adds each path of makeDefaultGirdleMusclePaths(model's description, linesPerMuscle) to
/// `lines` as a LineMuscle between its first and last point, with strengthScale times the path's
/// maximum isometric force (N). Names as the paths'.
/// @throws shellmuscle::Error as makeDefaultGirdleMusclePaths, or for strengthScale not finite
/// and >= 0
void addDefaultGirdleStandIns(const FullShoulderModel& model, LineMuscleActuatorModel& lines,
                              int linesPerMuscle = 1, double strengthScale = 1);

}  // namespace shellmuscle
