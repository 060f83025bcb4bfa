#include <shellmuscle/Error.h>
#include <shellmuscle/shell/ShellAssembler.h>

#include <Eigen/OrderingMethods>

#include <algorithm>
#include <cmath>
#include <limits>

namespace shellmuscle {
namespace {

// The positive part of the symmetric 2 x 2 stress resultant [[n0, n2], [n2, n1]] (stored as
// (n0, n1, n2)): its negative eigenvalues set to zero.
Eigen::Vector3d calcTensionPart(const Eigen::Vector3d& n) {
    const double mean = 0.5 * (n[0] + n[1]);
    const double radius = std::hypot(0.5 * (n[0] - n[1]), n[2]);
    const double larger = mean + radius, smaller = mean - radius;
    if (smaller >= 0)
        return n;
    if (larger <= 0)
        return Eigen::Vector3d::Zero();
    // the unit eigenvector of the larger eigenvalue: (larger - n1, n2), or an axis when the
    // resultant is diagonal
    Eigen::Vector2d e(larger - n[1], n[2]);
    if (!(e.norm() > 1e-12 * radius))
        e = n[0] >= n[1] ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
    e.normalize();
    return larger * Eigen::Vector3d(e[0] * e[0], e[1] * e[1], e[0] * e[1]);
}

}  // namespace

void ShellAssembler::initialize(const ShellModel& model, const ShellDofMap& dofs,
                                const Terms& terms, bool symmetric) {
    if (dofs.getNumControlPoints() != model.getNumControlPoints())
        throw Error("ShellAssembler: the dof map has " +
                    std::to_string(dofs.getNumControlPoints()) + " control points, the model " +
                    std::to_string(model.getNumControlPoints()));
    m_model = &model;
    m_dofs = &dofs;
    m_terms = &terms;
    m_symmetric = symmetric;
    std::vector<std::pair<int, int>> extra;
    for (const auto& term : terms)
        term->appendCouplings(model, extra);
    m_graph = ShellCouplingGraph(model, extra);

    // Full pattern in dof order: every free (row, column) of every coupled control-point pair.
    const int numPairs = m_graph.getNumPairs();
    const int numFree = dofs.getNumFreeDofs();
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(static_cast<size_t>(numPairs) * 9);
    for (int p = 0; p < numPairs; ++p) {
        const int k = m_graph.getPairRow(p), l = m_graph.getPairColumn(p);
        for (int c = 0; c < 3; ++c)
            for (int d = 0; d < 3; ++d) {
                const int row = dofs.getDof(k, c), col = dofs.getDof(l, d);
                if (row >= 0 && col >= 0)
                    triplets.emplace_back(row, col, 1.0);
            }
    }
    Eigen::SparseMatrix<double> pattern(numFree, numFree);
    pattern.setFromTriplets(triplets.begin(), triplets.end());

    // Fill-reducing order, once: the factorisation then runs on the matrix as stored.
    m_permutation.resize(numFree);
    if (numFree > 0) {
        Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
        Eigen::AMDOrdering<int> amd;
        amd(pattern, inverse);
        const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> forward =
            inverse.inverse();
        for (int d = 0; d < numFree; ++d)
            m_permutation[d] = forward.indices()[d];
    }
    const auto keep = [this](int row, int col) { return !m_symmetric || row <= col; };
    std::vector<Eigen::Triplet<double>> stored;
    stored.reserve(triplets.size());
    for (const auto& t : triplets) {
        const int row = m_permutation[t.row()], col = m_permutation[t.col()];
        if (keep(row, col))
            stored.emplace_back(row, col, 1.0);
    }
    m_tangent.resize(numFree, numFree);
    m_tangent.setFromTriplets(stored.begin(), stored.end());
    m_tangent.makeCompressed();
    const int* outer = m_tangent.outerIndexPtr();
    const int* inner = m_tangent.innerIndexPtr();
    m_pairValueIndex.assign(static_cast<size_t>(numPairs) * 9, -1);
    for (int p = 0; p < numPairs; ++p) {
        const int k = m_graph.getPairRow(p), l = m_graph.getPairColumn(p);
        for (int c = 0; c < 3; ++c)
            for (int d = 0; d < 3; ++d) {
                const int rowDof = dofs.getDof(k, c), colDof = dofs.getDof(l, d);
                if (rowDof < 0 || colDof < 0)
                    continue;
                const int row = m_permutation[rowDof], col = m_permutation[colDof];
                if (!keep(row, col))
                    continue;
                const int* it = std::lower_bound(inner + outer[col], inner + outer[col + 1], row);
                m_pairValueIndex[9 * static_cast<size_t>(p) + 3 * c + d] =
                    static_cast<int>(it - inner);
            }
    }
    m_diagonalIndex.assign(numFree, -1);
    for (int col = 0; col < numFree; ++col) {
        const int* it = std::lower_bound(inner + outer[col], inner + outer[col + 1], col);
        if (it != inner + outer[col + 1] && *it == col)
            m_diagonalIndex[col] = static_cast<int>(it - inner);
    }
    m_blocks.assign(numPairs, Eigen::Matrix3d::Zero());
    const int numPoints = model.getNumControlPoints();
    m_gradient.setZero(3, numPoints);
    m_termGradient.setZero(3, numPoints);
    m_residual.setZero(numFree);
    const int nE = model.getNumElementControlPoints();
    m_kinematics.resize(nE);
    m_elementX.resize(3, nE);
    m_elementGradient.resize(3, nE);
    m_elementBlocks.setZero(9, nE * nE);
    m_U.setZero(9, nE);
    m_V.setZero(9, nE);
    m_DBn.assign(nE, Eigen::Matrix3d::Zero());
    m_DBm.assign(nE, Eigen::Matrix3d::Zero());
}

void ShellAssembler::assembleInternal(const Eigen::Matrix3Xd& x_G, bool wantTangent,
                                      ShellAssemblyResult& result) {
    const ShellModel& model = *m_model;
    const ShellMaterial& material = model.getMaterial();
    const bool bending = model.hasBending();
    const int nE = model.getNumElementControlPoints();
    const int perElement = model.getNumQuadraturePointsPerElement();
    ShellSectionState state;
    state.hasBending = bending;
    ShellSectionResponse response;
    double energy = 0;

    for (int e = 0; e < model.getNumElements(); ++e) {
        const int* cps = model.getElementControlPoints(e);
        for (int i = 0; i < nE; ++i)
            m_elementX.col(i) = x_G.col(cps[i]);
        m_elementGradient.setZero();
        if (wantTangent)
            m_elementBlocks.setZero();

        const int firstPoint = model.getElementFirstQuadraturePoint(e);
        for (int qi = firstPoint; qi < firstPoint + perElement; ++qi) {
            const ShellQuadraturePoint& point = model.getQuadraturePoint(qi);
            const auto basis = model.getBasis(qi);
            if (!m_kinematics.calc(basis, m_elementX, bending)) {
                result.valid = false;
                continue;
            }
            const ShellPointGeometry& g = m_kinematics.getGeometry();
            state.A = point.A;
            state.B = point.B;
            if (bending)
                state.setCurrent(g.metric, g.curvature);
            else
                state.setCurrent(g.metric, point.B);  // kappa = 0, unused
            material.calcSectionResponse(state, model.getParameters(qi), wantTangent, response);
            if (!response.valid) {
                result.valid = false;
                continue;
            }
            const double w = point.area_m2;
            energy += w * response.energy;
            const Eigen::Vector3d wn = w * response.n;
            const Eigen::Vector3d wm = w * response.m;
            for (int k = 0; k < nE; ++k) {
                Eigen::Vector3d gk = m_kinematics.getMembraneDerivative(k).transpose() * wn;
                if (bending)
                    gk += m_kinematics.getBendingDerivative(k).transpose() * wm;
                m_elementGradient.col(k) += gk;
            }
            if (!wantTangent)
                continue;

            const Eigen::Matrix<double, 6, 6> D = w * response.tangent;
            // the stress resultant of the geometric stiffness (setTensionOnlyGeometricStiffness)
            const Eigen::Vector3d wnGeometric = m_tensionOnly ? calcTensionPart(wn) : wn;
            if (!bending) {
                // Block (k, l) = Bm_k^T D Bm_l + g_kl I with Bm_k^T = [R_k,u a1 | R_k,v a2 |
                // R_k,u a2 + R_k,v a1], so it is R_k,u U_l + R_k,v V_l with
                //   U_l = a1 r0 + a2 r2 + (n0 R_l,u + n2 R_l,v) I,
                //   V_l = a2 r1 + a1 r2 + (n1 R_l,v + n2 R_l,u) I,   r_i = row i of D Bm_l.
                const Eigen::Matrix3d Dmm = D.topLeftCorner<3, 3>();
                for (int l = 0; l < nE; ++l) {
                    const Eigen::Matrix3d DB = Dmm * m_kinematics.getMembraneDerivative(l);
                    const double Ru = basis(1, l), Rv = basis(2, l);
                    Eigen::Map<Eigen::Matrix3d> U(m_U.col(l).data()), V(m_V.col(l).data());
                    U.noalias() = g.a1 * DB.row(0) + g.a2 * DB.row(2);
                    V.noalias() = g.a2 * DB.row(1) + g.a1 * DB.row(2);
                    U.diagonal().array() += wnGeometric[0] * Ru + wnGeometric[2] * Rv;
                    V.diagonal().array() += wnGeometric[1] * Rv + wnGeometric[2] * Ru;
                }
                for (int l = 0; l < nE; ++l) {
                    const auto Ul = m_U.col(l);
                    const auto Vl = m_V.col(l);
                    for (int k = 0; k <= l; ++k)
                        m_elementBlocks.col(k + nE * l).noalias() +=
                            basis(1, k) * Ul + basis(2, k) * Vl;
                }
            } else {
                m_kinematics.prepareSecondDerivatives(wnGeometric, wm);
                const Eigen::Matrix3d Dmm = D.topLeftCorner<3, 3>(), Dmb = D.topRightCorner<3, 3>(),
                                      Dbm = D.bottomLeftCorner<3, 3>(),
                                      Dbb = D.bottomRightCorner<3, 3>();
                for (int l = 0; l < nE; ++l) {
                    const Eigen::Matrix3d& Bm = m_kinematics.getMembraneDerivative(l);
                    const Eigen::Matrix3d& Bb = m_kinematics.getBendingDerivative(l);
                    m_DBn[l] = Dmm * Bm + Dmb * Bb;
                    m_DBm[l] = Dbm * Bm + Dbb * Bb;
                }
                for (int l = 0; l < nE; ++l)
                    for (int k = 0; k <= l; ++k) {
                        Eigen::Map<Eigen::Matrix3d> K(m_elementBlocks.col(k + nE * l).data());
                        K.noalias() += m_kinematics.getMembraneDerivative(k).transpose() * m_DBn[l];
                        K.noalias() += m_kinematics.getBendingDerivative(k).transpose() * m_DBm[l];
                        K += m_kinematics.calcSecondDerivativeBlock(k, l);
                    }
            }
        }

        for (int i = 0; i < nE; ++i)
            m_gradient.col(cps[i]) += m_elementGradient.col(i);
        if (wantTangent) {
            const int* pairs = m_graph.getElementPairs(e);
            for (int l = 0; l < nE; ++l)
                for (int k = 0; k <= l; ++k) {
                    const Eigen::Map<const Eigen::Matrix3d> K(
                        m_elementBlocks.col(k + nE * l).data());
                    m_blocks[pairs[k + nE * l]] += K;
                    if (k != l)
                        m_blocks[pairs[l + nE * k]] += K.transpose();
                }
        }
    }
    result.internalEnergy = energy;
}

ShellAssemblyResult ShellAssembler::assemble(const Eigen::Matrix3Xd& x_G, double loadFactor,
                                             bool wantTangent) {
    if (!m_model)
        throw Error("ShellAssembler::assemble: initialize() was not called");
    if (x_G.cols() != m_model->getNumControlPoints())
        throw Error("ShellAssembler::assemble: " + std::to_string(x_G.cols()) +
                    " control points given, the model has " +
                    std::to_string(m_model->getNumControlPoints()));
    ShellAssemblyResult result;
    m_gradient.setZero();
    m_termGradient.setZero();
    if (wantTangent)
        for (auto& block : m_blocks)
            block.setZero();

    assembleInternal(x_G, wantTangent, result);
    result.internalForceNorm = m_gradient.norm();

    double termEnergy = 0;
    ShellTermOutput out(m_graph, termEnergy, m_termGradient, m_blocks, result.valid);
    const ShellTermInput in{*m_model, x_G, loadFactor, wantTangent};
    for (const auto& term : *m_terms)
        term->addContribution(in, out);
    result.termForceNorm = m_termGradient.norm();
    m_gradient += m_termGradient;
    result.energy = result.internalEnergy + termEnergy;
    if (!result.valid)
        result.energy = std::numeric_limits<double>::infinity();

    m_dofs->reduce(m_gradient, m_residual);
    if (wantTangent) {
        double* values = m_tangent.valuePtr();
        std::fill(values, values + m_tangent.nonZeros(), 0.0);
        const int numPairs = m_graph.getNumPairs();
        for (int p = 0; p < numPairs; ++p) {
            const int k = m_graph.getPairRow(p), l = m_graph.getPairColumn(p);
            const int* index = &m_pairValueIndex[9 * static_cast<size_t>(p)];
            if (m_dofs->hasRotatedFrame(k) || m_dofs->hasRotatedFrame(l)) {
                const Eigen::Matrix3d K =
                    m_dofs->getFrame(k).transpose() * m_blocks[p] * m_dofs->getFrame(l);
                for (int c = 0; c < 3; ++c)
                    for (int d = 0; d < 3; ++d)
                        if (index[3 * c + d] >= 0)
                            values[index[3 * c + d]] += K(c, d);
            } else {
                const Eigen::Matrix3d& K = m_blocks[p];
                for (int c = 0; c < 3; ++c)
                    for (int d = 0; d < 3; ++d)
                        if (index[3 * c + d] >= 0)
                            values[index[3 * c + d]] += K(c, d);
            }
        }
    }
    return result;
}

void ShellAssembler::addToDiagonal(const Eigen::VectorXd& d) {
    if (d.size() != static_cast<Eigen::Index>(m_permutation.size()))
        throw Error("ShellAssembler::addToDiagonal: " + std::to_string(d.size()) + " values for " +
                    std::to_string(m_permutation.size()) + " free dofs");
    double* values = m_tangent.valuePtr();
    for (size_t dof = 0; dof < m_permutation.size(); ++dof)
        values[m_diagonalIndex[m_permutation[dof]]] += d[static_cast<Eigen::Index>(dof)];
}

ShellAssemblyResult ShellAssembler::assembleInternalOnly(const Eigen::Matrix3Xd& x_G) {
    if (!m_model)
        throw Error("ShellAssembler::assembleInternalOnly: initialize() was not called");
    if (x_G.cols() != m_model->getNumControlPoints())
        throw Error("ShellAssembler::assembleInternalOnly: " + std::to_string(x_G.cols()) +
                    " control points given, the model has " +
                    std::to_string(m_model->getNumControlPoints()));
    ShellAssemblyResult result;
    m_gradient.setZero();
    assembleInternal(x_G, false, result);
    result.internalForceNorm = m_gradient.norm();
    result.energy = result.valid ? result.internalEnergy : std::numeric_limits<double>::infinity();
    m_dofs->reduce(m_gradient, m_residual);
    return result;
}

double ShellAssembler::calcMaxDiagonal() const {
    double maxDiagonal = 0;
    const double* values = m_tangent.valuePtr();
    for (int index : m_diagonalIndex)
        if (index >= 0)
            maxDiagonal = std::max(maxDiagonal, std::abs(values[index]));
    return maxDiagonal;
}

void ShellAssembler::multiplyFullTangent(const Eigen::Matrix3Xd& dx, Eigen::Matrix3Xd& y) const {
    y.setZero(3, dx.cols());
    for (int p = 0; p < m_graph.getNumPairs(); ++p)
        y.col(m_graph.getPairRow(p)) += m_blocks[p] * dx.col(m_graph.getPairColumn(p));
}

Eigen::MatrixXd ShellAssembler::calcDenseTangent() const {
    const int n = static_cast<int>(m_tangent.rows());
    const Eigen::MatrixXd stored = Eigen::MatrixXd(m_tangent);
    Eigen::MatrixXd dense(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            int row = m_permutation[i], col = m_permutation[j];
            if (m_symmetric && row > col)
                std::swap(row, col);
            dense(i, j) = stored(row, col);
        }
    return dense;
}

}  // namespace shellmuscle
