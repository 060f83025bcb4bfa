#pragma once
/// @file
/// Reads triangle meshes from OBJ and STL (ASCII and binary) files with assimp, PLY files (ASCII
/// and binary) with a reader of its own, and VTK PolyData (.vtp) files through readVtpPolyData()
/// (VtpReader.h).

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <string>

namespace shellmuscle {

/// Options for MeshLoader::load.
struct MeshLoadOptions {
    /// Metres per file unit: 1 for files in metres, 1e-3 for files in millimetres (> 0).
    double scale_m_per_unit = 1.0;
    /// Merge vertices with bitwise identical coordinates after reading, so that a mesh split into
    /// several groups/objects (or an STL, which stores no connectivity) comes out closed.
    bool weldIdenticalVertices = true;

    static MeshLoadOptions inMillimetres() {
        MeshLoadOptions options;
        options.scale_m_per_unit = 1e-3;
        return options;
    }
};

/// Loads triangle meshes from files. Polygons are triangulated as fans (exact for convex
/// polygons), points and lines dropped, every mesh and node of the file merged into one
/// TriangleMesh (node transforms applied), vertices scaled to metres. TriangleMesh::source is
/// set to the path.
///
/// Precision: Debian's assimp stores coordinates as float, so OBJ and STL files keep about
/// 7 significant digits (0.01 micrometre on a 20 cm bone) whatever the file holds; PLY is read
/// in double precision. (PLY does not go through assimp 5.2 because its parser silently shifts
/// binary data whose first byte is a line feed, assimp issue #5341.)
class MeshLoader {
public:
    /// Reads `path`; the format follows the extension (.obj, .stl, .ply, .vtp; case-insensitive),
    /// other extensions are tried with assimp.
    /// @throws shellmuscle::Error naming the file if it is missing or unreadable, the content
    /// cannot be parsed, it holds no triangles, or the scale is not positive
    static TriangleMesh load(const std::string& path, const MeshLoadOptions& options = {});

    /// Merges vertices of `mesh` whose coordinates are bitwise identical and drops vertices no
    /// triangle uses; triangles are renumbered, their order and orientation kept.
    static void weldIdenticalVertices(TriangleMesh& mesh);
};

}  // namespace shellmuscle
