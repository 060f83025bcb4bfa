#include "inverse/ActivationQpNlp.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/inverse/ActivationQpSolver.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <cstdlib>

namespace shellmuscle {

namespace {
const char* statusName(Ipopt::ApplicationReturnStatus s) {
    switch (s) {
        case Ipopt::Solve_Succeeded:
            return "Solve_Succeeded";
        case Ipopt::Solved_To_Acceptable_Level:
            return "Solved_To_Acceptable_Level";
        case Ipopt::Infeasible_Problem_Detected:
            return "Infeasible_Problem_Detected";
        case Ipopt::Search_Direction_Becomes_Too_Small:
            return "Search_Direction_Becomes_Too_Small";
        case Ipopt::Diverging_Iterates:
            return "Diverging_Iterates";
        case Ipopt::User_Requested_Stop:
            return "User_Requested_Stop";
        case Ipopt::Feasible_Point_Found:
            return "Feasible_Point_Found";
        case Ipopt::Maximum_Iterations_Exceeded:
            return "Maximum_Iterations_Exceeded";
        case Ipopt::Restoration_Failed:
            return "Restoration_Failed";
        case Ipopt::Error_In_Step_Computation:
            return "Error_In_Step_Computation";
        case Ipopt::Maximum_CpuTime_Exceeded:
            return "Maximum_CpuTime_Exceeded";
        case Ipopt::Not_Enough_Degrees_Of_Freedom:
            return "Not_Enough_Degrees_Of_Freedom";
        case Ipopt::Invalid_Problem_Definition:
            return "Invalid_Problem_Definition";
        case Ipopt::Invalid_Option:
            return "Invalid_Option";
        case Ipopt::Invalid_Number_Detected:
            return "Invalid_Number_Detected";
        default:
            return "Ipopt_Internal_Error";
    }
}
}  // namespace

class ActivationQpSolver::Impl {
public:
    explicit Impl(const Options& o) : options(o), nlp(new ActivationQpNlp) {
        app = IpoptApplicationFactory();
        Ipopt::OptionsList& opts = *app->Options();
        opts.SetIntegerValue("print_level", o.printLevel);
        opts.SetStringValue("sb", "yes");  // no banner
        opts.SetNumericValue("tol", o.tolerance);
        opts.SetIntegerValue("max_iter", o.maxIterations);
        // a convex QP: constant Hessian, no constraints, so skip what only general NLPs need
        opts.SetStringValue("hessian_constant", "yes");
        opts.SetStringValue("jac_c_constant", "yes");
        opts.SetStringValue("jac_d_constant", "yes");
        opts.SetStringValue("mehrotra_algorithm", "yes");
        opts.SetStringValue("mu_strategy", "adaptive");
        opts.SetStringValue("linear_solver", "mumps");
        // MUMPS allocates (and the C library returns) its workspace at every solve, so the
        // default 1000 % extra workspace dominates the cost of these small solves
        opts.SetIntegerValue("mumps_mem_percent", 10);
        for (const auto& [name, value] : o.ipoptOptions) {
            // the registered type of the option decides how the value is read
            const Ipopt::SmartPtr<const Ipopt::RegisteredOption> option =
                app->RegOptions()->GetOption(name);
            bool ok = Ipopt::IsValid(option);
            if (ok) {
                char* end = nullptr;
                const double number = std::strtod(value.c_str(), &end);
                const bool isNumber = end != value.c_str() && *end == '\0';
                switch (option->Type()) {
                    case Ipopt::OT_Number:
                        ok = isNumber && opts.SetNumericValue(name, number);
                        break;
                    case Ipopt::OT_Integer:
                        ok = isNumber && opts.SetIntegerValue(name, static_cast<int>(number));
                        break;
                    default:
                        ok = opts.SetStringValue(name, value);
                }
            }
            if (!ok) {
                throw Error("ActivationQpSolver: Ipopt rejected option " + name + " = " + value);
            }
        }
        if (app->Initialize() != Ipopt::Solve_Succeeded) {
            throw Error("ActivationQpSolver: Ipopt failed to initialise");
        }
    }

    void setWarm(bool warm) {
        Ipopt::OptionsList& opts = *app->Options();
        if (warm == warmOptionsSet) {
            return;
        }
        if (warm) {
            opts.SetStringValue("warm_start_init_point", "yes");
            opts.SetNumericValue("warm_start_bound_push", 1e-9);
            opts.SetNumericValue("warm_start_bound_frac", 1e-9);
            opts.SetNumericValue("warm_start_slack_bound_push", 1e-9);
            opts.SetNumericValue("warm_start_slack_bound_frac", 1e-9);
            opts.SetNumericValue("warm_start_mult_bound_push", 1e-9);
            opts.SetNumericValue("mu_init", options.warmStartMu);
        } else {
            opts.SetStringValue("warm_start_init_point", "no");
            opts.SetNumericValue("mu_init", 0.1);
        }
        warmOptionsSet = warm;
    }

    Options options;
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
    Ipopt::SmartPtr<ActivationQpNlp> nlp;
    Result result;
    bool haveSolution = false;
    bool warmOptionsSet = false;
};

ActivationQpSolver::ActivationQpSolver() : ActivationQpSolver(Options()) {}
ActivationQpSolver::ActivationQpSolver(const Options& options)
    : m_impl(std::make_unique<Impl>(options)) {}
ActivationQpSolver::~ActivationQpSolver() = default;

void ActivationQpSolver::resetWarmStart() {
    m_impl->haveSolution = false;
}

const ActivationQpSolver::Result& ActivationQpSolver::solve(const ActivationQpProblem& problem) {
    Impl& s = *m_impl;
    ActivationQpNlp& nlp = *s.nlp;
    const int previousN = nlp.getN();
    nlp.setProblem(problem);
    const int n = nlp.getN();
    const bool warm = s.options.warmStart && s.haveSolution && previousN == n;
    const auto attempt = [&](bool fromWarm) {
        if (fromWarm) {
            // the previous solution clamped into the new bounds (they move with the state)
            nlp.start = nlp.solution.cwiseMax(problem.lower).cwiseMin(problem.upper);
            nlp.startZL = nlp.solutionZL;
            nlp.startZU = nlp.solutionZU;
            nlp.useStartMultipliers = true;
        } else {
            nlp.start = 0.5 * (problem.lower + problem.upper);
            nlp.useStartMultipliers = false;
        }
        s.setWarm(fromWarm);
        return (previousN == n && s.haveSolution) ? s.app->ReOptimizeTNLP(s.nlp)
                                                  : s.app->OptimizeTNLP(s.nlp);
    };
    const auto solved = [](Ipopt::ApplicationReturnStatus st) {
        return st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
    };
    Ipopt::ApplicationReturnStatus status = attempt(warm);
    Result& r = s.result;
    r.iterations = 0;
    if (Ipopt::IsValid(s.app->Statistics())) {
        r.iterations = s.app->Statistics()->IterationCount();
    }
    // A warm start from the previous step's solution and multipliers, with a small barrier
    // parameter, can stall when the active bounds change a lot between steps; the same QP from
    // the middle of the box is then solved afresh.
    if (warm && !solved(status)) {
        status = attempt(false);
        if (Ipopt::IsValid(s.app->Statistics())) {
            r.iterations += s.app->Statistics()->IterationCount();
        }
    }
    r.ipoptStatus = static_cast<int>(status);
    r.statusText = statusName(status);
    r.succeeded = solved(status);
    if (nlp.solution.size() == n && nlp.solution.allFinite()) {
        r.activations = nlp.solution.cwiseMax(problem.lower).cwiseMin(problem.upper);
        r.objective = nlp.solutionObjective;
    } else {
        r.activations = nlp.start;
        r.objective = calcObjective(problem, r.activations);
    }
    s.haveSolution = r.succeeded;
    return r;
}

double ActivationQpSolver::calcObjective(const ActivationQpProblem& problem,
                                         const Eigen::VectorXd& a) {
    ActivationQpNlp nlp;
    nlp.setProblem(problem);
    double f = 0;
    nlp.eval_f(nlp.getN(), a.data(), true, f);
    return f;
}

Eigen::VectorXd ActivationQpSolver::calcGradient(const ActivationQpProblem& problem,
                                                 const Eigen::VectorXd& a) {
    ActivationQpNlp nlp;
    nlp.setProblem(problem);
    Eigen::VectorXd g(nlp.getN());
    nlp.eval_grad_f(nlp.getN(), a.data(), true, g.data());
    return g;
}

Eigen::MatrixXd ActivationQpSolver::calcHessian(const ActivationQpProblem& problem,
                                                const Eigen::VectorXd& a) {
    ActivationQpNlp nlp;
    nlp.setProblem(problem);
    const int n = nlp.getN();
    const int nnz = n * (n + 1) / 2;
    std::vector<Ipopt::Index> rows(nnz), cols(nnz);
    std::vector<double> values(nnz);
    nlp.eval_h(n, a.data(), true, 1.0, 0, nullptr, true, nnz, rows.data(), cols.data(), nullptr);
    nlp.eval_h(n, a.data(), true, 1.0, 0, nullptr, true, nnz, nullptr, nullptr, values.data());
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < nnz; ++k) {
        H(rows[k], cols[k]) = values[k];
        H(cols[k], rows[k]) = values[k];
    }
    return H;
}

Eigen::VectorXd ActivationQpSolver::solveUnconstrained(const ActivationQpProblem& p) {
    Eigen::MatrixXd N = p.A.transpose() * p.rowWeights.asDiagonal() * p.A;
    N.diagonal().array() += p.regularization + p.smoothness;
    Eigen::VectorXd rhs = p.A.transpose() * p.rowWeights.cwiseProduct(p.d);
    if (p.smoothness != 0) {
        rhs += p.smoothness * p.previous;
    }
    return N.ldlt().solve(rhs);
}

}  // namespace shellmuscle
