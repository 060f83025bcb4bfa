// BoneGeometry: the bundle of a bone's mesh and derived structures, built lazily and once, with
// errors that name the bone.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>
#include <shellmuscle/bodies/model/BoneGeometry.h>

#include <gtest/gtest.h>

#include <thread>

namespace shellmuscle {
namespace {

BoneDescription makeHeadBone() {
    BoneDescription bone;
    bone.name = bone::kHumerus;
    bone.mesh = MeshPrimitives::makeIcosphere(0.024, 3);
    bone.mesh.vertices_m.colwise() += Eigen::Vector3d(0, -0.02, 0);
    return bone;
}

TEST(BoneGeometry, BundlesCheckMassDistanceAndHull) {
    BoneDescription bone = makeHeadBone();
    SignedDistanceGridOptions grid;
    grid.spacing_m = 2e-3;
    grid.bandWidth_m = 4e-3;
    const BoneGeometry geometry(bone, grid);
    EXPECT_EQ(geometry.getName(), "humerus");
    EXPECT_TRUE(geometry.hasClosedSurface());
    EXPECT_EQ(geometry.getMeshCheck().numTriangles, bone.mesh.getNumTriangles());

    const MassProperties props = geometry.calcMassPropertiesFromMass(2.0);
    BoneGeometry::applyMassProperties(props, bone);
    EXPECT_EQ(bone.mass_kg, 2.0);
    EXPECT_LE((bone.p_BCom_m - Eigen::Vector3d(0, -0.02, 0)).norm(), 1e-12);
    EXPECT_NEAR(bone.I_BCom_kgm2(0, 0), 0.4 * 2.0 * 0.024 * 0.024, 0.03 * bone.I_BCom_kgm2(0, 0));

    // Same objects on repeated calls; queries agree with each other.
    const MeshSignedDistance& exact = geometry.getSignedDistance();
    EXPECT_EQ(&exact, &geometry.getSignedDistance());
    EXPECT_EQ(&exact, geometry.getSignedDistancePointer().get());
    const SignedDistanceGrid& gridQuery = geometry.getSignedDistanceGrid();
    EXPECT_EQ(&gridQuery, &geometry.getSignedDistanceGrid());
    EXPECT_EQ(&gridQuery.getExactQuery(), &exact);
    EXPECT_EQ(gridQuery.getSpacing_m(), 2e-3);
    const Eigen::Vector3d p(0.0, -0.02 + 0.025, 0.0);  // 1 mm above the head
    EXPECT_NEAR(exact.findSignedDistance(p).distance_m, 0.001, 2e-4);
    EXPECT_NEAR(gridQuery.findSignedDistance(p).distance_m, exact.findSignedDistance(p).distance_m,
                0.02 * 2e-3);
    EXPECT_EQ(geometry.getConvexHull().getNumVertices(), bone.mesh.getNumVertices());
}

TEST(BoneGeometry, ConcurrentFirstUseBuildsOnce) {
    const BoneGeometry geometry(makeHeadBone());
    const MeshSignedDistance* seen[2] = {nullptr, nullptr};
    std::thread a([&] { seen[0] = &geometry.getSignedDistance(); });
    std::thread b([&] { seen[1] = &geometry.getSignedDistance(); });
    a.join();
    b.join();
    EXPECT_EQ(seen[0], seen[1]);
}

TEST(BoneGeometry, ErrorsNameTheBone) {
    BoneDescription bone = makeHeadBone();
    bone.name = "scapula";
    bone.mesh.triangles.conservativeResize(3, bone.mesh.getNumTriangles() - 1);
    const BoneGeometry geometry(bone);
    EXPECT_FALSE(geometry.hasClosedSurface());
    for (int what = 0; what < 4; ++what) {
        try {
            if (what == 0)
                geometry.getSignedDistance();
            else if (what == 1)
                geometry.calcMassPropertiesFromDensity(1100);
            else if (what == 2)
                geometry.getSignedDistanceGrid();
            else
                geometry.requireClosedSurface("compute contact");
            ADD_FAILURE() << "no error for case " << what;
        } catch (const Error& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find("Bone 'scapula'"), std::string::npos) << message;
            EXPECT_NE(message.find("open boundary edges"), std::string::npos) << message;
        }
    }
    // The hull does not need a closed mesh.
    EXPECT_NO_THROW(geometry.getConvexHull());
    // An empty mesh (a bone without geometry) is reported, not crashed on.
    BoneDescription empty;
    empty.name = "forearm";
    const BoneGeometry none(empty);
    EXPECT_FALSE(none.hasClosedSurface());
    EXPECT_THROW(none.getSignedDistance(), Error);
    EXPECT_THROW(none.getConvexHull(), Error);
}

}  // namespace
}  // namespace shellmuscle
