#include <shellmuscle/Error.h>
#include <shellmuscle/material/StVenantKirchhoffShellMaterial.h>

#include <cmath>

namespace shellmuscle {

StVenantKirchhoffShellMaterial::StVenantKirchhoffShellMaterial(double youngsModulus_Pa,
                                                               double poissonRatio)
    : m_youngsModulus_Pa(youngsModulus_Pa), m_poissonRatio(poissonRatio) {
    if (!(youngsModulus_Pa > 0) || !std::isfinite(youngsModulus_Pa))
        throw Error("StVenantKirchhoffShellMaterial: Young's modulus must be positive, got " +
                    std::to_string(youngsModulus_Pa) + " Pa");
    if (!(poissonRatio > -1.0 && poissonRatio < 0.5))
        throw Error("StVenantKirchhoffShellMaterial: Poisson's ratio must be in (-1, 0.5), got " +
                    std::to_string(poissonRatio));
}

void StVenantKirchhoffShellMaterial::calcSectionResponse(const ShellSectionState& state,
                                                         const ShellMaterialParameters& parameters,
                                                         bool wantTangent,
                                                         ShellSectionResponse& response) const {
    const double t = parameters.thickness_m;
    double detA = 0;
    const Eigen::Vector3d Ainv = calcInverseMetric(state.A, detA);
    const double nu = m_poissonRatio;
    const double factor = m_youngsModulus_Pa / (1.0 - nu * nu);
    const Eigen::Matrix3d C =
        factor * (nu * Ainv * Ainv.transpose() + (1.0 - nu) * calcSymmetricProductVoigt(Ainv));

    response.valid = detA > 0;
    response.n = t * (C * state.epsilon);
    if (state.hasBending) {
        response.m = (t * t * t / 12.0) * (C * state.kappa);
    } else {
        response.m.setZero();
    }
    response.energy = 0.5 * (state.epsilon.dot(response.n) + state.kappa.dot(response.m));
    if (wantTangent) {
        response.tangent.setZero();
        response.tangent.topLeftCorner<3, 3>() = t * C;
        if (state.hasBending)
            response.tangent.bottomRightCorner<3, 3>() = (t * t * t / 12.0) * C;
    }
}

}  // namespace shellmuscle
