#include <shellmuscle/Error.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>

#include <cmath>
#include <limits>

namespace shellmuscle {

NeoHookeanShellMaterial::NeoHookeanShellMaterial(double shearModulus_Pa, int numThicknessPoints)
    : m_shearModulus_Pa(shearModulus_Pa), m_thicknessRule(std::max(numThicknessPoints, 1)) {
    if (!(shearModulus_Pa > 0) || !std::isfinite(shearModulus_Pa))
        throw Error("NeoHookeanShellMaterial: the shear modulus must be positive, got " +
                    std::to_string(shearModulus_Pa) + " Pa");
    if (numThicknessPoints < 2)
        throw Error("NeoHookeanShellMaterial: at least 2 thickness points are needed, got " +
                    std::to_string(numThicknessPoints));
}

bool NeoHookeanShellMaterial::calcLayer(const Eigen::Vector3d& G, const Eigen::Vector3d& g,
                                        bool wantTangent, double& energy, Eigen::Vector3d& S,
                                        Eigen::Matrix3d& C) const {
    double detG = 0, detg = 0;
    const Eigen::Vector3d Ginv = calcInverseMetric(G, detG);
    const Eigen::Vector3d ginv = calcInverseMetric(g, detg);
    if (!(detg > 0) || !(detG > 0))
        return false;
    const double mu = m_shearModulus_Pa;
    // lambda3^2 = det G / det g from incompressibility.
    const double c33 = detG / detg;
    const double I1 = Ginv[0] * g[0] + Ginv[1] * g[1] + 2.0 * Ginv[2] * g[2] + c33;
    energy = 0.5 * mu * (I1 - 3.0);
    S = mu * (Ginv - c33 * ginv);
    if (wantTangent)
        C = (2.0 * mu * c33) * (ginv * ginv.transpose() + calcSymmetricProductVoigt(ginv));
    return true;
}

void NeoHookeanShellMaterial::calcSectionResponse(const ShellSectionState& state,
                                                  const ShellMaterialParameters& parameters,
                                                  bool wantTangent,
                                                  ShellSectionResponse& response) const {
    integrateShellLayers(
        state, parameters.thickness_m, m_thicknessRule, wantTangent,
        [&](const Eigen::Vector3d& G, const Eigen::Vector3d& g, double, double& psi,
            Eigen::Vector3d& S,
            Eigen::Matrix3d& C) { return calcLayer(G, g, wantTangent, psi, S, C); },
        response);
}

}  // namespace shellmuscle
