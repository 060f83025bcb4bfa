#pragma once
// Stage 2 of OpenSimShoulderImporter: the bones. identify() maps OpenSim bodies to thorax,
// clavicle, scapula and humerus from the name lists, and the forearm to the listed forearm
// bodies and (by default) everything they carry. describe() fills the bone descriptions once
// the frames are known: the bodies of a bone merged rigidly at the rest pose (masses add, the
// centre of mass is the mass-weighted mean, inertias add after the parallel-axis shift to the
// common centre of mass; see repairInertias), landmarks and pose X_TB in the bone's frame B.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportBones {
public:
    // Fills state.bones, state.boneOrder and state.boneOfBody.
    // Throws an Error naming the model file if a bone's body is missing, mapped twice or has no
    // rest pose.
    static void identify(OpenSimImportState& state);
    // Appends a BoneDescription per bone to state.out (frames from OpenSimImportIsbFrames).
    static void describe(OpenSimImportState& state);
};

}  // namespace shellmuscle
