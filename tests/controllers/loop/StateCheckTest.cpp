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

}  // namespace
}  // namespace shellmuscle
