#pragma once
/// @file
/// A closed, outward-oriented surface around a triangle mesh that is not one (holes,
/// non-manifold edges, self-intersections, as in the imported OpenSim bone meshes), so that
/// signed-distance queries and muscle generation can use it.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

namespace shellmuscle {

/// Settings of makeClosedOffsetSurface.
struct MeshOffsetOptions {
    double offset_m = 1e-3;            ///< the new surface lies this far outside the input (m, > 0)
    double spacing_m = 1.5e-3;         ///< grid step of the remeshing (m, > 0)
    double targetEdgeLength_m = 3e-3;  ///< edges of the result are coarsened up to this (m)
};

/// Remeshes the outer offset of `mesh`: the zero level set of f = s u - offset, u the distance
/// to the nearest triangle and s = -1 inside, +1 outside by the generalised winding number
/// (w > 1/2 inside; Jacobson et al. 2013, "Robust inside-outside segmentation using
/// generalized winding numbers"), which is robust to small holes, flipped or duplicated
/// triangles and self-intersections. Holes narrower than about twice the offset close; parts
/// thinner than the grid step are thickened to about 2 offset. The level set is meshed by
/// marching tetrahedra with coarsening and relaxation (the default-model generator's mesher)
/// from f sampled at the grid nodes and interpolated trilinearly. Nodes farther than 4 grid
/// steps from the mesh take the winding number of the nearest node of a coarse (3 grid steps)
/// grid. Only the largest connected inside region is kept (floating pieces, or pockets a
/// defective mesh's winding number puts inside); their number goes to `droppedRegions` if
/// given. Deterministic.
/// @throws shellmuscle::Error naming the mesh if it is empty, options are not positive, or the
///         offset solid is not one closed component
TriangleMesh makeClosedOffsetSurface(const TriangleMesh& mesh,
                                     const MeshOffsetOptions& options = {},
                                     int* droppedRegions = nullptr);

}  // namespace shellmuscle
