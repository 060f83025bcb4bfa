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

/// The default of findRunawayBody's limit (rad/s). A straight arm falling freely from the
/// horizontal reaches about 7 rad/s and the activities of daily living stay below 10 rad/s, so a
/// body turning at 50 rad/s (2 900 deg/s) is driven by a model that has blown up (e.g. muscle
/// forces from a diverged solve), not by anything a shoulder does; a run that went on from there
/// would write joint forces of kilonewtons and more as if they were results.
constexpr double kDefaultMaxBodyAngularSpeed_radps = 50.0;

/// Empty if every body of `state` turns at most maxAngularSpeed_radps (rad/s) relative to ground,
/// else the first that turns faster, as "body '<name>' (mobilized body <index>) turns at <w>
/// rad/s (<deg/s>), more than the limit of <limit> rad/s". `state` must be realized to
/// Stage::Velocity. An infinite limit checks nothing.
std::string findRunawayBody(const SimTK::MultibodySystem& system, const SimTK::State& state,
                            double maxAngularSpeed_radps, const BodyNames& bodyNames = {});

}  // namespace shellmuscle
