#pragma once
// Stage 7 of OpenSimShoulderImporter: scapulothoracic contact points: the medial border TS-AI
// sampled at 7 points, each snapped to the nearest scapula vertex, plus up to 16 scapula
// vertices (10 mm apart) among those within 10 mm of the scapula's smallest distance to the
// thorax mesh at rest.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportScapulothoracic {
public:
    // Fills state.out.scapulothoracic (needs the bone meshes).
    static void describe(OpenSimImportState& state);
};

}  // namespace shellmuscle
