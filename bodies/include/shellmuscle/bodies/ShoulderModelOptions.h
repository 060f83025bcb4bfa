#pragma once
/// @file
/// Options of the Simbody shoulder skeleton that are not part of the anatomy: gravity, the load
/// in the hand, the prescribed elbow motion and the passive stabilisers.

#include <shellmuscle/bodies/PassiveStabilizerParameters.h>

#include <Simbody.h>

#include <memory>

namespace shellmuscle {

/// How ShoulderModel builds the multibody system from a ShoulderModelDescription.
struct ShoulderModelOptions {
    /// Gravitational acceleration (m/s^2), >= 0, along -Y of the thorax frame (thorax welded to
    /// ground with X_GT = identity, so -Y of ground too).
    double gravity_mps2 = 9.81;
    /// Mass held in the hand (kg), >= 0: a point mass at the description's elbow.p_ForearmHand_m
    /// merged into the forearm body, so it adds weight and inertia. Fixed at topology: changing
    /// it needs a new ShoulderModel.
    double handLoad_kg = 0;
    /// Prescribed elbow flexion (rad) as a function of time (s), one argument, with first and
    /// second derivatives (SimTK::Function::Constant, ::Sinusoid, ::Linear, a Spline from motion
    /// data). Null: constant at the description's elbow.flexion_rad.
    std::shared_ptr<const SimTK::Function> elbowFlexion_rad;
    PassiveStabilizerParameters passive;
};

}  // namespace shellmuscle
