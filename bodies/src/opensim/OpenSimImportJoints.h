#pragma once
// Stage 5 of OpenSimShoulderImporter: the joints from the kinematic tree. calcCentres() finds
// the SC, AC, GH and elbow centres as the child-frame origins of the joint (chain) between two
// bones (a scapula that hangs from the thorax takes its AC centre from a PointConstraint between
// clavicle and scapula, else from the AC landmark) and lets joint centres stand in for missing
// SC, GH and AC landmarks. describe() fills the joint descriptions: SC and AC ball joints, and
// the elbow hinge about the rotation axis of the elbow's first coordinate (else EL-EM) with
// that coordinate's rest value as the flexion and the hand load point at the centre of mass of
// handBodies.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportJoints {
public:
    // Sets state.sc, state.ac, state.gh and state.elbow (in the child bones' S frames).
    // Throws an Error naming the model file if the AC joint cannot be placed.
    static void calcCentres(OpenSimImportState& state);
    // Fills the sternoclavicular, acromioclavicular and elbow descriptions of state.out.
    static void describe(OpenSimImportState& state);
};

}  // namespace shellmuscle
