// ShellContactTerm against a SignedDistanceGrid of a sphere mesh: finite-difference checks of the
// contact residual and tangent on an interpolated distance field.

#include "support/ContactTermEvaluation.h"

#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <memory>

namespace shellmuscle {
namespace {

constexpr double kOffset = 1e-3;

// Largest | |grad d| - 1 | of the grid at the quadrature points in contact (what a residual built
// from the unit normal alone would get wrong).
double calcGradientNormDefect(const ShellContactTerm& term, const ShellModel& model,
                              const Eigen::Matrix3Xd& x, const SignedDistanceGrid& grid,
                              const Eigen::Matrix3d& R_GB, const Eigen::Vector3d& p_GB) {
    double defect = 0;
    const int nE = model.getNumElementControlPoints();
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q) {
        if (term.getPressures_Pa()[q] <= 0)
            continue;
        const int* cps = model.getElementControlPoints(model.getQuadraturePoint(q).element);
        Eigen::Vector3d xq = Eigen::Vector3d::Zero();
        for (int i = 0; i < nE; ++i)
            xq += model.getBasis(q)(0, i) * x.col(cps[i]);
        defect = std::max(
            defect,
            std::abs(grid.findSignedDistance(R_GB.transpose() * (xq - p_GB)).gradientNorm - 1));
    }
    return defect;
}

TEST(ShellContactGrid, ResidualAndTangentMatchFiniteDifferences) {
    // Icosphere of radius 0.05 m (5120 triangles), grid spacing 1 mm, band 6 mm.
    SignedDistanceGridOptions gridOptions;
    gridOptions.spacing_m = 1e-3;
    gridOptions.bandWidth_m = 6e-3;
    const SignedDistanceGrid grid(MeshPrimitives::makeIcosphere(0.05, 4), gridOptions);

    ShellMaterialParameters p;
    p.thickness_m = 2 * kOffset;
    ShellModelOptions modelOptions;
    modelOptions.bending = false;
    const ShellModel model(makeRectangle(0.1, 0.1, 2, 2).refine(4, 4),
                           std::make_shared<NeoHookeanShellMaterial>(1e5), p, modelOptions);
    Eigen::Matrix3Xd x = model.getReferenceControlPoints();
    for (int k = 0; k < x.cols(); ++k)
        x(2, k) += 5e-4 * std::sin(1.3 * k + 0.4);

    ShellContactOptions options;
    options.stiffness_Pa_per_m = 1e6;
    options.smoothingWidth_m = 1e-3;
    ShellContactTerm term(options);
    term.addBody(&grid, kOffset, "icosphere grid");
    const Eigen::Matrix3d R_GB =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
    const Eigen::Vector3d p_GB(0.05, 0.05, -0.05 + 0.0015);
    term.setBodyPose(0, R_GB, p_GB);
    term.calcResults(model, x);
    ASSERT_GT(term.getNumActivePoints(), 10);
    EXPECT_GT(term.getMaxPenetration_m(), 1.2 * options.smoothingWidth_m);

    const test::FiniteDifferenceErrors e = test::checkTermByFiniteDifferences(term, model, x, 1e-7);
    std::printf("grid: |grad d| at the points in contact deviates from 1 by up to %.2e\n",
                calcGradientNormDefect(term, model, x, grid, R_GB, p_GB));
    std::printf(
        "grid: gradient error %.3e of %.3e, tangent error %.3e (symmetric part %.3e, "
        "skew part of the FD tangent %.3e) of %.3e\n",
        e.gradientError, e.gradientScale, e.tangentError, e.symmetricTangentError, e.fdSkew,
        e.tangentScale);
    // The term uses grad d = |grad d| n of the interpolated field, so the residual is the exact
    // gradient of the energy; the tangent differentiates grad d by central differences (1 um step,
    // ContactSurface default), exact up to O(step^2) where no cell face lies within a step.
    EXPECT_LT(e.gradientError, 1e-6 * e.gradientScale);
    EXPECT_LT(e.tangentError, 1e-5 * e.tangentScale);
    EXPECT_LT(e.asymmetry, 1e-12 * e.tangentScale);
}

}  // namespace
}  // namespace shellmuscle
