// Line muscles as an ActuatorModel: generalized force per unit activation equals maxForce times
// minus the length gradient (finite differences), activations integrated by Simbody follow the
// closed form of the activation dynamics, and a changed muscle set needs a new topology.

#include <shellmuscle/Error.h>
#include "support/PlanarArmModel.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

constexpr double kFdStep_rad = 1e-6;
constexpr double kFdTolerance = 1e-6;

TEST(LineMuscleActuatorModel, ForcePerActivationIsMinusLengthGradient) {
    PlanarArmModel arm;
    const auto& muscles = arm.getActuators();
    SimTK::State state = arm.makeState();
    state.updQ()[0] = 0.4;
    state.updQ()[1] = 1.1;
    arm.getSystem().realize(state, SimTK::Stage::Velocity);
    Eigen::MatrixXd T;
    muscles.calcGeneralizedForcesPerUnitActivation(state, T);
    ASSERT_EQ(T.rows(), 2);
    ASSERT_EQ(T.cols(), 6);
    for (int j = 0; j < 2; ++j) {
        SimTK::State plus = state, minus = state;
        plus.updQ()[j] += kFdStep_rad;
        minus.updQ()[j] -= kFdStep_rad;
        arm.getSystem().realize(plus, SimTK::Stage::Position);
        arm.getSystem().realize(minus, SimTK::Stage::Position);
        for (int i = 0; i < 6; ++i) {
            const double dLdq =
                (muscles.calcLength(plus, i) - muscles.calcLength(minus, i)) / (2 * kFdStep_rad);
            const double F = muscles.getMuscle(i).maxForce_N;
            EXPECT_NEAR(T(j, i), -F * dLdq, kFdTolerance * F) << muscles.getActuatorName(i);
        }
    }
    // every joint can be driven both ways: the base set is redundant in both directions
    for (int j = 0; j < 2; ++j) {
        EXPECT_GT(T.row(j).maxCoeff(), 0.0);
        EXPECT_LT(T.row(j).minCoeff(), 0.0);
    }
}

TEST(LineMuscleActuatorModel, SimbodyActivationFollowsClosedForm) {
    PlanarArmModel::Options options;
    options.gravity = false;
    PlanarArmModel arm(options);
    const auto& muscles = arm.getActuators();
    SimTK::State state = arm.makeState();
    Eigen::VectorXd e(6), a0(6);
    e << 1.0, 0.0, 0.5, 0.2, 0.8, 0.0;
    a0 << 0.01, 0.6, 0.3, 0.2, 0.9, 0.01;
    muscles.setActivations(state, a0);
    muscles.setExcitations(state, e);
    SimTK::RungeKuttaMersonIntegrator integrator(arm.getSystem());
    integrator.setAccuracy(1e-9);
    integrator.initialize(state);
    while (integrator.getTime() < 0.02) {  // the first call only reports the interval start
        integrator.stepTo(0.02, 0.02);
    }
    Eigen::VectorXd a;
    muscles.getActivations(integrator.getState(), a);
    for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(a[i], muscles.getActivationDynamics(i).calcActivationAfter(a0[i], e[i], 0.02),
                    1e-6)
            << i;
    }
}

TEST(LineMuscleActuatorModel, AddingAMuscleInvalidatesTopology) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(0.01)));
    SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    LineMuscleActuatorModel muscles(matter, forces);
    LineMuscle m;
    m.name = "m";
    m.originBody = SimTK::GroundIndex;
    m.p_AO_m = SimTK::Vec3(0, 0.1, 0);
    m.insertionBody = pin.getMobilizedBodyIndex();
    m.p_BI_m = SimTK::Vec3(0.2, 0, 0);
    muscles.addMuscle(m);
    SimTK::State state = system.realizeTopology();
    Eigen::VectorXd e = Eigen::VectorXd::Constant(1, 0.5);
    muscles.setExcitations(state, e);
    m.name = "second";
    muscles.addMuscle(m);
    EXPECT_THROW(muscles.setExcitations(state, Eigen::VectorXd::Constant(2, 0.5)), Error);
    state = system.realizeTopology();
    EXPECT_NO_THROW(muscles.setExcitations(state, Eigen::VectorXd::Constant(2, 0.5)));
    m.maxForce_N = -1;
    EXPECT_THROW(muscles.addMuscle(m), Error);
}

}  // namespace
}  // namespace shellmuscle
