#pragma once
// Stage 6 of OpenSimShoulderImporter: glenoid and humeral head. Glenoid centre: a
// glenoidCentreMarkers marker, else the centroid of the face vertices (scapula mesh vertices in
// a 45 degree cone from GH around the direction to the glenoid and within 6 mm of the smallest
// distance from GH in that cone); normal: from the centre to GH; superior: the ISB scapula's y
// axis projected into the face; rim half-axes: the largest extents of the face vertices, kept
// only if there are 6 or more vertices and both lie in 8-30 mm. Humeral head: centre GH,
// radius of a humeral-head WrapSphere, else the median distance from GH of the humerus mesh
// vertices within 60 degrees of the direction to the glenoid.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportGlenohumeral {
public:
    // Fills state.out.glenoid and state.out.humeralHead (needs the bone meshes).
    static void describe(OpenSimImportState& state);
};

}  // namespace shellmuscle
