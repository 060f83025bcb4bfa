#pragma once
// Test helper: a random, well-posed activation QP (the inverse controller's subproblem) of a
// given size, the same for a seed, for the QP solver's tests and the tracking verification.

#include <shellmuscle/controllers/inverse/ActivationQpSolver.h>

#include <Eigen/Core>

#include <random>

namespace shellmuscle::test {

// rows x n sensitivities and targets of order 10, weights in [0.5, 1.5], previous activations in
// [0.1, 0.9], bounds [-bound, bound].
inline ActivationQpProblem makeRandomActivationQp(int rows, int n, unsigned seed, double bound) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    ActivationQpProblem p;
    p.A = Eigen::MatrixXd::NullaryExpr(rows, n, [&]() { return 20 * u(rng); });
    p.d = Eigen::VectorXd::NullaryExpr(rows, [&]() { return 10 * u(rng); });
    p.rowWeights = Eigen::VectorXd::NullaryExpr(rows, [&]() { return 1.0 + 0.5 * u(rng); });
    p.regularization = 1e-2;
    p.smoothness = 0.3;
    p.previous = Eigen::VectorXd::NullaryExpr(n, [&]() { return 0.5 + 0.4 * u(rng); });
    p.lower = Eigen::VectorXd::Constant(n, -bound);
    p.upper = Eigen::VectorXd::Constant(n, bound);
    return p;
}

}  // namespace shellmuscle::test
