#pragma once
// Stage 9 of OpenSimShoulderImporter: muscle paths. Every path actuator's points active at the
// rest pose (conditional points in range, moving points evaluated at the rest coordinates) on
// mapped bones, in the bones' frames B; points on other bodies are dropped and paths left with
// fewer than 2 points skipped, with warnings.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportMusclePaths {
public:
    // Appends a MusclePathDescription per kept actuator to state.out.musclePaths.
    static void describe(OpenSimImportState& state);
};

}  // namespace shellmuscle
