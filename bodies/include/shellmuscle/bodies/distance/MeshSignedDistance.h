#pragma once
/// @file
/// Exact signed distance, closest point and normal of a closed triangle mesh, by an AABB tree.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>
#include <shellmuscle/contact/ContactSurface.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <string>
#include <vector>

namespace shellmuscle {

/// Exact signed distance to a closed, outward-oriented triangle mesh (in the mesh's frame B).
///
/// The closest triangle is found in a bounding-volume hierarchy of axis-aligned boxes (median
/// split, nearest child first, pruning by box distance), the closest point on it by Ericson's
/// region test ("Real-Time Collision Detection", 5.1.5). The sign comes from the angle-weighted
/// pseudo-normal of the closest feature (face, edge or vertex), which is correct for every query
/// point of a closed manifold mesh, including points near edges and vertices (Baerentzen & Aanaes
/// 2005, "Signed distance computation using the angle weighted pseudonormal").
///
/// Queries are const, allocate nothing and are safe to run concurrently. The returned normal is
/// the gradient of the signed distance, (Q - closest) / |Q - closest| times the sign; on the
/// surface itself it is the feature's pseudo-normal. Every finite point is a valid query: points
/// outside the mesh's bounding box are outside, and points more than 1e8 bounding radii away
/// are answered by the support vertex (the closest point to double precision there), so the
/// distance is right up to the largest double. Every query throws shellmuscle::Error, naming the
/// mesh source, for a non-finite point.
class MeshSignedDistance : public ContactSurface {
public:
    /// Builds the hierarchy (O(n log n)); the mesh is copied.
    /// @throws shellmuscle::Error naming the mesh source unless it is a closed, consistently
    /// outward-oriented manifold without self-intersections
    /// (MeshCheck::requireClosedOutwardSurface): the pseudo-normal sign needs all of that
    explicit MeshSignedDistance(const TriangleMesh& mesh);

    /// Signed distance (m, > 0 outside), outward normal and closest point at p_BQ.
    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const override;

    /// As findSignedDistance, warm-started from a triangle index (of the input mesh) that was
    /// closest to a nearby earlier query; triangleHint is updated to the closest triangle. Any
    /// value (including -1) is valid input; a good hint only makes the search faster. A far
    /// query (see the class) leaves the hint as it is.
    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ, int& triangleHint) const;

    /// Searches only within maxDistance_m (m) of p_BQ: returns false, leaving `result` untouched,
    /// when no surface point is that close (cheaper than a full query for far points).
    bool findSignedDistanceWithin(const Eigen::Vector3d& p_BQ, double maxDistance_m,
                                  ContactQuery& result) const;

    /// The same answer by testing every triangle: O(n), for verification only.
    ContactQuery calcSignedDistanceBruteForce(const Eigen::Vector3d& p_BQ) const;

    /// Bounding box of the mesh vertices (m, in B).
    const Eigen::AlignedBox3d& getBoundingBox_B() const { return m_box_B; }
    int getNumTriangles() const { return static_cast<int>(m_order.size()); }
    int getNumNodes() const { return static_cast<int>(m_nodes.size()); }
    /// Longest triangle edge (m): the mesh's resolution for faceting estimates.
    double getMaxEdgeLength_m() const { return m_maxEdgeLength_m; }
    const std::string& getSource() const { return m_source; }

private:
    struct Node {
        float lo[3], hi[3];  // rounded outwards, so the box still bounds its triangles
        int first;  // leaf: first triangle slot; inner: index of the left child (right = first + 1)
        int count;  // leaf: number of triangles (> 0); inner: 0
    };
    // Triangle geometry in tree order (hot data): vertex a, edges b - a, c - a, unit normal
    // (zero if degenerate) for a cheap plane-distance rejection.
    struct Triangle {
        double a[3], ab[3], ac[3], n[3];
    };
    // Pseudo-normals for the sign (cold data), in tree order.
    struct Features {
        double face[3];     // unit face normal (zero for a degenerate triangle)
        double edge[3][3];  // edges ab, bc, ca: sum of the two adjacent face normals
        int vertex[3];      // vertex indices of a, b, c (into m_vertexNormals)
    };
    struct Closest {
        double distanceSq = std::numeric_limits<double>::infinity();
        int slot = -1;  // triangle slot in tree order
        int region = 0;
        double p[3] = {0, 0, 0};
    };

    void build(std::vector<int>& triangles, int begin, int end,
               const std::vector<Eigen::Vector3d>& centroids, const TriangleMesh& mesh);
    void searchTree(const double q[3], Closest& best) const;
    void testTriangle(const double q[3], int slot, Closest& best) const;
    ContactQuery finish(const Eigen::Vector3d& p_BQ, const Closest& best) const;
    void requireFinite(const Eigen::Vector3d& p_BQ) const;
    bool isFar(const Eigen::Vector3d& p_BQ) const;
    ContactQuery findFar(const Eigen::Vector3d& p_BQ) const;

    std::string m_source;
    Eigen::AlignedBox3d m_box_B;
    Eigen::Vector3d m_centre_B = Eigen::Vector3d::Zero();  // of the box
    double m_farDistance_m = 0;  // from the centre, beyond which findFar answers
    Eigen::Matrix3Xd m_vertices_B;
    double m_maxEdgeLength_m = 0;
    std::vector<Node> m_nodes;
    std::vector<Triangle> m_triangles;
    std::vector<Features> m_features;
    std::vector<int> m_order;                      // tree slot -> triangle index in the input mesh
    std::vector<int> m_slotOf;                     // input triangle index -> tree slot
    std::vector<Eigen::Vector3d> m_vertexNormals;  // angle-weighted, unit
};

}  // namespace shellmuscle
