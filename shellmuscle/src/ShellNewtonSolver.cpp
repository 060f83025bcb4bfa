#include <shellmuscle/Error.h>
#include <shellmuscle/ShellNewtonSolver.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shellmuscle {

ShellNewtonSolver::ShellNewtonSolver(ShellModel model, ShellDofMap dofs,
                                     const ShellNewtonOptions& options)
    : m_model(std::move(model)), m_dofs(std::move(dofs)), m_options(options) {
    if (m_dofs.getNumControlPoints() != m_model.getNumControlPoints())
        throw Error("ShellNewtonSolver: the dof map has " +
                    std::to_string(m_dofs.getNumControlPoints()) + " control points, the model " +
                    std::to_string(m_model.getNumControlPoints()));
    m_x = m_model.getReferenceControlPoints();
    const Eigen::Vector3d extent = m_x.rowwise().maxCoeff() - m_x.rowwise().minCoeff();
    m_lengthScale = extent.norm() > 0 ? extent.norm() : 1.0;
}

void ShellNewtonSolver::addTerm(std::shared_ptr<ShellEnergyTerm> term) {
    if (!term)
        throw Error("ShellNewtonSolver::addTerm: null term");
    m_terms.push_back(std::move(term));
    m_needsInitialization = true;
}

void ShellNewtonSolver::setPositions(const Eigen::Matrix3Xd& x_G) {
    if (x_G.cols() != m_model.getNumControlPoints() || !x_G.allFinite())
        throw Error("ShellNewtonSolver::setPositions: expected " +
                    std::to_string(m_model.getNumControlPoints()) + " finite control points, got " +
                    std::to_string(x_G.cols()));
    m_dofs.calcDisplacements(x_G, m_q, m_fixed);
    m_dofs.calcPositions(m_q, m_fixed, m_x);
}

void ShellNewtonSolver::resetToReference() {
    m_x = m_model.getReferenceControlPoints();
    m_loadFactor = 0.0;
}

void ShellNewtonSolver::ensureInitialized() {
    if (!m_needsInitialization && m_dofs.getTopologyRevision() == m_builtRevision)
        return;
    m_assembler.initialize(m_model, m_dofs, m_terms);
    m_symmetric = std::all_of(m_terms.begin(), m_terms.end(),
                              [](const auto& term) { return term->isSymmetric(); });
    m_conservative = std::all_of(m_terms.begin(), m_terms.end(),
                                 [](const auto& term) { return term->isConservative(); });
    m_analyzed = false;
    m_builtRevision = m_dofs.getTopologyRevision();
    m_needsInitialization = false;
    // New ties or frames: project the state on the constraints.
    m_dofs.calcDisplacements(m_x, m_q, m_fixed);
    m_dofs.calcPositions(m_q, m_fixed, m_x);
}

ShellAssemblyResult ShellNewtonSolver::assemble(bool wantTangent) {
    ensureInitialized();
    return m_assembler.assemble(m_x, m_loadFactor, wantTangent);
}

bool ShellNewtonSolver::factorizeAndSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution) {
    const Eigen::SparseMatrix<double>& K = m_assembler.getTangent();
    if (m_symmetric) {
        if (!m_analyzed) {
            m_ldlt.analyzePattern(K);
            m_analyzed = true;
        }
        m_ldlt.factorize(K);
        if (m_ldlt.info() != Eigen::Success)
            return false;
        solution = m_ldlt.solve(rhs);
    } else {
        if (!m_analyzed) {
            m_lu.analyzePattern(K);
            m_analyzed = true;
        }
        m_lu.factorize(K);
        if (m_lu.info() != Eigen::Success)
            return false;
        solution = m_lu.solve(rhs);
    }
    return solution.allFinite();
}

bool ShellNewtonSolver::runNewton(double loadFactor, ShellNewtonReport& report) {
    const ShellNewtonOptions& opt = m_options;
    ShellAssemblyResult current;
    bool haveAssembly = false;
    bool haveIncrement = false;
    double lastIncrement = 0;
    for (int iteration = 0;; ++iteration) {
        if (!haveAssembly)
            current = m_assembler.assemble(m_x, loadFactor, true);
        haveAssembly = false;
        if (!current.valid)
            return false;
        const double residual = m_assembler.getResidual().norm();
        const double forceScale = std::max(current.internalForceNorm, current.termForceNorm);
        report.residualHistory.push_back(residual);
        report.residualNorm = residual;
        report.forceScale = forceScale;
        if (!std::isfinite(residual))
            return false;
        const bool residualOk = residual <= opt.residualTolerance * forceScale;
        const bool incrementOk =
            !haveIncrement || lastIncrement <= opt.incrementTolerance * m_lengthScale;
        if (residualOk && incrementOk)
            return true;
        if (iteration >= opt.maxIterations)
            return false;

        const Eigen::VectorXd rhs = -m_assembler.getResidual();
        if (!factorizeAndSolve(rhs, m_dq))
            return false;
        ++report.iterations;

        // Line search. The first trial also assembles the tangent: it is reused by the next
        // iteration when the full step is accepted (the usual case).
        const double energy0 = current.energy;
        const double slope = -rhs.dot(m_dq);  // d energy / d alpha at alpha = 0
        const bool useEnergy = m_conservative && slope < 0 && std::isfinite(energy0);
        double alpha = 1.0;
        m_trialX = m_x;
        m_dofs.addIncrement(m_dq, alpha, m_trialX);
        ShellAssemblyResult trial = m_assembler.assemble(m_trialX, loadFactor, true);
        bool trialHasTangent = true;
        if (opt.lineSearch != ShellLineSearch::None) {
            for (int cut = 0;; ++cut) {
                const double trialResidual = m_assembler.getResidual().norm();
                bool accept = trial.valid && std::isfinite(trialResidual);
                if (accept && opt.lineSearch == ShellLineSearch::Backtracking) {
                    if (useEnergy)
                        accept = trial.energy <= energy0 + 1e-4 * alpha * slope ||
                                 trialResidual < residual;
                    else
                        accept = trialResidual <= (1.0 - 1e-4 * alpha) * residual;
                }
                if (accept)
                    break;
                if (cut >= opt.maxLineSearchSteps) {
                    if (!trial.valid || !std::isfinite(trialResidual))
                        return false;
                    break;  // take the shortest step tried
                }
                alpha *= 0.5;
                ++report.lineSearchCuts;
                m_trialX = m_x;
                m_dofs.addIncrement(m_dq, alpha, m_trialX);
                trial = m_assembler.assemble(m_trialX, loadFactor, false);
                trialHasTangent = false;
            }
        } else if (!trial.valid) {
            return false;
        }
        m_x.swap(m_trialX);
        lastIncrement = alpha * m_dq.lpNorm<Eigen::Infinity>();
        haveIncrement = true;
        if (trialHasTangent) {
            current = trial;
            haveAssembly = true;
        }
    }
}

ShellNewtonReport ShellNewtonSolver::solve(double loadFactor) {
    if (!std::isfinite(loadFactor))
        throw Error("ShellNewtonSolver::solve: the load factor is not finite");
    ensureInitialized();
    ShellNewtonReport report;
    report.usedLU = !m_symmetric;

    const Eigen::Matrix3Xd startX = m_x;
    const double startLoad = m_loadFactor;
    Eigen::VectorXd q0, fixed0;
    m_dofs.calcDisplacements(m_x, q0, fixed0);
    const Eigen::VectorXd fixedTarget = m_dofs.getPrescribedValues();
    for (const auto& term : m_terms)
        term->checkpoint();

    const double maxStep = 1.0 / std::max(1, m_options.numLoadSteps);
    double s = 0.0, step = maxStep;
    double previousS = -1.0;
    Eigen::VectorXd previousQ;
    Eigen::Matrix3Xd stepStart;
    while (s < 1.0) {
        const double s1 = (s + step >= 1.0 - 1e-12) ? 1.0 : s + step;
        stepStart = m_x;
        m_dofs.calcDisplacements(m_x, m_q, m_fixed);
        const Eigen::VectorXd acceptedQ = m_q;
        if (m_options.extrapolate && previousS >= 0.0)
            m_q += (m_q - previousQ) * ((s1 - s) / (s - previousS));
        m_fixed = fixed0 + s1 * (fixedTarget - fixed0);
        m_dofs.calcPositions(m_q, m_fixed, m_x);
        const double lambda = startLoad + s1 * (loadFactor - startLoad);

        const int iterationsBefore = report.iterations;
        const bool ok = m_dofs.getNumFreeDofs() == 0 || runNewton(lambda, report);
        if (ok) {
            previousQ = acceptedQ;
            previousS = s;
            s = s1;
            m_loadFactor = lambda;
            ++report.loadSteps;
            const ShellTermInput in = makeInput(lambda);
            for (const auto& term : m_terms)
                term->commit(in);
            // Easy steps let the step grow back towards the initial size.
            if (report.iterations - iterationsBefore <= 4)
                step = std::min(maxStep, 2.0 * step);
            continue;
        }
        m_x = stepStart;
        ++report.stepHalvings;
        if (report.stepHalvings > m_options.maxStepHalvings) {
            m_x = startX;
            m_loadFactor = startLoad;
            for (const auto& term : m_terms)
                term->rollback();
            std::ostringstream message;
            message << "ShellNewtonSolver: no convergence to load factor " << loadFactor
                    << " after " << report.stepHalvings - 1 << " step halvings (reached "
                    << startLoad + s * (loadFactor - startLoad) << ", last residual "
                    << report.residualNorm << " N against tolerance "
                    << m_options.residualTolerance * report.forceScale << " N, "
                    << report.iterations << " Newton iterations); the state is unchanged";
            throw ConvergenceError(message.str(), report.iterations, report.residualNorm);
        }
        step *= 0.5;
    }
    report.converged = true;
    return report;
}

ShellNewtonReport ShellNewtonSolver::solveLinear(double loadFactor) {
    ensureInitialized();
    ShellNewtonReport report;
    report.usedLU = !m_symmetric;
    const Eigen::Matrix3Xd startX = m_x;
    m_dofs.calcDisplacements(m_x, m_q, m_fixed);
    m_dofs.calcPositions(m_q, m_dofs.getPrescribedValues(), m_x);
    if (m_dofs.getNumFreeDofs() > 0) {
        const ShellAssemblyResult result = m_assembler.assemble(m_x, loadFactor, true);
        report.residualNorm = m_assembler.getResidual().norm();
        report.forceScale = std::max(result.internalForceNorm, result.termForceNorm);
        report.residualHistory.push_back(report.residualNorm);
        const Eigen::VectorXd rhs = -m_assembler.getResidual();
        if (!result.valid || !factorizeAndSolve(rhs, m_dq)) {
            m_x = startX;
            throw ConvergenceError(
                "ShellNewtonSolver::solveLinear: the tangent is singular or the state invalid "
                "(check the constraints for rigid-body modes)",
                0, report.residualNorm);
        }
        m_dofs.addIncrement(m_dq, 1.0, m_x);
        report.iterations = 1;
    }
    m_loadFactor = loadFactor;
    report.loadSteps = 1;
    report.converged = true;
    return report;
}

}  // namespace shellmuscle
