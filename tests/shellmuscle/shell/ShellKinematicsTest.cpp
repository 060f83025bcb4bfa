#include <shellmuscle/geometry/BSplineSurface.h>
#include <shellmuscle/material/ShellMaterial.h>
#include <shellmuscle/shell/ShellKinematics.h>
#include "support/WavySurface.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace shellmuscle {
namespace {

// Measured errors go to the test XML output (--gtest_output=xml).
std::string formatNumber(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3e", x);
    return buffer;
}

constexpr double kStep = 1e-6;
// Central differences with h = 1e-6 on O(1) geometry: truncation ~1e-12, round-off ~1e-10.
constexpr double kFdTolerance = 1e-7;

// A doubly curved rational surface of degree (3, 2) with a non-uniform knot vector.
BSplineSurface makeCurvedSurface() {
    return test::makeWavySurface(KnotVector(3, {0, 0, 0, 0, 0.4, 1, 1, 1, 1}),
                                 KnotVector(2, {0, 0, 0, 0.5, 1, 1, 1}),
                                 {0.4, 0.03, 0.5, 0.04, 0.3, 1.1, 0.6, 0.3, 0.8, 1.4});
}

struct PointSetup {
    Eigen::Matrix<double, 6, Eigen::Dynamic> basis;
    Eigen::Matrix3Xd x;  // current element control points (perturbed)
};

PointSetup makePoint(const BSplineSurface& s, double u, double v, unsigned seed) {
    SurfaceBasisValues values;
    s.calcBasis(u, v, values);
    PointSetup setup;
    setup.basis = values.values.leftCols(values.count);
    setup.x.resize(3, values.count);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-0.1, 0.1);
    for (int c = 0; c < values.count; ++c)
        setup.x.col(c) = s.getControlPoints().col(values.controlPoint[c]) +
                         Eigen::Vector3d(d(rng), d(rng), d(rng));
    return setup;
}

// Strains relative to a fixed (arbitrary) reference metric and curvature.
void calcStrains(ShellKinematics& kin, const PointSetup& p, const Eigen::Matrix3Xd& x,
                 Eigen::Vector3d& eps, Eigen::Vector3d& kappa) {
    kin.calc(p.basis, x, true);
    ShellSectionState state;
    state.A = Eigen::Vector3d(1.1, 0.9, 0.1);
    state.B = Eigen::Vector3d(0.2, -0.1, 0.05);
    state.setCurrent(kin.getGeometry().metric, kin.getGeometry().curvature);
    eps = state.epsilon;
    kappa = state.kappa;
}

TEST(ShellKinematics, GeometryMatchesSurfaceDerivatives) {
    const BSplineSurface s = makeCurvedSurface();
    const double u = 0.63, v = 0.27;
    SurfaceBasisValues values;
    s.calcBasis(u, v, values);
    Eigen::Matrix3Xd x(3, values.count);
    for (int c = 0; c < values.count; ++c)
        x.col(c) = s.getControlPoints().col(values.controlPoint[c]);
    ShellKinematics kin(values.count);
    ASSERT_TRUE(kin.calc(values.values.leftCols(values.count), x, true));
    const SurfaceDerivatives d = s.calcDerivatives(u, v);
    const ShellPointGeometry& g = kin.getGeometry();
    EXPECT_LT((g.x - d.x).norm(), 1e-12);
    EXPECT_LT((g.a1 - d.xu).norm(), 1e-12);
    EXPECT_LT((g.a2 - d.xv).norm(), 1e-12);
    const Eigen::Vector3d a3 = d.xu.cross(d.xv).normalized();
    EXPECT_LT((g.a3 - a3).norm(), 1e-12);
    EXPECT_NEAR(g.curvature[0], d.xuu.dot(a3), 1e-12);
    EXPECT_NEAR(g.curvature[1], d.xvv.dot(a3), 1e-12);
    EXPECT_NEAR(g.curvature[2], d.xuv.dot(a3), 1e-12);
    EXPECT_NEAR(g.metric[2], d.xu.dot(d.xv), 1e-12);
}

class ShellKinematicsDerivatives : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(ShellKinematicsDerivatives, FirstDerivativesMatchFiniteDifferences) {
    const BSplineSurface s = makeCurvedSurface();
    const PointSetup p = makePoint(s, GetParam().first, GetParam().second, 3);
    const int n = static_cast<int>(p.x.cols());
    ShellKinematics kin(n);
    ASSERT_TRUE(kin.calc(p.basis, p.x, true));
    Eigen::MatrixXd dEps, dKappa;
    kin.getStrainJacobians(dEps, dKappa);

    ShellKinematics probe(n);
    double maxError = 0, maxValue = 0;
    for (int k = 0; k < n; ++k)
        for (int i = 0; i < 3; ++i) {
            Eigen::Matrix3Xd xp = p.x, xm = p.x;
            xp(i, k) += kStep;
            xm(i, k) -= kStep;
            Eigen::Vector3d ep, kp, em, km;
            calcStrains(probe, p, xp, ep, kp);
            calcStrains(probe, p, xm, em, km);
            const Eigen::Vector3d fdEps = (ep - em) / (2 * kStep);
            const Eigen::Vector3d fdKappa = (kp - km) / (2 * kStep);
            maxError = std::max(maxError, (fdEps - dEps.col(3 * k + i)).lpNorm<Eigen::Infinity>());
            maxError =
                std::max(maxError, (fdKappa - dKappa.col(3 * k + i)).lpNorm<Eigen::Infinity>());
            maxValue = std::max(maxValue, dKappa.col(3 * k + i).lpNorm<Eigen::Infinity>());
        }
    EXPECT_GT(maxValue, 1e-2);  // the check is not vacuous
    EXPECT_LT(maxError, kFdTolerance);
    RecordProperty("maxFirstDerivativeError", formatNumber(maxError));
}

TEST_P(ShellKinematicsDerivatives, SecondDerivativesMatchFiniteDifferences) {
    const BSplineSurface s = makeCurvedSurface();
    const PointSetup p = makePoint(s, GetParam().first, GetParam().second, 5);
    const int n = static_cast<int>(p.x.cols());
    const Eigen::Vector3d weightN(0.7, -1.3, 0.4), weightM(-0.6, 0.9, 1.7);
    ShellKinematics kin(n);
    ASSERT_TRUE(kin.calc(p.basis, p.x, true));
    kin.prepareSecondDerivatives(weightN, weightM);

    // Gradient of weightN . eps + weightM . kappa, analytic, at a configuration.
    ShellKinematics probe(n);
    const auto gradient = [&](const Eigen::Matrix3Xd& x) {
        probe.calc(p.basis, x, true);
        Eigen::MatrixXd dEps, dKappa;
        probe.getStrainJacobians(dEps, dKappa);
        Eigen::VectorXd g = dEps.transpose() * weightN + dKappa.transpose() * weightM;
        return g;
    };
    double maxError = 0, maxValue = 0, maxAsymmetry = 0;
    for (int l = 0; l < n; ++l)
        for (int j = 0; j < 3; ++j) {
            Eigen::Matrix3Xd xp = p.x, xm = p.x;
            xp(j, l) += kStep;
            xm(j, l) -= kStep;
            const Eigen::VectorXd fd = (gradient(xp) - gradient(xm)) / (2 * kStep);
            for (int k = 0; k < n; ++k) {
                const Eigen::Matrix3d block = kin.calcSecondDerivativeBlock(k, l);
                const Eigen::Matrix3d blockT = kin.calcSecondDerivativeBlock(l, k).transpose();
                maxAsymmetry = std::max(maxAsymmetry, (block - blockT).lpNorm<Eigen::Infinity>());
                for (int i = 0; i < 3; ++i) {
                    maxError = std::max(maxError, std::abs(fd[3 * k + i] - block(i, j)));
                    maxValue = std::max(maxValue, std::abs(block(i, j)));
                }
            }
        }
    EXPECT_GT(maxValue, 1e-2);
    EXPECT_LT(maxError, kFdTolerance);
    EXPECT_LT(maxAsymmetry, 1e-12);
    RecordProperty("maxSecondDerivativeError", formatNumber(maxError));
}

INSTANTIATE_TEST_SUITE_P(Points, ShellKinematicsDerivatives,
                         ::testing::Values(std::make_pair(0.13, 0.21), std::make_pair(0.57, 0.83),
                                           std::make_pair(0.91, 0.44)));

TEST(ShellKinematics, MembraneOnlySkipsCurvature) {
    const BSplineSurface s = makeCurvedSurface();
    const PointSetup p = makePoint(s, 0.3, 0.6, 9);
    ShellKinematics kin(static_cast<int>(p.x.cols()));
    ASSERT_TRUE(kin.calc(p.basis, p.x, false));
    kin.prepareSecondDerivatives(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6));
    // Only the membrane part remains: a multiple of the identity.
    const Eigen::Matrix3d block = kin.calcSecondDerivativeBlock(1, 2);
    EXPECT_NEAR(block(0, 1), 0.0, 0.0);
    EXPECT_NEAR(block(0, 0), kin.calcMembraneSecondDerivative(1, 2), 1e-15);
    EXPECT_NEAR(block(2, 2), block(0, 0), 1e-15);
}

}  // namespace
}  // namespace shellmuscle
