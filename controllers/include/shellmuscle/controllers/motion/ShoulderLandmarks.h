#pragma once
/// @file
/// The landmarks of a ShoulderModel (ISB names on thorax, clavicle, scapula, humerus, forearm) as
/// controller Landmarks, and their model positions for registering motion capture to the model.

#include <shellmuscle/bodies/skeleton/ShoulderModel.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>

#include <string>
#include <vector>

namespace shellmuscle {

/// Every landmark of every bone of `model`, with the bone's MobilizedBodyIndex and the station
/// in the bone frame (m). A name used on one bone only keeps its ISB name ("EM"); a name used on
/// several bones is qualified by the bone on each ("clavicle/AC", "scapula/AC").
std::vector<Landmark> makeShoulderLandmarks(const ShoulderModel& model);

/// Positions in ground (m) of the named landmarks at `state` (Stage::Position).
/// @throws shellmuscle::Error for an unknown name (listing the known ones).
std::vector<Eigen::Vector3d> findLandmarkLocations(const ShoulderModel& model,
                                                   const SimTK::State& state,
                                                   const std::vector<Landmark>& landmarks,
                                                   const std::vector<std::string>& names);

}  // namespace shellmuscle
