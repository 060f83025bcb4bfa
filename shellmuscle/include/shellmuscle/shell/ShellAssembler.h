#pragma once
/// @file
/// Assembly of the reduced residual and sparse tangent of a shell system: the shell's internal
/// energy (element loop over the precomputed quadrature points) plus any energy terms, mapped to
/// the free degrees of freedom of a ShellDofMap.

#include <shellmuscle/shell/ShellCouplingGraph.h>
#include <shellmuscle/shell/ShellDofMap.h>
#include <shellmuscle/shell/ShellEnergyTerm.h>
#include <shellmuscle/shell/ShellKinematics.h>
#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <vector>

namespace shellmuscle {

/// Summary of one assembly.
struct ShellAssemblyResult {
    /// Total potential energy: internal strain energy plus the terms' energies (J).
    double energy = 0;
    /// Internal strain energy alone (J).
    double internalEnergy = 0;
    /// Norm of the internal forces at all control-point coordinates, constrained ones included
    /// (reactions), and of the terms' forces (N): the force scale of convergence tests.
    double internalForceNorm = 0;
    double termForceNorm = 0;
    /// False if some quadrature point left the material's domain or the surface degenerated.
    bool valid = true;
};

/// Builds the sparsity pattern once (initialize) and re-assembles into it (assemble): the tangent
/// values are zeroed and added through precomputed indices, without allocation.
///
/// The tangent is stored in a fill-reducing order (AMD, computed once from the pattern): row and
/// column getPermutation()[d] hold free dof d, so that a sparse factorisation needs no ordering
/// or copy per iteration. For a symmetric system only the upper triangle (in that order) is
/// stored.
class ShellAssembler {
public:
    using Terms = std::vector<std::shared_ptr<ShellEnergyTerm>>;

    /// Builds the coupling graph, the reduced sparse pattern and the scatter maps. The model,
    /// dof map and terms must outlive the assembler's use (or re-initialize).
    /// @param symmetric  store only the upper triangle (all terms symmetric)
    void initialize(const ShellModel& model, const ShellDofMap& dofs, const Terms& terms,
                    bool symmetric);
    bool isInitialized() const { return m_model != nullptr; }

    /// With `tensionOnly`, the tangent's geometric stiffness (the membrane stress resultant times
    /// the second derivative of the strain) uses the positive part of the membrane stress: its
    /// compressive principal part is dropped from the tangent, the energy and gradient stay
    /// exact. A compressed sheet's exact tangent is indefinite (it would buckle or wrinkle), so
    /// a solver has to shift it to factorise it, and a shift large enough for a stiff tendon in
    /// compression also stops the step from relaxing the rest of the sheet; the tension-only
    /// tangent is positive semidefinite in its geometric part and exact wherever the sheet is
    /// in tension. Default false (the exact tangent, as the finite-difference checks use).
    void setTensionOnlyGeometricStiffness(bool tensionOnly) { m_tensionOnly = tensionOnly; }
    bool getTensionOnlyGeometricStiffness() const { return m_tensionOnly; }

    /// Assembles at control points x_G (3 x N) and load factor: energy, full gradient, reduced
    /// residual and (if wantTangent) the reduced tangent.
    ShellAssemblyResult assemble(const Eigen::Matrix3Xd& x_G, double loadFactor, bool wantTangent);
    /// The shell's internal (strain) energy alone, without the terms: energy, full gradient and
    /// reduced residual of the internal part; the tangent is not touched.
    ShellAssemblyResult assembleInternalOnly(const Eigen::Matrix3Xd& x_G);

    /// Gradient of the total energy at every control-point coordinate (3 x N, N), constrained
    /// ones included: at a fixed control point it is the force the support exerts on the shell.
    const Eigen::Matrix3Xd& getFullGradient() const { return m_gradient; }
    /// The terms' part of the full gradient of the last assemble() (3 x N, N).
    const Eigen::Matrix3Xd& getTermGradient() const { return m_termGradient; }
    /// Reduced residual r = T^T dE/dx (free degrees of freedom, N).
    const Eigen::VectorXd& getResidual() const { return m_residual; }
    /// Reduced tangent dr/dq in the permuted order (upper triangle only if symmetric).
    const Eigen::SparseMatrix<double>& getTangent() const { return m_tangent; }
    /// New index of each free dof in the tangent's order.
    const std::vector<int>& getPermutation() const { return m_permutation; }
    bool isSymmetricStorage() const { return m_symmetric; }
    /// Adds d[dof] to the reduced tangent's diagonal entry of every free dof (d in dof order), e.g.
    /// a lumped mass matrix over h^2 for an implicit time step. Changes the stored tangent until
    /// the next assembly with tangent.
    /// @throws shellmuscle::Error if d has not one entry per free dof
    void addToDiagonal(const Eigen::VectorXd& d);
    /// Largest |diagonal entry| of the reduced tangent of the last assembly with tangent (N/m).
    double calcMaxDiagonal() const;
    /// y = K dx with the full (unconstrained) tangent of the last assembly with tangent, in
    /// Cartesian control-point coordinates (3 x N each). Used for the coupling of prescribed
    /// motions to the free dofs.
    void multiplyFullTangent(const Eigen::Matrix3Xd& dx, Eigen::Matrix3Xd& y) const;
    /// The tangent as a dense matrix in dof order, both triangles (for tests; allocates).
    Eigen::MatrixXd calcDenseTangent() const;
    const ShellCouplingGraph& getGraph() const { return m_graph; }

private:
    void assembleInternal(const Eigen::Matrix3Xd& x_G, bool wantTangent,
                          ShellAssemblyResult& result);

    const ShellModel* m_model = nullptr;
    const ShellDofMap* m_dofs = nullptr;
    const Terms* m_terms = nullptr;
    ShellCouplingGraph m_graph;
    Eigen::SparseMatrix<double> m_tangent;
    std::vector<int> m_pairValueIndex;  // 9 per pair: value index of (c, d), or -1
    std::vector<int> m_permutation;     // dof -> row/column of the tangent
    std::vector<int> m_diagonalIndex;   // value index of each diagonal entry
    bool m_symmetric = true;
    bool m_tensionOnly = false;
    std::vector<Eigen::Matrix3d> m_blocks;
    Eigen::Matrix3Xd m_gradient, m_termGradient;
    Eigen::VectorXd m_residual;
    // Element workspace.
    ShellKinematics m_kinematics;
    Eigen::Matrix3Xd m_elementX, m_elementGradient;
    // Element tangent blocks, column k + nE l is the 3 x 3 block (k, l) stored column-major.
    Eigen::Matrix<double, 9, Eigen::Dynamic> m_elementBlocks;
    // Membrane: block (k, l) = R_k,u U_l + R_k,v V_l (columns per l, 3 x 3 column-major).
    Eigen::Matrix<double, 9, Eigen::Dynamic> m_U, m_V;
    std::vector<Eigen::Matrix3d> m_DBn, m_DBm;
};

}  // namespace shellmuscle
