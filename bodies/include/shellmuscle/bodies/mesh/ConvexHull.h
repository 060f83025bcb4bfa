#pragma once
/// @file
/// Convex hull of a point set (quickhull), with a support mapping for GJK/MPR proximity queries.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// 3-D convex hull by quickhull (Barber, Dobkin & Huhdanpaa 1996): start from an extreme
/// tetrahedron, repeatedly add the farthest outside point of a face, replacing the faces it sees
/// by a cone to their horizon. Points within a relative tolerance (1e-10 of the extent) of the
/// current hull count as inside, so nearly coplanar points do not create slivers.
///
/// The hull is stored as a closed, outward-oriented triangle mesh over the hull vertices only,
/// plus vertex adjacency for hill-climbing support queries.
class ConvexHull {
public:
    /// Hull of the columns of points_B (m, in frame B). `source` names the points in messages.
    /// @throws shellmuscle::Error if there are fewer than 4 points, non-finite coordinates, or all
    /// points are (nearly) collinear or coplanar
    explicit ConvexHull(const Eigen::Matrix3Xd& points_B, const std::string& source = "");
    /// Hull of a mesh's vertices; the source is the mesh's.
    explicit ConvexHull(const TriangleMesh& mesh);

    /// The hull surface: closed, outward, triangulated (coplanar faces are split into triangles).
    const TriangleMesh& getMesh() const { return m_mesh; }
    /// For hull vertex k, the column of the input points it came from.
    const std::vector<int>& getInputIndices() const { return m_inputIndex; }
    int getNumVertices() const { return m_mesh.getNumVertices(); }
    /// A point strictly inside the hull (the vertex mean) (m, in B).
    const Eigen::Vector3d& getInteriorPoint_B() const { return m_interior_B; }

    /// Index of a hull vertex maximising direction_B . p (hill climbing from startVertex over the
    /// vertex graph, which finds the global maximum on a convex polytope). No allocation.
    int findSupportVertex(const Eigen::Vector3d& direction_B, int startVertex = 0) const;
    /// The support point (m, in B) in direction_B (need not be unit).
    Eigen::Vector3d findSupportPoint_B(const Eigen::Vector3d& direction_B) const {
        return m_mesh.vertices_m.col(findSupportVertex(direction_B));
    }
    /// Signed distance of p_B to the plane of the hull face it is farthest outside (m): <= 0 for
    /// points inside the hull, and a lower bound of the true distance for points outside.
    double calcFacePlaneDistance(const Eigen::Vector3d& p_B) const;

private:
    void build(const Eigen::Matrix3Xd& points, const std::string& source);

    TriangleMesh m_mesh;
    std::vector<int> m_inputIndex;
    Eigen::Vector3d m_interior_B = Eigen::Vector3d::Zero();
    std::vector<int> m_neighbourStart;  // CSR adjacency: neighbours of k are
    std::vector<int> m_neighbours;      // m_neighbours[m_neighbourStart[k] .. [k + 1])
    Eigen::Matrix3Xd m_faceNormals;     // unit outward normals
    Eigen::VectorXd m_faceOffsets;      // n . p = offset on the face plane
};

}  // namespace shellmuscle
