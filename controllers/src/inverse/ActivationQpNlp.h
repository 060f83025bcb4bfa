#pragma once
// The TNLP of ActivationQpSolver: a dense bound-constrained quadratic in least-squares form.
// The data are condensed once per problem (Q = A^T W A, c = A^T W d, k = d^T W d) so that every
// Ipopt callback costs O(n^2) whatever the number of landmark rows.

#include <shellmuscle/controllers/inverse/ActivationQpSolver.h>

#include <IpTNLP.hpp>

namespace shellmuscle {

class ActivationQpNlp : public Ipopt::TNLP {
public:
    /// Copies and condenses `problem` (buffers are reused when n does not change).
    void setProblem(const ActivationQpProblem& problem);

    /// Starting point and bound multipliers for the next solve.
    Eigen::VectorXd start;
    Eigen::VectorXd startZL, startZU;
    bool useStartMultipliers = false;

    /// Filled by finalize_solution.
    Eigen::VectorXd solution, solutionZL, solutionZU;
    double solutionObjective = 0;

    int getN() const { return static_cast<int>(m_lower.size()); }

    bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                      Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
    bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                         Ipopt::Number* g_l, Ipopt::Number* g_u) override;
    bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                            Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                            bool init_lambda, Ipopt::Number* lambda) override;
    bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                Ipopt::Number& obj_value) override;
    bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                     Ipopt::Number* grad_f) override;
    bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                Ipopt::Number* g) override;
    bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                    Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                    Ipopt::Number* values) override;
    bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
                Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda,
                Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
                Ipopt::Number* values) override;
    void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                           const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                           const Ipopt::Number* g, const Ipopt::Number* lambda,
                           Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                           Ipopt::IpoptCalculatedQuantities* ip_cq) override;

private:
    Eigen::MatrixXd m_H;   // Hessian of the objective, 2 (Q + (eps + s) I)
    Eigen::VectorXd m_g0;  // gradient at a = 0: -2 (c + s aPrevious)
    double m_f0 = 0;       // objective at a = 0: k + s |aPrevious|^2
    Eigen::VectorXd m_lower, m_upper;
    Eigen::VectorXd m_scratch;
};

}  // namespace shellmuscle
