// MuscleShell's static solves at given bone poses, without Simbody: continuation from a warm start
// and the follow-the-bones predictor with its fallback.

#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/muscle/MuscleShell.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace shellmuscle {
namespace {

constexpr double kLength_m = 0.2, kWidth_m = 0.01, kOffset_m = 0.02;

// A muscle strip from bone 0 (fixed) to bone 1, which turns about the z axis through the origin,
// kOffset_m under the middle of the strip: turning it kinks the strip over the pin.
std::unique_ptr<MuscleShell> makeStrip(bool predictor, int tryIterations = 100) {
    BSplineSurface strip = makeRectangle(kLength_m, kWidth_m, 2, 2).refine(8, 2);
    Eigen::Matrix3Xd P = strip.getControlPoints();
    for (int k = 0; k < P.cols(); ++k)
        P.col(k) = Eigen::Vector3d(P(0, k) - 0.5 * kLength_m, kOffset_m, P(1, k) - 0.5 * kWidth_m);
    strip.setControlPoints(P);
    MuscleFields fields;
    fields.setThickness_m(1e-3);
    fields.setSigmaMax_Pa(3e5);
    ShellModelOptions shell;
    shell.bending = false;
    std::vector<MuscleBoneAttachment> attachments(2);
    const ShellModel probe(strip, std::make_shared<MuscleShellMaterial>(),
                           ShellMaterialParameters{}, shell);
    for (int end = 0; end < 2; ++end) {
        attachments[end].bone = end;
        attachments[end].controlPoints =
            probe.getEdgeControlPoints(end == 0 ? ShellEdge::UMin : ShellEdge::UMax);
        for (int k : attachments[end].controlPoints)
            attachments[end].p_BQ.push_back(P.col(k));
    }
    MuscleShellOptions options;
    options.newton.residualTolerance = 1e-10;
    options.followBonesPredictor = predictor;
    options.predictorTryIterations = tryIterations;
    return std::make_unique<MuscleShell>("strip", strip, std::make_shared<MuscleShellMaterial>(),
                                         fields, shell, 2, attachments,
                                         std::vector<MuscleContactBody>{}, options);
}

BonePoses armAt(double angle_rad) {
    BonePoses X(2, Eigen::Isometry3d::Identity());
    X[1].linear() = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()).matrix();
    return X;
}

// Solves at the arm angles 0, step, 2 step, ... (n steps), each from the last solution.
Eigen::Matrix3Xd walk(MuscleShell& shell, double step, int n) {
    MuscleWarmStart start = shell.makeReferenceStart(armAt(0));
    shell.solveStatic(armAt(0), start, 0.3, 0);
    for (int i = 1; i <= n; ++i) {
        start.x_G = shell.getSolver().getPositions();
        start.X_GB = armAt(step * (i - 1));
        start.haveContactPoses = true;
        start.isReference = false;
        shell.solveStatic(armAt(step * i), start, 0.3, 0.01 * i);
    }
    return shell.getSolver().getPositions();
}

TEST(MuscleShell, PredictorFallsBackAndKeepsTheSolutions) {
    // a predicted start given a single Newton iteration fails: every sub-step is solved again
    // from the unpredicted start, with the same result
    auto with = makeStrip(true, 1), without = makeStrip(false);
    const Eigen::Matrix3Xd a = walk(*with, 0.1, 10), b = walk(*without, 0.1, 10);
    EXPECT_GT(with->getNumPredictorFallbacks(), 5);
    EXPECT_EQ(without->getNumPredictorFallbacks(), 0);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9);
    // with its default try the predicted starts converge to the same solutions
    auto predicted = makeStrip(true);
    EXPECT_LT((walk(*predicted, 0.1, 10) - b).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(MuscleShell, LargePoseJumpIsContinuedToTheSameSolution) {
    auto jump = makeStrip(true), steps = makeStrip(true);
    const MuscleStaticReport report =
        jump->solveStatic(armAt(1.0), jump->makeReferenceStart(armAt(0)), 0.3, 0);
    EXPECT_GT(report.continuationSteps, 1);
    EXPECT_LT((walk(*steps, 0.1, 10) - jump->getSolver().getPositions()).cwiseAbs().maxCoeff(),
              1e-9);
}

TEST(MuscleShell, FailedSolveNamesTheMuscleAndTime) {
    auto shell = makeStrip(false);
    // a pose that stretches the strip beyond any equilibrium within the solver's few iterations
    shell->updSolver().updOptions().maxIterations = 1;
    shell->updSolver().updOptions().maxStepHalvings = 0;
    BonePoses X = armAt(0);
    X[1].translation() = Eigen::Vector3d(0.05, 0, 0);
    try {
        shell->solveStatic(X, shell->makeReferenceStart(armAt(0)), 0.3, 1.25);
        FAIL() << "the solve did not fail";
    } catch (const ConvergenceError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("'strip'"), std::string::npos) << what;
        EXPECT_NE(what.find("t = 1.25"), std::string::npos) << what;
    }
    EXPECT_THROW(shell->solveStatic(BonePoses(1), shell->makeReferenceStart(armAt(0)), 0.3, 0),
                 Error);
}

}  // namespace
}  // namespace shellmuscle
