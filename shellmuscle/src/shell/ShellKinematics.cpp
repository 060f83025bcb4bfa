#include <shellmuscle/shell/ShellKinematics.h>

#include <Eigen/Geometry>

#include <cmath>

namespace shellmuscle {

namespace {
// [v]x, the matrix of v x (.)
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
    return S;
}
}  // namespace

ShellKinematics::ShellKinematics(int numControlPoints) {
    resize(numControlPoints);
}

void ShellKinematics::resize(int numControlPoints) {
    m_n = numControlPoints;
    m_dEps.resize(m_n);
    m_dKappa.resize(m_n);
    m_T.resize(m_n);
    m_dA3.resize(m_n);
    m_jRow.resize(m_n);
    m_mA3.resize(m_n);
    m_mR.resize(m_n);
}

bool ShellKinematics::calc(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& basis,
                           const Eigen::Ref<const Eigen::Matrix3Xd>& x, bool bending) {
    m_bending = bending;
    m_basis = basis.data();
    const int n = m_n;
    ShellPointGeometry& g = m_geometry;
    g.x.setZero();
    g.a1.setZero();
    g.a2.setZero();
    for (int k = 0; k < n; ++k) {
        const double* R = m_basis + 6 * k;
        const Eigen::Vector3d xk = x.col(k);
        g.x += R[0] * xk;
        g.a1 += R[1] * xk;
        g.a2 += R[2] * xk;
    }
    g.metric = Eigen::Vector3d(g.a1.dot(g.a1), g.a2.dot(g.a2), g.a1.dot(g.a2));
    // d eps / d x_k: rows R_u a1, R_v a2, R_u a2 + R_v a1.
    for (int k = 0; k < n; ++k) {
        const double* R = m_basis + 6 * k;
        Eigen::Matrix3d& D = m_dEps[k];
        D.row(0) = R[1] * g.a1.transpose();
        D.row(1) = R[2] * g.a2.transpose();
        D.row(2) = R[1] * g.a2.transpose() + R[2] * g.a1.transpose();
    }
    if (!bending)
        return true;

    g.xuu.setZero();
    g.xuv.setZero();
    g.xvv.setZero();
    for (int k = 0; k < n; ++k) {
        const double* R = m_basis + 6 * k;
        const Eigen::Vector3d xk = x.col(k);
        g.xuu += R[3] * xk;
        g.xuv += R[4] * xk;
        g.xvv += R[5] * xk;
    }
    const Eigen::Vector3d t = g.a1.cross(g.a2);
    g.j = t.norm();
    if (!(g.j > 0) || !std::isfinite(g.j))
        return false;
    g.a3 = t / g.j;
    g.curvature = Eigen::Vector3d(g.xuu.dot(g.a3), g.xvv.dot(g.a3), g.xuv.dot(g.a3));

    // t~_k = d(a1 x a2)/dx_k = R_v [a1]x - R_u [a2]x, a3_k = (I - a3 a3^T) t~_k / j.
    const Eigen::Matrix3d S1 = skew(g.a1), S2 = skew(g.a2);
    const Eigen::Matrix3d P = (Eigen::Matrix3d::Identity() - g.a3 * g.a3.transpose()) / g.j;
    // Rows of the bending strain derivative: -(R_I a3^T + xt_I^T A3_k), xt = [xuu, xvv, 2 xuv].
    const Eigen::Vector3d xt[3] = {g.xuu, g.xvv, 2.0 * g.xuv};
    for (int k = 0; k < n; ++k) {
        const double* R = m_basis + 6 * k;
        Eigen::Matrix3d& T = m_T[k];
        T = R[2] * S1 - R[1] * S2;
        Eigen::Matrix3d& A3k = m_dA3[k];
        A3k = P * T;
        m_jRow[k] = g.a3.transpose() * T;
        const double RI[3] = {R[3], R[5], 2.0 * R[4]};
        Eigen::Matrix3d& D = m_dKappa[k];
        for (int I = 0; I < 3; ++I)
            D.row(I) = -(RI[I] * g.a3.transpose() + xt[I].transpose() * A3k);
    }
    return true;
}

void ShellKinematics::prepareSecondDerivatives(const Eigen::Vector3d& n, const Eigen::Vector3d& m) {
    m_n3 = n;
    m_m3 = m;
    if (!m_bending)
        return;
    const ShellPointGeometry& g = m_geometry;
    // M = sum_I m_I xt_I, and the per-point contractions used by every block.
    m_M = m[0] * g.xuu + m[1] * g.xvv + 2.0 * m[2] * g.xuv;
    m_Ma3 = m_M.dot(g.a3);
    // W(v)_ij = eps_ijm v_m = -[v]x: the contraction of (e_i x e_j) with v.
    m_WM = -skew(m_M);
    m_Wa3 = -skew(g.a3);
    for (int k = 0; k < m_n; ++k) {
        const double* R = m_basis + 6 * k;
        m_mR[k] = m[0] * R[3] + m[1] * R[5] + 2.0 * m[2] * R[4];
        m_mA3[k] = m_M.transpose() * m_dA3[k];
    }
}

double ShellKinematics::calcMembraneSecondDerivative(int k, int l) const {
    // d2 a_ab / dx_ki dx_lj = (R_k,a R_l,b + R_k,b R_l,a) delta_ij.
    const double* Rk = m_basis + 6 * k;
    const double* Rl = m_basis + 6 * l;
    return m_n3[0] * Rk[1] * Rl[1] + m_n3[1] * Rk[2] * Rl[2] +
           m_n3[2] * (Rk[1] * Rl[2] + Rk[2] * Rl[1]);
}

Eigen::Matrix3d ShellKinematics::calcSecondDerivativeBlock(int k, int l) const {
    Eigen::Matrix3d block = calcMembraneSecondDerivative(k, l) * Eigen::Matrix3d::Identity();
    if (!m_bending)
        return block;
    const ShellPointGeometry& g = m_geometry;
    const double* Rk = m_basis + 6 * k;
    const double* Rl = m_basis + 6 * l;
    // d2 (a1 x a2) / dx_ki dx_lj = c_kl (e_i x e_j) with c_kl = R_k,u R_l,v - R_k,v R_l,u.
    const double c = Rk[1] * Rl[2] - Rk[2] * Rl[1];
    // sum_I m_I d2 b_I = mR_k A3_l + mR_l A3_k^T + M . a3_rs, with
    // a3_rs = (t_rs - a3_s j_r - a3_r j_s - a3 j_rs) / j,  j_rs = a3_s . t_r + a3 . t_rs.
    Eigen::Matrix3d d2b = m_mR[k] * m_dA3[l] + m_mR[l] * m_dA3[k].transpose();
    const Eigen::Matrix3d jrs = m_T[k].transpose() * m_dA3[l] + c * m_Wa3;
    d2b += (c * m_WM - m_jRow[k].transpose() * m_mA3[l] - m_mA3[k].transpose() * m_jRow[l] -
            m_Ma3 * jrs) /
           g.j;
    // kappa = B - b.
    block -= d2b;
    return block;
}

void ShellKinematics::getStrainJacobians(Eigen::MatrixXd& dEps, Eigen::MatrixXd& dKappa) const {
    dEps.setZero(3, 3 * m_n);
    dKappa.setZero(3, 3 * m_n);
    for (int k = 0; k < m_n; ++k) {
        dEps.block<3, 3>(0, 3 * k) = m_dEps[k];
        if (m_bending)
            dKappa.block<3, 3>(0, 3 * k) = m_dKappa[k];
    }
}

}  // namespace shellmuscle
