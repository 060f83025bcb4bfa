#pragma once
// Test helper: evaluates one ShellEnergyTerm alone (energy, gradient, dense tangent) and checks
// its gradient and tangent against central finite differences. Shared by the contact tests of
// tests/shellmuscle and tests/bodies.

#include <shellmuscle/shell/ShellCouplingGraph.h>
#include <shellmuscle/shell/ShellEnergyTerm.h>
#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Core>

#include <algorithm>
#include <vector>

namespace shellmuscle {
namespace test {

struct TermValues {
    double energy = 0;
    Eigen::Matrix3Xd gradient;  // 3 x N
    Eigen::MatrixXd tangent;    // 3N x 3N, coordinate 3 k + c
    bool valid = true;
};

inline TermValues calcTermValues(const ShellEnergyTerm& term, const ShellModel& model,
                                 const Eigen::Matrix3Xd& x_G, bool wantTangent) {
    std::vector<std::pair<int, int>> extra;
    term.appendCouplings(model, extra);
    const ShellCouplingGraph graph(model, extra);
    TermValues v;
    v.gradient = Eigen::Matrix3Xd::Zero(3, x_G.cols());
    std::vector<Eigen::Matrix3d> blocks(graph.getNumPairs(), Eigen::Matrix3d::Zero());
    ShellTermOutput out(graph, v.energy, v.gradient, blocks, v.valid);
    term.addContribution(ShellTermInput{model, x_G, 1.0, wantTangent}, out);
    if (wantTangent) {
        const int n = static_cast<int>(x_G.cols());
        v.tangent = Eigen::MatrixXd::Zero(3 * n, 3 * n);
        for (int p = 0; p < graph.getNumPairs(); ++p)
            v.tangent.block<3, 3>(3 * graph.getPairRow(p), 3 * graph.getPairColumn(p)) = blocks[p];
    }
    return v;
}

struct FiniteDifferenceErrors {
    double gradientError = 0, gradientScale = 0;  // max |analytic - FD|, max |analytic|
    double tangentError = 0, tangentScale = 0;
    double asymmetry = 0;  // max |K - K^T|
    // Against the symmetric part of the finite-difference tangent, and that tangent's skew part
    // max |K_fd - K_fd^T| / 2 (non-zero when the residual is not exactly a gradient field).
    double symmetricTangentError = 0, fdSkew = 0;
};

// Central differences of the energy (-> gradient) and of the gradient (-> tangent) at x_G, over
// every coordinate of the control points.
inline FiniteDifferenceErrors checkTermByFiniteDifferences(const ShellEnergyTerm& term,
                                                           const ShellModel& model,
                                                           const Eigen::Matrix3Xd& x_G,
                                                           double step_m) {
    const TermValues at = calcTermValues(term, model, x_G, true);
    FiniteDifferenceErrors e;
    e.gradientScale = at.gradient.cwiseAbs().maxCoeff();
    e.tangentScale = at.tangent.cwiseAbs().maxCoeff();
    e.asymmetry = (at.tangent - at.tangent.transpose()).cwiseAbs().maxCoeff();
    const int n = static_cast<int>(x_G.cols());
    Eigen::MatrixXd fd(3 * n, 3 * n);
    for (int k = 0; k < n; ++k)
        for (int c = 0; c < 3; ++c) {
            Eigen::Matrix3Xd plus = x_G, minus = x_G;
            plus(c, k) += step_m;
            minus(c, k) -= step_m;
            const TermValues p = calcTermValues(term, model, plus, false);
            const TermValues m = calcTermValues(term, model, minus, false);
            const double fdGradient = (p.energy - m.energy) / (2 * step_m);
            e.gradientError = std::max(e.gradientError, std::abs(fdGradient - at.gradient(c, k)));
            const Eigen::Matrix3Xd fdColumn = (p.gradient - m.gradient) / (2 * step_m);
            for (int l = 0; l < n; ++l)
                for (int d = 0; d < 3; ++d) {
                    fd(3 * l + d, 3 * k + c) = fdColumn(d, l);
                    e.tangentError =
                        std::max(e.tangentError,
                                 std::abs(fdColumn(d, l) - at.tangent(3 * l + d, 3 * k + c)));
                }
        }
    e.symmetricTangentError = (0.5 * (fd + fd.transpose()) - at.tangent).cwiseAbs().maxCoeff();
    e.fdSkew = 0.5 * (fd - fd.transpose()).cwiseAbs().maxCoeff();
    return e;
}

}  // namespace test
}  // namespace shellmuscle
