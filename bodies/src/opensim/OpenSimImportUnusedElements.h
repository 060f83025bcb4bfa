#pragma once
// Stage 11 of OpenSimShoulderImporter: a warning for every element of the model not used, e.g.
// the ScapulothoracicJoint's ellipsoid, the ground-to-thorax joint, wrap objects and path
// wraps, coupler and other constraints, coordinate actuators and other forces, probes, and
// unmapped bodies with mass.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportUnusedElements {
public:
    // Appends the warnings to state.out (the gravity in the thorax frame set first).
    static void warn(OpenSimImportState& state);
};

}  // namespace shellmuscle
