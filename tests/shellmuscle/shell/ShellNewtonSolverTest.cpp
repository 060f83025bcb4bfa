#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/material/StVenantKirchhoffShellMaterial.h>
#include <shellmuscle/shell/ShellDeadLoad.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>
#include <shellmuscle/shell/ShellPressureLoad.h>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {
namespace {

std::shared_ptr<ShellMaterial> makeMaterial(bool neoHookean) {
    if (neoHookean)
        return std::make_shared<NeoHookeanShellMaterial>(4e5, 3);
    return std::make_shared<StVenantKirchhoffShellMaterial>(1.2e6, 0.3);
}

ShellMaterialParameters thickness(double t) {
    ShellMaterialParameters p;
    p.thickness_m = t;
    return p;
}

// ---- Rigid-body motion ---------------------------------------------------------------------

class RigidBodyMotion : public ::testing::TestWithParam<std::pair<bool, bool>> {};

TEST_P(RigidBodyMotion, GivesZeroResidualAndEnergy) {
    const bool neoHookean = GetParam().first, bending = GetParam().second;
    ShellModelOptions options;
    options.bending = bending;
    ShellModel model(makeSpherePatch(2.0, 0.3, 1.2, 0.1, 1.3).refine(3, 3),
                     makeMaterial(neoHookean), thickness(0.05), options);
    const Eigen::Matrix3Xd X = model.getReferenceControlPoints();
    ShellNewtonSolver solver(
        std::move(model),
        ShellDofMap(ShellModel(makeSpherePatch(2.0, 0.3, 1.2, 0.1, 1.3).refine(3, 3),
                               makeMaterial(neoHookean), thickness(0.05), options)));
    // A 1 % stretch sets the force scale the rigid motion is compared with.
    solver.setPositions(1.01 * X);
    solver.assemble(false);
    const double scale = solver.getResidual().norm();
    ASSERT_GT(scale, 0.0);

    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -1, 0.5).normalized()).toRotationMatrix();
    const Eigen::Matrix3Xd moved = (R * X).colwise() + Eigen::Vector3d(0.7, -3, 12);
    solver.setPositions(moved);
    const ShellAssemblyResult result = solver.assemble(true);
    EXPECT_TRUE(result.valid);
    EXPECT_LT(solver.getResidual().norm(), 1e-9 * scale);
    EXPECT_LT(std::abs(result.energy), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Materials, RigidBodyMotion,
                         ::testing::Values(std::make_pair(false, true),
                                           std::make_pair(false, false), std::make_pair(true, true),
                                           std::make_pair(true, false)));

// ---- Patch test ---------------------------------------------------------------------------

// A flat plate with a distorted (non-uniform) parametrisation, pulled by a uniform dead edge
// traction: the exact solution is a homogeneous uniaxial stretch with lambda1 (lambda1^2 - 1)/2 E
// = P and lambda2^2 = 1 - 2 nu E11 (St.Venant-Kirchhoff, S22 = 0), so every control point maps by
// x = F X and the resultant is n = t S everywhere.
TEST(ShellPatchTest, UniformTractionGivesExactHomogeneousStretch) {
    const double Lx = 2.0, Ly = 1.0, E = 1e6, nu = 0.3, t = 0.01, P = 2e4;
    BSplineSurface surface = makeRectangle(Lx, Ly, 3, 3).refine(3, 2);
    Eigen::Matrix3Xd P0 = surface.getControlPoints();
    for (int j = 1; j + 1 < surface.getNumV(); ++j)
        for (int i = 1; i + 1 < surface.getNumU(); ++i) {
            const int k = surface.index(i, j);
            P0(0, k) += 0.05 * std::sin(1.7 * k);
            P0(1, k) += 0.04 * std::cos(2.3 * k);
        }
    surface.setControlPoints(P0);
    ShellModel model(surface, std::make_shared<StVenantKirchhoffShellMaterial>(E, nu),
                     thickness(t));
    ShellDofMap dofs(model);
    dofs.fixEdge(model, ShellEdge::UMin, {true, false, false});
    dofs.fixEdge(model, ShellEdge::VMin, {false, true, false});
    for (int k = 0; k < model.getNumControlPoints(); ++k)
        dofs.fix(k, 2);
    ShellNewtonSolver solver(std::move(model), std::move(dofs));
    auto traction = std::make_shared<ShellDeadLoad>();
    traction->addEdgeForce(solver.getModel(), ShellEdge::UMax, Eigen::Vector3d(P * t, 0, 0));
    solver.addTerm(traction);
    const ShellNewtonReport report = solver.solve(1.0);
    EXPECT_TRUE(report.converged);

    // Exact stretch: Newton on lambda (lambda^2 - 1)/2 E = P.
    double lambda1 = 1.0;
    for (int i = 0; i < 50; ++i)
        lambda1 -= (0.5 * lambda1 * (lambda1 * lambda1 - 1) * E - P) /
                   (0.5 * (3 * lambda1 * lambda1 - 1) * E);
    const double E11 = 0.5 * (lambda1 * lambda1 - 1);
    const double lambda2 = std::sqrt(1 - 2 * nu * E11);
    const Eigen::Vector3d F(lambda1, lambda2, 1.0);
    const Eigen::Matrix3Xd& X = solver.getModel().getReferenceControlPoints();
    double maxPositionError = 0;
    for (int k = 0; k < X.cols(); ++k)
        maxPositionError = std::max(
            maxPositionError, (solver.getPositions().col(k) - F.cwiseProduct(X.col(k))).norm());
    EXPECT_LT(maxPositionError, 1e-10 * Lx);

    // Resultants at every quadrature point: n^ab A_a A_b = t S, S = diag(E E11, 0).
    const ShellModel& m = solver.getModel();
    ShellKinematics kinematics(m.getNumElementControlPoints());
    Eigen::Matrix3Xd xe(3, m.getNumElementControlPoints());
    double maxStressError = 0;
    for (int q = 0; q < m.getNumQuadraturePoints(); ++q) {
        const ShellQuadraturePoint& point = m.getQuadraturePoint(q);
        const int* cps = m.getElementControlPoints(point.element);
        for (int c = 0; c < m.getNumElementControlPoints(); ++c)
            xe.col(c) = solver.getPositions().col(cps[c]);
        kinematics.calc(m.getBasis(q), xe, true);
        ShellSectionState state;
        state.A = point.A;
        state.B = point.B;
        state.setCurrent(kinematics.getGeometry().metric, kinematics.getGeometry().curvature);
        ShellSectionResponse response;
        m.getMaterial().calcSectionResponse(state, m.getParameters(q), false, response);
        const Eigen::Matrix3d n =
            response.n[0] * point.A1 * point.A1.transpose() +
            response.n[1] * point.A2 * point.A2.transpose() +
            response.n[2] * (point.A1 * point.A2.transpose() + point.A2 * point.A1.transpose());
        Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
        expected(0, 0) = t * E * E11;
        maxStressError = std::max(maxStressError, (n - expected).lpNorm<Eigen::Infinity>());
    }
    EXPECT_LT(maxStressError, 1e-8 * t * E * E11);
}

// ---- Symmetry -----------------------------------------------------------------------------

// Mid-span deflection of a plate clamped at x = 0 and x = 2 L under a uniform load, from the full
// model, from the half model with a symmetry plane at x = L, and from the half model rotated by
// 30 degrees about z (oblique symmetry plane: rotated control-point frames).
double calcPlateDeflection(bool half, double rotation, bool nonlinear) {
    const double L = 1.0, b = 0.5, q = 2.0;
    const int elementsU = half ? 4 : 8;
    BSplineSurface surface = makeRectangle(half ? L : 2 * L, b, 2, 2).refine(elementsU, 2);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(rotation, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    surface.setControlPoints(R * surface.getControlPoints());
    ShellModel model(surface, makeMaterial(false), thickness(0.02));
    ShellDofMap dofs(model);
    dofs.clampEdge(model, ShellEdge::UMin);
    if (half)
        dofs.applySymmetryPlane(model, ShellEdge::UMax, R * Eigen::Vector3d::UnitX());
    else
        dofs.clampEdge(model, ShellEdge::UMax);
    ShellNewtonSolver solver(std::move(model), std::move(dofs));
    auto load = std::make_shared<ShellDeadLoad>();
    load->addAreaForce(solver.getModel(), Eigen::Vector3d(0, 0, -q));
    solver.addTerm(load);
    if (nonlinear)
        solver.solve(1.0);
    else
        solver.solveLinear(1.0);
    const Eigen::Matrix3Xd& x = solver.getPositions();
    const double uMid = half ? 1.0 : 0.5;
    return -solver.getModel().getReferenceSurface().calcDerivatives(uMid, 0.5, x).x[2];
}

TEST(ShellSymmetry, HalfModelMatchesFullModel) {
    for (bool nonlinear : {false, true}) {
        const double full = calcPlateDeflection(false, 0.0, nonlinear);
        const double half = calcPlateDeflection(true, 0.0, nonlinear);
        const double rotated = calcPlateDeflection(true, M_PI / 6, nonlinear);
        EXPECT_GT(full, 0.0);
        // Degree 2: the symmetric subspace of the full C1 space is exactly the half space with
        // the symmetry constraint, so the results agree to round-off. (From degree 3 on, the
        // antisymmetric in-plane component would also need u'' = 0 on the plane, and nonlinear
        // results then differ by the discretisation error.)
        EXPECT_NEAR(half, full, 1e-8 * full) << (nonlinear ? "nonlinear" : "linear");
        EXPECT_NEAR(rotated, full, 1e-8 * full) << (nonlinear ? "nonlinear" : "linear");
    }
}

// ---- Constraints, reactions, warm start, failure ------------------------------------------

struct Strip {
    std::unique_ptr<ShellNewtonSolver> solver;
    std::shared_ptr<ShellDeadLoad> load;
    int tipA, tipB;
};

// A cantilever strip along x, clamped at x = 0, with a dead load on one tip corner.
Strip makeStrip(double force) {
    ShellModel model(makeRectangle(4.0, 1.0, 2, 2).refine(6, 2), makeMaterial(false),
                     thickness(0.05));
    ShellDofMap dofs(model);
    dofs.clampEdge(model, ShellEdge::UMin);
    const std::vector<int> tip = model.getEdgeControlPoints(ShellEdge::UMax, 0);
    Strip strip;
    strip.tipA = tip.front();
    strip.tipB = tip.back();
    dofs.tieComponent(strip.tipA, 2, strip.tipB, 2);
    strip.solver = std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs));
    strip.load = std::make_shared<ShellDeadLoad>();
    strip.load->addControlPointForce(strip.tipA, Eigen::Vector3d(0, 0, force));
    strip.solver->addTerm(strip.load);
    return strip;
}

TEST(ShellNewtonSolver, FixedStayTiedMoveTogetherReactionsBalanceLoads) {
    Strip strip = makeStrip(5.0);
    ShellNewtonSolver& solver = *strip.solver;
    const ShellNewtonReport report = solver.solve(1.0);
    ASSERT_TRUE(report.converged);
    EXPECT_GT(report.iterations, 1);  // nonlinear: large deflection
    const Eigen::Matrix3Xd& x = solver.getPositions();
    const Eigen::Matrix3Xd& X = solver.getModel().getReferenceControlPoints();
    const double wA = x(2, strip.tipA) - X(2, strip.tipA);
    const double wB = x(2, strip.tipB) - X(2, strip.tipB);
    EXPECT_GT(wA, 0.1);
    EXPECT_NEAR(wA, wB, 1e-12);
    Eigen::Vector3d reaction = Eigen::Vector3d::Zero();
    for (int row = 0; row < 2; ++row)
        for (int k : solver.getModel().getEdgeControlPoints(ShellEdge::UMin, row)) {
            EXPECT_EQ((x.col(k) - X.col(k)).norm(), 0.0);
            reaction += solver.getFullGradient().col(k);
        }
    // The supports exert the gradient at the fixed points on the shell: it balances the load.
    EXPECT_LT((reaction + strip.load->calcTotalForce()).norm(), 1e-6);
}

TEST(ShellNewtonSolver, WarmStartAndPrescribedMotion) {
    // A neo-Hookean membrane clamped on two opposite edges; one edge is moved.
    ShellModelOptions options;
    options.bending = false;
    ShellModel model(makeRectangle(0.1, 0.04, 2, 2).refine(6, 4),
                     std::make_shared<NeoHookeanShellMaterial>(1e4), thickness(1e-3), options);
    ShellDofMap dofs(model);
    dofs.fixEdge(model, ShellEdge::UMin, {true, true, true});
    dofs.fixEdge(model, ShellEdge::UMax, {true, true, true});
    // A flat, unstressed membrane has no out-of-plane stiffness: keep it in its plane.
    for (int k = 0; k < model.getNumControlPoints(); ++k)
        dofs.fix(k, 2);
    const std::vector<int> moving = model.getEdgeControlPoints(ShellEdge::UMax, 0);
    ShellNewtonSolver solver(std::move(model), std::move(dofs));
    // Stretch by 20 % with a little shear.
    const Eigen::Matrix3Xd X = solver.getModel().getReferenceControlPoints();
    for (int k : moving)
        solver.updDofMap().setPrescribedPosition(k, X.col(k) + Eigen::Vector3d(0.02, 0.005, 0.0));
    ShellNewtonReport first = solver.solve(1.0);
    EXPECT_TRUE(first.converged);
    for (int k : moving)
        EXPECT_LT(
            (solver.getPositions().col(k) - X.col(k) - Eigen::Vector3d(0.02, 0.005, 0)).norm(),
            1e-15);
    // Nothing changed: converged without an iteration.
    EXPECT_EQ(solver.solve(1.0).iterations, 0);
    // A small move needs only a few warm-started iterations.
    for (int k : moving)
        solver.updDofMap().setPrescribedPosition(k, X.col(k) + Eigen::Vector3d(0.0205, 0.005, 0));
    const ShellNewtonReport warm = solver.solve(1.0);
    EXPECT_LE(warm.iterations, 4);
    EXPECT_LT(warm.iterations, first.iterations);
}

TEST(ShellNewtonSolver, TangentReuseConvergesToTheSameSolution) {
    // Same warm-started sequence of motions with full and with modified Newton.
    Eigen::Matrix3Xd results[2];
    int factorizations[2] = {0, 0}, iterations[2] = {0, 0};
    for (int reuse = 0; reuse < 2; ++reuse) {
        Strip strip = makeStrip(0.5);
        ShellNewtonSolver& solver = *strip.solver;
        solver.updOptions().reuseTangent = reuse != 0;
        solver.solve(1.0);
        const Eigen::Matrix3Xd X = solver.getModel().getReferenceControlPoints();
        for (int step = 1; step <= 5; ++step)
            for (int k : solver.getModel().getEdgeControlPoints(ShellEdge::UMin, 0)) {
                solver.updDofMap().setPrescribedPosition(
                    k, X.col(k) + Eigen::Vector3d(0, 0, 1e-3 * step));
                const ShellNewtonReport report = solver.solve(1.0);
                factorizations[reuse] += report.factorizations;
                iterations[reuse] += report.iterations;
            }
        results[reuse] = solver.getPositions();
    }
    EXPECT_LT((results[0] - results[1]).lpNorm<Eigen::Infinity>(), 1e-7);
    EXPECT_EQ(factorizations[0], iterations[0]);
    EXPECT_LT(factorizations[1], iterations[1]);
}

TEST(ShellNewtonSolver, PrescribedMotionPredictorMovesFreePoints) {
    // A rigid translation of every clamped point is met by the predictor exactly: the free
    // points follow and Newton has nothing left to do.
    Strip strip = makeStrip(0.0);
    ShellNewtonSolver& solver = *strip.solver;
    const Eigen::Matrix3Xd X = solver.getModel().getReferenceControlPoints();
    for (int row = 0; row < 2; ++row)
        for (int k : solver.getModel().getEdgeControlPoints(ShellEdge::UMin, row))
            solver.updDofMap().setPrescribedPosition(k, X.col(k) + Eigen::Vector3d(0.1, 0.2, 0.3));
    const ShellNewtonReport report = solver.solve(1.0);
    EXPECT_EQ(report.iterations, 1);
    for (int k = 0; k < X.cols(); ++k)
        EXPECT_LT((solver.getPositions().col(k) - X.col(k) - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(),
                  1e-12);
}

TEST(ShellNewtonSolver, MinimumForceScaleSetsTheResidualTolerance) {
    // the loaded strip at its reference: |r| = the load. A force-scale floor far above the
    // strip's own forces accepts that state as converged, the plain relative criterion does not
    for (int floor = 0; floor < 2; ++floor) {
        Strip strip = makeStrip(0.5);
        ShellNewtonSolver& solver = *strip.solver;
        solver.setLoadFactor(1.0);
        solver.assemble(false);
        const double r0 = solver.getResidual().norm();
        ASSERT_GT(r0, 0.0);
        if (floor)
            solver.updOptions().minForceScale_N = 2 * r0 / solver.getOptions().residualTolerance;
        const ShellNewtonReport report = solver.solve(1.0);
        ASSERT_TRUE(report.converged);
        if (floor) {
            EXPECT_EQ(report.iterations, 0);
            EXPECT_NEAR(report.forceScale, 2 * r0 / solver.getOptions().residualTolerance,
                        1e-9 * report.forceScale);
        } else {
            EXPECT_GT(report.iterations, 0);
        }
    }
}

TEST(ShellNewtonSolver, NonConvergenceThrowsAndKeepsState) {
    Strip strip = makeStrip(5.0);
    ShellNewtonSolver& solver = *strip.solver;
    solver.solve(0.2);
    const Eigen::Matrix3Xd before = solver.getPositions();
    solver.updOptions().maxIterations = 1;
    solver.updOptions().maxStepHalvings = 2;
    strip.load->scale(1e3);
    try {
        solver.solve(1.0);
        FAIL() << "expected a ConvergenceError";
    } catch (const ConvergenceError& e) {
        EXPECT_GT(e.getIterations(), 0);
        EXPECT_GT(e.getResidualNorm(), 0.0);
        EXPECT_NE(std::string(e.what()).find("last failure: the iteration limit (1) was reached"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ((solver.getPositions() - before).norm(), 0.0);
    EXPECT_EQ(solver.getLoadFactor(), 0.2);
}

// A start state no Newton step can leave (every free control point on one spot: the surface has
// no tangent plane) fails without an iteration, and the error says why.
TEST(ShellNewtonSolver, InvalidStartStateIsNamedInTheError) {
    Strip strip = makeStrip(5.0);
    ShellNewtonSolver& solver = *strip.solver;
    solver.updOptions().maxStepHalvings = 0;
    Eigen::Matrix3Xd collapsed = solver.getPositions();
    for (int k = 0; k < collapsed.cols(); ++k)
        collapsed.col(k) = collapsed.col(0);
    solver.setPositions(collapsed);  // the clamped edge keeps its place
    const Eigen::Matrix3Xd start = solver.getPositions();
    try {
        solver.solve(1.0);
        FAIL() << "expected a ConvergenceError";
    } catch (const ConvergenceError& e) {
        EXPECT_EQ(e.getIterations(), 0);
        EXPECT_NE(std::string(e.what()).find("last failure: an invalid state"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ((solver.getPositions() - start).norm(), 0.0);
}

TEST(ShellNewtonSolver, FollowerPressureUsesLU) {
    ShellModelOptions options;
    options.bending = false;
    ShellModel model(makeSpherePatch(1.0, 0.0, M_PI / 2, 0.0, M_PI / 2).refine(2, 2),
                     std::make_shared<NeoHookeanShellMaterial>(1e3), thickness(0.01), options);
    ShellDofMap dofs(model);
    dofs.applySymmetryPlane(model, ShellEdge::VMin, Eigen::Vector3d::UnitY(), false);
    dofs.applySymmetryPlane(model, ShellEdge::VMax, Eigen::Vector3d::UnitX(), false);
    dofs.applySymmetryPlane(model, ShellEdge::UMax, Eigen::Vector3d::UnitZ(), false);
    dofs.tieEdge(model, ShellEdge::UMin);
    dofs.fix(0, 0);
    dofs.fix(0, 1);
    ShellNewtonSolver solver(std::move(model), std::move(dofs));
    solver.addTerm(std::make_shared<ShellPressureLoad>(5.0));
    const ShellNewtonReport report = solver.solve(1.0);
    EXPECT_TRUE(report.usedLU);
    EXPECT_TRUE(report.converged);
    // The pole moved up and stays on the z axis.
    EXPECT_GT(solver.getPositions()(2, 0), 1.0);
    EXPECT_NEAR(solver.getPositions()(0, 0), 0.0, 1e-14);
}

// The frozen pressure forces are what the follower pressure applies at load factor 1: minus its
// gradient at a stress-free (so internal-force-free) curved state, and p A n on a flat sheet.
TEST(ShellPressureLoad, ControlPointForcesEqualTheAppliedLoad) {
    ShellModelOptions options;
    options.bending = false;
    ShellModel model(makeSpherePatch(1.0, 0.2, 1.1, 0.3, 1.4).refine(2, 2),
                     std::make_shared<NeoHookeanShellMaterial>(1e3), thickness(0.01), options);
    const auto load = std::make_shared<ShellPressureLoad>(7.0);
    const Eigen::Matrix3Xd forces =
        load->calcControlPointForces(model, model.getReferenceControlPoints());
    ShellDofMap dofs(model);
    ShellNewtonSolver solver(ShellModel(model), std::move(dofs));
    solver.addTerm(load);
    solver.setLoadFactor(1.0);
    solver.assemble(false);
    ASSERT_GT(forces.norm(), 0.0);
    EXPECT_LT((solver.getFullGradient() + forces).norm(), 1e-12 * forces.norm());

    ShellModel flat(makeRectangle(0.3, 0.2, 2, 2).refine(1, 2),
                    std::make_shared<NeoHookeanShellMaterial>(1e3), thickness(0.01), options);
    const Eigen::Matrix3Xd f =
        ShellPressureLoad(5.0).calcControlPointForces(flat, flat.getReferenceControlPoints());
    const Eigen::Vector3d total = f.rowwise().sum();
    EXPECT_NEAR(std::abs(total.z()), 5.0 * 0.3 * 0.2, 1e-12);
    EXPECT_NEAR(total.head<2>().norm(), 0.0, 1e-12);
    EXPECT_THROW(ShellPressureLoad(5.0).calcControlPointForces(flat, Eigen::Matrix3Xd(3, 2)),
                 Error);
}

// ---- Indefinite tangents ---------------------------------------------------------------------

// A double well c (z^2 - h^2)^2 on the out-of-plane coordinate of every free control point: at
// z = 0 the energy has a maximum along z, at |z| = h its minima.
class DoubleWellTerm : public ShellEnergyTerm {
public:
    DoubleWellTerm(std::vector<int> points, double c, double h)
        : m_points(std::move(points)), m_c(c), m_h(h) {}
    std::string getName() const override { return "double well"; }
    void addContribution(const ShellTermInput& in, ShellTermOutput& out) const override {
        for (int k : m_points) {
            const double z = in.x_G(2, k), s = z * z - m_h * m_h;
            out.addEnergy(m_c * s * s);
            out.addGradient(k, Eigen::Vector3d(0, 0, 4 * m_c * z * s));
            if (in.wantTangent) {
                Eigen::Matrix3d K = Eigen::Matrix3d::Zero();
                K(2, 2) = 4 * m_c * (3 * z * z - m_h * m_h);
                out.addTangent(k, k, K);
            }
        }
    }

private:
    std::vector<int> m_points;
    double m_c, m_h;
};

// From a state just off the energy maximum, plain Newton converges to that stationary point (its
// tangent has negative pivots); with modifyIndefiniteTangent the shifted steps descend into the
// wells, and the last steps are pure Newton steps on a positive definite tangent.
TEST(ShellNewtonSolver, ModifiedIndefiniteTangentDescendsToAMinimum) {
    const double h = 1e-3;
    double energy[2], minEigenvalue[2];
    int shifted[2];
    for (int modify = 0; modify < 2; ++modify) {
        ShellModelOptions options;
        options.bending = false;
        ShellModel model(makeRectangle(0.1, 0.04, 2, 2).refine(4, 2),
                         std::make_shared<NeoHookeanShellMaterial>(1e4), thickness(1e-3), options);
        ShellDofMap dofs(model);
        dofs.fixEdge(model, ShellEdge::UMin, {true, true, true});
        dofs.fixEdge(model, ShellEdge::UMax, {true, true, true});
        std::vector<int> free;
        for (int k = 0; k < model.getNumControlPoints(); ++k)
            if (!dofs.isFixed(k, 2))
                free.push_back(k);
        ASSERT_FALSE(free.empty());
        Eigen::Matrix3Xd x = model.getReferenceControlPoints();
        ShellNewtonOptions newton;
        newton.lineSearch = ShellLineSearch::Backtracking;
        newton.modifyIndefiniteTangent = modify != 0;
        newton.residualTolerance = 1e-10;
        newton.maxIterations = 60;
        ShellNewtonSolver solver(std::move(model), std::move(dofs), newton);
        solver.addTerm(std::make_shared<DoubleWellTerm>(free, 1e6, h));
        for (size_t i = 0; i < free.size(); ++i)
            x(2, free[i]) = 1e-3 * h * (i % 2 ? 1.0 : -0.5);
        solver.setPositions(x);
        const ShellNewtonReport report = solver.solve(1.0);
        ASSERT_TRUE(report.converged);
        shifted[modify] = report.shiftedFactorizations;
        energy[modify] = solver.assemble(true).energy;
        minEigenvalue[modify] =
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(solver.calcDenseTangent())
                .eigenvalues()
                .minCoeff();
        if (modify) {
            // in the wells (the membrane's stretch pulls them in by a few micrometres)
            for (int k : free) {
                EXPECT_GT(std::abs(solver.getPositions()(2, k)), 0.99 * h);
                EXPECT_LT(std::abs(solver.getPositions()(2, k)), h);
            }
            // the final iterations were unshifted Newton steps
            EXPECT_LT(report.shiftedFactorizations, report.factorizations);
        }
    }
    EXPECT_EQ(shifted[0], 0);
    EXPECT_GT(shifted[1], 0);
    EXPECT_LT(minEigenvalue[0], 0.0);  // plain Newton: the maximum
    EXPECT_GT(minEigenvalue[1], 0.0);  // modified: a minimum
    EXPECT_LT(energy[1], energy[0] - 0.5 * 1e6 * h * h * h * h);
}

}  // namespace
}  // namespace shellmuscle
