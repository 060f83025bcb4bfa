#pragma once
/// @file
/// The material interface of the Kirchhoff–Love shell: from the section state at one quadrature
/// point (reference and current metric and curvature) to the stress resultants and their tangent.
///
/// Conventions (used by every material and by ShellKinematics):
/// - Surface tensors are stored in Voigt order [11, 22, 12] in the covariant basis (a1, a2).
/// - Membrane strain eps_ab = (a_ab - A_ab) / 2 and bending strain kappa_ab = B_ab - b_ab, where
///   b_ab = x_,ab . a3 (a3 = a1 x a2 / |a1 x a2|); a surface bent towards its normal a3 therefore
///   has b > 0 and the bending strain of bending it further towards a3 is negative. The
///   through-thickness Green–Lagrange strain is E_ab(theta3) = eps_ab + theta3 kappa_ab.
/// - Strain vectors carry the engineering shear: eps = [eps_11, eps_22, 2 eps_12], likewise kappa,
///   and the resultants are the contravariant components n = [n^11, n^22, n^12] (N/m) and
///   m = [m^11, m^22, m^12] (N), so that the virtual work per reference area is
///   delta W = n . delta eps + m . delta kappa.

#include <shellmuscle/geometry/GaussLegendreRule.h>

#include <Eigen/Core>

#include <array>
#include <limits>
#include <string>

namespace shellmuscle {

/// Material parameters of one quadrature point. A fixed set of named fields, so that per-point
/// storage is flat and materials read what they need without casts; fields a material does not
/// use are ignored. Spatially varying values (textures) are sampled into these at set-up.
struct ShellMaterialParameters {
    /// Shell thickness (m), > 0.
    double thickness_m = 1e-3;
    /// Unit fibre direction as contravariant components (f^1, f^2) in the reference tangent basis
    /// (A1, A2), so that the fibre vector is f^1 A1 + f^2 A2 (dimensionless; unit length in the
    /// reference metric). Used by fibre materials.
    Eigen::Vector2d fibreDirection = Eigen::Vector2d(1.0, 0.0);
    /// Muscle activation in [0, 1] (dimensionless). Used by active fibre materials.
    double activation = 0.0;
    /// Tendon fraction in [0, 1]: 0 muscle belly, 1 tendon (stiff, passive). Fibre materials blend.
    double tendonRatio = 0.0;
    /// Maximum isometric fibre stress (Pa). Used by active fibre materials.
    double sigmaMax_Pa = 3e5;
    /// Fibre stretch rate (1/s), for force–velocity laws; 0 for static equilibrium.
    double fibreStretchRate_per_s = 0.0;
    /// Free slots for materials that need more per-point data (meaning defined by the material).
    std::array<double, 4> extra{};
};

/// Geometry of the shell section at one quadrature point, reference and current.
/// Curvatures (B, b) and the normal a3 are valid only when hasBending is true.
struct ShellSectionState {
    /// Reference metric A_ab and curvature B_ab, Voigt [11, 22, 12] (m^2 and m per unit^2 of the
    /// parametric coordinates).
    Eigen::Vector3d A = Eigen::Vector3d(1, 1, 0), B = Eigen::Vector3d::Zero();
    /// Current metric a_ab and curvature b_ab, Voigt [11, 22, 12].
    Eigen::Vector3d a = Eigen::Vector3d(1, 1, 0), b = Eigen::Vector3d::Zero();
    /// Membrane and bending strain with engineering shear (see file comment).
    Eigen::Vector3d epsilon = Eigen::Vector3d::Zero(), kappa = Eigen::Vector3d::Zero();
    /// True if the model includes bending (curvatures computed, m and its tangent wanted).
    bool hasBending = true;

    /// Sets a (and b) and recomputes epsilon and kappa from them and A, B.
    void setCurrent(const Eigen::Vector3d& metric, const Eigen::Vector3d& curvature) {
        a = metric;
        b = curvature;
        epsilon = Eigen::Vector3d(0.5 * (a[0] - A[0]), 0.5 * (a[1] - A[1]), a[2] - A[2]);
        kappa = Eigen::Vector3d(B[0] - b[0], B[1] - b[1], 2.0 * (B[2] - b[2]));
    }
};

/// What a material returns for one section.
struct ShellSectionResponse {
    /// Strain energy per unit reference area (J/m^2).
    double energy = 0.0;
    /// Membrane resultants [n^11, n^22, n^12] (N/m) and bending moments [m^11, m^22, m^12] (N).
    Eigen::Vector3d n = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
    /// Tangent [dn/deps dn/dkappa; dm/deps dm/dkappa] (6 x 6). For a membrane-only state only the
    /// top-left 3 x 3 block is used; for an elastic material the matrix is symmetric.
    Eigen::Matrix<double, 6, 6> tangent = Eigen::Matrix<double, 6, 6>::Zero();
    /// False if the state is outside the material's domain (e.g. det a <= 0 for an incompressible
    /// material); energy is then +infinity and the solver rejects the step.
    bool valid = true;
};

/// A shell material law: a hyperelastic (or, later, active) constitutive law integrated through
/// the thickness. Implementations are stateless and thread-safe for concurrent calls.
class ShellMaterial {
public:
    virtual ~ShellMaterial() = default;
    /// Energy density, resultants and (if wantTangent) the 6 x 6 tangent of one section.
    /// The response is fully overwritten.
    virtual void calcSectionResponse(const ShellSectionState& state,
                                     const ShellMaterialParameters& parameters, bool wantTangent,
                                     ShellSectionResponse& response) const = 0;
    /// Short name for messages, e.g. "St.Venant-Kirchhoff".
    virtual std::string getName() const = 0;
};

/// The section response of a law given per material layer: `layer(G, g, theta, psi, S, C)` returns
/// the energy psi, stress S and (if wantTangent) tangent C per unit volume of the layer at height
/// theta (m) from the mid-surface, whose reference and current metrics are G and g, or false where
/// the layer has no valid state. A membrane (no bending) is `thickness_m` times the mid-surface
/// layer (theta = 0); otherwise the layers of `rule` across the thickness are summed into n, m
/// and the 6 x 6 tangent. An invalid layer makes the response invalid (energy +infinity,
/// n = m = 0).
template <class Layer>
void integrateShellLayers(const ShellSectionState& state, double thickness_m,
                          const GaussLegendreRule& rule, bool wantTangent, Layer&& layer,
                          ShellSectionResponse& response) {
    const double t = thickness_m;
    response.valid = true;
    response.m.setZero();
    if (wantTangent)
        response.tangent.setZero();
    auto markInvalid = [&response]() {
        response.valid = false;
        response.energy = std::numeric_limits<double>::infinity();
        response.n.setZero();
        response.m.setZero();
    };
    double psi = 0;
    Eigen::Vector3d S;
    Eigen::Matrix3d C;
    if (!state.hasBending) {
        if (!layer(state.A, state.a, 0.0, psi, S, C))
            return markInvalid();
        response.energy = t * psi;
        response.n = t * S;
        if (wantTangent)
            response.tangent.template topLeftCorner<3, 3>() = t * C;
        return;
    }
    response.energy = 0;
    response.n.setZero();
    for (int i = 0; i < rule.getNumPoints(); ++i) {
        const double theta = rule.getNode(i, -0.5 * t, 0.5 * t);
        const double w = rule.getWeight(i, -0.5 * t, 0.5 * t);
        const Eigen::Vector3d G = state.A - 2.0 * theta * state.B;
        const Eigen::Vector3d g = state.a - 2.0 * theta * state.b;
        if (!layer(G, g, theta, psi, S, C))
            return markInvalid();
        response.energy += w * psi;
        response.n += w * S;
        response.m += (w * theta) * S;
        if (wantTangent) {
            response.tangent.template topLeftCorner<3, 3>() += w * C;
            response.tangent.template topRightCorner<3, 3>() += (w * theta) * C;
            response.tangent.template bottomRightCorner<3, 3>() += (w * theta * theta) * C;
        }
    }
    if (wantTangent)
        response.tangent.template bottomLeftCorner<3, 3>() =
            response.tangent.template topRightCorner<3, 3>();
}

/// Contravariant components [A^11, A^22, A^12] of a 2 x 2 metric given in Voigt form, and its
/// determinant (det A = A11 A22 - A12^2).
inline Eigen::Vector3d calcInverseMetric(const Eigen::Vector3d& metric, double& determinant) {
    determinant = metric[0] * metric[1] - metric[2] * metric[2];
    const double inv = 1.0 / determinant;
    return Eigen::Vector3d(metric[1] * inv, metric[0] * inv, -metric[2] * inv);
}

/// The fourth-order tensor T^abcd = (H^ac H^bd + H^ad H^bc) / 2 of a contravariant metric H in
/// Voigt form, as a 3 x 3 Voigt matrix (rows ab, columns cd in [11, 22, 12] order).
inline Eigen::Matrix3d calcSymmetricProductVoigt(const Eigen::Vector3d& H) {
    // Index map of the Voigt components: 0 -> 11, 1 -> 22, 2 -> 12.
    const double h11 = H[0], h22 = H[1], h12 = H[2];
    Eigen::Matrix3d T;
    T(0, 0) = h11 * h11;
    T(0, 1) = h12 * h12;
    T(0, 2) = h11 * h12;
    T(1, 1) = h22 * h22;
    T(1, 2) = h22 * h12;
    T(2, 2) = 0.5 * (h11 * h22 + h12 * h12);
    T(1, 0) = T(0, 1);
    T(2, 0) = T(0, 2);
    T(2, 1) = T(1, 2);
    return T;
}

}  // namespace shellmuscle
