#pragma once
/// @file
/// Incompressible neo-Hookean shell material (Kiendl et al. 2015, CMAME 291, sec. 3–4).

#include <shellmuscle/geometry/GaussLegendreRule.h>
#include <shellmuscle/material/ShellMaterial.h>

namespace shellmuscle {

/// Incompressible neo-Hookean law Psi = mu/2 (I1 - 3) with the thickness stretch eliminated by
/// incompressibility, lambda3^2 = det G / det g, so I1 = G^ab g_ab + det G / det g (plane stress,
/// thickness change included; Kiendl et al. 2015 eq. 44–48).
///
/// - Membrane-only state: closed form at the mid-surface, W = t mu/2 (A^ab a_ab + det A/det a - 3),
///   n^ab = mu t (A^ab - (det A/det a) a^ab), C^abcd = mu t (det A/det a) (2 a^ab a^cd + a^ac a^bd
///   + a^ad a^bc).
/// - With bending: Gauss integration through the thickness of the same law on the shifted metrics
///   g_ab = a_ab - 2 theta3 b_ab and G_ab = A_ab - 2 theta3 B_ab (theta3 in [-t/2, t/2], quadratic
///   terms in theta3 and the shell shifter neglected), giving n = int S, m = int theta3 S and the
///   tangent blocks int [1, theta3; theta3, theta3^2] C.
class NeoHookeanShellMaterial : public ShellMaterial {
public:
    /// @param shearModulus_Pa     mu > 0 (Pa)
    /// @param numThicknessPoints  Gauss points through the thickness when bending is on (>= 2;
    ///                            2 already integrates the small-strain bending stiffness exactly)
    /// @throws shellmuscle::Error on out-of-range parameters
    explicit NeoHookeanShellMaterial(double shearModulus_Pa, int numThicknessPoints = 3);

    double getShearModulus_Pa() const { return m_shearModulus_Pa; }

    void calcSectionResponse(const ShellSectionState& state,
                             const ShellMaterialParameters& parameters, bool wantTangent,
                             ShellSectionResponse& response) const override;
    std::string getName() const override { return "incompressible neo-Hookean"; }

    /// The plane-stress law at one material layer: energy per reference volume (J/m^3), second
    /// Piola–Kirchhoff stress S^ab (Pa, Voigt) and tangent dS/dE (Pa, Voigt with engineering shear)
    /// from the reference metric G and the current metric g (Voigt). Returns false if det g <= 0.
    bool calcLayer(const Eigen::Vector3d& G, const Eigen::Vector3d& g, bool wantTangent,
                   double& energy, Eigen::Vector3d& S, Eigen::Matrix3d& C) const;

private:
    double m_shearModulus_Pa;
    GaussLegendreRule m_thicknessRule;
};

}  // namespace shellmuscle
