#include <shellmuscle/Error.h>
#include <shellmuscle/material/MuscleShellMaterial.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace shellmuscle;

namespace {

constexpr double kRelStep = 1e-7;
constexpr double kFdTolerance = 2e-6;

// A sheared, stretched reference metric and curvature, and a current state strained from it.
ShellSectionState makeState(bool bending, double stretch11, double stretch22, double shear) {
    ShellSectionState state;
    state.A = Eigen::Vector3d(1.3, 0.8, 0.2);
    state.B = bending ? Eigen::Vector3d(0.4, -0.3, 0.1) : Eigen::Vector3d::Zero();
    state.hasBending = bending;
    const Eigen::Vector3d a(state.A[0] * stretch11 * stretch11, state.A[1] * stretch22 * stretch22,
                            state.A[2] + shear);
    const Eigen::Vector3d b = bending ? Eigen::Vector3d(0.5, -0.2, 0.15) : Eigen::Vector3d::Zero();
    state.setCurrent(a, b);
    return state;
}

ShellMaterialParameters makeParameters(double activation, double tendonRatio,
                                       const Eigen::Vector2d& direction) {
    ShellMaterialParameters p;
    p.thickness_m = 0.004;
    p.activation = activation;
    p.tendonRatio = tendonRatio;
    p.fibreDirection = direction;
    p.sigmaMax_Pa = 3e5;
    return p;
}

// Strain vector [eps, kappa] of a state, and the state with a perturbed strain.
Eigen::Matrix<double, 6, 1> getStrain(const ShellSectionState& s) {
    Eigen::Matrix<double, 6, 1> e;
    e << s.epsilon, s.kappa;
    return e;
}

ShellSectionState withStrain(const ShellSectionState& s, const Eigen::Matrix<double, 6, 1>& e) {
    // epsilon = [(a11-A11)/2, (a22-A22)/2, a12-A12], kappa = [B11-b11, B22-b22, 2(B12-b12)]
    const Eigen::Vector3d a(s.A[0] + 2 * e[0], s.A[1] + 2 * e[1], s.A[2] + e[2]);
    const Eigen::Vector3d b(s.B[0] - e[3], s.B[1] - e[4], s.B[2] - 0.5 * e[5]);
    ShellSectionState out = s;
    out.setCurrent(a, b);
    return out;
}

// Central differences of energy (gradient) and of the resultants (tangent) against the analytic
// response, relative to the largest entry.
void expectConsistent(const MuscleShellMaterial& material, const ShellSectionState& state,
                      const ShellMaterialParameters& p) {
    ShellSectionResponse r;
    material.calcSectionResponse(state, p, true, r);
    ASSERT_TRUE(r.valid);
    const int dim = state.hasBending ? 6 : 3;
    Eigen::Matrix<double, 6, 1> stress;
    stress << r.n, r.m;
    const Eigen::Matrix<double, 6, 1> e0 = getStrain(state);
    Eigen::Matrix<double, 6, 6> fdTangent = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> fdStress = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i = 0; i < dim; ++i) {
        const double h = kRelStep * (1.0 + std::abs(e0[i])) * (i >= 3 ? 1.0 : 1.0);
        Eigen::Matrix<double, 6, 1> ep = e0, em = e0;
        ep[i] += h;
        em[i] -= h;
        ShellSectionResponse rp, rm;
        material.calcSectionResponse(withStrain(state, ep), p, false, rp);
        material.calcSectionResponse(withStrain(state, em), p, false, rm);
        ASSERT_TRUE(rp.valid && rm.valid);
        fdStress[i] = (rp.energy - rm.energy) / (2 * h);
        Eigen::Matrix<double, 6, 1> sp, sm;
        sp << rp.n, rp.m;
        sm << rm.n, rm.m;
        fdTangent.col(i) = (sp - sm) / (2 * h);
    }
    const double stressScale = stress.head(dim).cwiseAbs().maxCoeff() + 1e-12;
    const double tangentScale = r.tangent.topLeftCorner(dim, dim).cwiseAbs().maxCoeff();
    for (int i = 0; i < dim; ++i) {
        EXPECT_NEAR(stress[i], fdStress[i], kFdTolerance * stressScale) << "stress " << i;
        for (int j = 0; j < dim; ++j)
            EXPECT_NEAR(r.tangent(i, j), fdTangent(i, j), kFdTolerance * tangentScale)
                << "tangent " << i << "," << j;
    }
    // Fixed activation: the law is hyperelastic, so its tangent is symmetric.
    const Eigen::MatrixXd K = r.tangent.topLeftCorner(dim, dim);
    EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-12 * tangentScale);
}

}  // namespace

TEST(MuscleShellMaterialTest, MembraneResultantsAndTangentMatchFiniteDifferences) {
    for (auto shape : {ForceLengthShape::ThelenGaussian, ForceLengthShape::Blemker2005}) {
        for (auto passive :
             {PassiveFiberShape::Blemker2005, PassiveFiberShape::ThelenExponential}) {
            MuscleMaterialProperties props;
            props.forceLengthShape = shape;
            props.passiveFibreShape = passive;
            props.optimalFibreStretch = 1.05;
            const MuscleShellMaterial material(props);
            // stretches on the ascending limb, near the optimum and on the descending limb, with
            // the passive curve on and off; fibre directions oblique to the parametric lines
            for (double stretch : {0.75, 0.97, 1.15, 1.3}) {
                for (double activation : {0.0, 0.4, 1.0}) {
                    for (double tendon : {0.0, 0.3, 1.0}) {
                        SCOPED_TRACE(::testing::Message()
                                     << "shape " << int(shape) << " passive " << int(passive)
                                     << " stretch " << stretch << " a " << activation << " r "
                                     << tendon);
                        const auto p =
                            makeParameters(activation, tendon, Eigen::Vector2d(0.7, 0.45));
                        expectConsistent(material, makeState(false, stretch, 0.93, 0.05), p);
                    }
                }
            }
        }
    }
}

TEST(MuscleShellMaterialTest, BendingResultantsAndTangentMatchFiniteDifferences) {
    const MuscleShellMaterial material;
    for (double stretch : {0.85, 1.1, 1.25}) {
        for (double tendon : {0.0, 0.6}) {
            SCOPED_TRACE(::testing::Message() << "stretch " << stretch << " r " << tendon);
            auto p = makeParameters(0.8, tendon, Eigen::Vector2d(0.2, 1.0));
            p.thickness_m = 0.01;
            expectConsistent(material, makeState(true, stretch, 1.02, -0.04), p);
        }
    }
}

TEST(MuscleShellMaterialTest, ForceVelocityAndParalysisScaleTheActiveStressOnly) {
    MuscleMaterialProperties props;
    props.useForceVelocity = true;
    const MuscleShellMaterial material(props);
    auto p = makeParameters(1.0, 0.0, Eigen::Vector2d(1, 0));
    const double lambda = 1.2;
    const double isometric = material.calcFibreStress(lambda, p).active;
    EXPECT_NEAR(isometric, 3e5 * std::exp(-0.04 / 0.45), 1e-9);

    p.fibreStretchRate_per_s = -2.0;  // shortening: less force
    const FibreStress shortening = material.calcFibreStress(lambda, p);
    EXPECT_NEAR(shortening.active, isometric * ForceVelocity().calcValue(-2.0).value, 1e-9);
    EXPECT_LT(shortening.active, isometric);
    expectConsistent(material, makeState(false, lambda, 0.9, 0.0), p);

    p.fibreStretchRate_per_s = 0.0;
    p.extra[MuscleShellMaterial::kParalysisSlot] = 0.75;
    const FibreStress paralysed = material.calcFibreStress(lambda, p);
    EXPECT_NEAR(paralysed.active, 0.25 * isometric, 1e-9);
    EXPECT_GT(paralysed.passive, 0.0);
    EXPECT_EQ(paralysed.passive,
              material.calcFibreStress(lambda, makeParameters(0, 0, {1, 0})).passive);
}

TEST(MuscleShellMaterialTest, ActiveFibrePullsWithSigmaMaxTimesForceLengthPerReferenceArea) {
    // Fibre along A1 with an orthonormal reference metric: n^11 = t P / lambda, and the force per
    // reference width is n^11 * |a1| = t P.
    const MuscleShellMaterial material;
    for (double lambda : {0.7, 1.0, 1.3}) {
        ShellSectionState state;
        state.hasBending = false;
        state.setCurrent(Eigen::Vector3d(lambda * lambda, 1.0 / lambda, 0.0),
                         Eigen::Vector3d::Zero());
        auto active = makeParameters(1.0, 0.0, Eigen::Vector2d(2.0, 0.0));  // not unit: normalised
        auto passive = makeParameters(0.0, 0.0, Eigen::Vector2d(1.0, 0.0));
        ShellSectionResponse ra, rp;
        material.calcSectionResponse(state, active, false, ra);
        material.calcSectionResponse(state, passive, false, rp);
        const double forcePerWidth = (ra.n[0] - rp.n[0]) * lambda;
        const double fL = std::exp(-(lambda - 1) * (lambda - 1) / 0.45);
        EXPECT_NEAR(forcePerWidth, active.thickness_m * 3e5 * fL, 1e-9 * active.thickness_m * 3e5);
        EXPECT_NEAR(ra.n[1], rp.n[1], 1e-12);  // no active stress across the fibres
    }
}

TEST(MuscleShellMaterialTest, OptimalStretchShiftsThePeak) {
    MuscleMaterialProperties props;
    props.optimalFibreStretch = 1.2;
    const MuscleShellMaterial material(props);
    const auto p = makeParameters(1.0, 0.0, Eigen::Vector2d(1, 0));
    EXPECT_NEAR(material.calcFibreStress(1.2, p).active, 3e5, 1e-9);
    EXPECT_NEAR(material.calcFibreStress(1.2, p).derivative,
                3e5 * material.getPassiveFibre().calcValue(1.0).derivative / 1.2, 1e-6);
    EXPECT_LT(material.calcFibreStress(1.0, p).active, 3e5);
    double energy = 1;
    material.calcFibreStress(1.0, p, &energy);
    EXPECT_EQ(energy, 0.0);  // energy measured from the reference configuration
}

TEST(MuscleShellMaterialTest, TendonIsStiffPassiveAndTensionOnly) {
    MuscleMaterialProperties props;
    const MuscleShellMaterial material(props);
    const auto tendon = makeParameters(1.0, 1.0, Eigen::Vector2d(1, 0));
    // linear branch beyond the toe
    const double strain = 0.05;
    const FibreStress s = material.calcFibreStress(1.0 + strain, tendon);
    EXPECT_EQ(s.active, 0.0);
    EXPECT_EQ(s.passive, 0.0);
    EXPECT_NEAR(s.tendon, 1.2e9 * (strain - 0.01), 1e-3);
    EXPECT_NEAR(s.derivative, 1.2e9, 1e-3);
    // toe: continuous stress and slope at the toe strain, zero in compression
    const double e0 = props.tendonToeStrain;
    EXPECT_NEAR(material.calcFibreStress(1.0 + e0 - 1e-12, tendon).tendon,
                material.calcFibreStress(1.0 + e0 + 1e-12, tendon).tendon, 1e-2);
    EXPECT_NEAR(material.calcFibreStress(1.0 + e0 - 1e-12, tendon).derivative, 1.2e9, 1e-1);
    EXPECT_EQ(material.calcFibreStress(0.98, tendon).total, 0.0);
    // the energy differentiates to the stress across the toe and the linear branch
    for (double lambda : {1.005, 1.019, 1.021, 1.04}) {
        double ep = 0, em = 0;
        const double h = 1e-7;
        material.calcFibreStress(lambda + h, tendon, &ep);
        material.calcFibreStress(lambda - h, tendon, &em);
        const double stress = material.calcFibreStress(lambda, tendon).total;
        EXPECT_NEAR((ep - em) / (2 * h), stress, 1e-6 * stress) << lambda;
    }
    // a half-tendon point blends: half the tendon stress and half the muscle's
    const auto half = makeParameters(1.0, 0.5, Eigen::Vector2d(1, 0));
    const auto muscle = makeParameters(1.0, 0.0, Eigen::Vector2d(1, 0));
    EXPECT_NEAR(material.calcFibreStress(1.03, half).total,
                0.5 * (material.calcFibreStress(1.03, tendon).total +
                       material.calcFibreStress(1.03, muscle).total),
                1e-6);
    EXPECT_DOUBLE_EQ(material.calcMatrixShearModulus_Pa(0.5), 0.5 * (1e4 + 1e6));
}

TEST(MuscleShellMaterialTest, UniaxialStressMatchesTheMembraneResponse) {
    // At lateral stretch 1/sqrt(lambda) (incompressible, laterally free) the membrane carries no
    // lateral stress and its axial force per reference width is t times the uniaxial stress.
    const MuscleShellMaterial material;
    for (double tendon : {0.0, 1.0}) {
        for (double lambda : {0.8, 1.1, 1.3}) {
            const auto p = makeParameters(0.7, tendon, Eigen::Vector2d(1, 0));
            ShellSectionState state;
            state.hasBending = false;
            state.setCurrent(Eigen::Vector3d(lambda * lambda, 1.0 / lambda, 0.0),
                             Eigen::Vector3d::Zero());
            ShellSectionResponse r;
            material.calcSectionResponse(state, p, false, r);
            const double scale = std::abs(r.n[0] * lambda);
            EXPECT_NEAR(r.n[1], 0.0, 1e-12 * scale);
            EXPECT_NEAR(r.n[0] * lambda,
                        p.thickness_m * material.calcUniaxialNominalStress_Pa(lambda, p),
                        1e-10 * scale);
        }
    }
}

TEST(MuscleShellMaterialTest, RejectsBadInput) {
    EXPECT_THROW(MuscleShellMaterial([] {
                     MuscleMaterialProperties p;
                     p.muscleShearModulus_Pa = 0;
                     return p;
                 }()),
                 Error);
    EXPECT_THROW(MuscleShellMaterial([] {
                     MuscleMaterialProperties p;
                     p.optimalFibreStretch = -1;
                     return p;
                 }()),
                 Error);
    EXPECT_THROW(MuscleShellMaterial([] {
                     MuscleMaterialProperties p;
                     p.tendonToeStrain = -0.1;
                     return p;
                 }()),
                 Error);
    const MuscleShellMaterial material;
    const ShellSectionState state = makeState(false, 1.1, 1.0, 0.0);
    ShellSectionResponse r;
    auto expectThrowsWith = [&](ShellMaterialParameters p, const std::string& what) {
        try {
            material.calcSectionResponse(state, p, true, r);
            ADD_FAILURE() << "no error for " << what;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    auto p = makeParameters(0.5, 0.0, Eigen::Vector2d(1, 0));
    auto bad = p;
    bad.activation = 1.5;
    expectThrowsWith(bad, "activation");
    bad = p;
    bad.tendonRatio = std::nan("");
    expectThrowsWith(bad, "tendon ratio");
    bad = p;
    bad.fibreDirection.setZero();
    expectThrowsWith(bad, "fibre direction");
    bad = p;
    bad.thickness_m = 0;
    expectThrowsWith(bad, "thickness");
    bad = p;
    bad.sigmaMax_Pa = -1;
    expectThrowsWith(bad, "maximum stress");
    bad = p;
    bad.extra[MuscleShellMaterial::kParalysisSlot] = 2;
    expectThrowsWith(bad, "paralysed");
}

TEST(MuscleShellMaterialTest, InvertedStateIsInvalidNotNaN) {
    const MuscleShellMaterial material;
    ShellSectionState state;
    state.hasBending = false;
    state.setCurrent(Eigen::Vector3d(1.0, 1.0, 1.5), Eigen::Vector3d::Zero());  // det a < 0
    ShellSectionResponse r;
    material.calcSectionResponse(state, makeParameters(1, 0, {1, 0}), true, r);
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(std::isinf(r.energy));
}
