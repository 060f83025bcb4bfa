// ConvexHull: quickhull of known solids (cube corners plus interior points, points on a sphere,
// random clouds), validity of the result as a closed outward mesh containing every input point,
// hill-climbing support equal to brute force, and clear errors for degenerate input.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/ConvexHull.h>
#include <shellmuscle/bodies/mesh/MassProperties.h>
#include <shellmuscle/bodies/mesh/MeshCheck.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace shellmuscle {
namespace {

void expectValidHull(const ConvexHull& hull, const Eigen::Matrix3Xd& points) {
    const MeshCheck check = MeshCheck::calc(hull.getMesh());
    ASSERT_TRUE(check.isClosedOutwardSurface())
        << ::testing::PrintToString(check.describeProblems());
    const double size = (points.rowwise().maxCoeff() - points.rowwise().minCoeff()).norm();
    // Every input point is inside (or on) the hull.
    for (Eigen::Index k = 0; k < points.cols(); ++k)
        ASSERT_LE(hull.calcFacePlaneDistance(points.col(k)), 1e-9 * size) << "point " << k;
    // Hull vertices are input points, and the hull is convex: every vertex is behind every face.
    for (int k = 0; k < hull.getNumVertices(); ++k) {
        EXPECT_EQ(hull.getMesh().vertices_m.col(k), points.col(hull.getInputIndices()[k]));
        EXPECT_LE(hull.calcFacePlaneDistance(hull.getMesh().vertices_m.col(k)), 1e-9 * size);
    }
    EXPECT_LT(hull.calcFacePlaneDistance(hull.getInteriorPoint_B()), 0);
}

TEST(ConvexHull, CubeCornersWithInteriorPoints) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-0.99, 0.99);
    Eigen::Matrix3Xd points(3, 208);
    int n = 0;
    for (int i = 0; i < 8; ++i)
        points.col(n++) = Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    while (n < points.cols())
        points.col(n++) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const ConvexHull hull(points, "cube cloud");
    expectValidHull(hull, points);
    EXPECT_EQ(hull.getNumVertices(), 8);
    EXPECT_EQ(hull.getMesh().getNumTriangles(), 12);
    std::set<int> inputs(hull.getInputIndices().begin(), hull.getInputIndices().end());
    EXPECT_EQ(*inputs.rbegin(), 7);  // only the corners
    EXPECT_NEAR(MassProperties::calcFromDensity(hull.getMesh(), 1).getVolume_m3(), 8.0, 1e-12);
}

TEST(ConvexHull, CoplanarFacePointsAndDuplicatesAreNotVertices) {
    // A box mesh's vertices include face-interior lattice points: the hull keeps the corners.
    const TriangleMesh box = MeshPrimitives::makeBox(Eigen::Vector3d(0.01, 0.02, 0.03), 4);
    Eigen::Matrix3Xd points(3, 2 * box.getNumVertices());
    points << box.vertices_m, box.vertices_m;  // every point twice
    const ConvexHull hull(points);
    expectValidHull(hull, points);
    EXPECT_EQ(hull.getNumVertices(), 8);
    EXPECT_NEAR(MassProperties::calcFromDensity(hull.getMesh(), 1).getVolume_m3(), 4.8e-5, 1e-16);
}

TEST(ConvexHull, PointsOnSphereAreAllVertices) {
    const TriangleMesh sphere = MeshPrimitives::makeIcosphere(0.024, 3);
    const ConvexHull hull(sphere);
    expectValidHull(hull, sphere.vertices_m);
    EXPECT_EQ(hull.getNumVertices(), sphere.getNumVertices());
    // Same convex polytope as the icosphere: same volume.
    EXPECT_NEAR(MassProperties::calcFromDensity(hull.getMesh(), 1).getVolume_m3(),
                MassProperties::calcFromDensity(sphere, 1).getVolume_m3(), 1e-15);
}

TEST(ConvexHull, RandomCloudsAndSupport) {
    std::mt19937 rng(2);
    std::normal_distribution<double> g(0, 1);
    for (int trial = 0; trial < 20; ++trial) {
        const int n = 50 + 100 * trial;
        Eigen::Matrix3Xd points(3, n);
        for (int k = 0; k < n; ++k)
            points.col(k) = Eigen::Vector3d(g(rng), 0.5 * g(rng), 0.2 * g(rng));
        const ConvexHull hull(points);
        expectValidHull(hull, points);
        for (int d = 0; d < 50; ++d) {
            const Eigen::Vector3d dir(g(rng), g(rng), g(rng));
            const double best = (dir.transpose() * points).maxCoeff();
            for (int start : {0, hull.getNumVertices() / 2, hull.getNumVertices() - 1}) {
                const int k = hull.findSupportVertex(dir, start);
                EXPECT_NEAR(dir.dot(hull.getMesh().vertices_m.col(k)), best, 1e-12 * dir.norm());
            }
        }
    }
}

TEST(ConvexHull, DegenerateInputIsAnError) {
    Eigen::Matrix3Xd three(3, 3);
    three.setRandom();
    EXPECT_THROW(ConvexHull hull(three), Error);
    Eigen::Matrix3Xd collinear(3, 10);
    for (int k = 0; k < 10; ++k)
        collinear.col(k) = k * Eigen::Vector3d(1, 2, 3);
    try {
        ConvexHull hull(collinear, "a line of landmarks");
        ADD_FAILURE();
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("a line of landmarks"), std::string::npos) << message;
        EXPECT_NE(message.find("collinear"), std::string::npos) << message;
    }
    Eigen::Matrix3Xd coplanar(3, 30);
    coplanar.setRandom();
    coplanar.row(2).setConstant(0.5);
    try {
        ConvexHull hull(coplanar);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("coplanar"), std::string::npos) << e.what();
    }
    Eigen::Matrix3Xd nan = Eigen::Matrix3Xd::Random(3, 10);
    nan(1, 3) = std::nan("");
    EXPECT_THROW(ConvexHull hull(nan), Error);
}

}  // namespace
}  // namespace shellmuscle
