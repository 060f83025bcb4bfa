// MeshSignedDistance: exact against an analytic box (no faceting), within the faceting bound of
// an inscribed sphere mesh, identical to brute force, the sign right at edges, vertices and
// concave features, the normal equal to the gradient, concurrent queries safe, far points (up to
// the largest double) outside at the right distance, and a non-finite point an Error.

#include "support/MeshTestUtilities.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <thread>

namespace shellmuscle {
namespace {

using meshtest::boxSignedDistance;

constexpr double kExact = 1e-12;  // m; the box mesh is the analytic box

Eigen::Vector3d randomIn(std::mt19937& rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    std::uniform_real_distribution<double> u(0, 1);
    return lo + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(hi - lo);
}

class BoxDistance : public ::testing::Test {
protected:
    const Eigen::Vector3d half{0.02, 0.03, 0.015};
    MeshSignedDistance query{MeshPrimitives::makeBox(half, 3)};

    void expectAnalytic(const Eigen::Vector3d& p) const {
        const ContactQuery q = query.findSignedDistance(p);
        const double expected = boxSignedDistance(p, half);
        ASSERT_NEAR(q.distance_m, expected, kExact) << "at " << p.transpose();
        // Closest point on the box surface, and |Q - closest| = |d|.
        EXPECT_NEAR(boxSignedDistance(q.p_BClosest, half), 0.0, kExact);
        EXPECT_NEAR((p - q.p_BClosest).norm(), std::abs(expected), kExact);
        EXPECT_NEAR(q.n_B.norm(), 1.0, 1e-12);
        // Normal = gradient of the analytic distance (central differences) where it is smooth.
        const double h = 1e-7;
        Eigen::Vector3d gradient;
        for (int i = 0; i < 3; ++i) {
            Eigen::Vector3d e = Eigen::Vector3d::Zero();
            e[i] = h;
            gradient[i] =
                (boxSignedDistance(p + e, half) - boxSignedDistance(p - e, half)) / (2 * h);
        }
        if (std::abs(gradient.norm() - 1) < 1e-6)  // not on a crease of the inside distance
            EXPECT_LE((q.n_B - gradient).norm(), 1e-6) << "at " << p.transpose();
    }
};

TEST_F(BoxDistance, RandomPointsInsideAndOutside) {
    std::mt19937 rng(1);
    for (int i = 0; i < 3000; ++i)
        expectAnalytic(randomIn(rng, -3 * half, 3 * half));
}

TEST_F(BoxDistance, NearEdgesAndCorners) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> offset(-1e-3, 1e-3), tiny(-1e-9, 1e-9);
    for (int i = 0; i < 3000; ++i) {
        // A random corner or edge point of the box, then a small offset in any direction.
        Eigen::Vector3d p;
        for (int a = 0; a < 3; ++a)
            p[a] = (rng() % 2 ? 1 : -1) * half[a];
        const int along = static_cast<int>(rng() % 4);  // 3 = stay at the corner
        if (along < 3)
            p[along] = std::uniform_real_distribution<double>(-half[along], half[along])(rng);
        const bool veryClose = i % 3 == 0;
        for (int a = 0; a < 3; ++a)
            p[a] += veryClose ? tiny(rng) : offset(rng);
        expectAnalytic(p);
    }
}

TEST_F(BoxDistance, SignOnFaceDiagonalsAndAtCentre) {
    expectAnalytic(Eigen::Vector3d::Zero());
    // Points on the inside bisector planes of edges, where the closest point is not unique.
    expectAnalytic(Eigen::Vector3d(0.015, 0.025, 0.0));
    expectAnalytic(Eigen::Vector3d(0.0, 0.025, 0.010));
    // Exactly on the surface.
    const ContactQuery q = query.findSignedDistance(Eigen::Vector3d(0.02, 0.01, 0.0));
    EXPECT_NEAR(q.distance_m, 0.0, kExact);
    EXPECT_LE((q.n_B - Eigen::Vector3d::UnitX()).norm(), 1e-12);
    const ContactQuery corner = query.findSignedDistance(half);
    EXPECT_NEAR(corner.distance_m, 0.0, kExact);
    EXPECT_LE((corner.n_B - Eigen::Vector3d::Ones().normalized()).norm(), 1e-12);
}

// The distance from p to the box [-half, half] without overflow, for any finite p outside it.
double farBoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
    const Eigen::Vector3d diff = p - p.cwiseMax(-half).cwiseMin(half);
    const double scale = diff.cwiseAbs().maxCoeff();
    return scale * (diff / scale).norm();
}

TEST_F(BoxDistance, FarPointsAreOutsideAtTheirDistance) {
    // The distance to double precision (a few ulps), the closest point on the box and the
    // normal along Q - closest, from just outside to distances near the largest double, by every
    // query.
    constexpr double kUlps = 4 * std::numeric_limits<double>::epsilon();
    std::mt19937 rng(8);
    std::normal_distribution<double> g(0, 1);
    for (const double radius : {0.1, 10.0, 1e3, 1e6, 1e7, 1e9, 1e12, 1e50, 1e100, 1e154, 1e200,
                                1e300, 0.5 * std::numeric_limits<double>::max()}) {
        for (int i = 0; i < 50; ++i) {
            Eigen::Vector3d direction(g(rng), g(rng), g(rng));
            if (i < 3)
                direction = Eigen::Vector3d::Unit(i);  // straight over a face
            const Eigen::Vector3d p = radius * (direction / direction.cwiseAbs().maxCoeff());
            const double expected = farBoxDistance(p, half);
            int hint = i % 2 ? 0 : -1;
            ContactQuery within;
            ASSERT_TRUE(query.findSignedDistanceWithin(p, 2 * expected, within));
            EXPECT_FALSE(query.findSignedDistanceWithin(p, 0.5 * expected, within));
            for (const ContactQuery& q :
                 {query.findSignedDistance(p), query.findSignedDistance(p, hint), within,
                  query.calcSignedDistanceBruteForce(p)}) {
                ASSERT_GT(q.distance_m, 0) << "at " << p.transpose();
                EXPECT_LE(std::abs(q.distance_m - expected), kUlps * expected)
                    << "at " << p.transpose();
                EXPECT_NEAR(boxSignedDistance(q.p_BClosest, half), 0.0, kExact)
                    << "at " << p.transpose();
                EXPECT_NEAR(q.n_B.norm(), 1.0, 1e-12);
                const Eigen::Vector3d away = p - q.p_BClosest;
                const double scale = away.cwiseAbs().maxCoeff();
                EXPECT_LE((q.n_B - (away / scale).normalized()).norm(), 1e-12)
                    << "at " << p.transpose();
            }
        }
    }
}

TEST(MeshSignedDistance, NonFinitePointIsAnError) {
    TriangleMesh mesh = MeshPrimitives::makeIcosphere(0.02, 1);
    mesh.source = "humerus.stl";
    const MeshSignedDistance query(mesh);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p :
         {Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(0, 0, nan), Eigen::Vector3d(inf, 0, 0),
          Eigen::Vector3d(0, -inf, 0), Eigen::Vector3d(nan, inf, -inf)}) {
        int hint = 0;
        ContactQuery result;
        try {
            query.findSignedDistance(p);
            ADD_FAILURE() << "no error at " << p.transpose();
        } catch (const Error& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find("humerus.stl"), std::string::npos) << message;
            EXPECT_NE(message.find("not finite"), std::string::npos) << message;
        }
        EXPECT_THROW(query.findSignedDistance(p, hint), Error);
        EXPECT_THROW(query.findSignedDistanceWithin(p, 1.0, result), Error);
        EXPECT_THROW(query.calcSignedDistanceBruteForce(p), Error);
    }
}

TEST(MeshSignedDistance, SphereWithinFacetingBound) {
    const double radius = 0.02;
    const TriangleMesh mesh = MeshPrimitives::makeIcosphere(radius, 4);
    const MeshSignedDistance query(mesh);
    // Inscribed mesh: the ball of the smallest face-plane distance r_in lies inside it, so the
    // mesh distance lies between the two spheres' distances.
    double inRadius = radius;
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        const Eigen::Vector3d a = mesh.vertices_m.col(mesh.triangles(0, t));
        inRadius = std::min(inRadius, std::abs(meshtest::faceNormal(mesh, t).dot(a)));
    }
    const double faceting = radius - inRadius;
    std::mt19937 rng(3);
    for (int i = 0; i < 5000; ++i) {
        const Eigen::Vector3d p =
            randomIn(rng, Eigen::Vector3d::Constant(-0.04), Eigen::Vector3d::Constant(0.04));
        const ContactQuery q = query.findSignedDistance(p);
        const double r = p.norm();
        ASSERT_GE(q.distance_m, r - radius - 1e-15) << "at " << p.transpose();
        ASSERT_LE(q.distance_m, r - inRadius + 1e-15) << "at " << p.transpose();
        // The normal stays within the facet angle of the radial direction.
        if (r > 0.1 * radius)
            EXPECT_GT(q.n_B.dot(p / r), std::cos(0.2)) << "at " << p.transpose();
    }
    EXPECT_LT(faceting, 1e-4);
}

TEST(MeshSignedDistance, MatchesBruteForceOnNonConvexMesh) {
    // A bumpy star-shaped solid: concave and saddle edges and vertices everywhere.
    TriangleMesh mesh = MeshPrimitives::makeIcosphere(1.0, 3);
    for (int k = 0; k < mesh.getNumVertices(); ++k) {
        const Eigen::Vector3d u = mesh.vertices_m.col(k);
        const double r = 0.03 * (1 + 0.35 * std::sin(5 * u.x()) * std::cos(4 * u.y() + u.z()));
        mesh.vertices_m.col(k) = r * u;
    }
    const MeshSignedDistance query(mesh);
    std::mt19937 rng(4);
    int hint = -1;
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector3d p =
            randomIn(rng, Eigen::Vector3d::Constant(-0.045), Eigen::Vector3d::Constant(0.045));
        const ContactQuery q = query.findSignedDistance(p);
        const ContactQuery brute = query.calcSignedDistanceBruteForce(p);
        ASSERT_NEAR(q.distance_m, brute.distance_m, 1e-15) << "at " << p.transpose();
        // Sign against an independent inside test: the winding number (1 inside, 0 outside).
        const double winding = meshtest::windingNumber(mesh, p);
        ASSERT_NEAR(winding, q.distance_m < 0 ? 1.0 : 0.0, 1e-6) << "at " << p.transpose();
        // Warm-started and bounded variants give the same answer.
        const ContactQuery warm = query.findSignedDistance(p, hint);
        EXPECT_EQ(warm.distance_m, q.distance_m);
        ContactQuery within;
        ASSERT_TRUE(query.findSignedDistanceWithin(p, std::abs(q.distance_m) + 1e-9, within));
        EXPECT_EQ(within.distance_m, q.distance_m);
        EXPECT_FALSE(query.findSignedDistanceWithin(p, 0.99 * std::abs(q.distance_m), within));
    }
}

TEST(MeshSignedDistance, SignNearConcaveFeatures) {
    // Points just off vertices and edges of the bumpy solid, along and against the pseudo-normal
    // direction: the sign must follow the winding number even 1e-9 m from the surface.
    TriangleMesh mesh = MeshPrimitives::makeIcosphere(1.0, 2);
    for (int k = 0; k < mesh.getNumVertices(); ++k) {
        const Eigen::Vector3d u = mesh.vertices_m.col(k);
        mesh.vertices_m.col(k) *= 0.03 * (1 + 0.4 * std::sin(7 * u.x() + 3 * u.y()));
    }
    const MeshSignedDistance query(mesh);
    std::mt19937 rng(5);
    std::normal_distribution<double> gauss(0, 1);
    int checked = 0;
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        for (int c = 0; c < 3; ++c) {
            const Eigen::Vector3d a = mesh.vertices_m.col(mesh.triangles(c, t));
            const Eigen::Vector3d b = mesh.vertices_m.col(mesh.triangles((c + 1) % 3, t));
            for (const Eigen::Vector3d& base : {a, Eigen::Vector3d(0.5 * (a + b))}) {
                for (double scale : {1e-9, 1e-6, 1e-4}) {
                    const Eigen::Vector3d p =
                        base + scale * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
                    const double d = query.findSignedDistance(p).distance_m;
                    if (std::abs(d) < 1e-3 * scale)
                        continue;  // practically on the surface: either sign is right
                    const double winding = meshtest::windingNumber(mesh, p);
                    ASSERT_NEAR(winding, d < 0 ? 1.0 : 0.0, 1e-3)
                        << "d = " << d << " at " << p.transpose();
                    ++checked;
                }
            }
        }
    }
    EXPECT_GT(checked, 5000);
}

TEST(MeshSignedDistance, NormalIsTheGradient) {
    TriangleMesh mesh = MeshPrimitives::makeIcosphere(0.02, 2);
    const MeshSignedDistance query(mesh);
    std::mt19937 rng(6);
    const double h = 1e-8;
    int compared = 0;
    for (int i = 0; i < 500; ++i) {
        const Eigen::Vector3d p =
            randomIn(rng, Eigen::Vector3d::Constant(-0.03), Eigen::Vector3d::Constant(0.03));
        const ContactQuery q = query.findSignedDistance(p);
        Eigen::Vector3d gradient;
        for (int a = 0; a < 3; ++a) {
            Eigen::Vector3d e = Eigen::Vector3d::Zero();
            e[a] = h;
            gradient[a] = (query.findSignedDistance(p + e).distance_m -
                           query.findSignedDistance(p - e).distance_m) /
                          (2 * h);
        }
        // Skip points on a crease of the distance (the gradient jumps there).
        if (std::abs(gradient.norm() - 1) > 1e-5)
            continue;
        EXPECT_LE((gradient - q.n_B).norm(), 1e-5) << "at " << p.transpose();
        ++compared;
    }
    EXPECT_GT(compared, 400);
}

TEST(MeshSignedDistance, ConcurrentQueriesAgree) {
    const MeshSignedDistance query(MeshPrimitives::makeIcosphere(0.02, 4));
    std::vector<Eigen::Vector3d> points;
    std::mt19937 rng(7);
    for (int i = 0; i < 4000; ++i)
        points.push_back(
            randomIn(rng, Eigen::Vector3d::Constant(-0.03), Eigen::Vector3d::Constant(0.03)));
    std::vector<double> serial(points.size()), parallel(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        serial[i] = query.findSignedDistance(points[i]).distance_m;
    auto work = [&](size_t begin, size_t step) {
        for (size_t i = begin; i < points.size(); i += step)
            parallel[i] = query.findSignedDistance(points[i]).distance_m;
    };
    std::thread t1(work, 0, 2), t2(work, 1, 2);
    t1.join();
    t2.join();
    EXPECT_EQ(serial, parallel);
}

TEST(MeshSignedDistance, RejectsOpenMesh) {
    TriangleMesh mesh = MeshPrimitives::makeIcosphere(0.02, 1);
    mesh.source = "scapula_with_hole.stl";
    mesh.triangles.conservativeResize(3, mesh.getNumTriangles() - 1);
    try {
        MeshSignedDistance query(mesh);
        ADD_FAILURE();
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("scapula_with_hole.stl"), std::string::npos) << message;
        EXPECT_NE(message.find("signed-distance"), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace shellmuscle
