#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/material/StVenantKirchhoffShellMaterial.h>
#include <shellmuscle/shell/ShellAssembler.h>
#include <shellmuscle/shell/ShellDeadLoad.h>
#include <shellmuscle/shell/ShellEndMoment.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>
#include <shellmuscle/shell/ShellPressureLoad.h>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

namespace shellmuscle {
namespace {

std::string formatNumber(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3e", x);
    return buffer;
}

constexpr double kStep = 1e-6;
// Relative to the largest entry; central differences of smooth O(1) functions.
constexpr double kFdTolerance = 1e-6;

struct SystemCase {
    bool bending;
    bool neoHookean;
    bool pressure;
    bool moment;
};

// A curved patch (cylinder segment, degree 3 x 2, refined) with a clamped edge, a rotated frame
// and a tie, so that every part of the reduction is exercised.
std::unique_ptr<ShellNewtonSolver> makeSystem(const SystemCase& c) {
    BSplineSurface surface = makeCylinderPatch(1.0, 2.0, 0.2, 1.4, 3).refine(2, 2);
    std::shared_ptr<ShellMaterial> material;
    if (c.neoHookean)
        material = std::make_shared<NeoHookeanShellMaterial>(1.0, 3);
    else
        material = std::make_shared<StVenantKirchhoffShellMaterial>(3.0, 0.3);
    ShellMaterialParameters params;
    params.thickness_m = 0.1;
    ShellModelOptions options;
    options.bending = c.bending;
    ShellModel model(surface, material, params, options);
    ShellDofMap dofs(model);
    dofs.clampEdge(model, ShellEdge::UMin);
    const std::vector<int> far = model.getEdgeControlPoints(ShellEdge::VMax, 0);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    dofs.setFrame(far[2], R);
    dofs.fix(far[2], 1);
    dofs.setFrame(far[3], R);
    dofs.tieComponent(far[2], 0, far[3], 0);
    auto solverPtr = std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs));
    ShellNewtonSolver& solver = *solverPtr;
    auto load = std::make_shared<ShellDeadLoad>();
    load->addAreaForce(solver.getModel(), Eigen::Vector3d(0.1, -0.2, 0.3));
    load->addPointForce(solver.getModel(), 0.7, 0.4, Eigen::Vector3d(0.5, 0.2, -0.1));
    solver.addTerm(load);
    if (c.pressure)
        solver.addTerm(std::make_shared<ShellPressureLoad>(0.8));
    if (c.moment)
        solver.addTerm(std::make_shared<ShellEndMoment>(solver.getModel(), ShellEdge::UMax,
                                                        Eigen::Vector3d(0.2, 1, 0.1), 0.4));
    solver.setLoadFactor(1.0);
    return solverPtr;
}

// Random free displacements of moderate size (strains of a few percent).
Eigen::VectorXd randomDisplacements(int n, double size, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-size, size);
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i)
        q[i] = d(rng);
    return q;
}

class ShellSystemDerivatives : public ::testing::TestWithParam<SystemCase> {};

TEST_P(ShellSystemDerivatives, ResidualIsEnergyGradientAndTangentIsResidualJacobian) {
    const SystemCase c = GetParam();
    const auto solverPtr = makeSystem(c);
    ShellNewtonSolver& solver = *solverPtr;
    solver.assemble();
    const ShellDofMap& dofs = solver.getDofMap();
    const int n = dofs.getNumFreeDofs();
    const Eigen::VectorXd fixed = dofs.getPrescribedValues();
    const Eigen::VectorXd q0 = randomDisplacements(n, 0.03, 11);
    Eigen::Matrix3Xd x;
    const auto evaluate = [&](const Eigen::VectorXd& q, bool tangent) {
        dofs.calcPositions(q, fixed, x);
        solver.setPositions(x);
        return solver.assemble(tangent);
    };
    const ShellAssemblyResult r0 = evaluate(q0, true);
    ASSERT_TRUE(r0.valid);
    const Eigen::VectorXd residual = solver.getResidual();
    const Eigen::MatrixXd tangent = solver.calcDenseTangent();

    double maxGradientError = 0, maxTangentError = 0;
    const double gradientScale = residual.lpNorm<Eigen::Infinity>();
    const double tangentScale = tangent.lpNorm<Eigen::Infinity>();
    for (int d = 0; d < n; ++d) {
        Eigen::VectorXd qp = q0, qm = q0;
        qp[d] += kStep;
        qm[d] -= kStep;
        const ShellAssemblyResult rp = evaluate(qp, false);
        const Eigen::VectorXd residualP = solver.getResidual();
        const ShellAssemblyResult rm = evaluate(qm, false);
        const Eigen::VectorXd residualM = solver.getResidual();
        if (!c.pressure) {
            const double fd = (rp.energy - rm.energy) / (2 * kStep);
            maxGradientError = std::max(maxGradientError, std::abs(fd - residual[d]));
        }
        const Eigen::VectorXd fdColumn = (residualP - residualM) / (2 * kStep);
        maxTangentError =
            std::max(maxTangentError, (fdColumn - tangent.col(d)).lpNorm<Eigen::Infinity>());
    }
    EXPECT_GT(gradientScale, 0.0);
    EXPECT_LT(maxGradientError, kFdTolerance * gradientScale);
    EXPECT_LT(maxTangentError, kFdTolerance * tangentScale);
    if (!c.pressure)
        EXPECT_LT((tangent - tangent.transpose()).lpNorm<Eigen::Infinity>(), 1e-12 * tangentScale);
    RecordProperty("gradientError", formatNumber(maxGradientError / gradientScale));
    RecordProperty("tangentError", formatNumber(maxTangentError / tangentScale));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ShellSystemDerivatives,
    ::testing::Values(SystemCase{true, false, false, false}, SystemCase{false, false, false, false},
                      SystemCase{true, true, false, false}, SystemCase{false, true, false, false},
                      SystemCase{true, false, true, false}, SystemCase{false, true, true, false},
                      SystemCase{true, false, false, true}, SystemCase{true, true, true, true}));

// The tension-only geometric stiffness: a flat sheet stretched both ways has the exact tangent;
// stretched along x and compressed along y its exact tangent is indefinite (the sheet would
// wrinkle) and the tension-only one positive semidefinite, with the same energy gradient.
void checkTensionOnlyGeometricStiffness(bool bending) {
    const BSplineSurface surface = makeRectangle(0.08, 0.04, 2, 2).refine(2, 2);
    ShellMaterialParameters params;
    params.thickness_m = 1e-3;
    ShellModelOptions options;
    options.bending = bending;
    const ShellModel model(surface, std::make_shared<StVenantKirchhoffShellMaterial>(1e6, 0.3),
                           params, options);
    const ShellDofMap dofs(model);
    const ShellAssembler::Terms terms;
    ShellAssembler exact, tensionOnly;
    exact.initialize(model, dofs, terms, true);
    tensionOnly.initialize(model, dofs, terms, true);
    tensionOnly.setTensionOnlyGeometricStiffness(true);
    EXPECT_FALSE(exact.getTensionOnlyGeometricStiffness());
    EXPECT_TRUE(tensionOnly.getTensionOnlyGeometricStiffness());
    const auto stretched = [&](double sx, double sy) {
        Eigen::Matrix3Xd x = model.getReferenceControlPoints();
        x.row(0) *= sx;
        x.row(1) *= sy;
        return x;
    };
    const auto minEigenvalue = [](const Eigen::MatrixXd& K) {
        return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues().minCoeff();
    };

    const Eigen::Matrix3Xd both = stretched(1.05, 1.03);
    ASSERT_TRUE(exact.assemble(both, 1.0, true).valid);
    ASSERT_TRUE(tensionOnly.assemble(both, 1.0, true).valid);
    const Eigen::MatrixXd K = exact.calcDenseTangent();
    EXPECT_LE((tensionOnly.calcDenseTangent() - K).lpNorm<Eigen::Infinity>(),
              1e-12 * K.lpNorm<Eigen::Infinity>());

    const Eigen::Matrix3Xd mixed = stretched(1.05, 0.97);
    ASSERT_TRUE(exact.assemble(mixed, 1.0, true).valid);
    ASSERT_TRUE(tensionOnly.assemble(mixed, 1.0, true).valid);
    const Eigen::MatrixXd exactK = exact.calcDenseTangent();
    const Eigen::MatrixXd tensionK = tensionOnly.calcDenseTangent();
    const double scale = exactK.lpNorm<Eigen::Infinity>();
    EXPECT_LT(minEigenvalue(exactK), -1e-4 * scale);
    EXPECT_GE(minEigenvalue(tensionK), -1e-10 * scale);
    EXPECT_GT((tensionK - exactK).lpNorm<Eigen::Infinity>(), 1e-4 * scale);
    EXPECT_LE((tensionOnly.getFullGradient() - exact.getFullGradient()).lpNorm<Eigen::Infinity>(),
              1e-12 * exact.getFullGradient().lpNorm<Eigen::Infinity>());
    std::printf("bending %d: smallest eigenvalue %.3e exact, %.3e tension-only (scale %.3e)\n",
                bending ? 1 : 0, minEigenvalue(exactK), minEigenvalue(tensionK), scale);
}

TEST(ShellAssembler, TensionOnlyGeometricStiffnessOfAMembrane) {
    checkTensionOnlyGeometricStiffness(false);
}

TEST(ShellAssembler, TensionOnlyGeometricStiffnessWithBending) {
    checkTensionOnlyGeometricStiffness(true);
}

}  // namespace
}  // namespace shellmuscle
