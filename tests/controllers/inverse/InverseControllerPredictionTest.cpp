// The inverse controller's affine model of the landmark accelerations: the instantaneous one equals
// the accelerations Simbody computes at any activation (line muscles are linear in activation);
// the implicit-step one equals the closed-form linearised backward-Euler step of a spring-mass-
// damper, treats a prescribed mobility like a weld, and lets the planar arm on a stiff, soft
// shoulder track where the instantaneous model does not.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include "support/PlanarArmModel.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

std::shared_ptr<const TargetTrajectory> fixedTarget(const Eigen::Vector3d& p0) {
    return std::make_shared<FunctionTargetTrajectory>(
        [p0](double, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
            p = p0;
            v.setZero();
            a.setZero();
        });
}

Eigen::Vector3d realizedAcceleration(const SimTK::MultibodySystem& system, const SimTK::State& s,
                                     const Landmark& l) {
    system.realize(s, SimTK::Stage::Acceleration);
    const SimTK::Vec3 a =
        system.getMatterSubsystem().getMobilizedBody(l.body).findStationAccelerationInGround(
            s, l.p_BL_m);
    return Eigen::Vector3d(a[0], a[1], a[2]);
}

TEST(InverseControllerPrediction, InstantaneousModelEqualsRealizedAccelerations) {
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    arm.setHandState(state, Eigen::Vector3d(0.3, 0.25, 0), Eigen::Vector3d(0.2, -0.1, 0));
    const Landmark hand = arm.getHandLandmark();
    InverseController controller(arm.getSystem(), arm.getActuators(),
                                 {LandmarkTarget{hand, fixedTarget({0.3, 0.2, 0}), 1.0}});
    const InverseController::AccelerationModel model =
        controller.calcAccelerationModel(state, 0.01);
    ASSERT_EQ(model.A.rows(), 3);
    ASSERT_EQ(model.A.cols(), 6);
    for (int trial = 0; trial < 3; ++trial) {
        Eigen::VectorXd a(6);
        for (int i = 0; i < 6; ++i)
            a[i] = 0.05 + 0.9 * std::fmod(0.37 * (i + 1) * (trial + 1), 1.0);
        SimTK::State s = state;
        arm.getActuators().setActivations(s, a);
        const Eigen::Vector3d expected = realizedAcceleration(arm.getSystem(), s, hand);
        const Eigen::Vector3d predicted = model.A * a + model.b;
        EXPECT_LE((predicted - expected).norm(), 1e-9 * (1 + expected.norm()))
            << "predicted " << predicted.transpose() << ", realized " << expected.transpose();
    }
}

// A block of mass m on a slider along x of ground, a linear spring k and damper c to ground,
// gravity along -x and a line muscle pulling it along +x: one mobility, closed-form step.
struct SpringMassRig {
    static constexpr double m = 2.0, k = 2e5, c = 300, Fmax = 400, g = 9.81;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    std::unique_ptr<LineMuscleActuatorModel> actuators;
    SimTK::MobilizedBodyIndex block;

    SpringMassRig() {
        SimTK::Force::Gravity(forces, matter, SimTK::Vec3(-g, 0, 0));
        SimTK::MobilizedBody::Slider slider(
            matter.Ground(), SimTK::Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(m, SimTK::Vec3(0), SimTK::Inertia(1e-3))),
            SimTK::Transform());
        SimTK::Force::MobilityLinearSpring(forces, slider, SimTK::MobilizerQIndex(0), k, 0);
        SimTK::Force::MobilityLinearDamper(forces, slider, SimTK::MobilizerUIndex(0), c);
        block = slider.getMobilizedBodyIndex();
        actuators = std::make_unique<LineMuscleActuatorModel>(matter, forces);
        LineMuscle muscle;
        muscle.name = "puller";
        muscle.originBody = SimTK::GroundIndex;
        muscle.p_AO_m = SimTK::Vec3(1, 0, 0);
        muscle.insertionBody = block;
        muscle.p_BI_m = SimTK::Vec3(0);
        muscle.maxForce_N = Fmax;
        actuators->addMuscle(muscle);
        system.realizeTopology();
    }
};

TEST(InverseControllerPrediction, ImplicitStepEqualsBackwardEulerOfSpringMassDamper) {
    using R = SpringMassRig;
    R rig;
    SimTK::State state = rig.system.getDefaultState();
    const double x0 = 1.3e-3, u0 = -0.04, a0 = 0.3, h = 0.01;
    state.updQ()[0] = x0;
    state.updU()[0] = u0;
    Eigen::VectorXd activation(1);
    activation[0] = a0;
    rig.actuators->setActivations(state, activation);
    const Landmark centre{"centre", rig.block, SimTK::Vec3(0)};
    InverseController::Options options;
    options.prediction = InverseController::Prediction::ImplicitStep;
    InverseController controller(rig.system, *rig.actuators,
                                 {LandmarkTarget{centre, fixedTarget(Eigen::Vector3d::Zero()), 1}},
                                 options);
    const InverseController::AccelerationModel model = controller.calcAccelerationModel(state, h);

    // m ubar = f(x0 + h (u0 + h ubar), u0 + h ubar) + Fmax (a - a0) with f linear:
    // ubar = (f0 - h k u0 + Fmax (a - a0)) / (m + h c + h^2 k)
    const double f0 = -R::k * x0 - R::c * u0 - R::m * R::g + R::Fmax * a0;
    const double meff = R::m + h * R::c + h * h * R::k;
    const double slope = R::Fmax / meff;
    const double intercept = (f0 - h * R::k * u0 - R::Fmax * a0) / meff;
    EXPECT_NEAR(model.A(0, 0), slope, 1e-6 * slope);
    EXPECT_NEAR(model.b[0], intercept, 1e-6 * std::abs(intercept));
    EXPECT_NEAR(model.A(1, 0), 0, 1e-12);
    EXPECT_NEAR(model.A(2, 0), 0, 1e-12);

    // the instantaneous model of the same state is M^-1: slope Fmax / m
    InverseController instantaneous(
        rig.system, *rig.actuators,
        {LandmarkTarget{centre, fixedTarget(Eigen::Vector3d::Zero()), 1}});
    const InverseController::AccelerationModel now = instantaneous.calcAccelerationModel(state, h);
    EXPECT_NEAR(now.A(0, 0), R::Fmax / R::m, 1e-9 * R::Fmax / R::m);
    EXPECT_NEAR(now.b[0], (f0 - R::Fmax * a0) / R::m, 1e-9 * std::abs(f0 / R::m));
}

// A body on a slider with a second body on a pin whose angle is prescribed constant: the implicit
// step must treat the pin as a weld (the prescribed mobility keeps its zero acceleration).
class PrescribedZeroAngle : public SimTK::Motion::Custom::Implementation {
public:
    SimTK::Motion::Level getLevel(const SimTK::State&) const override {
        return SimTK::Motion::Position;
    }
    void calcPrescribedPosition(const SimTK::State&, int nq, SimTK::Real* q) const override {
        for (int i = 0; i < nq; ++i)
            q[i] = 0;
    }
    void calcPrescribedPositionDot(const SimTK::State&, int nq, SimTK::Real* qdot) const override {
        for (int i = 0; i < nq; ++i)
            qdot[i] = 0;
    }
    void calcPrescribedPositionDotDot(const SimTK::State&, int nq,
                                      SimTK::Real* qdotdot) const override {
        for (int i = 0; i < nq; ++i)
            qdotdot[i] = 0;
    }
};

struct TwoBodyRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    std::unique_ptr<LineMuscleActuatorModel> actuators;
    SimTK::MobilizedBodyIndex tip;

    explicit TwoBodyRig(bool prescribedPin) {
        SimTK::Force::Gravity(forces, matter, SimTK::Vec3(0, -9.81, 0));
        const SimTK::Vec3 com(0.1, 0, 0);
        const SimTK::Body::Rigid body(
            SimTK::MassProperties(1.5, com, SimTK::Inertia(0.01).shiftFromMassCenter(com, 1.5)));
        SimTK::MobilizedBody::Slider base(matter.Ground(), SimTK::Transform(), body,
                                          SimTK::Transform());
        SimTK::Force::MobilityLinearSpring(forces, base, SimTK::MobilizerQIndex(0), 5e4, 0);
        SimTK::Force::MobilityLinearDamper(forces, base, SimTK::MobilizerUIndex(0), 100);
        const SimTK::Transform X_PF(SimTK::Vec3(0.2, 0, 0));
        SimTK::MobilizedBody child;
        if (prescribedPin) {
            SimTK::MobilizedBody::Pin pin(base, X_PF, body, SimTK::Transform());
            SimTK::Motion::Custom(pin, new PrescribedZeroAngle);
            child = pin;
        } else {
            child = SimTK::MobilizedBody::Weld(base, X_PF, body, SimTK::Transform());
        }
        tip = child.getMobilizedBodyIndex();
        actuators = std::make_unique<LineMuscleActuatorModel>(matter, forces);
        LineMuscle muscle;
        muscle.name = "puller";
        muscle.originBody = SimTK::GroundIndex;
        muscle.p_AO_m = SimTK::Vec3(1, 0.3, 0);
        muscle.insertionBody = tip;
        muscle.p_BI_m = SimTK::Vec3(0.15, 0, 0);
        muscle.maxForce_N = 200;
        actuators->addMuscle(muscle);
        system.realizeTopology();
    }

    InverseController::AccelerationModel calcModel() {
        SimTK::State state = system.getDefaultState();
        system.realize(state, SimTK::Stage::Time);
        system.prescribe(state);
        state.updQ()[0] = 2e-3;
        state.updU()[0] = 0.05;
        Eigen::VectorXd a(1);
        a[0] = 0.4;
        actuators->setActivations(state, a);
        InverseController::Options options;
        options.prediction = InverseController::Prediction::ImplicitStep;
        InverseController controller(
            system, *actuators,
            {LandmarkTarget{Landmark{"tip", tip, SimTK::Vec3(0.3, 0.05, 0)},
                            fixedTarget(Eigen::Vector3d::Zero()), 1}},
            options);
        return controller.calcAccelerationModel(state, 0.01);
    }
};

TEST(InverseControllerPrediction, ImplicitStepTreatsPrescribedMobilityAsWeld) {
    TwoBodyRig pinned(true), welded(false);
    const InverseController::AccelerationModel p = pinned.calcModel();
    const InverseController::AccelerationModel w = welded.calcModel();
    EXPECT_LE((p.A - w.A).norm(), 1e-6 * w.A.norm()) << p.A << "\nvs\n" << w.A;
    EXPECT_LE((p.b - w.b).norm(), 1e-6 * w.b.norm()) << p.b << "\nvs\n" << w.b;
}

// The circle of InverseControllerTest on an arm whose shoulder translates on a stiff spring
// (2e5 N/m, 300 N s/m: a soft glenohumeral joint, a tenth of the default stiffness). The
// instantaneous model credits the shoulder muscles with translating the arm along the spring; the
// implicit step does not.
double trackSoftShoulderCircle(InverseController::Prediction prediction, int& saturated,
                               double& translation_m) {
    PlanarArmModel::Options armOptions;
    armOptions.shoulderTranslationStiffness_Npm = 2e5;
    armOptions.shoulderTranslationDamping_Nspm = 300;
    PlanarArmModel arm(armOptions);
    SimTK::State state = arm.makeState();
    const double period = 2.0, radius = 0.08;
    const Eigen::Vector3d centre(0.30, 0.20, 0.0);
    auto circle = std::make_shared<FunctionTargetTrajectory>(
        [=](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
            const double w = 2 * M_PI / period;
            p = centre + radius * Eigen::Vector3d(std::cos(w * t), std::sin(w * t), 0);
            v = radius * w * Eigen::Vector3d(-std::sin(w * t), std::cos(w * t), 0);
            a = -w * w * (p - centre);
        });
    LandmarkTarget target{arm.getHandLandmark(), circle, 1.0};
    Eigen::Vector3d p, v, a;
    target.target->calcTarget(0, p, v, a);
    arm.setHandState(state, p, v);
    InverseController::Options options;
    options.prediction = prediction;
    options.integratorAccuracy = 1e-5;
    options.warn = [](const std::string&) {};
    InverseController controller(arm.getSystem(), arm.getActuators(), {target}, options);
    controller.initializeActivations(state);
    const ControlRunResult result = controller.run(state, period);
    EXPECT_TRUE(result.completed) << result.stopReason;
    saturated = result.saturatedSteps;
    translation_m = arm.findShoulderTranslation(state).norm();
    return result.log.calcRmsError_m(0);
}

TEST(InverseControllerPrediction, ImplicitStepTracksArmOnSoftShoulder) {
    int saturatedImplicit = 0, saturatedInstant = 0;
    double translationImplicit = 0, translationInstant = 0;
    const double implicit = trackSoftShoulderCircle(InverseController::Prediction::ImplicitStep,
                                                    saturatedImplicit, translationImplicit);
    const double instant = trackSoftShoulderCircle(InverseController::Prediction::Instantaneous,
                                                   saturatedInstant, translationInstant);
    std::printf(
        "soft shoulder circle RMSE: implicit step %.4g mm (%d saturated), instantaneous %.4g mm "
        "(%d saturated); shoulder translation at the end %.3g mm vs %.3g mm\n",
        1e3 * implicit, saturatedImplicit, 1e3 * instant, saturatedInstant,
        1e3 * translationImplicit, 1e3 * translationInstant);
    EXPECT_LE(implicit, 1e-3);
    EXPECT_EQ(saturatedImplicit, 0);
    // the head stays where the spring holds it against gravity and the muscles' pull
    EXPECT_LE(translationImplicit, 3e-3);
    // the instantaneous model is the wrong one here: the test fails when that stops being true,
    // so that its reason is re-examined
    EXPECT_GT(instant, 10 * implicit);
}

}  // namespace
}  // namespace shellmuscle
