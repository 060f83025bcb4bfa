// makeClosedOffsetSurface on defective meshes: a sphere with a hole and a flipped triangle, and a
// sphere with a small floating box beside it.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshCheck.h>
#include <shellmuscle/bodies/mesh/MeshOffsetSurface.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <gtest/gtest.h>

namespace shellmuscle {
namespace {

constexpr double kRadius = 0.02;

// Radial distance error (m) of the vertices from the sphere of radius r.
double maxRadialError(const TriangleMesh& mesh, double r) {
    double e = 0;
    for (int k = 0; k < mesh.getNumVertices(); ++k)
        e = std::max(e, std::abs(mesh.vertices_m.col(k).norm() - r));
    return e;
}

TEST(MeshOffsetSurface, ClosesHolesAndFlipsAtTheOffset) {
    TriangleMesh sphere = MeshPrimitives::makeIcosphere(kRadius, 3);
    // remove three triangles (a hole) and flip one
    const int n = sphere.getNumTriangles();
    Eigen::Matrix3Xi kept(3, n - 3);
    for (int t = 3; t < n; ++t)
        kept.col(t - 3) = sphere.triangles.col(t);
    std::swap(kept(1, 10), kept(2, 10));
    sphere.triangles = kept;
    ASSERT_FALSE(MeshCheck::calc(sphere).isClosedOutwardSurface());
    MeshOffsetOptions options;
    int dropped = -1;
    const TriangleMesh closed = makeClosedOffsetSurface(sphere, options, &dropped);
    EXPECT_TRUE(MeshCheck::calc(closed).isClosedOutwardSurface());
    EXPECT_EQ(dropped, 0);
    // the level set of the sampled field: within a quarter grid step of R + offset (the
    // icosphere's facets lie up to 0.2 mm inside the sphere)
    EXPECT_LT(maxRadialError(closed, kRadius + options.offset_m), 0.25 * options.spacing_m);
}

TEST(MeshOffsetSurface, KeepsOnlyTheLargestPiece) {
    TriangleMesh mesh = MeshPrimitives::makeIcosphere(kRadius, 3);
    TriangleMesh box = MeshPrimitives::makeBox(Eigen::Vector3d::Constant(0.002));
    const int nv = mesh.getNumVertices();
    box.vertices_m.colwise() += Eigen::Vector3d(0.03, 0, 0);
    mesh.vertices_m.conservativeResize(3, nv + box.getNumVertices());
    mesh.vertices_m.rightCols(box.getNumVertices()) = box.vertices_m;
    const int nt = mesh.getNumTriangles();
    mesh.triangles.conservativeResize(3, nt + box.getNumTriangles());
    mesh.triangles.rightCols(box.getNumTriangles()) = box.triangles.array() + nv;
    int dropped = -1;
    const TriangleMesh closed = makeClosedOffsetSurface(mesh, {}, &dropped);
    EXPECT_EQ(dropped, 1);
    EXPECT_TRUE(MeshCheck::calc(closed).isClosedOutwardSurface());
    EXPECT_LT(closed.vertices_m.row(0).maxCoeff(), kRadius + 2e-3);
}

TEST(MeshOffsetSurface, BadInputGivesErrors) {
    EXPECT_THROW(makeClosedOffsetSurface(TriangleMesh()), Error);
    MeshOffsetOptions bad;
    bad.offset_m = 0;
    EXPECT_THROW(makeClosedOffsetSurface(MeshPrimitives::makeIcosphere(kRadius, 1), bad), Error);
}

}  // namespace
}  // namespace shellmuscle
