#pragma once
/// @file
/// A triangle surface mesh in a bone's frame, as read from OBJ/STL/PLY/VTP files.

#include <Eigen/Core>

#include <string>

namespace shellmuscle {

/// Indexed triangle mesh. Vertex k is column k of vertices_m (m, in the frame of the body that
/// owns the mesh); triangle t is column t of triangles (vertex indices, counter-clockwise seen
/// from outside for a closed, outward-oriented mesh).
struct TriangleMesh {
    Eigen::Matrix3Xd vertices_m;
    Eigen::Matrix3Xi triangles;
    /// Where the mesh came from (a file path or a generator's name), used in error messages.
    std::string source;

    int getNumVertices() const { return static_cast<int>(vertices_m.cols()); }
    int getNumTriangles() const { return static_cast<int>(triangles.cols()); }
};

}  // namespace shellmuscle
