// ConvexProximity: intersection, penetration depth and separation distance of posed hulls
// against configurations with known answers (face-face, edge-edge, vertex-face, spheres).

#include <shellmuscle/bodies/distance/ConvexProximity.h>
#include <shellmuscle/bodies/mesh/ConvexHull.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-6;  // m; ConvexProximityOptions::tolerance_m is 1e-7

Eigen::Isometry3d at(const Eigen::Vector3d& p,
                     const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R;
    X.translation() = p;
    return X;
}

class ProximityTest : public ::testing::Test {
protected:
    // Two cubes of side 20 mm, like two small bony processes.
    ConvexHull cube{MeshPrimitives::makeBox(Eigen::Vector3d::Constant(0.01), 1)};
    ConvexProximity proximity;
};

TEST_F(ProximityTest, FaceToFaceSeparation) {
    for (double gap : {0.0005, 0.003, 0.02}) {
        const Eigen::Isometry3d X_GA = at(Eigen::Vector3d(0.1, 0.2, 0.3));
        const Eigen::Isometry3d X_GB = at(Eigen::Vector3d(0.1 + 0.02 + gap, 0.2 + 0.004, 0.3));
        EXPECT_FALSE(proximity.calcIntersects(cube, X_GA, cube, X_GB));
        EXPECT_FALSE(proximity.calcPenetration(cube, X_GA, cube, X_GB).intersecting);
        EXPECT_FALSE(proximity.calcPenetrationMpr(cube, X_GA, cube, X_GB).intersecting);
        Eigen::Vector3d direction;
        const double d = proximity.calcSignedDistance(cube, X_GA, cube, X_GB, &direction);
        EXPECT_NEAR(d, gap, kTolerance) << "gap " << gap;
        EXPECT_GT(direction.x(), 0.999);
    }
}

TEST_F(ProximityTest, ParallelEdgesSeparation) {
    // A's edge at (0.01, 0.01, z) and B's edge at its own (-0.01, -0.01, z), B shifted along the
    // diagonal: the closest features are the two parallel edges, the gap along the diagonal.
    const double gap = 0.002;
    const Eigen::Vector3d diagonal = Eigen::Vector3d(1, 1, 0).normalized();
    const Eigen::Isometry3d X_GA = at(Eigen::Vector3d::Zero());
    const Eigen::Isometry3d X_GB = at(Eigen::Vector3d(0.02, 0.02, 0.005) + gap * diagonal);
    EXPECT_FALSE(proximity.calcIntersects(cube, X_GA, cube, X_GB));
    Eigen::Vector3d direction;
    EXPECT_NEAR(proximity.calcSignedDistance(cube, X_GA, cube, X_GB, &direction), gap, kTolerance);
    EXPECT_GT(direction.dot(diagonal), 0.999);
}

TEST_F(ProximityTest, CrossedEdgesSeparation) {
    // Crossed edges: A rotated 45 deg about y has a top edge along y at height 0.01 sqrt(2); B
    // rotated 45 deg about x has a bottom edge along x. Their distance is the height gap.
    const double gap = 0.001;
    const Eigen::Matrix3d Rb =
        Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d Ra =
        Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const double h = 0.01 * std::sqrt(2.0);
    const Eigen::Isometry3d X_GA = at(Eigen::Vector3d::Zero(), Ra);
    const Eigen::Isometry3d X_GB = at(Eigen::Vector3d(0.003, -0.002, 2 * h + gap), Rb);
    EXPECT_NEAR(proximity.calcSignedDistance(cube, X_GA, cube, X_GB), gap, kTolerance);
}

TEST_F(ProximityTest, FaceToFacePenetration) {
    for (double depth : {0.0005, 0.004}) {
        const Eigen::Isometry3d X_GA = at(Eigen::Vector3d::Zero());
        const Eigen::Isometry3d X_GB = at(Eigen::Vector3d(0.003, 0.02 - depth, -0.001));
        EXPECT_TRUE(proximity.calcIntersects(cube, X_GA, cube, X_GB));
        const ConvexPenetration epa = proximity.calcPenetration(cube, X_GA, cube, X_GB);
        ASSERT_TRUE(epa.intersecting);
        EXPECT_NEAR(epa.depth_m, depth, kTolerance);
        EXPECT_GT(epa.direction_G.y(), 0.999);  // B must move up (+y) to separate
        // The contact point lies in the overlap slab, mid-depth.
        EXPECT_NEAR(epa.p_GContact.y(), 0.01 - depth / 2, kTolerance);
        EXPECT_NEAR(proximity.calcSignedDistance(cube, X_GA, cube, X_GB), -depth, kTolerance);
        // MPR: depth along the line through the centres, here an upper bound close to it.
        const ConvexPenetration mpr = proximity.calcPenetrationMpr(cube, X_GA, cube, X_GB);
        ASSERT_TRUE(mpr.intersecting);
        EXPECT_GE(mpr.depth_m, depth - kTolerance);
        EXPECT_LT(mpr.depth_m, 1.5 * depth);
    }
}

TEST_F(ProximityTest, SpheresLikeHumeralHeadAndAcromion) {
    // Hulls of inscribed sphere meshes: their separation lies between the spheres' gap and the
    // gap of the in-spheres (faceting).
    const double rHead = 0.024, rAcromion = 0.01;
    const TriangleMesh head = MeshPrimitives::makeIcosphere(rHead, 3);
    const TriangleMesh acromion = MeshPrimitives::makeIcosphere(rAcromion, 3);
    const ConvexHull headHull(head), acromionHull(acromion);
    // Radius minus in-radius (smallest face-plane distance from the centre) of each hull.
    const double facetingHead = rHead + headHull.calcFacePlaneDistance(Eigen::Vector3d::Zero());
    const double facetingAcromion =
        rAcromion + acromionHull.calcFacePlaneDistance(Eigen::Vector3d::Zero());
    for (double gap : {-0.003, 0.002, 0.007}) {
        const Eigen::Vector3d direction = Eigen::Vector3d(0.3, 1, 0.2).normalized();
        const Eigen::Isometry3d X_GH = at(Eigen::Vector3d(0.01, 0.02, 0.03));
        const Eigen::Isometry3d X_GA =
            at(X_GH.translation() + (rHead + rAcromion + gap) * direction,
               Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()).toRotationMatrix());
        const double d = proximity.calcSignedDistance(headHull, X_GH, acromionHull, X_GA);
        EXPECT_GE(d, gap - kTolerance) << "gap " << gap;
        EXPECT_LE(d, gap + facetingHead + facetingAcromion + kTolerance) << "gap " << gap;
        EXPECT_EQ(proximity.calcIntersects(headHull, X_GH, acromionHull, X_GA), gap < 0);
    }
}

}  // namespace
}  // namespace shellmuscle
