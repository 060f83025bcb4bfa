#pragma once
// Stage 3 of OpenSimShoulderImporter: landmarks. Every marker on a bone's bodies is kept under
// its own name in the bone's S frame and, through markerLandmarks, under its ISB name (the first
// listed marker present on the bone); markers on other bodies are reported.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportLandmarks {
public:
    static void collect(OpenSimImportState& state);
};

}  // namespace shellmuscle
