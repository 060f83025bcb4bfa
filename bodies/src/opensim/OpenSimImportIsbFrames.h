#pragma once
// Stage 4 of OpenSimShoulderImporter: the ISB frames (Wu et al. 2005) of the bones: thorax (IJ,
// PX, C7, T8), clavicle (SC, AC and the thorax y axis at rest), scapula (AA, TS, AI), humerus
// (GH, EL, EM), forearm (US, RS with EL, EM at rest). A bone whose landmarks are incomplete or
// collinear keeps its OpenSim frame, with a warning. With useIsbFrames each bone's final frame
// B is its ISB frame, else its S frame.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportIsbFrames {
public:
    // Sets each bone's X_SIsb, hasIsb and X_SB, and state.X_GT.
    static void calc(OpenSimImportState& state);
};

}  // namespace shellmuscle
