// Verification of the bone-mesh layer (suite "skeleton"): mass properties of meshed solids
// against exact values, signed distance against analytic shapes, and convex-hull proximity
// against known gaps.
//
// "Resolution" in the signed-distance rows: for the grid it is the grid spacing h (rows
// require error <= 2 % of h); the exact BVH query has no resolution of its own, so its rows
// check it against brute force (round-off only) and, separately, report the faceting error of
// the mesh against the analytic sphere, bounded by R - r_in (r_in = smallest face-plane
// distance from the centre), the gap between the circumscribed and inscribed spheres.

#include "VerifyRegistry.h"

#include <shellmuscle/bodies/distance/ConvexProximity.h>
#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/mesh/ConvexHull.h>
#include <shellmuscle/bodies/mesh/MassProperties.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <random>

namespace shellmuscle::verify {
namespace {

constexpr double kMassTolerance = 0.005;  // 0.5 %

// A rigid pose far from the origin, so that centroid and inertia transforms are exercised.
Eigen::Isometry3d testPose() {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() =
        Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(0.12, -0.05, 0.31);
    return X;
}

void applyPose(TriangleMesh& mesh, const Eigen::Isometry3d& X) {
    mesh.vertices_m = (X.linear() * mesh.vertices_m).colwise() + X.translation();
}

// Rows for volume, centroid (error relative to `size`) and inertia (Frobenius error relative to
// the exact tensor's norm).
std::vector<Row> massRows(const std::string& name, const TriangleMesh& mesh, double density,
                          double volume, const Eigen::Vector3d& centroid,
                          const Eigen::Matrix3d& inertia, double size) {
    const MassProperties props = MassProperties::calcFromDensity(mesh, density);
    return {match("mesh.mass." + name + ".volume_m3", volume, props.getVolume_m3(), kMassTolerance),
            match("mesh.mass." + name + ".centroid_error_m", 0.0,
                  (props.getCentroid_B_m() - centroid).norm(), kMassTolerance, size),
            match("mesh.mass." + name + ".inertia_error_kgm2", 0.0,
                  (props.getInertiaAboutCentroid_B_kgm2() - inertia).norm(), kMassTolerance,
                  inertia.norm())};
}

std::vector<Row> checkMassCube(const Options&) {
    const double side = 0.04, density = 1800;
    const Eigen::Isometry3d X = testPose();
    std::vector<Row> rows;
    TriangleMesh cube = MeshPrimitives::makeBox(Eigen::Vector3d::Constant(side / 2), 4);
    applyPose(cube, X);
    const double mass = density * side * side * side;
    const Eigen::Matrix3d I = (mass * side * side / 6.0) * Eigen::Matrix3d::Identity();
    for (auto& r : massRows("cube", cube, density, side * side * side, X.translation(), I, side))
        rows.push_back(r);
    // A box with three different sides: an anisotropic tensor, rotated.
    const Eigen::Vector3d s(0.03, 0.05, 0.08);
    TriangleMesh box = MeshPrimitives::makeBox(s / 2, 3);
    applyPose(box, X);
    const double m = density * s.prod();
    const Eigen::Vector3d s2 = s.cwiseProduct(s);
    const Eigen::Matrix3d local =
        (m / 12.0) *
        Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()).asDiagonal();
    const Eigen::Matrix3d rotated = X.linear() * local * X.linear().transpose();
    for (auto& r : massRows("box", box, density, s.prod(), X.translation(), rotated, s.norm()))
        rows.push_back(r);
    return rows;
}

std::vector<Row> checkMassSphere(const Options& options) {
    // A humeral-head-sized sphere: 81920 triangles (20480 in quick mode).
    const double radius = 0.024, density = 1100;
    TriangleMesh sphere = MeshPrimitives::makeIcosphere(radius, options.quick ? 5 : 6);
    const Eigen::Isometry3d X = testPose();
    applyPose(sphere, X);
    const double volume = 4.0 / 3.0 * M_PI * std::pow(radius, 3);
    const Eigen::Matrix3d I =
        (0.4 * density * volume * radius * radius) * Eigen::Matrix3d::Identity();
    return massRows("sphere", sphere, density, volume, X.translation(), I, 2 * radius);
}

double boxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
    const Eigen::Vector3d q = p.cwiseAbs() - half;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Points near a box: uniform in an enlarged box, and near edges and corners.
std::vector<Eigen::Vector3d> boxPoints(const Eigen::Vector3d& half, double reach, int count,
                                       std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1), offset(-reach, reach);
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < count; ++i) {
        Eigen::Vector3d p;
        if (i % 2 == 0) {
            p = (half + Eigen::Vector3d::Constant(reach))
                    .cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
        } else {
            for (int a = 0; a < 3; ++a)
                p[a] = (u(rng) > 0 ? 1 : -1) * half[a] + offset(rng);
            const int along = i % 8;  // < 3: slide along an edge; otherwise stay at a corner
            if (along < 3)
                p[along] = half[along] * u(rng);
        }
        points.push_back(p);
    }
    return points;
}

std::vector<Row> checkDistanceBox(const Options& options) {
    const Eigen::Vector3d half(0.02, 0.015, 0.01);
    const TriangleMesh mesh = MeshPrimitives::makeBox(half, 3);
    auto exact = std::make_shared<const MeshSignedDistance>(mesh);
    const double h = 1e-3, band = 3e-3;
    SignedDistanceGridOptions gridOptions;
    gridOptions.spacing_m = h;
    gridOptions.bandWidth_m = band;
    const SignedDistanceGrid grid(exact, gridOptions);
    std::mt19937 rng(11);
    const auto points = boxPoints(half, band, options.quick ? 4000 : 40000, rng);
    double bvhError = 0, normalError = 0, gridSmooth = 0, gridEdges = 0;
    int wrongSign = 0;
    for (const auto& p : points) {
        const double d = boxDistance(p, half);
        const ContactQuery q = exact->findSignedDistance(p);
        bvhError = std::max(bvhError, std::abs(q.distance_m - d));
        if (std::abs(d) > 1e-12 && (q.distance_m > 0) != (d > 0))
            ++wrongSign;
        // Outside, the analytic normal is (p - closest) / d.
        if (d > 1e-6) {
            const Eigen::Vector3d onBox = p.cwiseMax(-half).cwiseMin(half);
            normalError = std::max(normalError, (q.n_B - (p - onBox) / d).norm());
        }
        if (std::abs(d) > band)
            continue;
        const double e = std::abs(grid.findSignedDistance(p).distance_m - d);
        // Smooth region: no other face within 2 h + |d| + 2 h (stencil reach and bisectors).
        const Eigen::Vector3d gap = (p.cwiseAbs() - half).cwiseAbs();
        int nearFaces = 0;
        for (int a = 0; a < 3; ++a)
            nearFaces += gap[a] < 4 * h + std::abs(d);
        (nearFaces <= 1 ? gridSmooth : gridEdges) =
            std::max(nearFaces <= 1 ? gridSmooth : gridEdges, e);
    }
    return {bound("mesh.sdf.bvh.box.max_error_vs_analytic_m", 1e-12, bvhError),
            bound("mesh.sdf.bvh.box.wrong_signs", 0.0, wrongSign),
            bound("mesh.sdf.bvh.box.max_normal_error_outside", 1e-9, normalError),
            bound("mesh.sdf.grid.box.smooth_region.max_error_m (<= 2% h)", 0.02 * h, gridSmooth),
            // Near edges the box distance has a kink (inside) or a curvature jump (outside);
            // the interpolation error of a kink of slope jump sqrt(2) is about sqrt(2) h / 4.
            bound("mesh.sdf.grid.box.near_edges.max_error_m (<= sqrt(2)/4 h)",
                  std::sqrt(2.0) / 4 * h, gridEdges)};
}

std::vector<Row> checkDistanceSphere(const Options& options) {
    const double radius = 0.02, h = 1e-3, band = 3e-3;
    const TriangleMesh mesh = MeshPrimitives::makeIcosphere(radius, 5);
    auto exact = std::make_shared<const MeshSignedDistance>(mesh);
    double inRadius = radius;
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        const Eigen::Vector3d a = mesh.vertices_m.col(mesh.triangles(0, t));
        const Eigen::Vector3d b = mesh.vertices_m.col(mesh.triangles(1, t));
        const Eigen::Vector3d c = mesh.vertices_m.col(mesh.triangles(2, t));
        inRadius = std::min(inRadius, std::abs((b - a).cross(c - a).normalized().dot(a)));
    }
    const double faceting = radius - inRadius;
    SignedDistanceGridOptions gridOptions;
    gridOptions.spacing_m = h;
    gridOptions.bandWidth_m = band;
    const SignedDistanceGrid grid(exact, gridOptions);
    std::mt19937 rng(12);
    std::normal_distribution<double> g(0, 1);
    std::uniform_real_distribution<double> depth(-band, band);
    const int count = options.quick ? 2000 : 20000;
    double bruteError = 0, facetingError = 0, gridVsMesh = 0, gridVsAnalytic = 0;
    for (int i = 0; i < count; ++i) {
        const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        const Eigen::Vector3d p = (radius + depth(rng)) * u;
        const double analytic = p.norm() - radius;
        const ContactQuery q = exact->findSignedDistance(p);
        if (i < count / 10)
            bruteError = std::max(
                bruteError,
                std::abs(q.distance_m - exact->calcSignedDistanceBruteForce(p).distance_m));
        facetingError = std::max(facetingError, std::abs(q.distance_m - analytic));
        const double d = grid.findSignedDistance(p).distance_m;
        gridVsMesh = std::max(gridVsMesh, std::abs(d - q.distance_m));
        gridVsAnalytic = std::max(gridVsAnalytic, std::abs(d - analytic));
    }
    return {bound("mesh.sdf.bvh.sphere.max_error_vs_brute_force_m", 1e-15, bruteError),
            bound("mesh.sdf.bvh.sphere.faceting_error_vs_analytic_m (<= R - r_in)", faceting,
                  facetingError),
            bound("mesh.sdf.grid.sphere.max_error_vs_mesh_m (<= 2% h)", 0.02 * h, gridVsMesh),
            bound("mesh.sdf.grid.sphere.max_error_vs_analytic_m (<= 2% h + R - r_in)",
                  0.02 * h + faceting, gridVsAnalytic)};
}

std::vector<Row> checkConvexProximity(const Options&) {
    const ConvexHull cube(MeshPrimitives::makeBox(Eigen::Vector3d::Constant(0.01), 1));
    const ConvexProximity proximity;
    auto pose = [](const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.linear() = R;
        X.translation() = p;
        return X;
    };
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const double gap = 0.002, depth = 0.0015;
    const double faceGap =
        proximity.calcSignedDistance(cube, pose(Eigen::Vector3d::Zero(), I), cube,
                                     pose(Eigen::Vector3d(0.02 + gap, 0.004, 0), I));
    const Eigen::Matrix3d Ra =
        Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d Rb =
        Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const double edgeGap = proximity.calcSignedDistance(
        cube, pose(Eigen::Vector3d::Zero(), Ra), cube,
        pose(Eigen::Vector3d(0.003, -0.002, 0.02 * std::sqrt(2.0) + gap), Rb));
    const double overlap =
        proximity.calcSignedDistance(cube, pose(Eigen::Vector3d::Zero(), I), cube,
                                     pose(Eigen::Vector3d(0.003, 0.02 - depth, 0), I));
    return {match("mesh.hull.face_face_separation_m", gap, faceGap, 1e-3),
            match("mesh.hull.edge_edge_separation_m", gap, edgeGap, 1e-3),
            match("mesh.hull.face_face_penetration_m", -depth, overlap, 1e-3)};
}

SHELLMUSCLE_VERIFY_CHECK("skeleton", "mesh mass properties: cube and box", checkMassCube);
SHELLMUSCLE_VERIFY_CHECK("skeleton", "mesh mass properties: sphere", checkMassSphere);
SHELLMUSCLE_VERIFY_CHECK("skeleton", "mesh signed distance: box", checkDistanceBox);
SHELLMUSCLE_VERIFY_CHECK("skeleton", "mesh signed distance: sphere", checkDistanceSphere);
SHELLMUSCLE_VERIFY_CHECK("skeleton", "convex hull proximity", checkConvexProximity);

}  // namespace
}  // namespace shellmuscle::verify
