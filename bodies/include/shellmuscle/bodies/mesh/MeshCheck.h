#pragma once
/// @file
/// Topological and geometric check of a triangle mesh: what is wrong with it, with counts and one
/// example of each problem, and a guard for code that needs a closed, outward-oriented surface.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <array>
#include <string>
#include <vector>

namespace shellmuscle {

/// Result of checking a TriangleMesh. Counts are exact; each `example...` member names one
/// instance of the problem (vertex or triangle indices, -1 when there is none).
///
/// Edges are undirected vertex pairs. A closed (watertight) 2-manifold surface has every edge
/// used by exactly two triangles, and a consistently oriented one traverses each edge in opposite
/// directions in those two triangles. The surface is outward-oriented when its signed volume
/// (divergence theorem) is positive, i.e. triangles are counter-clockwise seen from outside.
struct MeshCheck {
    /// Where the mesh came from (TriangleMesh::source), repeated in messages.
    std::string source;
    int numVertices = 0;
    int numTriangles = 0;

    /// Vertices with a NaN or infinite coordinate.
    int numNonFiniteVertices = 0;
    int exampleNonFiniteVertex = -1;
    /// Triangles with a vertex index outside [0, numVertices). Other checks skip them.
    int numInvalidTriangles = 0;
    int exampleInvalidTriangle = -1;
    /// Triangles with a repeated vertex index, or (almost) collinear vertices:
    /// |ab x ac| <= degenerateTolerance * (longest edge)^2. Harmless for volume integrals; their
    /// normals are undefined, so distance queries give them no weight.
    int numDegenerateTriangles = 0;
    int exampleDegenerateTriangle = -1;
    /// Pairs of distinct vertices with bitwise identical coordinates (usually unwelded vertices,
    /// which show up as open boundary edges too). Each extra copy counts once.
    int numDuplicateVertices = 0;
    std::array<int, 2> exampleDuplicateVertices = {-1, -1};
    /// Vertices no triangle uses (harmless).
    int numUnreferencedVertices = 0;

    /// Edges used by exactly one triangle (holes, open boundary).
    int numBoundaryEdges = 0;
    std::array<int, 2> exampleBoundaryEdge = {-1, -1};
    /// Edges used by more than two triangles.
    int numNonManifoldEdges = 0;
    std::array<int, 2> exampleNonManifoldEdge = {-1, -1};
    /// Edges used by two triangles that traverse it in the same direction (one of them flipped).
    int numInconsistentEdges = 0;
    std::array<int, 2> exampleInconsistentEdge = {-1, -1};

    /// Connected components (triangles joined through shared manifold edges).
    int numComponents = 0;
    /// Components with negative signed volume, i.e. oriented inward (only meaningful for closed,
    /// consistently oriented components).
    int numInwardComponents = 0;
    /// Signed volume enclosed by all triangles (m^3); negative for an inward-oriented mesh.
    double signedVolume_m3 = 0;
    /// Pairs of triangles that share no vertex but intersect (an edge of one crosses the
    /// other): the surface passes through itself, or two components overlap. Inside-outside is
    /// then ambiguous, so signed distances jump and volumes count overlaps twice. Coplanar
    /// overlaps and folds at a shared vertex are not detected.
    int numSelfIntersections = 0;
    std::array<int, 2> exampleSelfIntersection = {-1, -1};  ///< two triangle indices

    /// Checks `mesh`. degenerateTolerance is the relative collinearity threshold described above.
    /// Never throws; about O(n log n) in the number of triangles (the intersection test uses a
    /// spatial hash of the triangles' boxes).
    static MeshCheck calc(const TriangleMesh& mesh, double degenerateTolerance = 1e-12);

    bool isEmpty() const { return numTriangles == 0 || numVertices == 0; }
    /// No boundary and no non-manifold edges (and nothing invalid).
    bool isClosedManifold() const;
    /// Closed, manifold, consistently oriented, every component outward, not self-intersecting,
    /// all data finite and valid: what mass properties and signed-distance queries require.
    bool isClosedOutwardSurface() const;
    /// One line per problem found (errors first, then harmless findings such as degenerate
    /// triangles or duplicate vertices); empty for a clean mesh.
    std::vector<std::string> describeProblems() const;
    /// @throws shellmuscle::Error naming the source, `purpose` (e.g. "compute mass properties")
    /// and the problems found, unless isClosedOutwardSurface()
    void requireClosedOutwardSurface(const std::string& purpose) const;
};

}  // namespace shellmuscle
