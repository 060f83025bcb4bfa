#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

namespace shellmuscle {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kExact = 1e-12;

std::string formatNumber(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3e", x);
    return buffer;
}

// Gauss–Legendre nodes and weights on [0, 1] (Newton iteration on the Legendre polynomial).
void gaussLegendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
    nodes.resize(n);
    weights.resize(n);
    for (int i = 0; i < n; ++i) {
        double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
        double derivative = 0.0;
        for (int iteration = 0; iteration < 100; ++iteration) {
            double p0 = 1.0, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            derivative = n * (x * p1 - p0) / (x * x - 1.0);
            const double step = p1 / derivative;
            x -= step;
            if (std::abs(step) < 1e-16)
                break;
        }
        nodes[i] = 0.5 * (1.0 - x);
        weights[i] = 1.0 / ((1.0 - x * x) * derivative * derivative);
    }
}

// Area of a surface, integrating |x_u x x_v| element by element with n x n Gauss points.
double calcArea(const BSplineSurface& s, int n) {
    std::vector<double> x, w;
    gaussLegendre(n, x, w);
    const std::vector<double> bu = s.getKnotsU().getBreakpoints();
    const std::vector<double> bv = s.getKnotsV().getBreakpoints();
    double area = 0.0;
    for (size_t e = 0; e + 1 < bu.size(); ++e)
        for (size_t f = 0; f + 1 < bv.size(); ++f) {
            const double hu = bu[e + 1] - bu[e], hv = bv[f + 1] - bv[f];
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b) {
                    const SurfaceDerivatives d =
                        s.calcDerivatives(bu[e] + hu * x[a], bv[f] + hv * x[b]);
                    area += w[a] * w[b] * hu * hv * d.xu.cross(d.xv).norm();
                }
        }
    return area;
}

std::vector<double> grid(int n) {
    std::vector<double> t;
    for (int i = 0; i <= n; ++i)
        t.push_back(static_cast<double>(i) / n);
    return t;
}

TEST(BSplinePrimitives, Rectangle) {
    const BSplineSurface s = makeRectangle(2.0, 0.5, 3, 2);
    EXPECT_EQ(s.getDegreeU(), 3);
    EXPECT_EQ(s.getDegreeV(), 2);
    EXPECT_FALSE(s.isRational());
    for (double u : grid(7))
        for (double v : grid(5)) {
            const SurfaceDerivatives d = s.calcDerivatives(u, v);
            EXPECT_LT((d.x - Eigen::Vector3d(2.0 * u, 0.5 * v, 0.0)).norm(), kExact);
            EXPECT_LT((d.xu - Eigen::Vector3d(2.0, 0, 0)).norm(), kExact);
            EXPECT_LT((d.xv - Eigen::Vector3d(0, 0.5, 0)).norm(), kExact);
            EXPECT_LT(d.xuu.norm() + d.xuv.norm() + d.xvv.norm(), 1e-11);
        }
    EXPECT_NEAR(calcArea(s.refine(3, 2), 4), 1.0, kExact);
    EXPECT_THROW(makeRectangle(0.0, 1.0, 2, 2), Error);
    EXPECT_THROW(makeRectangle(1.0, -1.0, 2, 2), Error);
    EXPECT_THROW(makeRectangle(1.0, 1.0, 0, 2), Error);
    EXPECT_THROW(makeRectangle(1.0, 1.0, 2, 9), Error);
}

TEST(BSplinePrimitives, CylinderRadiusIsExact) {
    const double R = 0.7, L = 1.3;
    double maxRadiusError = 0.0;
    for (auto [a0, a1, segments] :
         std::vector<std::tuple<double, double, int>>{{0.0, 0.3, 1},
                                                      {0.0, kPi / 2, 1},
                                                      {-0.4, 2.5, 2},
                                                      {0.2, 0.2 + 1.5 * kPi, 3},
                                                      {0.0, 2 * kPi, 4}}) {
        for (int degreeAxial : {1, 2, 4}) {
            const BSplineSurface s = makeCylinderPatch(R, L, a0, a1, degreeAxial);
            EXPECT_EQ(s.getDegreeU(), degreeAxial);
            EXPECT_EQ(s.getDegreeV(), 2);
            EXPECT_EQ(s.getKnotsV().getNumElements(), segments);
            EXPECT_EQ(s.getNumV(), 2 * segments + 1);
            for (double u : grid(6))
                for (double v : grid(64)) {
                    const Eigen::Vector3d x = s.calcPoint(u, v);
                    const double error = std::abs(std::hypot(x.y(), x.z()) - R);
                    maxRadiusError = std::max(maxRadiusError, error);
                    EXPECT_LT(error, kExact);
                    EXPECT_NEAR(x.x(), L * u, kExact);
                }
            // The ends of the arc are at the requested angles.
            EXPECT_LT(
                (s.calcPoint(0, 0) - Eigen::Vector3d(0, R * std::cos(a0), R * std::sin(a0))).norm(),
                kExact);
            EXPECT_LT(
                (s.calcPoint(1, 1) - Eigen::Vector3d(L, R * std::cos(a1), R * std::sin(a1))).norm(),
                kExact);
        }
    }
    RecordProperty("maxRadiusError", formatNumber(maxRadiusError));
}

TEST(BSplinePrimitives, CylinderNormalsAndCurvature) {
    const double R = 2.0;
    const BSplineSurface s = makeCylinderPatch(R, 1.0, -0.5, 2.9, 3);
    for (double u : grid(4))
        for (double v : grid(40)) {
            const SurfaceDerivatives d = s.calcDerivatives(u, v);
            const Eigen::Vector3d n = d.xu.cross(d.xv).normalized();
            const Eigen::Vector3d towardsAxis = -Eigen::Vector3d(0, d.x.y(), d.x.z()) / R;
            EXPECT_LT((n - towardsAxis).norm(), 1e-12);
            // Second fundamental form: curvature 1/R around, straight along the axis.
            EXPECT_NEAR(d.xvv.dot(n) / d.xv.squaredNorm(), 1.0 / R, 1e-12);
            EXPECT_NEAR(d.xuu.dot(n), 0.0, 1e-12);
            EXPECT_NEAR(d.xuv.dot(n), 0.0, 1e-12);
        }
}

TEST(BSplinePrimitives, QuarterCylinderArea) {
    const double R = 1.7, L = 2.3;
    const double exact = 0.5 * kPi * R * L;
    const double error = std::abs(calcArea(makeCylinderPatch(R, L, 0.0, kPi / 2), 16) - exact);
    RecordProperty("areaError", formatNumber(error));
    EXPECT_LT(error, 1e-10 * exact);
    const double full = calcArea(makeCylinderPatch(R, L, 0.0, 2 * kPi), 16);
    EXPECT_NEAR(full, 2 * kPi * R * L, 1e-10 * full);
}

TEST(BSplinePrimitives, SphereRadiusIsExactIncludingThePole) {
    const double R = 1.25;
    double maxRadiusError = 0.0;
    for (auto [p0, p1, az0, az1] :
         std::vector<std::tuple<double, double, double, double>>{{0.0, kPi / 2, 0.0, kPi / 2},
                                                                 {0.0, kPi, 0.0, 2 * kPi},
                                                                 {0.3, 2.0, -1.0, 2.2},
                                                                 {1.0, kPi, 0.5, 0.9}}) {
        const BSplineSurface s = makeSpherePatch(R, p0, p1, az0, az1);
        EXPECT_TRUE(s.isRational());
        EXPECT_EQ(s.getDegreeU(), 2);
        EXPECT_EQ(s.getDegreeV(), 2);
        std::vector<double> us = grid(48);
        us.insert(us.end(), {1e-12, 1e-8, 1e-5, 1 - 1e-8});
        for (double u : us)
            for (double v : grid(48)) {
                const Eigen::Vector3d x = s.calcPoint(u, v);
                const double error = std::abs(x.norm() - R);
                maxRadiusError = std::max(maxRadiusError, error);
                EXPECT_LT(error, kExact) << "u=" << u << " v=" << v;
            }
        // Corner points have the requested polar and azimuth angles.
        const Eigen::Vector3d c = s.calcPoint(1.0, 1.0);
        EXPECT_NEAR(std::acos(c.z() / R), p1, 1e-7);
        if (p1 < kPi - 1e-9)
            EXPECT_NEAR(std::remainder(std::atan2(c.y(), c.x()) - az1, 2 * kPi), 0.0, 1e-12);
        EXPECT_NEAR(std::acos(s.calcPoint(0.0, 0.0).z() / R), p0, 1e-7);
    }
    RecordProperty("maxRadiusError", formatNumber(maxRadiusError));
}

TEST(BSplinePrimitives, SpherePoleIsACollapsedRow) {
    const double R = 0.8;
    const BSplineSurface s = makeSpherePatch(R, 0.0, kPi, 0.0, 1.5 * kPi);
    for (int j = 0; j < s.getNumV(); ++j) {
        EXPECT_EQ(s.getControlPoint(0, j), Eigen::Vector3d(0, 0, R)) << j;
        EXPECT_EQ(s.getControlPoint(s.getNumU() - 1, j), Eigen::Vector3d(0, 0, -R)) << j;
    }
    for (double v : grid(10)) {
        // The rational basis sums to one up to round-off only.
        EXPECT_LT((s.calcPoint(0.0, v) - Eigen::Vector3d(0, 0, R)).norm(), 1e-15);
        EXPECT_LT((s.calcPoint(1.0, v) - Eigen::Vector3d(0, 0, -R)).norm(), 1e-15);
    }
}

TEST(BSplinePrimitives, SphereNormalsAreRadialAndCurvatureIsOneOverR) {
    const double R = 1.5;
    const BSplineSurface s = makeSpherePatch(R, 0.0, 2.5, -0.3, 3.0);
    std::vector<double> us = grid(30);
    us.front() = 1e-6;  // at the pole itself x_v = 0 and the normal is undefined
    double maxNormalError = 0.0;
    for (double u : us)
        for (double v : grid(30)) {
            const SurfaceDerivatives d = s.calcDerivatives(u, v);
            const Eigen::Vector3d n = d.xu.cross(d.xv).normalized();
            const double normalError = (n - d.x / R).norm();
            maxNormalError = std::max(maxNormalError, normalError);
            // Near the pole x_v is O(u) and the normal loses digits.
            EXPECT_LT(normalError, u < 1e-3 ? 1e-9 : 1e-13) << "u=" << u;
            if (u < 1e-3)
                continue;  // the metric degenerates at the pole
            // Umbilic: b = -g / R for the outward normal.
            EXPECT_NEAR(d.xuu.dot(n), -d.xu.squaredNorm() / R, 1e-11);
            EXPECT_NEAR(d.xuv.dot(n), -d.xu.dot(d.xv) / R, 1e-11);
            EXPECT_NEAR(d.xvv.dot(n), -d.xv.squaredNorm() / R, 1e-11);
        }
    RecordProperty("maxNormalError", formatNumber(maxNormalError));
}

TEST(BSplinePrimitives, SphereOctantAndFullSphereArea) {
    const double R = 0.9;
    const double exact = 0.5 * kPi * R * R;  // 4 pi R^2 / 8
    const double error =
        std::abs(calcArea(makeSpherePatch(R, 0.0, kPi / 2, 0.0, kPi / 2), 16) - exact);
    RecordProperty("octantAreaError", formatNumber(error));
    EXPECT_LT(error, 1e-10 * exact);
    const double full = calcArea(makeSpherePatch(R, 0.0, kPi, 0.0, 2 * kPi), 16);
    EXPECT_NEAR(full, 4 * kPi * R * R, 1e-10 * full);
}

TEST(BSplinePrimitives, RefinedPrimitivesStayExact) {
    const BSplineSurface s = makeSpherePatch(1.0, 0.0, 2.0, 0.0, 4.0).elevateDegreeU().refine(3, 2);
    const BSplineSurface c = makeCylinderPatch(1.0, 1.0, 0.0, 3.0, 2).elevateDegreeV().refine(2, 3);
    for (double u : grid(20))
        for (double v : grid(20)) {
            EXPECT_NEAR(s.calcPoint(u, v).norm(), 1.0, kExact);
            const Eigen::Vector3d x = c.calcPoint(u, v);
            EXPECT_NEAR(std::hypot(x.y(), x.z()), 1.0, kExact);
        }
}

TEST(BSplinePrimitives, RejectInvalidInput) {
    EXPECT_THROW(makeCylinderPatch(0.0, 1.0, 0.0, 1.0), Error);
    EXPECT_THROW(makeCylinderPatch(1.0, -1.0, 0.0, 1.0), Error);
    EXPECT_THROW(makeCylinderPatch(1.0, 1.0, 1.0, 1.0), Error);
    EXPECT_THROW(makeCylinderPatch(1.0, 1.0, 1.0, 0.5), Error);
    EXPECT_THROW(makeCylinderPatch(1.0, 1.0, 0.0, 7.0), Error);
    EXPECT_THROW(makeCylinderPatch(1.0, 1.0, 0.0, 1.0, 0), Error);
    EXPECT_THROW(makeCylinderPatch(1.0, 1.0, 0.0, std::nan("")), Error);
    EXPECT_THROW(makeSpherePatch(-1.0, 0.0, 1.0, 0.0, 1.0), Error);
    EXPECT_THROW(makeSpherePatch(1.0, -0.1, 1.0, 0.0, 1.0), Error);
    EXPECT_THROW(makeSpherePatch(1.0, 0.0, 3.2, 0.0, 1.0), Error);
    EXPECT_THROW(makeSpherePatch(1.0, 1.0, 0.5, 0.0, 1.0), Error);
    EXPECT_THROW(makeSpherePatch(1.0, 0.0, 1.0, 1.0, 1.0), Error);
    try {
        makeSpherePatch(1.0, 0.0, 3.2, 0.0, 1.0);
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("polar range"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace shellmuscle
