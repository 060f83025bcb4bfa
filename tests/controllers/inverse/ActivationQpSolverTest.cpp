// The Ipopt activation QP: without bounds it equals the closed-form regularised least squares;
// with bounds its solution satisfies the KKT conditions; the TNLP's gradient and Hessian match
// finite differences of its objective; warm starts take fewer iterations; bad data is an Error.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/inverse/ActivationQpSolver.h>
#include "support/RandomActivationQp.h"

#include <gtest/gtest.h>

#include <random>

namespace shellmuscle {
namespace {

constexpr double kClosedFormTolerance = 1e-6;
constexpr double kFdTolerance = 1e-6;
constexpr double kKktTolerance = 1e-6;

TEST(ActivationQpSolver, UnboundedSolutionEqualsClosedFormLeastSquares) {
    // Ipopt treats |bounds| >= 1e19 as infinite
    const ActivationQpProblem p = test::makeRandomActivationQp(9, 7, 1, 1e20);
    ActivationQpSolver solver;
    const ActivationQpSolver::Result& r = solver.solve(p);
    ASSERT_TRUE(r.succeeded) << r.statusText;
    const Eigen::VectorXd reference = ActivationQpSolver::solveUnconstrained(p);
    EXPECT_LE((r.activations - reference).norm() / reference.norm(), kClosedFormTolerance);
}

TEST(ActivationQpSolver, BoundedSolutionSatisfiesKkt) {
    ActivationQpProblem p = test::makeRandomActivationQp(6, 12, 2, 1.0);
    p.lower.setZero();
    ActivationQpSolver solver;
    const ActivationQpSolver::Result r = solver.solve(p);
    ASSERT_TRUE(r.succeeded) << r.statusText;
    const Eigen::VectorXd g = solver.calcGradient(p, r.activations);
    const double scale = g.cwiseAbs().maxCoeff() + 1.0;
    int active = 0;
    for (int i = 0; i < 12; ++i) {
        const double a = r.activations[i];
        ASSERT_GE(a, 0.0);
        ASSERT_LE(a, 1.0);
        if (a < 1e-6) {
            EXPECT_GE(g[i], -kKktTolerance * scale);
            ++active;
        } else if (a > 1 - 1e-6) {
            EXPECT_LE(g[i], kKktTolerance * scale);
            ++active;
        } else {
            EXPECT_LE(std::abs(g[i]), kKktTolerance * scale) << i;
        }
    }
    EXPECT_GT(active, 0);  // the problem is built so that some bounds bind
}

TEST(ActivationQpSolver, GradientAndHessianMatchFiniteDifferences) {
    const ActivationQpProblem p = test::makeRandomActivationQp(6, 5, 3, 1.0);
    ActivationQpSolver solver;
    const Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(5, 0.1, 0.9);
    const Eigen::VectorXd g = solver.calcGradient(p, a);
    const Eigen::MatrixXd H = solver.calcHessian(p, a);
    const double h = 1e-5;
    for (int i = 0; i < 5; ++i) {
        Eigen::VectorXd ap = a, am = a;
        ap[i] += h;
        am[i] -= h;
        const double fd = (solver.calcObjective(p, ap) - solver.calcObjective(p, am)) / (2 * h);
        EXPECT_NEAR(g[i], fd, kFdTolerance * (std::abs(fd) + 1.0));
        const Eigen::VectorXd dg =
            (solver.calcGradient(p, ap) - solver.calcGradient(p, am)) / (2 * h);
        for (int j = 0; j < 5; ++j) {
            EXPECT_NEAR(H(j, i), dg[j], kFdTolerance * (std::abs(dg[j]) + 1.0));
        }
    }
}

TEST(ActivationQpSolver, WarmStartTakesFewerIterations) {
    ActivationQpProblem p = test::makeRandomActivationQp(6, 10, 4, 1.0);
    p.lower.setZero();
    ActivationQpSolver solver;
    const int cold = solver.solve(p).iterations;
    p.d *= 1.01;  // the next control step: a slightly different problem
    const ActivationQpSolver::Result& warm = solver.solve(p);
    ASSERT_TRUE(warm.succeeded);
    std::printf("cold %d iterations, warm %d\n", cold, warm.iterations);
    EXPECT_LT(warm.iterations, cold);
}

TEST(ActivationQpSolver, BadDataIsAnError) {
    ActivationQpProblem p = test::makeRandomActivationQp(3, 2, 5, 1.0);
    ActivationQpSolver solver;
    ActivationQpProblem nan = p;
    nan.d[0] = std::nan("");
    EXPECT_THROW(solver.solve(nan), Error);
    ActivationQpProblem sizes = p;
    sizes.lower.resize(3);
    EXPECT_THROW(solver.solve(sizes), Error);
    ActivationQpProblem crossed = p;
    crossed.lower[0] = 2.0;
    EXPECT_THROW(solver.solve(crossed), Error);
    ActivationQpProblem negative = p;
    negative.rowWeights[1] = -1;
    EXPECT_THROW(solver.solve(negative), Error);
}

}  // namespace
}  // namespace shellmuscle

namespace shellmuscle {
namespace {

TEST(ActivationQpSolver, PassesFurtherIpoptOptionsAndRejectsUnknownOnes) {
    ActivationQpSolver::Options options;
    options.ipoptOptions = {
        {"mehrotra_algorithm", "no"}, {"mumps_pivtol", "0"}, {"max_iter", "50"}};
    ActivationQpSolver solver(options);
    ActivationQpProblem p = test::makeRandomActivationQp(9, 7, 1, 1e20);
    const ActivationQpSolver::Result& r = solver.solve(p);
    ASSERT_TRUE(r.succeeded);
    const Eigen::VectorXd reference = ActivationQpSolver::solveUnconstrained(p);
    EXPECT_LE((r.activations - reference).norm() / reference.norm(), kClosedFormTolerance);
    ActivationQpSolver::Options bad;
    bad.ipoptOptions = {{"no_such_option", "1"}};
    EXPECT_THROW(ActivationQpSolver{bad}, Error);
    bad.ipoptOptions = {{"max_iter", "many"}};
    EXPECT_THROW(ActivationQpSolver{bad}, Error);
}

}  // namespace
}  // namespace shellmuscle
