#pragma once
// Meshes of OpenSimShoulderImporter, after the bone descriptions and before the stages built on
// them: the meshes of every bone's bodies, read with loadMesh (default: .vtp through
// readVtpPolyData()), scaled, re-expressed in the bone's frame B and merged into the bone's mesh
// (a mirroring scale turns the triangles back). Meshes that are not on a bone or cannot be read,
// and bones without a mesh, are reported.
// Private to the opensim layer.

#include "OpenSimImportState.h"

namespace shellmuscle {

class OpenSimImportMeshes {
public:
    // Fills the meshes of the bone descriptions in state.out (nothing without loadMeshes).
    static void load(OpenSimImportState& state);
};

}  // namespace shellmuscle
