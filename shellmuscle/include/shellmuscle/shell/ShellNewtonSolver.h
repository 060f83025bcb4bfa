#pragma once
/// @file
/// Static equilibrium of a shell system by Newton's method with line search and load stepping.

#include <shellmuscle/shell/ShellAssembler.h>
#include <shellmuscle/shell/ShellDofMap.h>
#include <shellmuscle/shell/ShellEnergyTerm.h>
#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// When the Newton solver shortens a step.
enum class ShellLineSearch {
    /// Always take the full Newton step (a step into an invalid state fails the load step).
    None,
    /// Halve the step only while the trial state is invalid (an inverted element, a degenerate
    /// surface, non-finite residual). Cheap and keeps the quadratic convergence of Newton on large
    /// rotations, where full steps temporarily raise the energy.
    Safeguard,
    /// Backtracking (Armijo) on the energy when all terms are conservative and the step is a
    /// descent direction, otherwise on |r|; a trial is also accepted if it lowers |r|.
    Backtracking,
};

/// Settings of ShellNewtonSolver. Defaults suit warm-started muscle solves and the benchmarks.
struct ShellNewtonOptions {
    /// Newton iterations allowed per load step.
    int maxIterations = 30;
    /// Converged when |r| <= max(residualTolerance * F, round-off floor), F = max(|internal
    /// forces incl. reactions|, |term forces|) (dimensionless), the floor 16 eps k_max |x|_max
    /// sqrt(n) (k_max the largest tangent diagonal entry) being what rounding leaves when the true
    /// forces vanish (e.g. a rigid motion without loads) ...
    double residualTolerance = 1e-8;
    /// Lower bound of the force scale F above (N, >= 0). For a sheet that carries far less than
    /// it can, e.g. a muscle at its minimum activation, F from its own small forces asks for a
    /// residual of millinewtons that Newton on interpolated bone grids does not reach; a muscle's
    /// capacity (sigma_max t w) is the scale its forces are used on.
    double minForceScale_N = 0;
    /// ... and the estimated displacement error max|dq| rho / (1 - rho) (dq the last correction,
    /// rho its residual contraction; max|dq| if rho >= 1/2) <= incrementTolerance * (size of the
    /// reference bounding box) (dimensionless).
    double incrementTolerance = 1e-6;
    /// Equal load steps a solve starts with (>= 1); failed steps are halved.
    int numLoadSteps = 1;
    /// Step halvings allowed in one solve before it gives up.
    int maxStepHalvings = 12;
    /// Line-search strategy.
    ShellLineSearch lineSearch = ShellLineSearch::Safeguard;
    /// Step halvings per line search.
    int maxLineSearchSteps = 6;
    /// Modified Newton: keep the factorised tangent (also across solves, while the pattern is
    /// unchanged) and refactorise only when an iteration reduces |r| by less than
    /// refreshRatio. Cheaper per iteration for warm-started re-solves after small motions;
    /// convergence becomes linear.
    bool reuseTangent = false;
    double refreshRatio = 0.25;
    /// Predict each load step by linear extrapolation of the displacements of the two previous
    /// steps (within a solve). Helps smooth membrane problems; hurts large rotations, where
    /// extrapolated displacements stretch the shell.
    bool extrapolate = false;
    /// Symmetric tangents only: when the factorisation finds a non-positive pivot (an indefinite
    /// tangent: compressed, wrinkling membranes; a sheet sliding over a convex bone), factorise
    /// K + tau I instead, tau growing tenfold from indefiniteShift * max diag(K) until every pivot
    /// is positive (Hessian modification, Nocedal & Wright 2006, Sec. 3.4). The step is then a
    /// descent direction of the energy, so the backtracking line search always makes progress;
    /// Newton's pure steps (and its quadratic rate) return where the tangent is positive
    /// definite. Only the step changes, not the equilibrium. Off by default: some benchmarks
    /// follow equilibria through indefinite tangents on purpose.
    bool modifyIndefiniteTangent = false;
    double indefiniteShift = 1e-6;
};

/// What a solve did.
struct ShellNewtonReport {
    bool converged = false;
    /// Newton iterations (linear solves) over all load steps.
    int iterations = 0;
    /// Tangent factorisations (equal to iterations unless reuseTangent is on).
    int factorizations = 0;
    /// Accepted load steps and step halvings.
    int loadSteps = 0;
    int stepHalvings = 0;
    /// Line-search step reductions over the solve.
    int lineSearchCuts = 0;
    /// Factorisations of an indefinite tangent that were shifted (modifyIndefiniteTangent).
    int shiftedFactorizations = 0;
    /// |r| (N) at every iteration of every load step, in order.
    std::vector<double> residualHistory;
    /// Final |r| (N) and the force scale F it was compared with.
    double residualNorm = 0;
    double forceScale = 0;
    /// True if the sparse LU solver was used (a non-symmetric term is present).
    bool usedLU = false;
    /// Why the last failed Newton attempt stopped (empty if none failed), e.g. an invalid state
    /// (a folded or collapsed element, or a strain outside the material's domain) or the
    /// iteration limit; part of the ConvergenceError message.
    std::string lastFailure;
};

/// Solves r(x) = dE/dq = 0 for a shell (ShellModel), its constraints (ShellDofMap) and any energy
/// terms (loads, contact). The state is the current control points; each solve starts from it
/// (warm start). The sparsity pattern and the symbolic factorisation are built once and rebuilt
/// only when the constraints' topology or the set of terms changes.
///
/// A solve moves from the current load factor and prescribed displacements to the requested load
/// factor and the dof map's current prescribed values, in load steps; a failed step is halved.
/// A step that moves prescribed values starts with a consistent predictor, K_ff dq = -(r +
/// K_fp du_p), so that the free control points follow the prescribed ones instead of starting
/// from a distorted state.
/// If no step size works, the solve throws ConvergenceError and the state is left as it was.
class ShellNewtonSolver {
public:
    using Terms = std::vector<std::shared_ptr<ShellEnergyTerm>>;

    ShellNewtonSolver(ShellModel model, ShellDofMap dofs, const ShellNewtonOptions& options = {});
    // The assembler refers to the model and dof map held here: not copyable or movable.
    ShellNewtonSolver(const ShellNewtonSolver&) = delete;
    ShellNewtonSolver& operator=(const ShellNewtonSolver&) = delete;

    const ShellModel& getModel() const { return m_model; }
    /// Writable model: material and per-point parameters may change between solves.
    ShellModel& updModel() { return m_model; }
    const ShellDofMap& getDofMap() const { return m_dofs; }
    /// Writable constraints; a topology change is detected at the next solve.
    ShellDofMap& updDofMap() { return m_dofs; }
    const ShellNewtonOptions& getOptions() const { return m_options; }
    ShellNewtonOptions& updOptions() { return m_options; }

    void addTerm(std::shared_ptr<ShellEnergyTerm> term);
    const Terms& getTerms() const { return m_terms; }

    /// Current control points (3 x N, m).
    const Eigen::Matrix3Xd& getPositions() const { return m_x; }
    /// Sets the state; the positions are projected on the constraints (ties and fixed values).
    void setPositions(const Eigen::Matrix3Xd& x_G);
    /// Returns to the reference configuration at load factor 0.
    void resetToReference();
    double getLoadFactor() const { return m_loadFactor; }
    /// Sets the load factor of the current state (e.g. to evaluate it at full load).
    void setLoadFactor(double loadFactor) { m_loadFactor = loadFactor; }

    /// Newton solve to load factor `loadFactor` and the current prescribed displacements.
    /// @throws shellmuscle::ConvergenceError if it fails (state unchanged)
    ShellNewtonReport solve(double loadFactor = 1.0);
    /// Linear analysis: one Newton step from the current state (the reference, for a linear
    /// analysis of a St.Venant–Kirchhoff shell) to `loadFactor` and the prescribed values.
    /// @throws shellmuscle::ConvergenceError if the tangent is singular
    ShellNewtonReport solveLinear(double loadFactor = 1.0);

    /// One Newton iteration without changing the state: assembles the residual and tangent at the
    /// current state and load factor, factorises and solves K dq = -r (returned; free dofs, m).
    /// @return false if the tangent is singular or the state invalid
    bool calcNewtonIncrement(Eigen::VectorXd& dq);

    /// Assembles at the current state (for tests and reactions).
    ShellAssemblyResult assemble(bool wantTangent = true);
    /// Results of the last assembly: reduced residual and tangent, and the full gradient
    /// (3 x N; at a fixed control point the force its support exerts on the shell, N).
    const Eigen::VectorXd& getResidual() const { return m_assembler.getResidual(); }
    /// The tangent as the assembler stores it (permuted, see ShellAssembler).
    const Eigen::SparseMatrix<double>& getTangent() const { return m_assembler.getTangent(); }
    /// The tangent as a dense matrix in dof order (for tests; allocates).
    Eigen::MatrixXd calcDenseTangent() const { return m_assembler.calcDenseTangent(); }
    const Eigen::Matrix3Xd& getFullGradient() const { return m_assembler.getFullGradient(); }
    /// Number of free degrees of freedom.
    int getNumFreeDofs() const { return m_dofs.getNumFreeDofs(); }

private:
    void ensureInitialized();
    bool factorize();
    // Factorises K + tau I with the smallest tau of the sequence that makes every pivot positive.
    bool factorizeShifted(const Eigen::SparseMatrix<double>& K);
    bool solveFactorized(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution);
    bool factorizeAndSolve(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution);
    bool runNewton(double loadFactor, ShellNewtonReport& report);
    bool predictPrescribedMotion(double loadFactor, const Eigen::VectorXd& newFixed,
                                 ShellNewtonReport& report);
    ShellTermInput makeInput(double loadFactor) const {
        return ShellTermInput{m_model, m_x, loadFactor, false};
    }

    ShellModel m_model;
    ShellDofMap m_dofs;
    ShellNewtonOptions m_options;
    Terms m_terms;
    ShellAssembler m_assembler;
    bool m_needsInitialization = true;
    int m_builtRevision = -1;
    bool m_symmetric = true;
    bool m_conservative = true;
    bool m_analyzed = false;
    bool m_haveFactorization = false;
    // The assembler stores the upper triangle in a fill-reducing order already.
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>
        m_ldlt;
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> m_lu;
    double m_lengthScale = 1.0;
    double m_maxDiagonal = 0.0;  // of the last assembled tangent (N/m)
    double m_lastShift = 0.0;    // tau of the last shifted factorisation (N/m), 0 if none

    Eigen::Matrix3Xd m_x;
    double m_loadFactor = 0.0;
    // Scratch.
    Eigen::Matrix3Xd m_trialX, m_motion, m_coupling;
    Eigen::VectorXd m_dq, m_q, m_fixed, m_rhs, m_permutedRhs, m_permutedSolution;
};

}  // namespace shellmuscle
