#pragma once
/// @file
/// Turns an implicit solid (negative inside) into a closed, 2-manifold, outward-oriented triangle
/// mesh (used for the offset surfaces of open bone meshes and by the default-model generator).

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <string>

namespace shellmuscle {

/// Meshes the zero level set of an implicit function in three stages:
///  1. marching tetrahedra on a regular grid, each cube split into the six tetrahedra around its
///     main diagonal (Kuhn). Neighbouring cubes split shared faces the same way, so the piecewise
///     linear level set is a closed 2-manifold whenever the function is positive on the boundary
///     of the box; triangles are oriented from the tetrahedra, not from normals.
///  2. coarsening by half-edge collapses (shortest edge first) that keep the link condition
///     (manifoldness), bound the new edge lengths, keep every new face normal within a cone
///     around the function's gradient and its centroid within a chord tolerance of the surface;
///     then Delaunay-like edge flips under the same checks.
///  3. tangential relaxation with the vertices projected back onto the level set (Newton along the
///     gradient), so the result lies on the implicit surface.
/// The output is deterministic (no hashing order, no threads). Validated before it is returned:
/// every edge shared by exactly two faces with opposite directions, one connected component.
class ImplicitSurfaceMesher {
public:
    using Function = std::function<double(const Eigen::Vector3d&)>;

    struct Options {
        double gridSpacing_m = 0.002;         ///< marching-tetrahedra grid step (m)
        double targetEdgeLength_m = 0.005;    ///< edges are coarsened up to about this length (m)
        double chordTolerance_m = 2e-4;       ///< max |f| at a new face centroid (m)
        double maxNormalDeviation_rad = 0.6;  ///< max angle between a face normal and the gradient
        int rounds = 3;                       ///< collapse + flip + relax rounds
        int relaxIterationsPerRound = 3;
    };

    /// @param function implicit function in metres (negative inside), about a distance near the
    ///        surface; it must be positive on the boundary of box.
    /// @param box region to mesh (m); keep a margin of a few grid steps around the solid.
    /// @param name used in error messages and as the mesh's source.
    ImplicitSurfaceMesher(Function function, const Eigen::AlignedBox3d& box, Options options,
                          std::string name);

    /// @throws shellmuscle::Error if the solid touches the box, is empty, splits into several
    ///         components, or the result fails the manifold checks.
    TriangleMesh calcMesh() const;

private:
    Function m_function;
    Eigen::AlignedBox3d m_box;
    Options m_options;
    std::string m_name;
};

}  // namespace shellmuscle
