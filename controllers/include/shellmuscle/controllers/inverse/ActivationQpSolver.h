#pragma once
/// @file
/// The bound-constrained least-squares problem of the inverse controller, solved with Ipopt
/// (exact gradient and Hessian, warm start). Ipopt itself stays private to the controllers library.

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

/// min_a  sum_r w_r (A a - d)_r^2 + eps |a|^2 + s |a - aPrevious|^2   subject to lower <= a <=
/// upper. Rows r are landmark acceleration components (m/s^2), columns activations (dimensionless).
struct ActivationQpProblem {
    Eigen::MatrixXd A;           ///< m x n, acceleration per unit activation (m/s^2)
    Eigen::VectorXd d;           ///< m, wanted acceleration minus the activation-free part (m/s^2)
    Eigen::VectorXd rowWeights;  ///< m, w_r >= 0 (s^4/m^2)
    double regularization = 0;   ///< eps >= 0 (weight of |a|^2)
    double smoothness = 0;       ///< s >= 0 (weight of |a - aPrevious|^2)
    Eigen::VectorXd previous;    ///< n, aPrevious (only read when smoothness > 0)
    Eigen::VectorXd lower;       ///< n, lower bounds
    Eigen::VectorXd upper;       ///< n, upper bounds (>= lower)
};

/// Ipopt on ActivationQpProblem through a TNLP with the exact gradient and the constant exact
/// Hessian 2 (A^T W A + (eps + s) I). The solver object keeps the Ipopt application and the last
/// primal and bound-multiplier solution, and warm-starts the next solve from them.
class ActivationQpSolver {
public:
    struct Options {
        double tolerance = 1e-10;   ///< Ipopt `tol` (scaled KKT error)
        int maxIterations = 100;    ///< Ipopt `max_iter`
        bool warmStart = true;      ///< start from the previous solution and multipliers
        double warmStartMu = 1e-6;  ///< Ipopt `mu_init` for warm-started solves
        int printLevel = 0;         ///< Ipopt `print_level` (0 silent .. 12)
        /// Further Ipopt options (name, value) set after the defaults, e.g.
        /// {"mehrotra_algorithm", "no"}; integers, reals (with . or e) and strings by their look.
        std::vector<std::pair<std::string, std::string>> ipoptOptions;
    };

    struct Result {
        Eigen::VectorXd activations;  ///< the solution (n); within the bounds
        int ipoptStatus = 0;          ///< Ipopt ApplicationReturnStatus (0 solved, 1 acceptable)
        std::string statusText;       ///< e.g. "Solve_Succeeded"
        bool succeeded = false;       ///< status 0 or 1
        int iterations = 0;           ///< Ipopt iterations
        double objective = 0;         ///< objective at the solution
    };

    ActivationQpSolver();
    explicit ActivationQpSolver(const Options& options);
    ~ActivationQpSolver();
    ActivationQpSolver(const ActivationQpSolver&) = delete;
    ActivationQpSolver& operator=(const ActivationQpSolver&) = delete;

    /// Solves `problem`; on failure the result carries the status and `activations` holds the
    /// last iterate clamped to the bounds (the caller decides whether to use it).
    /// @throws shellmuscle::Error for inconsistent sizes, negative weights or NaN data.
    const Result& solve(const ActivationQpProblem& problem);

    /// Forget the warm start (next solve starts cold from the bounds' midpoint).
    void resetWarmStart();

    /// The TNLP's objective, gradient and Hessian (full symmetric n x n) at `a`, evaluated
    /// through the same eval_f / eval_grad_f / eval_h calls Ipopt makes (for derivative checks).
    double calcObjective(const ActivationQpProblem& problem, const Eigen::VectorXd& a);
    Eigen::VectorXd calcGradient(const ActivationQpProblem& problem, const Eigen::VectorXd& a);
    Eigen::MatrixXd calcHessian(const ActivationQpProblem& problem, const Eigen::VectorXd& a);

    /// Closed-form minimiser without bounds: (A^T W A + (eps + s) I)^-1 (A^T W d + s aPrevious).
    static Eigen::VectorXd solveUnconstrained(const ActivationQpProblem& problem);

private:
    class Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace shellmuscle
