// The least-squares ellipsoid: exact on points of an ellipsoid, robust to noise, clear errors;
// the thorax stand-in built from it.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/EllipsoidFit.h>
#include <shellmuscle/bodies/model/PrimitiveShoulderDescription.h>
#include <shellmuscle/bodies/model/ThoraxEllipsoidStandIn.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace shellmuscle;

namespace {

constexpr double kExact = 1e-9;

// Points on an axis-aligned ellipsoid, spread by a Fibonacci lattice over its parameter sphere.
Eigen::Matrix3Xd sampleEllipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& radii,
                                 int n) {
    Eigen::Matrix3Xd p(3, n);
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double y = 1 - 2 * (i + 0.5) / n, r = std::sqrt(1 - y * y);
        const Eigen::Vector3d u(r * std::cos(golden * i), y, r * std::sin(golden * i));
        p.col(i) = centre + radii.cwiseProduct(u);
    }
    return p;
}

}  // namespace

TEST(EllipsoidFit, RecoversAnExactEllipsoid) {
    const Eigen::Vector3d c(-0.07, -0.14, 0.01), r(0.09, 0.22, 0.15);
    const EllipsoidFit fit = EllipsoidFit::calcAxisAligned(sampleEllipsoid(c, r, 200), "exact");
    EXPECT_LT((fit.centre_m - c).norm(), kExact);
    EXPECT_LT((fit.radii_m - r).norm(), kExact);
    EXPECT_LT(fit.rmsDistance_m, kExact);
    EXPECT_LT(fit.maxDistance_m, kExact);
    EXPECT_EQ(fit.numPoints, 200);
}

TEST(EllipsoidFit, NoisyPointsGiveAnRmsOfTheNoise) {
    const Eigen::Vector3d c(0.02, -0.1, 0), r(0.10, 0.20, 0.13);
    Eigen::Matrix3Xd p = sampleEllipsoid(c, r, 2000);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0, 0.002);
    for (int i = 0; i < p.cols(); ++i)
        p.col(i) += noise(rng) * (p.col(i) - c).cwiseQuotient(r.cwiseProduct(r)).normalized();
    const EllipsoidFit fit = EllipsoidFit::calcAxisAligned(p, "noisy");
    EXPECT_LT((fit.centre_m - c).norm(), 1e-3);
    EXPECT_LT((fit.radii_m - r).cwiseAbs().maxCoeff(), 1e-3);
    EXPECT_NEAR(fit.rmsDistance_m, 0.002, 0.0003);
}

TEST(EllipsoidFit, EllipsoidalRadiusAndScaling) {
    EllipsoidFit fit;
    fit.centre_m = Eigen::Vector3d(1, 2, 3);
    fit.radii_m = Eigen::Vector3d(0.1, 0.2, 0.4);
    EXPECT_NEAR(fit.calcEllipsoidalRadius(Eigen::Vector3d(1, 2.4, 3)), 2.0, 1e-12);
    EXPECT_NEAR(fit.calcEllipsoidalRadius(Eigen::Vector3d(1.05, 2, 3)), 0.5, 1e-12);
    const EllipsoidFit scaled = fit.calcScaled(2.0);
    EXPECT_NEAR(scaled.calcEllipsoidalRadius(Eigen::Vector3d(1, 2.4, 3)), 1.0, 1e-12);
    EXPECT_EQ(scaled.centre_m, fit.centre_m);
    EXPECT_THROW(fit.calcScaled(0.0), Error);
    EXPECT_THROW(fit.calcScaled(NAN), Error);
}

TEST(EllipsoidFit, ReportsBadClouds) {
    try {
        EllipsoidFit::calcAxisAligned(Eigen::Matrix3Xd::Random(3, 5), "five points");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("five points"), std::string::npos) << e.what();
    }
    Eigen::Matrix3Xd p = sampleEllipsoid(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 50);
    p(1, 3) = NAN;
    EXPECT_THROW(EllipsoidFit::calcAxisAligned(p, "nan"), Error);
    // a hyperboloid of one sheet x^2 + y^2 - z^2 = 1 is no ellipsoid
    Eigen::Matrix3Xd h(3, 60);
    for (int i = 0; i < 60; ++i) {
        const double t = 0.3 * i, z = -1 + 2.0 * (i % 7) / 6;
        const double rho = std::sqrt(1 + z * z);
        h.col(i) = Eigen::Vector3d(rho * std::cos(t), rho * std::sin(t), z);
    }
    try {
        EllipsoidFit::calcAxisAligned(h, "hyperboloid");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not an ellipsoid"), std::string::npos) << e.what();
    }
}

TEST(ThoraxEllipsoidStandIn, FitsThePrimitiveThoraxAndTouchesTheScapula) {
    // the primitive thorax mesh is an icosphere mapped onto the ellipsoid centre
    // (-0.08, -0.15, 0), radii (0.10, 0.20, 0.13); its contact points lie 0.2 mm outside
    const ShoulderModelDescription d = makePrimitiveShoulderDescription();
    const ThoraxEllipsoidStandIn s = ThoraxEllipsoidStandIn::calcFromDescription(d);
    EXPECT_LT((s.fit.centre_m - Eigen::Vector3d(-0.08, -0.15, 0)).norm(), 1e-9);
    EXPECT_LT((s.fit.radii_m - Eigen::Vector3d(0.10, 0.20, 0.13)).norm(), 1e-9);
    EXPECT_GT(s.scale, 1.0);
    EXPECT_LT(s.scale, 1.003);
    double closest = 1e9;
    for (const Eigen::Vector3d& p_Sc : d.scapulothoracic.p_ScPoints_m) {
        const double distance =
            s.surface->findSignedDistance(d.getBone(bone::kScapula).X_TB * p_Sc).distance_m;
        EXPECT_GT(distance, -1e-12);
        closest = std::min(closest, distance);
    }
    EXPECT_NEAR(closest, 0.0, 1e-12);
}

TEST(ThoraxEllipsoidStandIn, ReportsWhatIsMissing) {
    ShoulderModelDescription d = makePrimitiveShoulderDescription();
    d.scapulothoracic.p_ScPoints_m.clear();
    EXPECT_THROW(ThoraxEllipsoidStandIn::calcFromDescription(d), Error);
    d = makePrimitiveShoulderDescription();
    d.updBone(bone::kThorax).mesh = TriangleMesh();
    try {
        ThoraxEllipsoidStandIn::calcFromDescription(d);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no mesh"), std::string::npos) << e.what();
    }
}

// A bone vertex inside the top of the primitive thorax's ellipsoid: the muscle surface lowers
// its top until the vertex is outside, and keeps the scapulothoracic contact points outside.
TEST(ThoraxEllipsoidStandIn, MuscleSurfaceLeavesTheOtherBonesOutside) {
    ShoulderModelDescription d = makePrimitiveShoulderDescription();
    const ThoraxEllipsoidStandIn plain = ThoraxEllipsoidStandIn::calcFromDescription(d);
    ASSERT_NE(plain.muscleSurface, nullptr);
    // a point 10 mm below the top of the scaled ellipsoid, in the clavicle's frame
    const EllipsoidFit scaled = plain.fit.calcScaled(plain.scale);
    const Eigen::Vector3d p_T = scaled.centre_m + Eigen::Vector3d(0, scaled.radii_m.y() - 0.01, 0);
    BoneDescription& clavicle = d.updBone(bone::kClavicle);
    const Eigen::Vector3d p_C = clavicle.X_TB.inverse() * p_T;
    Eigen::Matrix3Xd v(3, clavicle.mesh.vertices_m.cols() + 1);
    v << clavicle.mesh.vertices_m, p_C;
    clavicle.mesh.vertices_m = v;
    const ThoraxEllipsoidStandIn s = ThoraxEllipsoidStandIn::calcFromDescription(d);
    EXPECT_LT(plain.surface->findSignedDistance(p_T).distance_m, -0.009);
    EXPECT_EQ(s.muscleBoneVerticesInside, 0);
    // the top 10 mm lower plus the 2 mm clearance: a shift of 12 mm (1 mm steps)
    EXPECT_EQ(plain.muscleShift_m, 0.0);
    EXPECT_NEAR(s.muscleShift_m, 0.012, 1e-12);
    EXPECT_GE(s.muscleSurface->findSignedDistance(p_T).distance_m, 0.002 - 1e-12);
    for (const BoneDescription& b : d.bones) {
        if (b.name == bone::kThorax)
            continue;
        for (int k = 0; k < b.mesh.vertices_m.cols(); ++k)
            EXPECT_GE(s.muscleSurface
                          ->findSignedDistance(b.X_TB * Eigen::Vector3d(b.mesh.vertices_m.col(k)))
                          .distance_m,
                      0.002 - 1e-12)
                << b.name << " vertex " << k;
    }
    for (const Eigen::Vector3d& p_Sc : d.scapulothoracic.p_ScPoints_m)
        EXPECT_GT(
            s.muscleSurface->findSignedDistance(d.getBone(bone::kScapula).X_TB * p_Sc).distance_m,
            -1e-12);
    // below the crease (shift / 2 under the centre) the muscle surface is the ellipsoid itself
    const Eigen::Vector3d low = scaled.centre_m - Eigen::Vector3d(0, s.muscleShift_m, 0) +
                                Eigen::Vector3d(scaled.radii_m.x() + 0.005, 0, 0);
    EXPECT_NEAR(s.muscleSurface->findSignedDistance(low).distance_m,
                s.surface->findSignedDistance(low).distance_m, 1e-12);
}
