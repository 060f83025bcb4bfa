#pragma once
/// @file
/// The numerical guard of stepping loops: finds the first non-finite value of a Simbody state, so
/// that a loop stops at the last valid state and says what went wrong where, instead of going on
/// (an integrator's error test does not reject NaN) and writing NaN rows as if they were results.

#include <Simbody.h>

#include <string>

namespace shellmuscle {

/// Empty if every value of `state` is finite, else which is not, as "<what> of mobilized body
/// <index>": coordinates (q), speeds (u) or, when `state` is realized to Stage::Acceleration,
/// accelerations (udot, from the forces on the body); then "an auxiliary state variable (z)"
/// (activations, muscle states). Realizes nothing.
std::string findNonFiniteStateValue(const SimTK::MultibodySystem& system,
                                    const SimTK::State& state);

}  // namespace shellmuscle
