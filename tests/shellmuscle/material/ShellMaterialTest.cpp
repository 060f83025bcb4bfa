#include <shellmuscle/Error.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/material/StVenantKirchhoffShellMaterial.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace shellmuscle {
namespace {

std::string formatNumber(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3e", x);
    return buffer;
}

// Central differences of O(1)-scaled quantities with h = 1e-6.
constexpr double kStep = 1e-6;
constexpr double kRelativeTolerance = 1e-6;

// A section state from reference metric/curvature and strains (Voigt, engineering shear).
ShellSectionState makeState(const Eigen::Vector3d& A, const Eigen::Vector3d& B,
                            const Eigen::Vector3d& eps, const Eigen::Vector3d& kappa,
                            bool bending) {
    ShellSectionState s;
    s.A = A;
    s.B = B;
    s.hasBending = bending;
    const Eigen::Vector3d a(A[0] + 2 * eps[0], A[1] + 2 * eps[1], A[2] + eps[2]);
    const Eigen::Vector3d b(B[0] - kappa[0], B[1] - kappa[1], B[2] - 0.5 * kappa[2]);
    s.setCurrent(a, bending ? b : B);
    return s;
}

struct Case {
    std::string name;
    std::shared_ptr<ShellMaterial> material;
    bool bending;
    double thickness;
};

class ShellMaterialDerivatives : public ::testing::TestWithParam<int> {
protected:
    static Case makeCase(int index) {
        switch (index) {
            case 0:
                return {"SVK membrane", std::make_shared<StVenantKirchhoffShellMaterial>(2.0, 0.3),
                        false, 0.1};
            case 1:
                return {"SVK bending", std::make_shared<StVenantKirchhoffShellMaterial>(2.0, 0.3),
                        true, 0.1};
            case 2:
                return {"NH membrane", std::make_shared<NeoHookeanShellMaterial>(1.5), false, 0.1};
            default:
                return {"NH bending", std::make_shared<NeoHookeanShellMaterial>(1.5, 4), true, 0.2};
        }
    }
};

// Energy -> resultants and resultants -> tangent, by central differences in every strain.
TEST_P(ShellMaterialDerivatives, ResultantsAndTangentMatchFiniteDifferences) {
    const Case c = makeCase(GetParam());
    const Eigen::Vector3d A(1.3, 0.8, 0.25), B(0.4, -0.2, 0.1);
    // Large strains on purpose (the neo-Hookean law is nonlinear).
    const Eigen::Vector3d eps(0.15, -0.08, 0.12), kappa(0.3, 0.5, -0.4);
    ShellMaterialParameters params;
    params.thickness_m = c.thickness;

    ShellSectionResponse r;
    c.material->calcSectionResponse(makeState(A, B, eps, kappa, c.bending), params, true, r);
    ASSERT_TRUE(r.valid);
    const int numStrains = c.bending ? 6 : 3;
    Eigen::Matrix<double, 6, 1> stress;
    stress << r.n, r.m;

    double maxStressError = 0, maxTangentError = 0;
    const double stressScale = stress.head(numStrains).lpNorm<Eigen::Infinity>();
    const double tangentScale =
        r.tangent.topLeftCorner(numStrains, numStrains).lpNorm<Eigen::Infinity>();
    for (int J = 0; J < numStrains; ++J) {
        Eigen::Vector3d ep = eps, em = eps, kp = kappa, km = kappa;
        if (J < 3) {
            ep[J] += kStep;
            em[J] -= kStep;
        } else {
            kp[J - 3] += kStep;
            km[J - 3] -= kStep;
        }
        ShellSectionResponse rp, rm;
        c.material->calcSectionResponse(makeState(A, B, ep, kp, c.bending), params, false, rp);
        c.material->calcSectionResponse(makeState(A, B, em, km, c.bending), params, false, rm);
        const double fdEnergy = (rp.energy - rm.energy) / (2 * kStep);
        maxStressError = std::max(maxStressError, std::abs(fdEnergy - stress[J]) / stressScale);
        Eigen::Matrix<double, 6, 1> sp, sm;
        sp << rp.n, rp.m;
        sm << rm.n, rm.m;
        const Eigen::Matrix<double, 6, 1> fd = (sp - sm) / (2 * kStep);
        for (int I = 0; I < numStrains; ++I)
            maxTangentError =
                std::max(maxTangentError, std::abs(fd[I] - r.tangent(I, J)) / tangentScale);
    }
    EXPECT_GT(stressScale, 0.0);
    EXPECT_LT(maxStressError, kRelativeTolerance) << c.name;
    EXPECT_LT(maxTangentError, kRelativeTolerance) << c.name;
    // Hyperelastic: symmetric tangent.
    EXPECT_LT((r.tangent - r.tangent.transpose()).lpNorm<Eigen::Infinity>(), 1e-12 * tangentScale);
    RecordProperty("stressError", formatNumber(maxStressError));
    RecordProperty("tangentError", formatNumber(maxTangentError));
}

INSTANTIATE_TEST_SUITE_P(Materials, ShellMaterialDerivatives, ::testing::Values(0, 1, 2, 3));

TEST(StVenantKirchhoffShellMaterial, CartesianPlaneStressValues) {
    // Flat Cartesian reference (A = I): n = t E/(1-nu^2) [1 nu 0; nu 1 0; 0 0 (1-nu)/2] eps.
    const double E = 210e9, nu = 0.3, t = 0.01;
    StVenantKirchhoffShellMaterial material(E, nu);
    ShellMaterialParameters params;
    params.thickness_m = t;
    const ShellSectionState s =
        makeState(Eigen::Vector3d(1, 1, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(1e-3, 0, 0),
                  Eigen::Vector3d(0, 0, 2.0), true);
    ShellSectionResponse r;
    material.calcSectionResponse(s, params, true, r);
    const double factor = E / (1 - nu * nu);
    EXPECT_NEAR(r.n[0], t * factor * 1e-3, 1e-6 * t * factor * 1e-3);
    EXPECT_NEAR(r.n[1], t * factor * nu * 1e-3, 1e-6 * t * factor * 1e-3);
    // Twisting moment with engineering shear: m12 = D (1-nu)/2 * (2 kappa_12).
    const double D = factor * t * t * t / 12;
    EXPECT_NEAR(r.m[2], D * 0.5 * (1 - nu) * 2.0, 1e-9 * D);
    EXPECT_THROW(StVenantKirchhoffShellMaterial(-1.0, 0.3), Error);
    EXPECT_THROW(StVenantKirchhoffShellMaterial(1.0, 0.5), Error);
}

TEST(NeoHookeanShellMaterial, SmallStrainLimitIsIncompressibleHooke) {
    // At the reference state the tangent equals plane-stress Hooke with E = 3 mu, nu = 1/2:
    // E/(1-nu^2) [nu A^ab A^cd + (1-nu)/2 (...)] = 2 mu (A^ab A^cd + (A^ac A^bd + A^ad A^bc)/2).
    const double mu = 2.5, t = 0.05;
    NeoHookeanShellMaterial material(mu, 3);
    ShellMaterialParameters params;
    params.thickness_m = t;
    const Eigen::Vector3d A(1.2, 0.9, 0.3);
    for (bool bending : {false, true}) {
        ShellSectionResponse r;
        material.calcSectionResponse(makeState(A, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                               Eigen::Vector3d::Zero(), bending),
                                     params, true, r);
        double detA = 0;
        const Eigen::Vector3d H = calcInverseMetric(A, detA);
        const Eigen::Matrix3d C = 2 * mu * (H * H.transpose() + calcSymmetricProductVoigt(H));
        EXPECT_LT((r.tangent.topLeftCorner<3, 3>() - t * C).norm(), 1e-12 * C.norm());
        EXPECT_LT(r.n.norm(), 1e-12);
        EXPECT_NEAR(r.energy, 0.0, 1e-14);
        if (bending)
            EXPECT_LT((r.tangent.bottomRightCorner<3, 3>() - t * t * t / 12 * C).norm(),
                      1e-12 * C.norm());
    }
}

TEST(NeoHookeanShellMaterial, EquibiaxialMembraneClosedForm) {
    // Flat sheet stretched by lambda in both directions: n^11 = mu t (1 - lambda^-6) in the
    // reference (Cartesian) basis, and det a <= 0 is rejected.
    const double mu = 4.225e5, t = 0.1, lambda = 1.3;
    NeoHookeanShellMaterial material(mu);
    ShellMaterialParameters params;
    params.thickness_m = t;
    ShellSectionState s;
    s.A = Eigen::Vector3d(1, 1, 0);
    s.hasBending = false;
    s.setCurrent(Eigen::Vector3d(lambda * lambda, lambda * lambda, 0), Eigen::Vector3d::Zero());
    ShellSectionResponse r;
    material.calcSectionResponse(s, params, false, r);
    EXPECT_NEAR(r.n[0], mu * t * (1 - std::pow(lambda, -6)), 1e-9 * mu * t);
    EXPECT_NEAR(r.n[2], 0.0, 1e-9 * mu * t);
    s.setCurrent(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Zero());
    material.calcSectionResponse(s, params, false, r);
    EXPECT_FALSE(r.valid);
    EXPECT_THROW(NeoHookeanShellMaterial(1.0, 1), Error);
}

}  // namespace
}  // namespace shellmuscle
