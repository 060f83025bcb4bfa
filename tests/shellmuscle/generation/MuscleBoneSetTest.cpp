#include <shellmuscle/Error.h>
#include <shellmuscle/contact/SphereContactSurface.h>
#include <shellmuscle/generation/MuscleBoneSet.h>

#include <gtest/gtest.h>

#include <memory>

using namespace shellmuscle;

namespace {

constexpr double kTolerance = 1e-12;

// Two spheres of radius 1 cm, one at the origin of G and one 5 cm along x, and a bone that
// carries attachments only (no surface).
MuscleBoneSet makeBones() {
    Eigen::Isometry3d X_GB = Eigen::Isometry3d::Identity();
    X_GB.translation() = Eigen::Vector3d(0.05, 0, 0);
    return MuscleBoneSet({{"a", std::make_shared<SphereContactSurface>(0.01)},
                          {"b", std::make_shared<SphereContactSurface>(0.01), X_GB},
                          {"c", nullptr}});
}

}  // namespace

TEST(MuscleBoneSet, LooksUpBonesByName) {
    const MuscleBoneSet bones = makeBones();
    EXPECT_EQ(bones.getBones().size(), 3u);
    EXPECT_EQ(bones.getBone("b").name, "b");
    EXPECT_EQ(bones.findBone("nowhere"), nullptr);
    EXPECT_THROW(bones.getBone("nowhere"), Error);
    EXPECT_THROW(MuscleBoneSet({{"a", nullptr}, {"a", nullptr}}), Error);
}

TEST(MuscleBoneSet, ContactBonesAreThoseWithASurface) {
    const MuscleBoneSet bones = makeBones();
    EXPECT_EQ(bones.findContactBones({}), (std::vector<std::string>{"a", "b"}));
    // in the order of the set, not of the request; a bone without surface is left out
    EXPECT_EQ(bones.findContactBones({"c", "b", "a"}), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(bones.findContactBones({"b"}), (std::vector<std::string>{"b"}));
    EXPECT_THROW(bones.findContactBones({"nowhere"}), Error);
}

TEST(MuscleBoneSet, SignedDistanceIsToTheNearestBone) {
    const MuscleBoneSet bones = makeBones();
    Eigen::Vector3d n_G;
    // 2 cm from a's centre, 3 cm from b's
    const Eigen::Vector3d p_G(0.02, 0, 0);
    EXPECT_NEAR(bones.findSignedDistance(p_G, {}, &n_G), 0.01, kTolerance);
    EXPECT_NEAR((n_G - Eigen::Vector3d::UnitX()).norm(), 0.0, kTolerance);
    EXPECT_NEAR(bones.findSignedDistance(p_G, {"b"}, &n_G), 0.02, kTolerance);
    EXPECT_NEAR((n_G + Eigen::Vector3d::UnitX()).norm(), 0.0, kTolerance);
    // inside b: negative
    EXPECT_NEAR(bones.findSignedDistance(Eigen::Vector3d(0.055, 0, 0), {}), -0.005, kTolerance);
    // no bone with a surface named: no distance
    EXPECT_EQ(bones.findSignedDistance(p_G, {"c"}), 1e300);
}
