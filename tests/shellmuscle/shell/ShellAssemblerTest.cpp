#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/material/StVenantKirchhoffShellMaterial.h>
#include <shellmuscle/shell/ShellDeadLoad.h>
#include <shellmuscle/shell/ShellEndMoment.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>
#include <shellmuscle/shell/ShellPressureLoad.h>

#include <gtest/gtest.h>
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

}  // namespace
}  // namespace shellmuscle
