// Forward control: piecewise-linear excitation tables, their CSV reader, and a run whose
// activations follow the exact activation dynamics under the sampled excitations.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/forward/ForwardController.h>
#include "support/PlanarArmModel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-12;

TEST(ExcitationTable, InterpolatesLinearlyAndHoldsTheEnds) {
    Eigen::VectorXd t(3);
    t << 0.0, 1.0, 2.0;
    Eigen::MatrixXd v(1, 3);
    v << 0.0, 1.0, 0.5;
    const ExcitationTable table({"m"}, t, v);
    EXPECT_NEAR(table.calcExcitation(0, -1.0), 0.0, kTolerance);
    EXPECT_NEAR(table.calcExcitation(0, 0.25), 0.25, kTolerance);
    EXPECT_NEAR(table.calcExcitation(0, 1.5), 0.75, kTolerance);
    EXPECT_NEAR(table.calcExcitation(0, 3.0), 0.5, kTolerance);
    v(0, 1) = 1.5;
    EXPECT_THROW(ExcitationTable({"m"}, t, v), Error);
}

TEST(ExcitationTable, ReadsCsvAndNamesBadLines) {
    const std::string path = ::testing::TempDir() + "shellmuscle_excitations.csv";
    std::ofstream(path) << "time,shoulder_flexor,elbow_flexor\n0,0,0.1\n1,1,0.1\n";
    const ExcitationTable table = ExcitationTable::readCsv(path);
    EXPECT_NEAR(table.calcExcitation(0, 0.5), 0.5, kTolerance);
    const std::string bad = ::testing::TempDir() + "shellmuscle_excitations_bad.csv";
    std::ofstream(bad) << "time,a\n0,0\n1,abc\n";
    try {
        ExcitationTable::readCsv(bad);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(bad + ":3:"), std::string::npos) << e.what();
    }
    // non-finite or absurd values name the line and the column
    const std::vector<std::pair<std::string, std::string>> rows = {{"1,nan", "'nan' (column a)"},
                                                                   {"1,1e300", "a 1e300"},
                                                                   {"1,-0.5", "a -0.5"},
                                                                   {"inf,0.5", "(column time)"},
                                                                   {"1e300,0.5", "time 1e300"}};
    for (const auto& [row, culprit] : rows) {
        const std::string absurd = ::testing::TempDir() + "shellmuscle_excitations_absurd.csv";
        std::ofstream(absurd) << "time,a\n0,0\n" << row << "\n";
        try {
            ExcitationTable::readCsv(absurd);
            ADD_FAILURE() << "no error for " << row;
        } catch (const Error& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find(absurd + ":3: "), std::string::npos) << message;
            EXPECT_NE(message.find(culprit), std::string::npos) << message;
        }
    }
}

TEST(ForwardController, ActivationsFollowSampledExcitations) {
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    state.updQ()[1] = 1.0;
    Eigen::VectorXd t(2);
    t << 0.0, 0.3;
    Eigen::MatrixXd v(2, 2);
    v << 0.0, 1.0,  // shoulder_flexor ramps up
        0.5, 0.5;   // elbow_flexor constant
    ExcitationTable table({"shoulder_flexor", "elbow_flexor"}, t, v);
    ForwardController controller(arm.getSystem(), arm.getActuators(), table,
                                 {arm.getHandLandmark()}, 100, 1e-9);
    const ControlRunResult result = controller.run(state, 0.3);
    ASSERT_TRUE(result.completed);
    ASSERT_EQ(result.steps, 30);
    // activation of muscle 0 from the exact step solution with the excitations held per step
    const ActivationDynamics& dynamics = arm.getActuators().getActivationDynamics(0);
    double a = dynamics.getParameters().minimumActivation;
    for (const TrackingStep& s : result.log.getSteps()) {
        EXPECT_NEAR(s.excitations[0], table.calcExcitation(0, s.time_s), kTolerance);
        EXPECT_NEAR(s.excitations[5], 0.0, kTolerance);  // not in the table
        EXPECT_NEAR(s.activations[0], a, 1e-6);
        a = dynamics.calcActivationAfter(a, s.excitations[0], 0.01);
    }
    Eigen::VectorXd final;
    arm.getActuators().getActivations(state, final);
    EXPECT_NEAR(final[0], a, 1e-6);
    // a duration that is not a multiple of the control period ends exactly at the end time
    const ControlRunResult partial = controller.run(state, 0.355);
    EXPECT_EQ(partial.steps, 6);
    EXPECT_NEAR(state.getTime(), 0.355, 1e-12);
    EXPECT_THROW(ForwardController(arm.getSystem(), arm.getActuators(),
                                   ExcitationTable({"nobody"}, t, v.topRows(1))),
                 Error);
    // rate and accuracy out of range, end times that cannot be run
    for (const double accuracy : {0.0, 1.0, std::nan("")})
        EXPECT_THROW(
            ForwardController(arm.getSystem(), arm.getActuators(), table, {}, 100, accuracy),
            Error);
    for (const double rate : {0.0, HUGE_VAL})
        EXPECT_THROW(ForwardController(arm.getSystem(), arm.getActuators(), table, {}, rate),
                     Error);
    for (const double end : {state.getTime(), HUGE_VAL, std::nan(""), 1e7})
        EXPECT_THROW(controller.run(state, end), Error);
}

// Prescribed excitations may spin a body up: no limit by default, and with one the run stops at
// the start of the interval that passes it, the state within the limit.
TEST(ForwardController, AngularSpeedLimitStopsASpunUpArm) {
    PlanarArmModel arm;
    Eigen::VectorXd t(2);
    t << 0.0, 0.3;
    Eigen::MatrixXd v(2, 2);
    v << 0.0, 1.0, 0.5, 0.5;
    const ExcitationTable table({"shoulder_flexor", "elbow_flexor"}, t, v);
    SimTK::State state = arm.makeState();
    state.updQ()[1] = 1.0;
    ForwardController free(arm.getSystem(), arm.getActuators(), table, {}, 100, 1e-9);
    ASSERT_TRUE(free.run(state, 0.3).completed);
    const double w_end = arm.calcLargestAngularSpeed_radps(state);
    ASSERT_GT(w_end, 1.0);

    state = arm.makeState();
    state.updQ()[1] = 1.0;
    ForwardController limited(arm.getSystem(), arm.getActuators(), table, {}, 100, 1e-9);
    limited.setBodyNames(arm.getBodyNames());
    limited.setMaxBodyAngularSpeed(0.5 * w_end);
    const ControlRunResult r = limited.run(state, 0.3);
    EXPECT_FALSE(r.completed);
    EXPECT_NE(r.stopReason.find("the model ran away"), std::string::npos) << r.stopReason;
    EXPECT_NE(r.stopReason.find("turns at"), std::string::npos) << r.stopReason;
    EXPECT_GE(r.steps, 1);
    EXPECT_LT(r.steps, 30);
    EXPECT_NEAR(state.getTime(), 0.01 * r.steps, 1e-12);
    EXPECT_LE(arm.calcLargestAngularSpeed_radps(state), 0.5 * w_end);
    EXPECT_THROW(limited.setMaxBodyAngularSpeed(0.0), Error);
}

// A force that fails once the time passes failAfter_s, as a muscle solve without equilibrium does.
class FailingForce : public SimTK::Force::Custom::Implementation {
public:
    explicit FailingForce(double failAfter_s) : m_failAfter_s(failAfter_s) {}
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        if (state.getTime() > m_failAfter_s)
            throw std::runtime_error("test force: no equilibrium");
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    double m_failAfter_s;
};

TEST(ForwardController, IntegratorFailureStopsAtTheLastValidStateWithTheReason) {
    PlanarArmModel arm;
    SimTK::Force::Custom(arm.updForces(), new FailingForce(0.055));
    Eigen::VectorXd t(2);
    t << 0.0, 0.3;
    Eigen::MatrixXd v(1, 2);
    v << 0.2, 0.2;
    ExcitationTable table({"shoulder_flexor"}, t, v);
    for (const IntegratorMethod method :
         {IntegratorMethod::RungeKuttaMerson, IntegratorMethod::CPodesBdf}) {
        SCOPED_TRACE(getIntegratorMethodName(method));
        SimTK::State state = arm.makeState();
        state.updQ()[1] = 1.0;
        ForwardController controller(arm.getSystem(), arm.getActuators(), table,
                                     {arm.getHandLandmark()}, 100, 1e-9);
        controller.setIntegrator(method);
        const ControlRunResult result = controller.run(state, 0.3);
        EXPECT_FALSE(result.completed);
        EXPECT_EQ(result.steps, 5);  // 0 -> 0.05 s
        EXPECT_EQ(result.log.getSteps().size(), 6u);
        EXPECT_NEAR(state.getTime(), 0.05, 1e-12);  // the last valid state, not a failed one
        for (int i = 0; i < state.getNQ(); ++i)
            EXPECT_TRUE(std::isfinite(state.getQ()[i]));
        EXPECT_NE(result.stopReason.find("integrator failed"), std::string::npos)
            << result.stopReason;
        EXPECT_NE(result.stopReason.find("t = 0.05"), std::string::npos) << result.stopReason;
    }
}

// A strong linear damper on one mobility: c/M of order 1e4 1/s, a decay rate that bounds an
// explicit integrator's step however smooth the motion is.
class MobilityDamper : public SimTK::Force::Custom::Implementation {
public:
    MobilityDamper(int mobility, double damping_Nmsprad)
        : m_mobility(mobility), m_damping(damping_Nmsprad) {}
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        mobilityForces[m_mobility] -= m_damping * state.getU()[m_mobility];
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    int m_mobility;
    double m_damping;
};

// The implicit integrator steps over a stiff damped mode that bounds RK-Merson's step, and both
// arrive at the same state at the same accuracy.
TEST(ForwardController, BdfIntegratorStepsOverAStiffDampedModeLikeRkMerson) {
    PlanarArmModel arm;
    {
        SimTK::State s = arm.makeState();
        s.updQ()[1] = 1.0;
        arm.getSystem().realize(s, SimTK::Stage::Position);
        SimTK::Matrix M;
        arm.getSystem().getMatterSubsystem().calcM(s, M);
        // the elbow's decay rate about c / M_11 = 3e4 1/s
        SimTK::Force::Custom(arm.updForces(), new MobilityDamper(1, 3e4 * M(1, 1)));
    }
    Eigen::VectorXd t(2);
    t << 0.0, 0.3;
    Eigen::MatrixXd v(2, 2);
    v << 0.0, 1.0, 0.5, 0.5;
    const ExcitationTable table({"shoulder_flexor", "elbow_flexor"}, t, v);
    ControlRunResult results[2];
    SimTK::State ends[2];
    const IntegratorMethod methods[2] = {IntegratorMethod::RungeKuttaMerson,
                                         IntegratorMethod::CPodesBdf};
    for (int m = 0; m < 2; ++m) {
        ends[m] = arm.makeState();
        ends[m].updQ()[1] = 1.0;
        ForwardController controller(arm.getSystem(), arm.getActuators(), table, {}, 100, 1e-6);
        controller.setIntegrator(methods[m]);
        results[m] = controller.run(ends[m], 0.3);
        ASSERT_TRUE(results[m].completed) << results[m].stopReason;
    }
    // RK-Merson's step is held near 3.5 / 3e4 s: about 85 steps per 10 ms interval
    EXPECT_GT(results[0].integratorSteps, 30 * 50);
    EXPECT_LT(5 * results[1].integratorSteps, results[0].integratorSteps)
        << "RK-Merson " << results[0].integratorSteps << ", CPodes " << results[1].integratorSteps;
    for (int i = 0; i < ends[0].getNQ(); ++i)
        EXPECT_NEAR(ends[1].getQ()[i], ends[0].getQ()[i], 1e-5) << "q " << i;
    for (int i = 0; i < ends[0].getNU(); ++i)
        EXPECT_NEAR(ends[1].getU()[i], ends[0].getU()[i], 1e-4) << "u " << i;
    EXPECT_STREQ(getIntegratorMethodName(IntegratorMethod::CPodesBdf), "CPodes BDF");
}

// A force that turns into NaN once the time passes nanAfter_s, as a broken muscle state would.
class NanForce : public SimTK::Force::Custom::Implementation {
public:
    explicit NanForce(double nanAfter_s) : m_nanAfter_s(nanAfter_s) {}
    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        if (state.getTime() > m_nanAfter_s)
            mobilityForces[0] += std::nan("");
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    double m_nanAfter_s;
};

TEST(ForwardController, NonFiniteForceStopsAtTheLastValidStateNamingBodyAndTime) {
    PlanarArmModel arm;
    SimTK::Force::Custom(arm.updForces(), new NanForce(0.055));
    SimTK::State state = arm.makeState();
    Eigen::VectorXd t(2);
    t << 0.0, 0.3;
    Eigen::MatrixXd v(1, 2);
    v << 0.2, 0.2;
    ExcitationTable table({"shoulder_flexor"}, t, v);
    ForwardController controller(arm.getSystem(), arm.getActuators(), table,
                                 {arm.getHandLandmark()}, 100, 1e-6);
    controller.setBodyNames(arm.getBodyNames());
    const ControlRunResult result = controller.run(state, 0.3);
    EXPECT_FALSE(result.completed);
    EXPECT_EQ(result.steps, 5);
    EXPECT_NEAR(state.getTime(), 0.05, 1e-12);
    for (int i = 0; i < state.getNQ(); ++i)
        EXPECT_TRUE(std::isfinite(state.getQ()[i]) && std::isfinite(state.getU()[i]));
    // no logged row holds a non-finite value
    for (const TrackingStep& step : result.log.getSteps()) {
        EXPECT_TRUE(step.landmarks_G_m.allFinite()) << step.time_s;
        EXPECT_TRUE(step.activations.allFinite() && step.excitations.allFinite()) << step.time_s;
    }
    EXPECT_NE(result.stopReason.find("non-finite value at t = 0.06 s"), std::string::npos)
        << result.stopReason;
    // the NaN mobility force is on the shoulder, the upper arm's only mobility
    EXPECT_NE(result.stopReason.find("of body 'upper_arm' (mobilized body 1)"), std::string::npos)
        << result.stopReason;
}

}  // namespace
}  // namespace shellmuscle
