#pragma once
/// @file
/// Transversely isotropic muscle shell material: an incompressible neo-Hookean matrix plus a
/// passive and an active fibre term along a unit fibre direction in the tangent plane, blended
/// with a stiff passive tendon law by the tendon ratio (Blemker et al. 2005, Ann Biomed Eng
/// 33:661, in membrane form; matrix as Kiendl et al. 2015).

#include <shellmuscle/geometry/GaussLegendreRule.h>
#include <shellmuscle/material/MuscleCurves.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/material/ShellMaterial.h>

namespace shellmuscle {

/// Constant properties of a muscle material (per muscle, not per point). Per-point values
/// (thickness, fibre direction, activation, tendon ratio, maximum stress, paralysis) come from
/// ShellMaterialParameters, usually sampled from textures by MuscleFields.
struct MuscleMaterialProperties {
    /// Shear modulus of the muscle matrix (Pa), > 0. Default 1e4 Pa: the order of elastography
    /// values of relaxed skeletal muscle (kPa range); it also keeps the membrane stable across the
    /// fibres, where no fibre stress acts.
    double muscleShearModulus_Pa = 1e4;
    /// Shear modulus of the tendon matrix (Pa), > 0. Default 1e6 Pa (tendon is far stiffer along
    /// its fibres than across them).
    double tendonShearModulus_Pa = 1e6;
    /// Young's modulus of tendon along its fibres beyond the toe region (Pa), > 0. Default 1.2e9
    /// Pa.
    double tendonFibreModulus_Pa = 1.2e9;
    /// Toe strain of tendon (dimensionless), >= 0: the fibre stress rises quadratically from zero
    /// at stretch 1 to the linear branch at strain tendonToeStrain (C1, tension only). 0 gives a
    /// linear tension-only law with a slope jump at stretch 1. Default 0.02.
    double tendonToeStrain = 0.02;
    /// Fibre stretch (relative to the reference configuration) at which the active force peaks,
    /// > 0 (dimensionless). Curves are evaluated at lambda / optimalFibreStretch. Default 1.
    double optimalFibreStretch = 1.0;
    /// Active force–length shape. Default Thelen 2003 Gaussian.
    ForceLengthShape forceLengthShape = ForceLengthShape::ThelenGaussian;
    /// Width of the Gaussian force–length curve (dimensionless), > 0. Default 0.45.
    double gaussianWidth = 0.45;
    /// Passive fibre shape (stress normalised by the point's sigmaMax_Pa). Default Blemker 2005.
    PassiveFiberShape passiveFibreShape = PassiveFiberShape::Blemker2005;
    /// Multiply the active stress by the force–velocity factor f_V of the point's
    /// fibreStretchRate_per_s (held fixed during a solve; see MuscleFields). Default off.
    bool useForceVelocity = false;
    /// Force–velocity curve: maximum shortening velocity (optimal lengths/s), Hill curvature and
    /// eccentric plateau. Defaults 10, 0.25, 1.8.
    double maxContractionVelocity_per_s = 10.0;
    double forceVelocityCurvature = 0.25;
    double eccentricPlateau = 1.8;
    /// Gauss points through the thickness when bending is on (>= 2). Default 3.
    int numThicknessPoints = 3;
};

/// Fibre stress of one point, split into its parts (all nominal: force per reference
/// cross-section area normal to the fibre, Pa).
struct FibreStress {
    double stretch = 1;     ///< fibre stretch lambda relative to the reference configuration
    double active = 0;      ///< (1 - r) a (1 - p) sigma_max f_L f_V
    double passive = 0;     ///< (1 - r) sigma_max f_P
    double tendon = 0;      ///< r P_tendon
    double total = 0;       ///< active + passive + tendon
    double derivative = 0;  ///< d total / d lambda (Pa)
};

/// Transversely isotropic muscle membrane/shell law with activation and tendon blending.
///
/// Strain energy per reference volume, with r the tendon ratio, lambda the fibre stretch
/// (lambda^2 = 1 + 2 E_ab f^a f^b, f unit in the reference metric) and l = lambda / lambda_opt:
///   Psi = [(1 - r) mu_m + r mu_t]/2 (I1 - 3)                               (matrix, plane stress,
///                                                                        incompressible)
///       + (1 - r) sigma_max lambda_opt [a_eff f_V F_L(l) + F_P(l)]_{l = 1/lambda_opt}^{l}
///       + r Psi_t(lambda),
/// where F_L, F_P are the antiderivatives of f_L, f_P, a_eff = activation (1 - p) with p the
/// paralysed fraction stored in parameters.extra[kParalysisSlot], and Psi_t the tendon fibre
/// energy (quadratic toe then linear stress). Its derivative in lambda is the nominal fibre stress
///   P(lambda) = (1 - r)[a_eff sigma_max f_L(l) f_V + sigma_max f_P(l)] + r P_t(lambda),
/// so an activated fibre pulls with sigma_max f_L per unit reference cross-section (the Hill
/// convention F = F_max f_L with F_max = sigma_max times the reference area). The fibre term
/// adds S^ab = (P / lambda) f^a f^b to the second Piola–Kirchhoff stress and
/// (P' / lambda^2 - P / lambda^3) f^a f^b f^c f^d to its tangent. For a fixed activation (and a
/// fixed stretch rate) the active term is the gradient of an energy, so the tangent is symmetric
/// and the line search may use the energy.
///
/// Membrane-only: evaluated at the mid-surface times the thickness. With bending: Gauss
/// integration through the thickness with E_ab(theta3) = eps_ab + theta3 kappa_ab for the fibre
/// term (shifter neglected, as for the matrix).
///
/// Parameter use: thickness_m, fibreDirection (normalised here in the reference metric; a zero
/// vector is an error), activation in [0, 1], tendonRatio in [0, 1], sigmaMax_Pa >= 0,
/// fibreStretchRate_per_s (only with useForceVelocity), extra[kParalysisSlot] in [0, 1].
/// Out-of-range values throw shellmuscle::Error.
class MuscleShellMaterial : public ShellMaterial {
public:
    /// Slot of ShellMaterialParameters::extra holding the paralysed fraction p in [0, 1]
    /// (0 = intact, the default; 1 = no active stress). It is 1 minus the activation-scale field.
    static constexpr int kParalysisSlot = 0;

    /// @throws shellmuscle::Error on out-of-range properties
    explicit MuscleShellMaterial(const MuscleMaterialProperties& properties = {});

    const MuscleMaterialProperties& getProperties() const { return m_properties; }
    const ActiveForceLength& getForceLength() const { return m_forceLength; }
    const PassiveFiberForce& getPassiveFibre() const { return m_passive; }
    const ForceVelocity& getForceVelocity() const { return m_forceVelocity; }

    void calcSectionResponse(const ShellSectionState& state,
                             const ShellMaterialParameters& parameters, bool wantTangent,
                             ShellSectionResponse& response) const override;
    std::string getName() const override { return "transversely isotropic muscle"; }

    /// Nominal fibre stress (Pa) and its derivative at fibre stretch lambda for the point's
    /// parameters, and the fibre energy per reference volume (J/m^3) if energy is not null.
    /// @throws shellmuscle::Error on out-of-range parameters
    FibreStress calcFibreStress(double stretch, const ShellMaterialParameters& parameters,
                                double* energy = nullptr) const;
    /// Fibre stretch at the mid-surface of a section: sqrt(a_ab f^a f^b / A_ab f^a f^b).
    /// @throws shellmuscle::Error if the fibre direction is zero
    static double calcFibreStretch(const ShellSectionState& state,
                                   const ShellMaterialParameters& parameters);
    /// The matrix shear modulus at tendon ratio r (Pa): (1 - r) mu_m + r mu_t.
    double calcMatrixShearModulus_Pa(double tendonRatio) const;

    /// Uniaxial nominal stress (Pa) of a laterally free strip stretched by lambda along its
    /// fibres (matrix plus fibre, lateral stretch 1/sqrt(lambda) from incompressibility and zero
    /// lateral stress): P = mu (lambda - lambda^-2) + P_fibre(lambda). For verification.
    double calcUniaxialNominalStress_Pa(double stretch,
                                        const ShellMaterialParameters& parameters) const;

private:
    /// Unit-metric fibre vector in Voigt form [f1^2, f2^2, f1 f2].
    static Eigen::Vector3d calcFibreTensor(const Eigen::Vector3d& A,
                                           const ShellMaterialParameters& parameters);
    void checkParameters(const ShellMaterialParameters& parameters) const;
    // calcFibreStress without the parameter checks (done once per section).
    FibreStress calcFibreStressUnchecked(double stretch, const ShellMaterialParameters& parameters,
                                         double* energy) const;

    MuscleMaterialProperties m_properties;
    ActiveForceLength m_forceLength;
    PassiveFiberForce m_passive;
    ForceVelocity m_forceVelocity;
    NeoHookeanShellMaterial m_unitMatrix;  // mu = 1 Pa, scaled by the blended modulus
    GaussLegendreRule m_thicknessRule;
};

}  // namespace shellmuscle
