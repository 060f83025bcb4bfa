#include "inverse/ActivationQpNlp.h"

#include <shellmuscle/Error.h>

namespace shellmuscle {

void ActivationQpNlp::setProblem(const ActivationQpProblem& p) {
    const Eigen::Index m = p.A.rows();
    const Eigen::Index n = p.A.cols();
    if (p.d.size() != m || p.rowWeights.size() != m || p.lower.size() != n || p.upper.size() != n ||
        (p.smoothness != 0 && p.previous.size() != n)) {
        throw Error("ActivationQpSolver: inconsistent problem sizes (A is " + std::to_string(m) +
                    " x " + std::to_string(n) + ")");
    }
    if (!(p.regularization >= 0) || !(p.smoothness >= 0) || !(p.rowWeights.array() >= 0).all()) {
        throw Error("ActivationQpSolver: weights, regularization and smoothness must be >= 0");
    }
    if (!p.A.allFinite() || !p.d.allFinite() || !p.rowWeights.allFinite() ||
        (p.smoothness != 0 && !p.previous.allFinite())) {
        throw Error("ActivationQpSolver: the problem data contain NaN or infinite values");
    }
    if (!(p.lower.array() <= p.upper.array()).all()) {
        throw Error("ActivationQpSolver: a lower bound exceeds its upper bound");
    }
    m_H.noalias() = p.A.transpose() * p.rowWeights.asDiagonal() * p.A;
    m_H.diagonal().array() += p.regularization + p.smoothness;
    m_H *= 2.0;
    m_scratch = p.rowWeights.cwiseProduct(p.d);
    m_g0.noalias() = -2.0 * (p.A.transpose() * m_scratch);
    m_f0 = p.d.dot(m_scratch);
    if (p.smoothness != 0) {
        m_g0 -= 2.0 * p.smoothness * p.previous;
        m_f0 += p.smoothness * p.previous.squaredNorm();
    }
    m_lower = p.lower;
    m_upper = p.upper;
    m_scratch.resize(n);
}

bool ActivationQpNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                   Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
    n = getN();
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = n * (n + 1) / 2;  // dense lower triangle
    index_style = C_STYLE;
    return true;
}

bool ActivationQpNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                      Ipopt::Index, Ipopt::Number*, Ipopt::Number*) {
    for (Ipopt::Index i = 0; i < n; ++i) {
        x_l[i] = m_lower[i];
        x_u[i] = m_upper[i];
    }
    return true;
}

bool ActivationQpNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                         Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index, bool,
                                         Ipopt::Number*) {
    const bool haveStart = start.size() == n;
    if (init_x) {
        for (Ipopt::Index i = 0; i < n; ++i) {
            x[i] = haveStart ? start[i] : 0.5 * (m_lower[i] + m_upper[i]);
        }
    }
    if (init_z) {
        if (!useStartMultipliers || startZL.size() != n || startZU.size() != n) {
            return false;  // Ipopt asks only when warm_start_init_point is yes
        }
        for (Ipopt::Index i = 0; i < n; ++i) {
            z_L[i] = startZL[i];
            z_U[i] = startZU[i];
        }
    }
    return true;
}

bool ActivationQpNlp::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool,
                             Ipopt::Number& obj_value) {
    Eigen::Map<const Eigen::VectorXd> a(x, n);
    m_scratch.noalias() = m_H.selfadjointView<Eigen::Lower>() * a;
    obj_value = 0.5 * a.dot(m_scratch) + m_g0.dot(a) + m_f0;
    return true;
}

bool ActivationQpNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool,
                                  Ipopt::Number* grad_f) {
    Eigen::Map<const Eigen::VectorXd> a(x, n);
    Eigen::Map<Eigen::VectorXd> g(grad_f, n);
    g.noalias() = m_H.selfadjointView<Eigen::Lower>() * a;
    g += m_g0;
    return true;
}

bool ActivationQpNlp::eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index,
                             Ipopt::Number*) {
    return true;
}

bool ActivationQpNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index,
                                 Ipopt::Index, Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) {
    return true;
}

bool ActivationQpNlp::eval_h(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number obj_factor,
                             Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index,
                             Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
    Ipopt::Index k = 0;
    if (values == nullptr) {
        for (Ipopt::Index i = 0; i < n; ++i) {
            for (Ipopt::Index j = 0; j <= i; ++j, ++k) {
                iRow[k] = i;
                jCol[k] = j;
            }
        }
        return true;
    }
    for (Ipopt::Index i = 0; i < n; ++i) {
        for (Ipopt::Index j = 0; j <= i; ++j, ++k) {
            values[k] = obj_factor * m_H(i, j);
        }
    }
    return true;
}

void ActivationQpNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                        const Ipopt::Number* z_L, const Ipopt::Number* z_U,
                                        Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                                        Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                        Ipopt::IpoptCalculatedQuantities*) {
    solution = Eigen::Map<const Eigen::VectorXd>(x, n);
    solutionZL = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    solutionZU = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    solutionObjective = obj_value;
}

}  // namespace shellmuscle
