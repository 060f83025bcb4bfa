// The numerical guard of the stepping loops: the first non-finite value of a state, named by its
// body (by name where the model gives one) and its entry.

#include <shellmuscle/controllers/loop/StateCheck.h>

#include "support/PlanarArmModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace shellmuscle {
namespace {

TEST(StateCheck, FiniteStateIsEmpty) {
    PlanarArmModel arm;
    const SimTK::State state = arm.makeState();
    EXPECT_EQ(findNonFiniteStateValue(arm.getSystem(), state, arm.getBodyNames()), "");
}

TEST(StateCheck, NamesTheBodyAndTheEntry) {
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    const SimTK::MobilizedBody& forearm =
        arm.getSystem().getMatterSubsystem().getMobilizedBody(SimTK::MobilizedBodyIndex(2));
    forearm.setOneU(state, 0, std::nan(""));
    EXPECT_EQ(findNonFiniteStateValue(arm.getSystem(), state, arm.getBodyNames()),
              "speed u[0] of body 'forearm' (mobilized body 2)");
    // without names, the index alone
    EXPECT_EQ(findNonFiniteStateValue(arm.getSystem(), state), "speed u[0] of mobilized body 2");
    // a coordinate is found before a speed, the first body before the second
    const SimTK::MobilizedBody& upper =
        arm.getSystem().getMatterSubsystem().getMobilizedBody(SimTK::MobilizedBodyIndex(1));
    upper.setOneQ(state, 0, INFINITY);
    EXPECT_EQ(findNonFiniteStateValue(arm.getSystem(), state, arm.getBodyNames()),
              "coordinate q[0] of body 'upper_arm' (mobilized body 1)");
}

TEST(StateCheck, AuxiliaryStateIsNamedByIndex) {
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    ASSERT_GT(state.getNZ(), 1);  // the muscles' activations
    state.updZ()[1] = std::nan("");
    EXPECT_EQ(findNonFiniteStateValue(arm.getSystem(), state, arm.getBodyNames()),
              "an auxiliary state variable z[1]");
}

// A body turning faster than the limit is named with its speed; the first such body is named,
// and an infinite limit checks nothing.
TEST(StateCheck, RunawayBodyIsNamedWithItsSpeed) {
    PlanarArmModel arm;
    SimTK::State state = arm.makeState();
    const SimTK::SimbodyMatterSubsystem& matter = arm.getSystem().getMatterSubsystem();
    const SimTK::MobilizedBody& upper = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(1));
    const SimTK::MobilizedBody& forearm = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(2));
    upper.setOneU(state, 0, 0.0);
    forearm.setOneU(state, 0, 10.0);
    arm.getSystem().realize(state, SimTK::Stage::Velocity);
    EXPECT_EQ(findRunawayBody(arm.getSystem(), state, 50.0, arm.getBodyNames()), "");
    forearm.setOneU(state, 0, 60.0);
    arm.getSystem().realize(state, SimTK::Stage::Velocity);
    const std::string forearmFound =
        findRunawayBody(arm.getSystem(), state, 50.0, arm.getBodyNames());
    EXPECT_EQ(forearmFound.rfind("body 'forearm' (mobilized body 2) turns at 60 rad/s (3437", 0),
              0u)
        << forearmFound;
    EXPECT_NE(forearmFound.find("more than the limit of 50 rad/s"), std::string::npos)
        << forearmFound;
    // the forearm's speed in ground adds the upper arm's: -40 + 60 = 20 rad/s
    upper.setOneU(state, 0, -40.0);
    arm.getSystem().realize(state, SimTK::Stage::Velocity);
    EXPECT_EQ(findRunawayBody(arm.getSystem(), state, 50.0, arm.getBodyNames()), "");
    upper.setOneU(state, 0, 70.0);
    arm.getSystem().realize(state, SimTK::Stage::Velocity);
    const std::string upperFound = findRunawayBody(arm.getSystem(), state, 50.0);
    EXPECT_EQ(upperFound.rfind("mobilized body 1 turns at 70 rad/s", 0), 0u) << upperFound;
    EXPECT_EQ(findRunawayBody(arm.getSystem(), state, SimTK::Infinity), "");
}

}  // namespace
}  // namespace shellmuscle
