#include "support/MuscleSubsystemRigs.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

using namespace shellmuscle;
using shellmuscle::rigs::PinStripRig;
using shellmuscle::rigs::WrapRig;

namespace {

// Central difference of the subsystem's own generalized force in activation, at a step 10x the
// adapter's (so the two are different computations), with the shell solved from scratch at each
// activation (makeState realizes a fresh topology).
template <class Rig>
double activationDifference(Rig& rig, double q, double a, double da) {
    auto tauAt = [&](double activation) {
        SimTK::State s = rig.system.realizeTopology();
        rig.matter.getMobilizedBody(rig.arm).setOneQ(s, 0, q);
        rig.muscles.setActivation(s, 0, activation);
        rig.system.realize(s, SimTK::Stage::Dynamics);
        return rig.muscles.calcGeneralizedForces(s, 0)[0];
    };
    return (tauAt(a + da) - tauAt(a - da)) / (2 * da);
}

// A bone surface whose query has gone wrong: every point penetrates it along a normal that is not
// a number.
class NanNormalSurface : public ContactSurface {
public:
    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const override {
        ContactQuery query;
        query.distance_m = -1e-3;
        query.n_B = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
        query.p_BClosest = p_BQ;
        return query;
    }
};

}  // namespace

TEST(ShellMuscleActuatorModel, ForcePerActivationMatchesDifferenceOfSubsystemForces) {
    PinStripRig rig(8, 2);
    const double q = 0.2, a = 0.4;
    SimTK::State state = rig.makeState(q, a);
    ShellMuscleActuatorModel model(rig.muscles);
    Eigen::MatrixXd T;
    model.calcGeneralizedForcesPerUnitActivation(state, T);
    ASSERT_EQ(T.rows(), 1);
    ASSERT_EQ(T.cols(), 1);
    const double fd = activationDifference(rig, q, a, 1e-2);
    ASSERT_GT(std::abs(fd), 1e-3);
    std::cout << "[ info ] free strip: T = " << T(0, 0) << " N m, difference " << fd
              << ", rel. error " << std::abs(T(0, 0) - fd) / std::abs(fd) << "\n";
    EXPECT_NEAR(T(0, 0), fd, 1e-4 * std::abs(fd));
    EXPECT_EQ(model.getNumDerivativeCalls(), 1);
}

TEST(ShellMuscleActuatorModel, ForcePerActivationOfAWrappedStripMatchesDifference) {
    WrapRig rig(false, 0.02, 0.01, 16, 2);
    const double q = -0.4, a = 0.3;
    SimTK::State state = rig.system.realizeTopology();
    // walk to the wrapped pose so every solve starts near its equilibrium
    for (int k = 1; k <= 8; ++k) {
        rig.matter.getMobilizedBody(rig.arm).setOneQ(state, 0, q * k / 8.0);
        rig.muscles.setActivation(state, 0, a);
        rig.system.realize(state, SimTK::Stage::Dynamics);
        rig.muscles.acceptSolution(state);
    }
    ShellMuscleActuatorModel model(rig.muscles);
    Eigen::MatrixXd T;
    model.calcGeneralizedForcesPerUnitActivation(state, T);
    const double fd = activationDifference(rig, q, a, 1e-2);
    ASSERT_GT(std::abs(fd), 1e-3);
    std::cout << "[ info ] wrapped strip: T = " << T(0, 0) << " N m, difference " << fd
              << ", rel. error " << std::abs(T(0, 0) - fd) / std::abs(fd) << "\n";
    EXPECT_NEAR(T(0, 0), fd, 1e-4 * std::abs(fd));
}

TEST(ShellMuscleActuatorModel, PassiveForceIsTheInterceptOfTheAffineModel) {
    PinStripRig rig(8, 2);
    SimTK::State state = rig.makeState(0.2, 0.4);
    ShellMuscleActuatorModel model(rig.muscles);
    Eigen::MatrixXd T;
    Eigen::VectorXd passive, a;
    model.calcGeneralizedForcesPerUnitActivation(state, T);
    model.calcPassiveGeneralizedForces(state, passive);
    model.getActivations(state, a);
    const double tau = rig.muscles.calcGeneralizedForces(state, 0)[0];
    EXPECT_NEAR(passive[0] + T(0, 0) * a[0], tau, 1e-9 * std::abs(tau));
}

TEST(ShellMuscleActuatorModel, NamesExcitationsAndActivationsRoundTrip) {
    PinStripRig rig(4, 1);
    ShellMuscleActuatorModel model(rig.muscles);
    ASSERT_EQ(model.getNumActuators(), 1);
    EXPECT_EQ(model.getActuatorName(0), "strip");
    SimTK::State state = rig.system.realizeTopology();
    for (double e : {0.0, 0.3, 1.0}) {
        model.setExcitations(state, Eigen::VectorXd::Constant(1, e));
        Eigen::VectorXd back;
        model.getExcitations(state, back);
        EXPECT_EQ(back[0], e);
        EXPECT_EQ(rig.muscles.getExcitation(state, 0), e);
    }
    for (double a : {0.05, 0.7}) {
        model.setActivations(state, Eigen::VectorXd::Constant(1, a));
        Eigen::VectorXd back;
        model.getActivations(state, back);
        EXPECT_EQ(back[0], a);
        EXPECT_EQ(rig.muscles.getActivation(state, 0), a);
    }
    EXPECT_THROW(model.setExcitations(state, Eigen::VectorXd::Zero(2)), Error);
    EXPECT_THROW(model.setActivations(state, Eigen::VectorXd::Zero(3)), Error);
    EXPECT_THROW(model.getActuatorName(1), Error);
    EXPECT_THROW(model.setExcitations(state, Eigen::VectorXd::Constant(1, std::nan(""))), Error);
}

TEST(ShellMuscleActuatorModel, SubsystemActivationFollowsTheControllersLaw) {
    // the controller's one-step inverse is exact only if the subsystem integrates the same law
    PinStripRig rig(4, 1);
    ShellMuscleActuatorModel model(rig.muscles);
    const ActivationDynamics& law = model.getActivationDynamics(0);
    EXPECT_EQ(
        law.getParameters().activationTimeConstant_s,
        rig.muscles.getMuscle(0).getActivationDynamics().getParameters().activationTimeConstant_s);
    for (double e : {0.0, 0.005, 0.4, 1.0}) {
        SimTK::State state = rig.makeState(0.0, 0.2);
        model.setExcitations(state, Eigen::VectorXd::Constant(1, e));
        SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
        integrator.setAccuracy(1e-9);
        SimTK::TimeStepper stepper(rig.system, integrator);
        stepper.initialize(state);
        const double h = 0.01;
        stepper.stepTo(h);
        EXPECT_NEAR(rig.muscles.getActivation(integrator.getState(), 0),
                    law.calcActivationAfter(0.2, e, h), 1e-7)
            << "excitation " << e;
    }
}

TEST(ShellMuscleActuatorModel, NamesTheBodyOfANonFiniteLoad) {
    // every control point attached (two rows at each end of a four-row strip), so the shell is
    // its bones' stations and stays finite while the contact with a broken surface on the arm
    // makes the contact load on the arm non-finite
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    ShellMuscleSubsystem muscles(system);
    SimTK::Body::Rigid body(
        SimTK::MassProperties(1.0, SimTK::Vec3(0.1, 0, 0), SimTK::UnitInertia(0.01, 0.02, 0.02)));
    SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    const SimTK::MobilizedBodyIndex arm = pin.getMobilizedBodyIndex();
    BSplineSurface strip = makeRectangle(0.2, 0.01, 2, 2).refine(2, 1);
    MuscleFields fields;
    fields.setThickness_m(1e-3);
    fields.setSigmaMax_Pa(3e5);
    ShellMuscle muscle("strip", strip, std::make_shared<MuscleShellMaterial>(), fields);
    muscle.attachEdge(ShellEdge::UMin, 2, arm, SimTK::Transform());
    muscle.attachEdge(ShellEdge::UMax, 2, SimTK::GroundIndex, SimTK::Transform());
    muscle.addContactBody(arm, std::make_shared<NanNormalSurface>(), "broken");
    muscles.addMuscle(muscle);
    ShellMuscleActuatorModel model(muscles);

    SimTK::State state = system.realizeTopology();
    system.realize(state, SimTK::Stage::Dynamics);
    ASSERT_TRUE(muscles.getSolution(state, 0).x_G.allFinite());
    const BodyNames names = {{SimTK::GroundIndex, "ground"}, {arm, "upper_arm"}};
    EXPECT_EQ(model.findNonFiniteValue(state, names),
              "load of muscle 'strip' on body 'upper_arm' (mobilized body 1)");
    EXPECT_EQ(model.findNonFiniteValue(state, {}), "load of muscle 'strip' on mobilized body 1");
}
