#pragma once
/// @file
/// The markers of an OpenSim model moved by a `.mot` file of its coordinates (an inverse
/// kinematics result), by the model's own forward kinematics.

#include <shellmuscle/bodies/opensim/OpenSimModel.h>
#include <shellmuscle/controllers/motion/MarkerTrajectories.h>
#include <shellmuscle/controllers/motion/MotFile.h>

#include <set>
#include <string>
#include <vector>

namespace shellmuscle::app {

/// The coordinates of `model` that are translations (m); all others are rotations (rad): a
/// CustomJoint's coordinates that drive only translation axes, a SliderJoint's, and the
/// translations of Free (last three) and Planar (last two) joints.
std::set<std::string> findTranslationalCoordinates(const OpenSimModel& model);

/// Every marker of `model` in the model's ground frame (m) at each row of `mot`: the row's
/// coordinates (degrees converted to radians for rotations when the file says inDegrees=yes;
/// coordinates absent from the file at their defaults with the couplers applied), then
/// OpenSimKinematics::calcBodyPosesInGround. Columns that are no coordinate of the model are
/// named in `notes`.
/// @throws shellmuscle::Error naming the file when no column is a coordinate of the model or a
///         marker's body cannot be placed
MarkerTrajectories calcMotMarkerTrajectories(const OpenSimModel& model, const MotTable& mot,
                                             std::vector<std::string>* notes = nullptr);

}  // namespace shellmuscle::app
