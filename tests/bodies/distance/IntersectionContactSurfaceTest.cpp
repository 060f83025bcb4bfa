// The intersection of two solids: max of the signed distances, the larger one's normal and
// closest point; exact inside; a null operand is an error.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/EllipsoidContactSurface.h>
#include <shellmuscle/bodies/distance/IntersectionContactSurface.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace shellmuscle {
namespace {

std::shared_ptr<const ContactSurface> makeSphere(const Eigen::Vector3d& centre, double radius) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = centre;
    return std::make_shared<EllipsoidContactSurface>(Eigen::Vector3d::Constant(radius), X);
}

// Two unit spheres 1 apart along x: the lens between them.
TEST(IntersectionContactSurface, IsTheLensOfTwoSpheres) {
    const auto a = makeSphere(Eigen::Vector3d(0, 0, 0), 1.0);
    const auto b = makeSphere(Eigen::Vector3d(1, 0, 0), 1.0);
    const IntersectionContactSurface lens(a, b);
    // the centre of the lens: 0.5 from either sphere's surface along x
    const ContactQuery mid = lens.findSignedDistance(Eigen::Vector3d(0.5, 0, 0));
    EXPECT_NEAR(mid.distance_m, -0.5, 1e-12);
    // a point inside a, outside b: outside the lens, b's distance, normal and closest point
    const Eigen::Vector3d p(-0.5, 0, 0);
    const ContactQuery q = lens.findSignedDistance(p);
    EXPECT_NEAR(q.distance_m, 0.5, 1e-12);
    EXPECT_NEAR((q.n_B - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-12);
    EXPECT_NEAR((q.p_BClosest - Eigen::Vector3d(0, 0, 0)).norm(), 0, 1e-12);
    // inside both, nearer a's surface: a's values (the exact distance to the lens)
    const ContactQuery r = lens.findSignedDistance(Eigen::Vector3d(0.8, 0, 0));
    EXPECT_NEAR(r.distance_m, -0.2, 1e-12);
    EXPECT_NEAR((r.n_B - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-12);
    // never smaller than either operand's distance (no penetration hidden)
    for (const Eigen::Vector3d& x :
         {Eigen::Vector3d(0.5, 0.9, 0), Eigen::Vector3d(2, 1, -1), Eigen::Vector3d(0.3, 0.2, 0.1)})
        EXPECT_GE(
            lens.findSignedDistance(x).distance_m,
            std::max(a->findSignedDistance(x).distance_m, b->findSignedDistance(x).distance_m) -
                1e-15);
    // the Hessian is the larger operand's (sphere: (I - n n^T) / (r + d))
    const Eigen::Matrix3d H = lens.calcDistanceHessian(p, q);
    const Eigen::Matrix3d expected =
        (Eigen::Matrix3d::Identity() - q.n_B * q.n_B.transpose()) / (1.0 + q.distance_m);
    EXPECT_LT((H - expected).norm(), 1e-5);
}

TEST(IntersectionContactSurface, NeedsBothSurfaces) {
    const auto a = makeSphere(Eigen::Vector3d::Zero(), 1.0);
    EXPECT_THROW(IntersectionContactSurface(a, nullptr), Error);
    EXPECT_THROW(IntersectionContactSurface(nullptr, a), Error);
}

}  // namespace
}  // namespace shellmuscle
