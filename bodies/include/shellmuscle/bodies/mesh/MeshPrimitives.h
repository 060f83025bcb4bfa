#pragma once
/// @file
/// Closed, outward-oriented triangle meshes of simple solids with known analytic properties, used
/// by tests, verification checks and benchmarks of the mesh layer (and as placeholder geometry).

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <Eigen/Core>

namespace shellmuscle {

/// Generators of closed triangle meshes whose volume, inertia and signed distance are known.
class MeshPrimitives {
public:
    /// Axis-aligned box centred at the origin with half side lengths halfExtents_m (m, all > 0);
    /// each face is split into divisions x divisions squares of two triangles each
    /// (divisions >= 1). Vertices are shared, so the mesh is closed and manifold.
    /// @throws shellmuscle::Error on non-positive sizes or divisions
    static TriangleMesh makeBox(const Eigen::Vector3d& halfExtents_m, int divisions = 1);

    /// Sphere of radius_m (m, > 0) centred at the origin: an icosahedron whose triangles are split
    /// into four `subdivisions` times (20 * 4^subdivisions triangles, 0 <= subdivisions <= 8),
    /// every vertex on the sphere (the mesh is inscribed: faces lie inside the sphere).
    /// @throws shellmuscle::Error on a non-positive radius or subdivisions out of range
    static TriangleMesh makeIcosphere(double radius_m, int subdivisions);
};

}  // namespace shellmuscle
