// The per-iteration path of ShellContactTerm (addContribution with tangent, calcResults) does
// not allocate once its caches are sized: counted by replacing the global operator new in this
// test executable.

#include <shellmuscle/contact/CylinderContactSurface.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/contact/SphereContactSurface.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>

#include <gtest/gtest.h>
#include <support/CountingOperatorNew.h>

namespace shellmuscle {
namespace {

TEST(ShellContactAllocation, EvaluationDoesNotAllocateAfterTheFirstCall) {
    ShellMaterialParameters parameters;
    parameters.thickness_m = 2e-3;
    ShellModelOptions options;
    options.bending = false;
    const ShellModel model(makeRectangle(0.1, 0.1, 2, 2).refine(4, 4),
                           std::make_shared<NeoHookeanShellMaterial>(1e5), parameters, options);
    Eigen::Matrix3Xd x = model.getReferenceControlPoints();
    const SphereContactSurface sphere(0.2);
    const CylinderContactSurface cylinder(0.05);
    ShellContactOptions contact;
    contact.stiffness_Pa_per_m = 1e6;
    contact.smoothingWidth_m = 1e-3;
    contact.sidePointsPerElement = 3;  // built on the first call, reused after it
    ShellContactTerm term(contact);
    term.addBody(&sphere, 1e-3, "sphere");
    term.addBody(&cylinder, 1e-3, "cylinder");
    term.setBodyPose(0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.05, -0.1985));
    term.setBodyPose(1, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.02, 0.05, -0.049));

    const ShellCouplingGraph graph(model, {});
    double energy = 0;
    bool valid = true;
    Eigen::Matrix3Xd gradient = Eigen::Matrix3Xd::Zero(3, x.cols());
    std::vector<Eigen::Matrix3d> blocks(graph.getNumPairs(), Eigen::Matrix3d::Zero());
    ShellTermOutput out(graph, energy, gradient, blocks, valid);
    const ShellTermInput in{model, x, 1.0, true};
    term.addContribution(in, out);  // sizes the caches
    term.calcResults(model, x);
    term.checkpoint();
    ASSERT_GT(term.getNumActivePoints(), 0);

    // The counter counts (an explicit call cannot be elided).
    const long start = test::getNumAllocations();
    ::operator delete(::operator new(16));
    ASSERT_EQ(test::getNumAllocations() - start, 1);

    const long before = test::getNumAllocations();
    for (int i = 0; i < 5; ++i) {
        x(2, 7) += 1e-5;
        term.addContribution(in, out);
        term.commit(in);
        term.checkpoint();
        term.rollback();
    }
    EXPECT_EQ(test::getNumAllocations() - before, 0);
    EXPECT_TRUE(valid);
}

}  // namespace
}  // namespace shellmuscle
