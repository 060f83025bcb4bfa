#pragma once
/// @file
/// Kinematics of the rotation-free Kirchhoff–Love shell at one quadrature point (Kiendl et al.
/// 2009, CMAME 198, sec. 3 and appendix): current base vectors, metric and curvature, and the first
/// and second derivatives of the membrane and bending strains with respect to the control-point
/// coordinates, all analytic. Strain conventions as in ShellMaterial.h.

#include <Eigen/Core>

#include <vector>

namespace shellmuscle {

/// Current geometry at a quadrature point.
struct ShellPointGeometry {
    Eigen::Vector3d x, a1, a2;      ///< position and covariant base vectors
    Eigen::Vector3d xuu, xuv, xvv;  ///< second parametric derivatives (bending only)
    Eigen::Vector3d a3;             ///< unit normal a1 x a2 / j (bending only)
    double j = 0;                   ///< |a1 x a2| (bending only)
    Eigen::Vector3d metric;         ///< a_ab, Voigt [11, 22, 12]
    Eigen::Vector3d curvature;      ///< b_ab = x_,ab . a3, Voigt [11, 22, 12] (bending only)
};

/// Workspace that evaluates the kinematics of one quadrature point at a time. Sized once for the
/// number of control points per element; calc() and the derivative queries never allocate.
///
/// Degrees of freedom are the Cartesian coordinates of the element's control points, ordered
/// (point 0: x, y, z), (point 1: x, y, z), ... Derivatives are returned per control point as 3 x 3
/// blocks (rows: Voigt strain component, columns: x, y, z).
class ShellKinematics {
public:
    explicit ShellKinematics(int numControlPoints = 0);
    /// Changes the number of control points per element (allocates).
    void resize(int numControlPoints);
    int getNumControlPoints() const { return m_n; }

    /// Geometry and first derivatives at a point with basis values `basis` (6 x n: R, R_u, R_v,
    /// R_uu, R_uv, R_vv) and the element's current control points x (3 x n).
    /// @return false if the surface is degenerate there (j = 0 or not finite, bending only)
    bool calc(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& basis,
              const Eigen::Ref<const Eigen::Matrix3Xd>& x, bool bending);

    const ShellPointGeometry& getGeometry() const { return m_geometry; }
    /// d eps / d x_k (3 x 3): eps = [eps_11, eps_22, 2 eps_12].
    const Eigen::Matrix3d& getMembraneDerivative(int k) const { return m_dEps[k]; }
    /// d kappa / d x_k (3 x 3): kappa = [kappa_11, kappa_22, 2 kappa_12] (bending only).
    const Eigen::Matrix3d& getBendingDerivative(int k) const { return m_dKappa[k]; }

    /// Prepares secondDerivativeBlock() for the weights n and m (e.g. the stress resultants).
    void prepareSecondDerivatives(const Eigen::Vector3d& n, const Eigen::Vector3d& m);
    /// The 3 x 3 block (k, l) of sum_I n_I d2 eps_I / dx_k dx_l + m_I d2 kappa_I / dx_k dx_l with
    /// the weights of the last prepareSecondDerivatives() call. Block (l, k) is its transpose.
    Eigen::Matrix3d calcSecondDerivativeBlock(int k, int l) const;
    /// Membrane part only, as a scalar: the block is this value times the identity.
    double calcMembraneSecondDerivative(int k, int l) const;

    /// Dense first derivatives (3 x 3n each), for tests and tools (allocates).
    void getStrainJacobians(Eigen::MatrixXd& dEps, Eigen::MatrixXd& dKappa) const;

private:
    int m_n = 0;
    bool m_bending = true;
    const double* m_basis = nullptr;  // 6 x n column-major, valid between calc() calls
    ShellPointGeometry m_geometry;
    std::vector<Eigen::Matrix3d> m_dEps, m_dKappa;
    // Bending: T_k = d(a1 x a2)/dx_k, A3_k = d a3 / dx_k, their contractions with a3 and M.
    std::vector<Eigen::Matrix3d> m_T, m_dA3;
    std::vector<Eigen::RowVector3d> m_jRow, m_mA3;
    std::vector<double> m_mR;
    Eigen::Vector3d m_n3 = Eigen::Vector3d::Zero(), m_m3 = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_M = Eigen::Vector3d::Zero();
    double m_Ma3 = 0;
    Eigen::Matrix3d m_WM, m_Wa3;
};

}  // namespace shellmuscle
