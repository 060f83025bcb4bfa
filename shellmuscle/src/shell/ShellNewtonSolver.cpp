#include <shellmuscle/Error.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace shellmuscle {

namespace {

const char* const kInvalidState =
    "an invalid state (a folded or collapsed element, or a strain outside the material's domain)";
const char* const kNoFactorization = "the tangent could not be factorised";
const char* const kNoSolve = "the factorised tangent could not be solved";

// Records why a Newton attempt stopped; returns false for `return fail(...)`.
bool fail(ShellNewtonReport& report, std::string reason) {
    report.lastFailure = std::move(reason);
    return false;
}

}  // namespace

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
    m_symmetric = std::all_of(m_terms.begin(), m_terms.end(),
                              [](const auto& term) { return term->isSymmetric(); });
    m_assembler.initialize(m_model, m_dofs, m_terms, m_symmetric);
    m_conservative = std::all_of(m_terms.begin(), m_terms.end(),
                                 [](const auto& term) { return term->isConservative(); });
    m_analyzed = false;
    m_haveFactorization = false;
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

bool ShellNewtonSolver::calcNewtonIncrement(Eigen::VectorXd& dq) {
    ensureInitialized();
    const ShellAssemblyResult result = m_assembler.assemble(m_x, m_loadFactor, true);
    if (!result.valid)
        return false;
    m_rhs = -m_assembler.getResidual();
    return factorizeAndSolve(m_rhs, dq);
}

bool ShellNewtonSolver::factorize() {
    const Eigen::SparseMatrix<double>& K = m_assembler.getTangent();
    m_haveFactorization = false;
    if (m_symmetric) {
        if (!m_analyzed) {
            m_ldlt.analyzePattern(K);
            m_analyzed = true;
        }
        m_ldlt.setShift(0.0, 1.0);
        m_ldlt.factorize(K);
        const bool positive =
            m_ldlt.info() == Eigen::Success && (m_ldlt.vectorD().array() > 0).all();
        if (m_options.modifyIndefiniteTangent && !positive)
            return factorizeShifted(K);
        if (m_ldlt.info() != Eigen::Success)
            return false;
        m_lastShift = 0;
    } else {
        if (!m_analyzed) {
            m_lu.analyzePattern(K);
            m_analyzed = true;
        }
        m_lu.factorize(K);
        if (m_lu.info() != Eigen::Success)
            return false;
    }
    m_haveFactorization = true;
    return true;
}

bool ShellNewtonSolver::factorizeShifted(const Eigen::SparseMatrix<double>& K) {
    const double maxDiagonal = K.diagonal().cwiseAbs().maxCoeff();
    if (!(maxDiagonal > 0) || !std::isfinite(maxDiagonal))
        return false;
    // Start a decade below the last shift that worked: consecutive iterations need similar ones.
    double tau = std::max(m_options.indefiniteShift * maxDiagonal, 0.1 * m_lastShift);
    for (int attempt = 0; attempt < 40; ++attempt, tau *= 10.0) {
        m_ldlt.setShift(tau, 1.0);
        m_ldlt.factorize(K);
        if (m_ldlt.info() == Eigen::Success && (m_ldlt.vectorD().array() > 0).all()) {
            m_ldlt.setShift(0.0, 1.0);
            m_lastShift = tau;
            m_haveFactorization = true;
            return true;
        }
    }
    m_ldlt.setShift(0.0, 1.0);
    return false;
}

bool ShellNewtonSolver::solveFactorized(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution) {
    const std::vector<int>& permutation = m_assembler.getPermutation();
    const int n = static_cast<int>(rhs.size());
    m_permutedRhs.resize(n);
    for (int d = 0; d < n; ++d)
        m_permutedRhs[permutation[d]] = rhs[d];
    if (m_symmetric)
        m_permutedSolution = m_ldlt.solve(m_permutedRhs);
    else
        m_permutedSolution = m_lu.solve(m_permutedRhs);
    solution.resize(n);
    for (int d = 0; d < n; ++d)
        solution[d] = m_permutedSolution[permutation[d]];
    return solution.allFinite();
}

bool ShellNewtonSolver::factorizeAndSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution) {
    return factorize() && solveFactorized(rhs, solution);
}

bool ShellNewtonSolver::runNewton(double loadFactor, ShellNewtonReport& report) {
    const ShellNewtonOptions& opt = m_options;
    ShellAssemblyResult current;
    bool haveResidual = false;  // current holds the assembly at m_x
    bool haveTangent = false;   // ... including the tangent
    bool haveIncrement = false;
    bool refresh = !opt.reuseTangent || !m_haveFactorization;
    double lastIncrement = 0;
    double previousResidual = 0;
    for (int iteration = 0;; ++iteration) {
        if (!haveResidual) {
            const bool wantTangent = refresh;
            current = m_assembler.assemble(m_x, loadFactor, wantTangent);
            haveTangent = wantTangent;
        }
        haveResidual = false;
        if (!current.valid)
            return fail(report, kInvalidState);
        const double residual = m_assembler.getResidual().norm();
        const double forceScale =
            std::max({current.internalForceNorm, current.termForceNorm, opt.minForceScale_N});
        report.residualHistory.push_back(residual);
        report.residualNorm = residual;
        report.forceScale = forceScale;
        if (!std::isfinite(residual))
            return fail(report, "the residual is not finite");
        if (haveTangent)
            m_maxDiagonal = m_assembler.calcMaxDiagonal();
        const double roundOff = 16.0 * std::numeric_limits<double>::epsilon() * m_maxDiagonal *
                                m_x.lpNorm<Eigen::Infinity>() *
                                std::sqrt(static_cast<double>(m_dofs.getNumFreeDofs()));
        const bool residualOk = residual <= std::max(opt.residualTolerance * forceScale, roundOff);
        // Error left after the last correction dq: about |dq| rho / (1 - rho) with the residual
        // contraction rho of that iteration (|dq| itself when the iteration did not contract).
        double errorEstimate = lastIncrement;
        if (haveIncrement && previousResidual > 0) {
            const double rho = residual / previousResidual;
            if (rho < 0.5)
                errorEstimate = lastIncrement * rho / (1.0 - rho);
        }
        const bool incrementOk =
            !haveIncrement || errorEstimate <= opt.incrementTolerance * m_lengthScale;
        if (residualOk && incrementOk)
            return true;
        if (iteration >= opt.maxIterations)
            return fail(report, "the iteration limit (" + std::to_string(opt.maxIterations) +
                                    ") was reached");
        // Modified Newton: refactorise when the reused tangent stops reducing |r| fast enough.
        if (opt.reuseTangent && iteration > 0 && residual > opt.refreshRatio * previousResidual)
            refresh = true;
        previousResidual = residual;

        m_rhs = -m_assembler.getResidual();
        if (refresh) {
            if (!haveTangent) {
                current = m_assembler.assemble(m_x, loadFactor, true);
                if (!current.valid)
                    return fail(report, kInvalidState);
            }
            m_maxDiagonal = m_assembler.calcMaxDiagonal();
            if (!factorize()) {
                m_haveFactorization = false;
                return fail(report, kNoFactorization);
            }
            ++report.factorizations;
            if (m_lastShift > 0)
                ++report.shiftedFactorizations;
            refresh = !opt.reuseTangent;
        }
        if (!solveFactorized(m_rhs, m_dq))
            return fail(report, kNoSolve);
        ++report.iterations;

        // Line search. Without tangent reuse the first trial also assembles the tangent: it is
        // reused by the next iteration when the full step is accepted (the usual case).
        const double energy0 = current.energy;
        const double slope = -m_rhs.dot(m_dq);  // d energy / d alpha at alpha = 0
        const bool useEnergy = m_conservative && slope < 0 && std::isfinite(energy0);
        double alpha = 1.0;
        m_trialX = m_x;
        m_dofs.addIncrement(m_dq, alpha, m_trialX);
        // In the quadratic regime |r_next| / F ~ (|r| / F)^2: when that already meets the
        // tolerance the trial is most likely the converged state and needs no tangent.
        const double relative = forceScale > 0 ? residual / forceScale : 1.0;
        bool trialHasTangent = refresh && relative * relative > opt.residualTolerance;
        ShellAssemblyResult trial = m_assembler.assemble(m_trialX, loadFactor, trialHasTangent);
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
                        return fail(report, "every step of the line search gave " +
                                                std::string(trial.valid ? "a non-finite residual"
                                                                        : kInvalidState));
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
            return fail(report, std::string("the Newton step gave ") + kInvalidState);
        }
        m_x.swap(m_trialX);
        lastIncrement = alpha * m_dq.lpNorm<Eigen::Infinity>();
        haveIncrement = true;
        current = trial;
        haveResidual = true;
        haveTangent = trialHasTangent;
    }
}

bool ShellNewtonSolver::predictPrescribedMotion(double loadFactor, const Eigen::VectorXd& newFixed,
                                                ShellNewtonReport& report) {
    // Prescribed increment in Cartesian coordinates.
    const int numPoints = m_model.getNumControlPoints();
    m_motion.setZero(3, numPoints);
    for (int k = 0; k < numPoints; ++k) {
        Eigen::Vector3d du = Eigen::Vector3d::Zero();
        for (int c = 0; c < 3; ++c) {
            const int f = m_dofs.getFixedIndex(k, c);
            if (f >= 0)
                du[c] = newFixed[f] - m_fixed[f];
        }
        m_motion.col(k) = m_dofs.getFrame(k) * du;
    }
    // With tangent reuse the last blocks and factorisation stand in for the current ones.
    const bool reuse = m_options.reuseTangent && m_haveFactorization;
    const ShellAssemblyResult result = m_assembler.assemble(m_x, loadFactor, !reuse);
    if (!result.valid)
        return fail(report, kInvalidState);
    if (!reuse) {
        if (!factorize())
            return fail(report, kNoFactorization);
        ++report.factorizations;
    }
    m_assembler.multiplyFullTangent(m_motion, m_coupling);
    m_dofs.reduce(m_coupling, m_rhs);
    m_rhs = -(m_assembler.getResidual() + m_rhs);
    if (!solveFactorized(m_rhs, m_dq))
        return fail(report, kNoSolve);
    ++report.iterations;
    m_q += m_dq;
    m_dofs.calcPositions(m_q, newFixed, m_x);
    return true;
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
        const double lambda = startLoad + s1 * (loadFactor - startLoad);
        const Eigen::VectorXd newFixed = fixed0 + s1 * (fixedTarget - fixed0);
        const int iterationsBefore = report.iterations;
        bool ok = true;
        if (m_dofs.getNumFreeDofs() > 0 && (newFixed - m_fixed).lpNorm<Eigen::Infinity>() > 0) {
            ok = predictPrescribedMotion(lambda, newFixed, report);
        } else {
            if (m_options.extrapolate && previousS >= 0.0)
                m_q += (m_q - previousQ) * ((s1 - s) / (s - previousS));
            m_dofs.calcPositions(m_q, newFixed, m_x);
        }
        ok = ok && (m_dofs.getNumFreeDofs() == 0 || runNewton(lambda, report));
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
        m_haveFactorization = false;  // a retry starts from a fresh tangent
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
                    << report.iterations << " Newton iterations";
            if (!report.lastFailure.empty())
                message << "; last failure: " << report.lastFailure;
            message << "); the state is unchanged";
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
