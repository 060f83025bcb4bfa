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
    const double t = parameters.thickness_m;
    response.valid = true;
    response.m.setZero();
    if (wantTangent)
        response.tangent.setZero();

    double psi = 0;
    Eigen::Vector3d S;
    Eigen::Matrix3d C;
    if (!state.hasBending) {
        if (!calcLayer(state.A, state.a, wantTangent, psi, S, C)) {
            response.valid = false;
            response.energy = std::numeric_limits<double>::infinity();
            response.n.setZero();
            return;
        }
        response.energy = t * psi;
        response.n = t * S;
        if (wantTangent)
            response.tangent.topLeftCorner<3, 3>() = t * C;
        return;
    }

    response.energy = 0;
    response.n.setZero();
    const int numLayers = m_thicknessRule.getNumPoints();
    for (int i = 0; i < numLayers; ++i) {
        const double theta = m_thicknessRule.getNode(i, -0.5 * t, 0.5 * t);
        const double w = m_thicknessRule.getWeight(i, -0.5 * t, 0.5 * t);
        const Eigen::Vector3d G = state.A - 2.0 * theta * state.B;
        const Eigen::Vector3d g = state.a - 2.0 * theta * state.b;
        if (!calcLayer(G, g, wantTangent, psi, S, C)) {
            response.valid = false;
            response.energy = std::numeric_limits<double>::infinity();
            return;
        }
        response.energy += w * psi;
        response.n += w * S;
        response.m += (w * theta) * S;
        if (wantTangent) {
            response.tangent.topLeftCorner<3, 3>() += w * C;
            response.tangent.topRightCorner<3, 3>() += (w * theta) * C;
            response.tangent.bottomRightCorner<3, 3>() += (w * theta * theta) * C;
        }
    }
    if (wantTangent)
        response.tangent.bottomLeftCorner<3, 3>() = response.tangent.topRightCorner<3, 3>();
}

}  // namespace shellmuscle
