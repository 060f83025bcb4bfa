#pragma once
// Stage 8 of OpenSimShoulderImporter: conoid and trapezoid ligaments, absent from the models,
// by a documented rule. Coracoid PC: a PC marker, else the most ventral (largest ISB x) scapula
// mesh vertex. Clavicle ends: the most inferior clavicle vertex within a 4 mm slab across the
// clavicle's extent along SC-AC, 42/149 (conoid) and 25.4/149 (trapezoid) of that extent from
// its lateral end (Rios et al. 2007, Am J Sports Med 35:811). Scapula ends: the scapula vertex
// nearest to each within 50 mm of PC. Slack length = rest length. Without the meshes: none,
// with a warning.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportLigaments {
public:
    // Appends the two ligaments to state.out.ligaments (needs the bone meshes).
    static void describe(OpenSimImportState& state);
};

}  // namespace shellmuscle
