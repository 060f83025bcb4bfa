#pragma once
/// @file
/// St.Venant–Kirchhoff shell material (Kiendl et al. 2009, CMAME 198, eq. 11–13).

#include <shellmuscle/material/ShellMaterial.h>

namespace shellmuscle {

/// Linear elastic law on the Green–Lagrange strains: n = t C eps, m = t^3/12 C kappa with the
/// isotropic plane-stress tensor C^abcd = E/(1-nu^2) [nu A^ab A^cd + (1-nu)/2 (A^ac A^bd +
/// A^ad A^bc)] built from the reference contravariant metric. Energy per reference area
/// W = (eps . n + kappa . m) / 2. Valid for small strains and arbitrary rotations.
class StVenantKirchhoffShellMaterial : public ShellMaterial {
public:
    /// @param youngsModulus_Pa  E > 0 (Pa)
    /// @param poissonRatio      nu in (-1, 0.5) (dimensionless)
    /// @throws shellmuscle::Error on out-of-range parameters
    StVenantKirchhoffShellMaterial(double youngsModulus_Pa, double poissonRatio);

    double getYoungsModulus_Pa() const { return m_youngsModulus_Pa; }
    double getPoissonRatio() const { return m_poissonRatio; }

    void calcSectionResponse(const ShellSectionState& state,
                             const ShellMaterialParameters& parameters, bool wantTangent,
                             ShellSectionResponse& response) const override;
    std::string getName() const override { return "St.Venant-Kirchhoff"; }

private:
    double m_youngsModulus_Pa;
    double m_poissonRatio;
};

}  // namespace shellmuscle
