#pragma once
// Private to bodies/: a reader of PLY files (ASCII and binary, either byte order) in double
// precision. MeshLoader uses it instead of assimp, whose PLY parser (5.2) misreads binary data
// whose first byte happens to be a line feed (assimp issue #5341) and keeps only floats.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <string>

namespace shellmuscle {

/// Reads the "vertex" (x, y, z) and "face" (vertex_indices / vertex_index lists) elements of a
/// PLY file; other elements and properties are skipped. Polygons are split into fans.
/// @throws shellmuscle::Error naming the file and what is malformed
TriangleMesh readPlyFile(const std::string& path);

}  // namespace shellmuscle
