#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/StVenantKirchhoffShellMaterial.h>
#include <shellmuscle/shell/ShellDofMap.h>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <memory>

namespace shellmuscle {
namespace {

constexpr double kExact = 1e-14;

ShellModel makePlate(int numElements = 3) {
    ShellMaterialParameters params;
    params.thickness_m = 0.01;
    return ShellModel(makeRectangle(2.0, 1.0, 2, 2).refine(numElements, numElements),
                      std::make_shared<StVenantKirchhoffShellMaterial>(1e6, 0.3), params);
}

TEST(ShellDofMap, AllFreeByDefault) {
    const ShellModel model = makePlate();
    const ShellDofMap dofs(model);
    EXPECT_EQ(dofs.getNumFreeDofs(), 3 * model.getNumControlPoints());
    EXPECT_EQ(dofs.getNumFixedValues(), 0);
    EXPECT_EQ(dofs.getDof(0, 0), 0);
    EXPECT_EQ(dofs.getDof(1, 2), 5);
}

TEST(ShellDofMap, ClampFixesTwoRows) {
    const ShellModel model = makePlate();
    ShellDofMap dofs(model);
    const int revision = dofs.getTopologyRevision();
    dofs.clampEdge(model, ShellEdge::VMin);
    EXPECT_GT(dofs.getTopologyRevision(), revision);
    const int nu = model.getNumU();
    EXPECT_EQ(dofs.getNumFreeDofs(), 3 * (model.getNumControlPoints() - 2 * nu));
    for (int i = 0; i < nu; ++i)
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(dofs.isFixed(i, c));
            EXPECT_TRUE(dofs.isFixed(i + nu, c));
            EXPECT_FALSE(dofs.isFixed(i + 2 * nu, c));
        }
}

TEST(ShellDofMap, PositionsRoundTripWithFramesTiesAndPrescribedValues) {
    const ShellModel model = makePlate();
    ShellDofMap dofs(model);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
    dofs.setFrame(5, R);
    dofs.setFrame(6, R);
    dofs.tieComponent(5, 1, 6, 1);
    dofs.setPrescribedDisplacement(5, 2, 0.125);
    dofs.tie(0, 1);
    dofs.fix(3, 0);
    const int n = dofs.getNumFreeDofs();
    // One tie of a component, one prescribed, one tie of a point (3), one fixed component.
    EXPECT_EQ(n, 3 * model.getNumControlPoints() - 1 - 1 - 3 - 1);
    EXPECT_EQ(dofs.getDof(5, 1), dofs.getDof(6, 1));
    EXPECT_EQ(dofs.getDof(0, 2), dofs.getDof(1, 2));

    Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -0.3, 0.7);
    Eigen::Matrix3Xd x;
    dofs.calcPositions(q, dofs.getPrescribedValues(), x);
    const Eigen::Matrix3Xd& X = model.getReferenceControlPoints();
    // Tied: equal displacement along the shared axis; fixed: prescribed value.
    EXPECT_NEAR((R.transpose() * (x.col(5) - X.col(5)))[1],
                (R.transpose() * (x.col(6) - X.col(6)))[1], kExact);
    EXPECT_NEAR((R.transpose() * (x.col(5) - X.col(5)))[2], 0.125, kExact);
    EXPECT_LT(((x.col(0) - X.col(0)) - (x.col(1) - X.col(1))).norm(), kExact);
    EXPECT_NEAR(x(0, 3), X(0, 3), kExact);

    Eigen::VectorXd q2, fixed2;
    dofs.calcDisplacements(x, q2, fixed2);
    EXPECT_LT((q2 - q).lpNorm<Eigen::Infinity>(), kExact);
    EXPECT_LT((fixed2 - dofs.getPrescribedValues()).lpNorm<Eigen::Infinity>(), kExact);

    // Increments move tied slots together and never touch fixed ones.
    Eigen::Matrix3Xd y = x;
    dofs.addIncrement(Eigen::VectorXd::Ones(n), 0.5, y);
    EXPECT_NEAR(y(0, 3), X(0, 3), kExact);
    EXPECT_LT(((y.col(0) - x.col(0)) - (y.col(1) - x.col(1))).norm(), kExact);

    // The reduction is the transpose of the increment map: <T^T g, dq> = <g, T dq>.
    Eigen::Matrix3Xd g = Eigen::Matrix3Xd::Random(3, model.getNumControlPoints());
    Eigen::VectorXd r;
    dofs.reduce(g, r);
    const Eigen::VectorXd dq = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
    Eigen::Matrix3Xd moved = x;
    dofs.addIncrement(dq, 1.0, moved);
    EXPECT_NEAR(r.dot(dq), (g.array() * (moved - x).array()).sum(), 1e-12);
}

TEST(ShellDofMap, PrescribedValueChangeKeepsTopology) {
    const ShellModel model = makePlate();
    ShellDofMap dofs(model);
    dofs.setPrescribedPosition(4, Eigen::Vector3d(1, 2, 3));
    const int n = dofs.getNumFreeDofs();
    const int revision = dofs.getTopologyRevision();
    dofs.setPrescribedPosition(4, Eigen::Vector3d(1, 2, 4));
    EXPECT_EQ(dofs.getTopologyRevision(), revision);
    EXPECT_EQ(dofs.getNumFreeDofs(), n);
    Eigen::Matrix3Xd x;
    dofs.calcPositions(Eigen::VectorXd::Zero(n), dofs.getPrescribedValues(), x);
    EXPECT_LT((x.col(4) - Eigen::Vector3d(1, 2, 4)).norm(), kExact);
}

TEST(ShellDofMap, SymmetryPlaneWithObliqueNormalUsesFrames) {
    const ShellModel model = makePlate();
    ShellDofMap dofs(model);
    const Eigen::Vector3d normal = Eigen::Vector3d(1, 1, 0).normalized();
    dofs.applySymmetryPlane(model, ShellEdge::UMax, normal);
    for (int k : model.getEdgeControlPoints(ShellEdge::UMax, 0)) {
        EXPECT_TRUE(dofs.hasRotatedFrame(k));
        EXPECT_LT((dofs.getFrame(k).col(0) - normal).norm(), kExact);
        EXPECT_TRUE(dofs.isFixed(k, 0));
        EXPECT_FALSE(dofs.isFixed(k, 1));
    }
    const auto row0 = model.getEdgeControlPoints(ShellEdge::UMax, 0);
    const auto row1 = model.getEdgeControlPoints(ShellEdge::UMax, 1);
    for (size_t j = 0; j < row0.size(); ++j) {
        EXPECT_EQ(dofs.getDof(row0[j], 1), dofs.getDof(row1[j], 1));
        EXPECT_EQ(dofs.getDof(row0[j], 2), dofs.getDof(row1[j], 2));
        EXPECT_GE(dofs.getDof(row1[j], 0), 0);
    }
}

TEST(ShellDofMap, InvalidInputThrows) {
    const ShellModel model = makePlate();
    ShellDofMap dofs(model);
    EXPECT_THROW(dofs.fix(-1, 0), Error);
    EXPECT_THROW(dofs.fix(0, 3), Error);
    EXPECT_THROW(dofs.setFrame(0, 2 * Eigen::Matrix3d::Identity()), Error);
    EXPECT_THROW(dofs.setPrescribedDisplacement(0, 0, std::nan("")), Error);
    EXPECT_THROW(dofs.applySymmetryPlane(model, ShellEdge::UMin, Eigen::Vector3d::Zero()), Error);
    // Tying components along different axes is rejected when the ties are resolved.
    dofs.tieComponent(2, 0, 3, 1);
    EXPECT_THROW(dofs.getNumFreeDofs(), Error);
}

}  // namespace
}  // namespace shellmuscle
