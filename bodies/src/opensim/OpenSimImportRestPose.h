#pragma once
// Stage 1 of OpenSimShoulderImporter: the model's rest pose. The default coordinates (with
// coupler constraints applied), the coordinate overrides checked against the model, the
// PointConstraints assembled (or their violation reported), rest values outside a coordinate's
// range reported, and every body's pose in ground through OpenSimKinematics.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportRestPose {
public:
    // Sets state.q and state.poses; the kinematics' notes become warnings.
    // Throws an Error naming the model file on an override of an unknown coordinate.
    static void calc(OpenSimImportState& state);
};

}  // namespace shellmuscle
