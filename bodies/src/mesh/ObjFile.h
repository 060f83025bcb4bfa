#pragma once
/// @file
/// Minimal Wavefront OBJ reading and writing of indexed triangle meshes, private to the bodies
/// library (the model-file reader and the default-model generator use it).

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <string>

namespace shellmuscle {

/// Reads and writes the `v` and `f` records of OBJ files; everything else (normals, texture
/// coordinates, groups, materials) is ignored on reading. Polygons are fanned into triangles.
/// Vertex indices are kept as in the file (no welding), so a closed mesh stays closed.
class ObjFile {
public:
    /// @param scale_m_per_unit multiplies every coordinate (1 for files in metres)
    /// @throws shellmuscle::Error naming the file and line of a malformed record, or if the file
    ///         cannot be opened or holds no triangle
    static TriangleMesh read(const std::string& path, double scale_m_per_unit = 1.0);

    /// Writes coordinates in metres with 10 decimals (0.1 nm) after the comment lines of header.
    /// @throws shellmuscle::Error if the file cannot be written
    static void write(const TriangleMesh& mesh, const std::string& path, const std::string& header);
};

}  // namespace shellmuscle
