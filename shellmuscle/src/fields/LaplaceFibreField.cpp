#include <shellmuscle/Error.h>
#include <shellmuscle/fields/LaplaceFibreField.h>
#include <shellmuscle/geometry/GaussLegendreRule.h>

#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <cmath>
#include <string>
#include <vector>

namespace shellmuscle {

namespace {

const char* edgeName(ShellEdge edge) {
    switch (edge) {
        case ShellEdge::UMin:
            return "UMin";
        case ShellEdge::UMax:
            return "UMax";
        case ShellEdge::VMin:
            return "VMin";
        case ShellEdge::VMax:
            return "VMax";
    }
    return "?";
}

std::vector<int> getEdgeRow(const BSplineSurface& surface, ShellEdge edge) {
    const int nu = surface.getNumU(), nv = surface.getNumV();
    std::vector<int> points;
    if (edge == ShellEdge::UMin || edge == ShellEdge::UMax) {
        const int i = (edge == ShellEdge::UMin) ? 0 : nu - 1;
        for (int j = 0; j < nv; ++j)
            points.push_back(surface.index(i, j));
    } else {
        const int j = (edge == ShellEdge::VMin) ? 0 : nv - 1;
        for (int i = 0; i < nu; ++i)
            points.push_back(surface.index(i, j));
    }
    return points;
}

// Reference tangent basis, metric and its inverse at a basis evaluation.
struct LocalMetric {
    Eigen::Vector3d a1, a2;
    Eigen::Matrix2d metric, inverse;
    double area = 0;  // |a1 x a2|
};

LocalMetric calcLocalMetric(const BSplineSurface& surface, const SurfaceBasisValues& basis) {
    LocalMetric m;
    m.a1.setZero();
    m.a2.setZero();
    const Eigen::Matrix3Xd& P = surface.getControlPoints();
    for (int c = 0; c < basis.count; ++c) {
        m.a1 += basis.values(1, c) * P.col(basis.controlPoint[c]);
        m.a2 += basis.values(2, c) * P.col(basis.controlPoint[c]);
    }
    m.metric << m.a1.dot(m.a1), m.a1.dot(m.a2), m.a1.dot(m.a2), m.a2.dot(m.a2);
    const double det = m.metric.determinant();
    m.area = std::sqrt(std::max(det, 0.0));
    if (det > 0)
        m.inverse = m.metric.inverse();
    else
        m.inverse.setZero();
    return m;
}

}  // namespace

LaplaceFibreField::LaplaceFibreField(BSplineSurface surface, ShellEdge originEdge,
                                     ShellEdge insertionEdge)
    : m_surface(std::move(surface)), m_origin(originEdge), m_insertion(insertionEdge) {
    if (originEdge == insertionEdge)
        throw Error(std::string("LaplaceFibreField: origin and insertion are the same edge (") +
                    edgeName(originEdge) + ")");
    for (ShellEdge edge : {originEdge, insertionEdge}) {
        const bool acrossU = (edge == ShellEdge::UMin || edge == ShellEdge::UMax);
        const KnotVector& knots = acrossU ? m_surface.getKnotsU() : m_surface.getKnotsV();
        if (!knots.isOpen())
            throw Error(std::string("LaplaceFibreField: the knot vector across edge ") +
                        edgeName(edge) + " is not open (" + knots.toString() +
                        "); the edge values cannot be imposed on its control points");
    }
    solve();
}

void LaplaceFibreField::solve() {
    const BSplineSurface& S = m_surface;
    const int n = S.getNumControlPoints();

    // Dirichlet values: -1 origin, +1 insertion, 0 at a corner both edges share.
    std::vector<int> fixedState(n, 0);  // 0 free, 1 fixed
    Eigen::VectorXd phi = Eigen::VectorXd::Zero(n);
    for (int k : getEdgeRow(S, m_origin)) {
        fixedState[k] = 1;
        phi[k] = -1;
    }
    for (int k : getEdgeRow(S, m_insertion)) {
        phi[k] = fixedState[k] ? 0.0 : 1.0;
        fixedState[k] = 1;
    }
    std::vector<int> freeIndex(n, -1);
    int numFree = 0;
    for (int k = 0; k < n; ++k)
        if (!fixedState[k])
            freeIndex[k] = numFree++;

    // Stiffness K_ij = int A^ab R_i,a R_j,b dA over the free rows; fixed columns go to the
    // right-hand side.
    const std::vector<double> breaksU = S.getKnotsU().getBreakpoints();
    const std::vector<double> breaksV = S.getKnotsV().getBreakpoints();
    const GaussLegendreRule ruleU(S.getDegreeU() + 1), ruleV(S.getDegreeV() + 1);
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(numFree);
    SurfaceBasisValues basis;
    Eigen::Matrix<double, 2, kMaxSurfaceSupport> grad;
    for (size_t eu = 0; eu + 1 < breaksU.size(); ++eu) {
        for (size_t ev = 0; ev + 1 < breaksV.size(); ++ev) {
            for (int gu = 0; gu < ruleU.getNumPoints(); ++gu) {
                for (int gv = 0; gv < ruleV.getNumPoints(); ++gv) {
                    const double u = ruleU.getNode(gu, breaksU[eu], breaksU[eu + 1]);
                    const double v = ruleV.getNode(gv, breaksV[ev], breaksV[ev + 1]);
                    const double w = ruleU.getWeight(gu, breaksU[eu], breaksU[eu + 1]) *
                                     ruleV.getWeight(gv, breaksV[ev], breaksV[ev + 1]);
                    S.calcBasis(u, v, basis);
                    const LocalMetric m = calcLocalMetric(S, basis);
                    if (!(m.area > 0) || !std::isfinite(m.area))
                        throw Error("LaplaceFibreField: the surface is degenerate at (u, v) = (" +
                                    std::to_string(u) + ", " + std::to_string(v) + ")");
                    const int count = basis.count;
                    for (int c = 0; c < count; ++c)
                        grad.col(c) = m.inverse * basis.values.block<2, 1>(1, c);
                    const double dA = w * m.area;
                    for (int i = 0; i < count; ++i) {
                        const int row = freeIndex[basis.controlPoint[i]];
                        if (row < 0)
                            continue;
                        for (int j = 0; j < count; ++j) {
                            const int kj = basis.controlPoint[j];
                            const double Kij = dA * grad.col(i).dot(basis.values.block<2, 1>(1, j));
                            const int col = freeIndex[kj];
                            if (col >= 0)
                                triplets.emplace_back(row, col, Kij);
                            else
                                rhs[row] -= Kij * phi[kj];
                        }
                    }
                }
            }
        }
    }
    if (numFree > 0) {
        Eigen::SparseMatrix<double> K(numFree, numFree);
        K.setFromTriplets(triplets.begin(), triplets.end());
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
        if (solver.info() != Eigen::Success)
            throw Error(
                "LaplaceFibreField: the Laplace system is singular (is some control point "
                "connected to neither edge?)");
        const Eigen::VectorXd x = solver.solve(rhs);
        if (solver.info() != Eigen::Success || !x.allFinite())
            throw Error("LaplaceFibreField: the Laplace solve failed");
        for (int k = 0; k < n; ++k)
            if (freeIndex[k] >= 0)
                phi[k] = x[freeIndex[k]];
    }
    m_phi = std::move(phi);
}

double LaplaceFibreField::calcPotential(double u, double v) const {
    SurfaceBasisValues basis;
    m_surface.calcBasis(u, v, basis);
    double value = 0;
    for (int c = 0; c < basis.count; ++c)
        value += basis.values(0, c) * m_phi[basis.controlPoint[c]];
    return value;
}

Eigen::Vector2d LaplaceFibreField::calcParametricGradient(double u, double v) const {
    SurfaceBasisValues basis;
    m_surface.calcBasis(u, v, basis);
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (int c = 0; c < basis.count; ++c)
        g += basis.values.block<2, 1>(1, c) * m_phi[basis.controlPoint[c]];
    return g;
}

Eigen::Vector2d LaplaceFibreField::calcDirection(double u, double v) const {
    SurfaceBasisValues basis;
    m_surface.calcBasis(u, v, basis);
    const LocalMetric m = calcLocalMetric(m_surface, basis);
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (int c = 0; c < basis.count; ++c)
        g += basis.values.block<2, 1>(1, c) * m_phi[basis.controlPoint[c]];
    const Eigen::Vector2d f = m.inverse * g;
    const double length2 = g.dot(f);
    const std::string where = "(u, v) = (" + std::to_string(u) + ", " + std::to_string(v) + ")";
    if (!(m.area > 0))
        throw Error("LaplaceFibreField: the surface is degenerate at " + where);
    // The potential drops by 2 across the surface: compare the gradient with that scale.
    const double scale = 1.0 / std::sqrt(m.metric.trace());
    if (!(length2 > 1e-20 * scale * scale) || !std::isfinite(length2))
        throw Error("LaplaceFibreField: the potential has no gradient at " + where +
                    "; no fibre direction can be taken from it");
    return f / std::sqrt(length2);
}

Eigen::Vector3d LaplaceFibreField::calcDirection_G(double u, double v) const {
    const Eigen::Vector2d f = calcDirection(u, v);
    const SurfaceDerivatives d = m_surface.calcDerivatives(u, v);
    return f[0] * d.xu + f[1] * d.xv;
}

}  // namespace shellmuscle
