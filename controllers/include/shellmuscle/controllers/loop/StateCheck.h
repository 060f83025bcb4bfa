#pragma once
/// @file
/// The numerical guard of stepping loops: finds the first non-finite value of a Simbody state, so
/// that a loop stops at the last valid state and says what went wrong where, instead of going on
/// (an integrator's error test does not reject NaN) and writing NaN rows as if they were results.

#include <shellmuscle/controllers/actuators/BodyNames.h>

#include <Simbody.h>

#include <string>

namespace shellmuscle {

/// Empty if every value of `state` is finite, else the first that is not, as "<value> of body
/// '<name>' (mobilized body <index>)" (or "of mobilized body <index>" for a body `bodyNames`
/// does not name): a coordinate q[i], a speed u[i] or, when `state` is realized to
/// Stage::Acceleration, an acceleration udot[i] (from the forces on the body), i counting the
/// body's own entries from 0; then "an auxiliary state variable z[i]" (activations, muscle
/// states). Realizes nothing.
std::string findNonFiniteStateValue(const SimTK::MultibodySystem& system, const SimTK::State& state,
                                    const BodyNames& bodyNames = {});

}  // namespace shellmuscle
