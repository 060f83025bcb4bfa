#include <shellmuscle/Error.h>
#include <shellmuscle/material/MuscleShellMaterial.h>

#include <cmath>
#include <limits>
#include <string>

namespace shellmuscle {

namespace {

bool isInUnitInterval(double x) {
    return x >= 0.0 && x <= 1.0;
}

void requirePositive(double value, const char* name) {
    if (!(value > 0) || !std::isfinite(value))
        throw Error(std::string("MuscleShellMaterial: ") + name + " must be positive, got " +
                    std::to_string(value));
}

}  // namespace

MuscleShellMaterial::MuscleShellMaterial(const MuscleMaterialProperties& properties)
    : m_properties(properties),
      m_forceLength(properties.forceLengthShape, properties.gaussianWidth),
      m_passive(properties.passiveFibreShape),
      m_forceVelocity(properties.maxContractionVelocity_per_s, properties.forceVelocityCurvature,
                      properties.eccentricPlateau),
      m_unitMatrix(1.0, 2),
      m_thicknessRule(std::max(properties.numThicknessPoints, 1)) {
    requirePositive(properties.muscleShearModulus_Pa, "the muscle shear modulus (Pa)");
    requirePositive(properties.tendonShearModulus_Pa, "the tendon shear modulus (Pa)");
    requirePositive(properties.tendonFibreModulus_Pa, "the tendon fibre modulus (Pa)");
    requirePositive(properties.optimalFibreStretch, "the optimal fibre stretch");
    if (!(properties.tendonToeStrain >= 0) || !std::isfinite(properties.tendonToeStrain))
        throw Error("MuscleShellMaterial: the tendon toe strain must be >= 0, got " +
                    std::to_string(properties.tendonToeStrain));
    if (properties.numThicknessPoints < 2)
        throw Error("MuscleShellMaterial: at least 2 thickness points are needed, got " +
                    std::to_string(properties.numThicknessPoints));
}

double MuscleShellMaterial::calcMatrixShearModulus_Pa(double tendonRatio) const {
    return (1.0 - tendonRatio) * m_properties.muscleShearModulus_Pa +
           tendonRatio * m_properties.tendonShearModulus_Pa;
}

void MuscleShellMaterial::checkParameters(const ShellMaterialParameters& p) const {
    if (!(p.thickness_m > 0) || !std::isfinite(p.thickness_m))
        throw Error("MuscleShellMaterial: thickness must be positive, got " +
                    std::to_string(p.thickness_m) + " m");
    if (!isInUnitInterval(p.activation))
        throw Error("MuscleShellMaterial: activation must be in [0, 1], got " +
                    std::to_string(p.activation));
    if (!isInUnitInterval(p.tendonRatio))
        throw Error("MuscleShellMaterial: tendon ratio must be in [0, 1], got " +
                    std::to_string(p.tendonRatio));
    if (!(p.sigmaMax_Pa >= 0) || !std::isfinite(p.sigmaMax_Pa))
        throw Error("MuscleShellMaterial: maximum stress must be >= 0, got " +
                    std::to_string(p.sigmaMax_Pa) + " Pa");
    if (!isInUnitInterval(p.extra[kParalysisSlot]))
        throw Error("MuscleShellMaterial: paralysed fraction (extra[" +
                    std::to_string(kParalysisSlot) + "]) must be in [0, 1], got " +
                    std::to_string(p.extra[kParalysisSlot]));
    if (m_properties.useForceVelocity && !std::isfinite(p.fibreStretchRate_per_s))
        throw Error("MuscleShellMaterial: fibre stretch rate is not finite");
}

Eigen::Vector3d MuscleShellMaterial::calcFibreTensor(const Eigen::Vector3d& A,
                                                     const ShellMaterialParameters& p) {
    const double f1 = p.fibreDirection[0], f2 = p.fibreDirection[1];
    const double length2 = A[0] * f1 * f1 + A[1] * f2 * f2 + 2.0 * A[2] * f1 * f2;
    if (!(length2 > 0) || !std::isfinite(length2))
        throw Error("MuscleShellMaterial: the fibre direction (" + std::to_string(f1) + ", " +
                    std::to_string(f2) + ") has no length in the reference metric");
    const double inv = 1.0 / length2;
    return Eigen::Vector3d(f1 * f1 * inv, f2 * f2 * inv, f1 * f2 * inv);
}

double MuscleShellMaterial::calcFibreStretch(const ShellSectionState& state,
                                             const ShellMaterialParameters& p) {
    const Eigen::Vector3d F = calcFibreTensor(state.A, p);
    const double c = F[0] * state.a[0] + F[1] * state.a[1] + 2.0 * F[2] * state.a[2];
    return std::sqrt(std::max(c, 0.0));
}

FibreStress MuscleShellMaterial::calcFibreStress(double lambda, const ShellMaterialParameters& p,
                                                 double* energy) const {
    checkParameters(p);
    return calcFibreStressUnchecked(lambda, p, energy);
}

FibreStress MuscleShellMaterial::calcFibreStressUnchecked(double lambda,
                                                          const ShellMaterialParameters& p,
                                                          double* energy) const {
    const MuscleMaterialProperties& props = m_properties;
    const double r = p.tendonRatio;
    const double lambdaOpt = props.optimalFibreStretch;
    const double l = lambda / lambdaOpt;
    const double l0 = 1.0 / lambdaOpt;  // the reference configuration in normalised stretch

    double fV = 1.0;
    if (props.useForceVelocity)
        fV = m_forceVelocity.calcValue(p.fibreStretchRate_per_s / lambdaOpt).value;
    const double aEff = p.activation * (1.0 - p.extra[kParalysisSlot]);
    const double muscle = 1.0 - r;

    FibreStress out;
    out.stretch = lambda;
    const CurveValue fL = m_forceLength.calcValue(l);
    const CurveValue fP = m_passive.calcValue(l);
    const double activeScale = muscle * aEff * p.sigmaMax_Pa * fV;
    const double passiveScale = muscle * p.sigmaMax_Pa;
    out.active = activeScale * fL.value;
    out.passive = passiveScale * fP.value;
    // chain rule d/dlambda = (1/lambda_opt) d/dl
    double derivative = (activeScale * fL.derivative + passiveScale * fP.derivative) / lambdaOpt;

    // Tendon: quadratic toe from strain 0 to e0, then linear with modulus E (tension only).
    const double E = props.tendonFibreModulus_Pa, e0 = props.tendonToeStrain;
    const double strain = lambda - 1.0;
    double tendonStress = 0, tendonSlope = 0, tendonEnergy = 0;
    if (r > 0 && strain > 0) {
        if (strain < e0) {
            tendonStress = 0.5 * E * strain * strain / e0;
            tendonSlope = E * strain / e0;
            tendonEnergy = E * strain * strain * strain / (6.0 * e0);
        } else {
            tendonStress = E * (strain - 0.5 * e0);
            tendonSlope = E;
            tendonEnergy =
                E * (e0 * e0 / 6.0 + 0.5 * (strain * strain - e0 * e0) - 0.5 * e0 * (strain - e0));
        }
    }
    out.tendon = r * tendonStress;
    derivative += r * tendonSlope;
    out.total = out.active + out.passive + out.tendon;
    out.derivative = derivative;

    if (energy) {
        const double activeEnergy =
            activeScale * lambdaOpt *
            (m_forceLength.calcIntegral(l) - m_forceLength.calcIntegral(l0));
        const double passiveEnergy =
            passiveScale * lambdaOpt * (m_passive.calcIntegral(l) - m_passive.calcIntegral(l0));
        *energy = activeEnergy + passiveEnergy + r * tendonEnergy;
    }
    return out;
}

double MuscleShellMaterial::calcUniaxialNominalStress_Pa(double lambda,
                                                         const ShellMaterialParameters& p) const {
    const double mu = calcMatrixShearModulus_Pa(p.tendonRatio);
    return mu * (lambda - 1.0 / (lambda * lambda)) + calcFibreStress(lambda, p).total;
}

void MuscleShellMaterial::calcSectionResponse(const ShellSectionState& state,
                                              const ShellMaterialParameters& parameters,
                                              bool wantTangent,
                                              ShellSectionResponse& response) const {
    checkParameters(parameters);
    const double t = parameters.thickness_m;
    const double mu = calcMatrixShearModulus_Pa(parameters.tendonRatio);
    const Eigen::Vector3d F = calcFibreTensor(state.A, parameters);

    // One material layer: the unit neo-Hookean matrix scaled by mu plus the fibre stress along
    // F, at the fibre Green strain of the layer's height.
    double psiMatrix = 0, psiFibre = 0;
    auto layer = [&](const Eigen::Vector3d& G, const Eigen::Vector3d& g, double theta, double& psi,
                     Eigen::Vector3d& S, Eigen::Matrix3d& C) -> bool {
        if (!m_unitMatrix.calcLayer(G, g, wantTangent, psiMatrix, S, C))
            return false;
        const double Eff =
            state.hasBending ? F.dot(state.epsilon + theta * state.kappa) : F.dot(state.epsilon);
        const double c = 1.0 + 2.0 * Eff;
        if (!(c > 0))
            return false;
        const double lambda = std::sqrt(c);
        const FibreStress fibre = calcFibreStressUnchecked(lambda, parameters, &psiFibre);
        psi = mu * psiMatrix + psiFibre;
        S = mu * S + (fibre.total / lambda) * F;
        if (wantTangent) {
            const double k = fibre.derivative / c - fibre.total / (c * lambda);
            C = mu * C + k * (F * F.transpose());
        }
        return true;
    };
    integrateShellLayers(state, t, m_thicknessRule, wantTangent, layer, response);
}

}  // namespace shellmuscle
