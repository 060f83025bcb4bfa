// MassProperties: exact for meshed boxes in any pose, converging to the analytic sphere, scaled
// by density or mass, and refusing meshes that do not bound a solid.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MassProperties.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

constexpr double kExactTolerance = 1e-12;  // relative, round-off only

Eigen::Matrix3d boxInertia(double mass, const Eigen::Vector3d& size) {
    const Eigen::Vector3d s2 = size.cwiseProduct(size);
    return (mass / 12.0) * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())
                               .asDiagonal()
                               .toDenseMatrix();
}

TEST(MassProperties, CubeIsExact) {
    const double side = 0.04, density = 1800;
    const TriangleMesh cube = MeshPrimitives::makeBox(Eigen::Vector3d::Constant(side / 2), 3);
    const MassProperties props = MassProperties::calcFromDensity(cube, density);
    const double mass = density * side * side * side;
    EXPECT_NEAR(props.getVolume_m3(), side * side * side, kExactTolerance * side * side * side);
    EXPECT_NEAR(props.getMass_kg(), mass, kExactTolerance * mass);
    EXPECT_LE(props.getCentroid_B_m().norm(), kExactTolerance * side);
    const Eigen::Matrix3d expected = boxInertia(mass, Eigen::Vector3d::Constant(side));
    EXPECT_LE((props.getInertiaAboutCentroid_B_kgm2() - expected).norm(),
              kExactTolerance * expected.norm());
}

TEST(MassProperties, RotatedTranslatedBoxIsExact) {
    const Eigen::Vector3d size(0.03, 0.05, 0.08);
    TriangleMesh box = MeshPrimitives::makeBox(size / 2, 2);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d p(0.2, -0.1, 0.35);  // far from the origin compared with the size
    box.vertices_m = (R * box.vertices_m).colwise() + p;
    const double mass = 0.25;
    const MassProperties props = MassProperties::calcFromMass(box, mass);
    const double volume = size.prod();
    EXPECT_NEAR(props.getVolume_m3(), volume, kExactTolerance * volume);
    EXPECT_NEAR(props.getDensity_kgpm3(), mass / volume, kExactTolerance * mass / volume);
    EXPECT_LE((props.getCentroid_B_m() - p).norm(), kExactTolerance * size.norm());
    const Eigen::Matrix3d expected = R * boxInertia(mass, size) * R.transpose();
    EXPECT_LE((props.getInertiaAboutCentroid_B_kgm2() - expected).norm(), 1e-10 * expected.norm());
    // Parallel axis theorem about the origin.
    const Eigen::Matrix3d aboutOrigin =
        expected + mass * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
    EXPECT_LE((props.calcInertiaAboutOrigin_B_kgm2() - aboutOrigin).norm(),
              1e-10 * aboutOrigin.norm());
    // Principal axes are the box axes, moments ascending.
    Eigen::Vector3d moments;
    Eigen::Matrix3d R_BP;
    props.calcPrincipalInertia(moments, R_BP);
    const Eigen::Matrix3d local = boxInertia(mass, size);
    EXPECT_NEAR(moments[0], local(2, 2), 1e-10 * local.norm());
    EXPECT_NEAR(moments[2], local(0, 0), 1e-10 * local.norm());
    EXPECT_NEAR(std::abs(R_BP.col(2).dot(R.col(0))), 1.0, 1e-9);
    EXPECT_NEAR(R_BP.determinant(), 1.0, 1e-12);
}

TEST(MassProperties, TetrahedronIsExact) {
    // Unit right tetrahedron: V = 1/6, centroid (1/4, 1/4, 1/4), and with unit density the
    // inertia about the centroid has diagonal 1/80 and products of inertia +1/480 (tensor
    // entries -(-1/480)); from the integrals x^2 dV = 1/60, xy dV = 1/120.
    TriangleMesh tetra;
    tetra.vertices_m.resize(3, 4);
    tetra.vertices_m << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
    tetra.triangles.resize(3, 4);
    tetra.triangles << 0, 0, 0, 1, 2, 1, 3, 2, 1, 3, 2, 3;
    const MassProperties props = MassProperties::calcFromDensity(tetra, 1.0);
    EXPECT_NEAR(props.getVolume_m3(), 1.0 / 6.0, 1e-15);
    EXPECT_LE((props.getCentroid_B_m() - Eigen::Vector3d::Constant(0.25)).norm(), 1e-15);
    const double xx = 1.0 / 60 - (1.0 / 6) / 16, xy = 1.0 / 120 - (1.0 / 6) / 16;
    Eigen::Matrix3d C = Eigen::Matrix3d::Constant(xy);
    C.diagonal().setConstant(xx);
    const Eigen::Matrix3d expected = C.trace() * Eigen::Matrix3d::Identity() - C;
    EXPECT_LE((props.getInertiaAboutCentroid_B_kgm2() - expected).norm(), 1e-15);
    EXPECT_NEAR(expected(0, 0), 1.0 / 80, 1e-15);
}

TEST(MassProperties, FineSphereApproachesAnalytic) {
    const double radius = 0.024, density = 1100;
    const double volume = 4.0 / 3.0 * M_PI * std::pow(radius, 3);
    double previousError = 1;
    for (int level = 2; level <= 5; ++level) {
        const MassProperties props =
            MassProperties::calcFromDensity(MeshPrimitives::makeIcosphere(radius, level), density);
        const double volumeError = std::abs(props.getVolume_m3() - volume) / volume;
        // The inscribed polyhedron loses volume; the loss shrinks 4x per level (h^2).
        EXPECT_LT(props.getVolume_m3(), volume);
        EXPECT_LT(volumeError, 0.3 * previousError);
        previousError = volumeError;
        const double inertia = 0.4 * density * volume * radius * radius;
        const Eigen::Matrix3d I = props.getInertiaAboutCentroid_B_kgm2();
        EXPECT_LE((I - inertia * Eigen::Matrix3d::Identity()).norm() / inertia,
                  3 * volumeError + 1e-12);
        EXPECT_LE(props.getCentroid_B_m().norm(), 1e-12 * radius);
        if (level == 5) {
            EXPECT_LT(volumeError, 1e-3);
        }
    }
}

TEST(MassProperties, RejectsOpenMeshesAndBadInput) {
    TriangleMesh open = MeshPrimitives::makeIcosphere(1, 1);
    open.source = "open_sphere.ply";
    open.triangles.conservativeResize(3, open.getNumTriangles() - 2);
    try {
        MassProperties::calcFromDensity(open, 1000);
        ADD_FAILURE();
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("open_sphere.ply"), std::string::npos) << message;
        EXPECT_NE(message.find("mass properties"), std::string::npos) << message;
        EXPECT_NE(message.find("open boundary edges"), std::string::npos) << message;
    }
    TriangleMesh inward = MeshPrimitives::makeIcosphere(1, 1);
    inward.triangles.row(0).swap(inward.triangles.row(1));
    EXPECT_THROW(MassProperties::calcFromDensity(inward, 1000), Error);
    const TriangleMesh sphere = MeshPrimitives::makeIcosphere(1, 1);
    EXPECT_THROW(MassProperties::calcFromDensity(sphere, 0), Error);
    EXPECT_THROW(MassProperties::calcFromMass(sphere, -1), Error);
    EXPECT_THROW(MassProperties::calcFromDensity(sphere, std::nan("")), Error);
}

}  // namespace
}  // namespace shellmuscle
