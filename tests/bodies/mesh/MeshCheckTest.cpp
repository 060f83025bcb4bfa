// MeshCheck: clean primitives pass; each kind of defect is counted, located and reported, and
// the closed-surface guard names the source and the problem.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshCheck.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace shellmuscle {
namespace {

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const auto& l : lines)
        text += l + "\n";
    return text;
}

TriangleMesh makeCube() {
    return MeshPrimitives::makeBox(Eigen::Vector3d(0.5, 0.5, 0.5), 1);
}

void appendTriangle(TriangleMesh& mesh, int a, int b, int c) {
    mesh.triangles.conservativeResize(3, mesh.getNumTriangles() + 1);
    mesh.triangles.col(mesh.getNumTriangles() - 1) = Eigen::Vector3i(a, b, c);
}

int appendVertex(TriangleMesh& mesh, const Eigen::Vector3d& p) {
    mesh.vertices_m.conservativeResize(3, mesh.getNumVertices() + 1);
    mesh.vertices_m.col(mesh.getNumVertices() - 1) = p;
    return mesh.getNumVertices() - 1;
}

TEST(MeshCheck, PrimitivesAreClosedAndOutward) {
    for (const TriangleMesh& mesh :
         {makeCube(), MeshPrimitives::makeBox(Eigen::Vector3d(1, 2, 3), 4),
          MeshPrimitives::makeIcosphere(0.3, 0), MeshPrimitives::makeIcosphere(0.3, 3)}) {
        const MeshCheck check = MeshCheck::calc(mesh);
        EXPECT_TRUE(check.isClosedOutwardSurface()) << joined(check.describeProblems());
        EXPECT_TRUE(check.describeProblems().empty()) << joined(check.describeProblems());
        EXPECT_EQ(check.numComponents, 1);
        EXPECT_EQ(check.numDuplicateVertices, 0);
        EXPECT_EQ(check.numDegenerateTriangles, 0);
        EXPECT_NO_THROW(check.requireClosedOutwardSurface("test"));
    }
    EXPECT_NEAR(MeshCheck::calc(makeCube()).signedVolume_m3, 1.0, 1e-14);
}

TEST(MeshCheck, EmptyMesh) {
    TriangleMesh empty;
    empty.source = "nothing.stl";
    const MeshCheck check = MeshCheck::calc(empty);
    EXPECT_TRUE(check.isEmpty());
    EXPECT_FALSE(check.isClosedOutwardSurface());
    try {
        check.requireClosedOutwardSurface("compute mass properties");
        ADD_FAILURE() << "no error for an empty mesh";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("nothing.stl"), std::string::npos) << message;
        EXPECT_NE(message.find("compute mass properties"), std::string::npos) << message;
        EXPECT_NE(message.find("empty mesh"), std::string::npos) << message;
    }
}

TEST(MeshCheck, OpenBoundary) {
    TriangleMesh mesh = makeCube();
    mesh.source = "holey.obj";
    const Eigen::Vector3i removed = mesh.triangles.col(mesh.getNumTriangles() - 1);
    mesh.triangles.conservativeResize(3, mesh.getNumTriangles() - 1);
    const MeshCheck check = MeshCheck::calc(mesh);
    EXPECT_EQ(check.numBoundaryEdges, 3);
    EXPECT_FALSE(check.isClosedManifold());
    // The example edge is an edge of the removed triangle.
    const auto& e = check.exampleBoundaryEdge;
    int hits = 0;
    for (int c = 0; c < 3; ++c)
        hits += (removed[c] == e[0]) + (removed[c] == e[1]);
    EXPECT_EQ(hits, 2);
    try {
        check.requireClosedOutwardSurface("build a signed-distance query");
        ADD_FAILURE();
    } catch (const Error& err) {
        const std::string message = err.what();
        EXPECT_NE(message.find("holey.obj"), std::string::npos) << message;
        EXPECT_NE(message.find("3 open boundary edges"), std::string::npos) << message;
        EXPECT_NE(message.find("between vertices " + std::to_string(e[0]) + " and " +
                               std::to_string(e[1])),
                  std::string::npos)
            << message;
    }
}

TEST(MeshCheck, NonManifoldEdge) {
    // A fin: a third triangle on an existing cube edge.
    TriangleMesh mesh = makeCube();
    const int a = mesh.triangles(0, 0), b = mesh.triangles(1, 0);
    const int tip = appendVertex(mesh, Eigen::Vector3d(3, 3, 3));
    appendTriangle(mesh, a, b, tip);
    const MeshCheck check = MeshCheck::calc(mesh);
    EXPECT_EQ(check.numNonManifoldEdges, 1);
    EXPECT_EQ(check.exampleNonManifoldEdge[0], std::min(a, b));
    EXPECT_EQ(check.exampleNonManifoldEdge[1], std::max(a, b));
    EXPECT_EQ(check.numBoundaryEdges, 2);  // the fin's two free edges
    EXPECT_NE(joined(check.describeProblems()).find("non-manifold"), std::string::npos);
    EXPECT_THROW(check.requireClosedOutwardSurface("test"), Error);
}

TEST(MeshCheck, FlippedTriangleIsInconsistent) {
    TriangleMesh mesh = MeshPrimitives::makeIcosphere(1.0, 1);
    std::swap(mesh.triangles(1, 7), mesh.triangles(2, 7));
    const MeshCheck check = MeshCheck::calc(mesh);
    EXPECT_TRUE(check.isClosedManifold());
    EXPECT_EQ(check.numInconsistentEdges, 3);
    EXPECT_FALSE(check.isClosedOutwardSurface());
    EXPECT_NE(joined(check.describeProblems()).find("inconsistent orientation"), std::string::npos);
}

TEST(MeshCheck, InwardOrientation) {
    TriangleMesh mesh = makeCube();
    mesh.triangles.row(1).swap(mesh.triangles.row(2));
    const MeshCheck check = MeshCheck::calc(mesh);
    EXPECT_EQ(check.numInconsistentEdges, 0);
    EXPECT_NEAR(check.signedVolume_m3, -1.0, 1e-14);
    EXPECT_EQ(check.numInwardComponents, 1);
    EXPECT_FALSE(check.isClosedOutwardSurface());
    EXPECT_NE(joined(check.describeProblems()).find("inward orientation"), std::string::npos);
}

TEST(MeshCheck, OneInwardComponentOfTwo) {
    // Two separate cubes, the second flipped: the total volume is 0, one component is inward.
    TriangleMesh a = makeCube(), mesh = makeCube();
    mesh.vertices_m.conservativeResize(3, 2 * a.getNumVertices());
    mesh.vertices_m.rightCols(a.getNumVertices()) =
        a.vertices_m.colwise() + Eigen::Vector3d(5, 0, 0);
    mesh.triangles.conservativeResize(3, 2 * a.getNumTriangles());
    for (int t = 0; t < a.getNumTriangles(); ++t)
        mesh.triangles.col(a.getNumTriangles() + t) =
            Eigen::Vector3i(a.triangles(0, t), a.triangles(2, t), a.triangles(1, t)) +
            Eigen::Vector3i::Constant(a.getNumVertices());
    const MeshCheck check = MeshCheck::calc(mesh);
    EXPECT_EQ(check.numComponents, 2);
    EXPECT_EQ(check.numInwardComponents, 1);
    EXPECT_FALSE(check.isClosedOutwardSurface());
}

TriangleMesh twoCubes(const Eigen::Vector3d& offset) {
    TriangleMesh a = makeCube(), mesh = makeCube();
    mesh.vertices_m.conservativeResize(3, 2 * a.getNumVertices());
    mesh.vertices_m.rightCols(a.getNumVertices()) = a.vertices_m.colwise() + offset;
    mesh.triangles.conservativeResize(3, 2 * a.getNumTriangles());
    mesh.triangles.rightCols(a.getNumTriangles()) = a.triangles.array() + a.getNumVertices();
    return mesh;
}

TEST(MeshCheck, OverlappingComponentsIntersect) {
    const MeshCheck apart = MeshCheck::calc(twoCubes(Eigen::Vector3d(1.5, 0, 0)));
    EXPECT_EQ(apart.numComponents, 2);
    EXPECT_EQ(apart.numSelfIntersections, 0);
    EXPECT_TRUE(apart.isClosedOutwardSurface());
    const MeshCheck overlapping = MeshCheck::calc(twoCubes(Eigen::Vector3d(0.5, 0.3, 0.2)));
    EXPECT_GT(overlapping.numSelfIntersections, 0);
    EXPECT_GE(overlapping.exampleSelfIntersection[0], 0);
    EXPECT_LT(overlapping.exampleSelfIntersection[0], 12);  // one triangle of each cube
    EXPECT_GE(overlapping.exampleSelfIntersection[1], 12);
    EXPECT_FALSE(overlapping.isClosedOutwardSurface());
    EXPECT_NE(joined(overlapping.describeProblems()).find("intersecting triangles"),
              std::string::npos);
}

TEST(MeshCheck, FoldedSurfaceIntersectsItself) {
    // Push one vertex of a fine sphere through the opposite side.
    TriangleMesh mesh = MeshPrimitives::makeIcosphere(1.0, 2);
    mesh.vertices_m.col(0) *= -1.3;
    const MeshCheck check = MeshCheck::calc(mesh);
    EXPECT_TRUE(check.isClosedManifold());
    EXPECT_GT(check.numSelfIntersections, 0);
    EXPECT_FALSE(check.isClosedOutwardSurface());
}

TEST(MeshCheck, DuplicateVerticesOpenTheSurface) {
    // Give one triangle its own copy of a vertex: one duplicate and four boundary edges.
    TriangleMesh mesh = makeCube();
    const int original = mesh.triangles(0, 0);
    const int copy = appendVertex(mesh, mesh.vertices_m.col(original));
    mesh.triangles(0, 0) = copy;
    const MeshCheck check = MeshCheck::calc(mesh);
    EXPECT_EQ(check.numDuplicateVertices, 1);
    EXPECT_EQ(check.exampleDuplicateVertices[0], original);
    EXPECT_EQ(check.exampleDuplicateVertices[1], copy);
    EXPECT_EQ(check.numBoundaryEdges, 4);  // two edges at the copy, two at the original
    EXPECT_NE(joined(check.describeProblems()).find("duplicate vertices"), std::string::npos);
}

TEST(MeshCheck, DegenerateTrianglesAreReportedButHarmless) {
    TriangleMesh mesh = makeCube();
    // A collinear sliver and a triangle with a repeated index, both dangling off the surface.
    const int m = appendVertex(mesh, 0.5 * (mesh.vertices_m.col(0) + mesh.vertices_m.col(1)));
    appendTriangle(mesh, 0, m, 1);
    appendTriangle(mesh, 2, 2, 3);
    const MeshCheck check = MeshCheck::calc(mesh);
    EXPECT_EQ(check.numDegenerateTriangles, 2);
    EXPECT_EQ(check.exampleDegenerateTriangle, 12);
    EXPECT_NE(joined(check.describeProblems()).find("degenerate"), std::string::npos);
}

TEST(MeshCheck, InvalidIndicesAndNonFiniteVertices) {
    TriangleMesh mesh = makeCube();
    appendTriangle(mesh, 0, 1, 99);
    mesh.vertices_m(2, 5) = std::numeric_limits<double>::quiet_NaN();
    const MeshCheck check = MeshCheck::calc(mesh);
    EXPECT_EQ(check.numInvalidTriangles, 1);
    EXPECT_EQ(check.exampleInvalidTriangle, 12);
    EXPECT_EQ(check.numNonFiniteVertices, 1);
    EXPECT_EQ(check.exampleNonFiniteVertex, 5);
    EXPECT_FALSE(check.isClosedOutwardSurface());
    const std::string text = joined(check.describeProblems());
    EXPECT_NE(text.find("out of range"), std::string::npos) << text;
    EXPECT_NE(text.find("NaN"), std::string::npos) << text;
}

TEST(MeshCheck, UnreferencedVerticesAreCounted) {
    TriangleMesh mesh = makeCube();
    appendVertex(mesh, Eigen::Vector3d(9, 9, 9));
    const MeshCheck check = MeshCheck::calc(mesh);
    EXPECT_EQ(check.numUnreferencedVertices, 1);
    EXPECT_TRUE(check.isClosedOutwardSurface());
}

}  // namespace
}  // namespace shellmuscle
