#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/StVenantKirchhoffShellMaterial.h>
#include <shellmuscle/shell/ShellEndMoment.h>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <memory>

namespace shellmuscle {
namespace {

ShellModel makeStripModel() {
    ShellMaterialParameters params;
    params.thickness_m = 0.1;
    return ShellModel(makeRectangle(4.0, 1.0, 2, 2).refine(4, 2),
                      std::make_shared<StVenantKirchhoffShellMaterial>(1e6, 0.0), params);
}

// Rotates the two tip rows rigidly about the y axis through the second row by `angle`.
Eigen::Matrix3Xd rotateTip(const ShellModel& model, double angle) {
    Eigen::Matrix3Xd x = model.getReferenceControlPoints();
    const std::vector<int> outer = model.getEdgeControlPoints(ShellEdge::UMax, 0);
    const std::vector<int> inner = model.getEdgeControlPoints(ShellEdge::UMax, 1);
    // Positive angle about -y turns +x towards +z.
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(angle, -Eigen::Vector3d::UnitY()).toRotationMatrix();
    for (size_t j = 0; j < outer.size(); ++j)
        x.col(outer[j]) = x.col(inner[j]) + R * (x.col(outer[j]) - x.col(inner[j]));
    return x;
}

TEST(ShellEndMoment, AngleIsUnwrappedOverSeveralTurnsAndRollsBack) {
    const ShellModel model = makeStripModel();
    ShellEndMoment moment(model, ShellEdge::UMax, -Eigen::Vector3d::UnitY(), 2.0);
    EXPECT_NEAR(moment.calcMeanAngle(model.getReferenceControlPoints()), 0.0, 1e-15);
    moment.checkpoint();
    const double step = 0.4 * M_PI;
    for (int i = 1; i <= 8; ++i) {  // 3.2 pi in total
        const Eigen::Matrix3Xd x = rotateTip(model, i * step);
        EXPECT_NEAR(moment.calcMeanAngle(x), i * step, 1e-12);
        moment.commit(ShellTermInput{model, x, 1.0, false});
    }
    // Energy of the potential -M theta at the committed state.
    const Eigen::Matrix3Xd x = rotateTip(model, 8 * step);
    std::vector<Eigen::Matrix3d> blocks;
    ShellCouplingGraph graph(model, {});
    blocks.assign(graph.getNumPairs(), Eigen::Matrix3d::Zero());
    double energy = 0;
    bool valid = true;
    Eigen::Matrix3Xd gradient = Eigen::Matrix3Xd::Zero(3, model.getNumControlPoints());
    ShellTermOutput out(graph, energy, gradient, blocks, valid);
    moment.addContribution(ShellTermInput{model, x, 0.5, false}, out);
    EXPECT_NEAR(energy, -0.5 * 2.0 * 8 * step, 1e-12);
    // Back to the checkpoint: the reference direction is the undeformed one again.
    moment.rollback();
    EXPECT_NEAR(moment.calcMeanAngle(model.getReferenceControlPoints()), 0.0, 1e-15);
    EXPECT_THROW(ShellEndMoment(model, ShellEdge::UMax, Eigen::Vector3d::UnitX(), 1.0), Error);
}

}  // namespace
}  // namespace shellmuscle
