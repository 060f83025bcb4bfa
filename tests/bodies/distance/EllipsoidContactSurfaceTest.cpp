// Exact signed distance to an ellipsoid: against a sphere's closed form, brute-force sampling of
// the surface, and finite differences of the distance (its gradient must be the normal).

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/EllipsoidContactSurface.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-12;

TEST(EllipsoidContactSurface, SphereMatchesClosedForm) {
    Eigen::Isometry3d X_BE = Eigen::Isometry3d::Identity();
    X_BE.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
    const EllipsoidContactSurface sphere(Eigen::Vector3d::Constant(0.5), X_BE);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        const Eigen::Vector3d p(u(rng), u(rng), u(rng));
        const Eigen::Vector3d r = p - X_BE.translation();
        const ContactQuery q = sphere.findSignedDistance(p);
        EXPECT_NEAR(q.distance_m, r.norm() - 0.5, kTolerance);
        EXPECT_NEAR((q.n_B - r.normalized()).norm(), 0, 1e-12);
        EXPECT_NEAR((q.p_BClosest - (X_BE.translation() + 0.5 * r.normalized())).norm(), 0,
                    kTolerance);
    }
}

class EllipsoidQueries : public ::testing::Test {
protected:
    void SetUp() override {
        X_BE_ = Eigen::Isometry3d::Identity();
        X_BE_.linear() =
            Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        X_BE_.translation() = Eigen::Vector3d(-0.08, -0.15, 0.02);
        surface_ = std::make_unique<EllipsoidContactSurface>(radii_, X_BE_);
    }
    double implicit(const Eigen::Vector3d& p_B) const {
        const Eigen::Vector3d p = X_BE_.inverse() * p_B;
        return p.cwiseQuotient(radii_).squaredNorm();
    }
    Eigen::Vector3d radii_{0.10, 0.20, 0.13};
    Eigen::Isometry3d X_BE_;
    std::unique_ptr<EllipsoidContactSurface> surface_;
};

TEST_F(EllipsoidQueries, ClosestPointIsOnSurfaceAlongNormal) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.35, 0.35);
    for (int k = 0; k < 500; ++k) {
        const Eigen::Vector3d p = X_BE_.translation() + Eigen::Vector3d(u(rng), u(rng), u(rng));
        const ContactQuery q = surface_->findSignedDistance(p);
        EXPECT_NEAR(implicit(q.p_BClosest), 1.0, 1e-12);
        // p = closest + d n exactly (the segment to the closest point is normal to the surface)
        EXPECT_NEAR((p - (q.p_BClosest + q.distance_m * q.n_B)).norm(), 0, 1e-12);
        EXPECT_EQ(q.distance_m < 0, implicit(p) < 1);
        EXPECT_NEAR(q.n_B.norm(), 1, 1e-14);
    }
}

TEST_F(EllipsoidQueries, DistanceIsMinimumOverSampledSurface) {
    // Brute force, independent of the root finding: the nearest sample of a dense parametric
    // sampling (about 1 mm apart) finds the basin of the closest point, a pattern search in the
    // parameters (theta, phi) from there refines it to the minimum. The distance to any surface
    // point can only be larger than the exact distance, and the refined one must equal it. The
    // nearest sample alone is no bound on the error near the surface: its excess over the exact
    // distance grows like spacing^2 / distance.
    const int nTheta = 400, nPhi = 800;
    const auto surfacePoint = [this](double theta, double phi) {
        const Eigen::Vector3d p_E(radii_.x() * std::sin(theta) * std::cos(phi),
                                  radii_.y() * std::sin(theta) * std::sin(phi),
                                  radii_.z() * std::cos(theta));
        return Eigen::Vector3d(X_BE_ * p_E);
    };
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    for (int k = 0; k < 30; ++k) {
        // one draw per statement: the order in which a call's arguments are evaluated is
        // unspecified (gcc and clang differ), and the points must not depend on the compiler
        const double dx = u(rng), dy = u(rng), dz = u(rng);
        const Eigen::Vector3d p = X_BE_.translation() + Eigen::Vector3d(dx, dy, dz);
        double best = 1e300, bestTheta = 0, bestPhi = 0;
        for (int i = 0; i <= nTheta; ++i) {
            for (int j = 0; j < nPhi; ++j) {
                const double theta = M_PI * i / nTheta, phi = 2 * M_PI * j / nPhi;
                const double d = (surfacePoint(theta, phi) - p).norm();
                if (d < best) {
                    best = d;
                    bestTheta = theta;
                    bestPhi = phi;
                }
            }
        }
        const double exact = std::abs(surface_->findSignedDistance(p).distance_m);
        EXPECT_LE(exact, best + 1e-12);
        double refined = best, step = 2 * M_PI / nPhi;
        while (step > 1e-12) {
            bool moved = false;
            for (int a = -1; a <= 1; ++a) {
                for (int b = -1; b <= 1; ++b) {
                    const double theta = bestTheta + a * step, phi = bestPhi + b * step;
                    const double d = (surfacePoint(theta, phi) - p).norm();
                    if (d < refined) {
                        refined = d;
                        bestTheta = theta;
                        bestPhi = phi;
                        moved = true;
                    }
                }
            }
            if (!moved)
                step *= 0.5;
        }
        EXPECT_LE(exact, refined + 1e-12) << "at " << p.transpose();
        EXPECT_LE(refined - exact, 1e-12) << "at " << p.transpose();
    }
}

TEST_F(EllipsoidQueries, NormalIsGradientOfDistance) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    const double h = 1e-6;
    for (int k = 0; k < 100; ++k) {
        const Eigen::Vector3d p = X_BE_.translation() + Eigen::Vector3d(u(rng), u(rng), u(rng));
        const ContactQuery q = surface_->findSignedDistance(p);
        if (std::abs(q.distance_m) > 0.05)
            continue;  // the medial axis of a long ellipsoid is far inside; stay near the surface
        Eigen::Vector3d gradient;
        for (int i = 0; i < 3; ++i) {
            const Eigen::Vector3d e = Eigen::Vector3d::Unit(i) * h;
            gradient[i] = (surface_->findSignedDistance(p + e).distance_m -
                           surface_->findSignedDistance(p - e).distance_m) /
                          (2 * h);
        }
        EXPECT_NEAR((gradient - q.n_B).norm(), 0, 1e-7) << "at " << p.transpose();
    }
}

TEST_F(EllipsoidQueries, PointsOnSymmetryPlanesAndCentre) {
    // The degenerate branches of the closest-point search: on the principal planes and axes.
    const std::vector<Eigen::Vector3d> p_E = {{0, 0, 0},       {0.05, 0, 0},     {0, 0.05, 0},
                                              {0, 0, 0.05},    {0.3, 0, 0},      {0, 0.3, 0},
                                              {0, 0, 0.3},     {0.02, 0.04, 0},  {0.02, 0, 0.04},
                                              {0, 0.02, 0.04}, {0.2, 0.25, 0.0}, {0.0, 0.1, 0.2}};
    for (const auto& p : p_E) {
        const Eigen::Vector3d p_B = X_BE_ * p;
        const ContactQuery q = surface_->findSignedDistance(p_B);
        EXPECT_NEAR(implicit(q.p_BClosest), 1.0, 1e-12) << p.transpose();
        EXPECT_NEAR((p_B - (q.p_BClosest + q.distance_m * q.n_B)).norm(), 0, 1e-12)
            << p.transpose();
    }
    // from the centre the nearest surface point is the end of the shortest axis (x, 0.10 m)
    EXPECT_NEAR(surface_->findSignedDistance(X_BE_.translation()).distance_m, -0.10, kTolerance);
}

TEST_F(EllipsoidQueries, AnyFinitePointAndNoOtherIsAQuery) {
    // far points: outside, between |p - centre| minus the largest and the smallest radius, the
    // normal along p - centre
    for (const double far : {1e3, 1e7, 1e9, 1e100, 1e200, 1e300}) {
        const Eigen::Vector3d u = Eigen::Vector3d(0.3, -1, 0.5).normalized();
        const Eigen::Vector3d p = X_BE_.translation() + far * u;
        const ContactQuery q = surface_->findSignedDistance(p);
        EXPECT_GE(q.distance_m, far * (1 - 1e-15) - radii_.maxCoeff()) << "at " << p.transpose();
        EXPECT_LE(q.distance_m, far * (1 + 1e-15) - radii_.minCoeff()) << "at " << p.transpose();
        EXPECT_NEAR(q.n_B.norm(), 1.0, 1e-12);
        EXPECT_LE((q.n_B - u).norm(), 1e-3);
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(0, -inf, 0)})
        EXPECT_THROW(surface_->findSignedDistance(p), Error);
}

TEST(EllipsoidContactSurface, RejectsBadRadii) {
    EXPECT_THROW(EllipsoidContactSurface(Eigen::Vector3d(0.1, 0, 0.1)), Error);
    EXPECT_THROW(EllipsoidContactSurface(Eigen::Vector3d(0.1, -1, 0.1)), Error);
    EXPECT_THROW(EllipsoidContactSurface(Eigen::Vector3d(0.1, NAN, 0.1)), Error);
}

}  // namespace
}  // namespace shellmuscle
