#pragma once
/// @file
/// Options of the Simbody shoulder skeleton that are not part of the anatomy: the load in the
/// hand, the prescribed elbow and thorax motion and the passive stabilisers. Gravity comes from
/// the description (ShoulderModelDescription::gravity_T_mps2).

#include <shellmuscle/bodies/forces/PassiveStabilizerParameters.h>

#include <Simbody.h>

#include <memory>
#include <vector>

namespace shellmuscle {

/// How the humerus is held on the scapula.
enum class GlenohumeralJointType {
    /// A Free mobilizer held at its socket by GlenohumeralTranslationParameters' spring-damper:
    /// the head translates, the joint force is the spring's.
    Soft,
    /// A Ball mobilizer at the socket: the head centre stays on it, the joint force is the
    /// mobilizer's reaction (Acceleration stage).
    Ball,
};

/// How ShoulderModel builds the multibody system from a ShoulderModelDescription.
struct ShoulderModelOptions {
    /// Mass held in the hand (kg), >= 0: a point mass at the description's elbow.p_ForearmHand_m
    /// merged into the forearm body, so it adds weight and inertia. Fixed at topology: changing
    /// it needs a new ShoulderModel.
    double handLoad_kg = 0;
    /// Prescribed elbow flexion (rad) as a function of time (s), one argument, with first and
    /// second derivatives (SimTK::Function::Constant, ::Sinusoid, ::Linear, a Spline from motion
    /// data). Null: constant at the description's elbow.flexion_rad.
    std::shared_ptr<const SimTK::Function> elbowFlexion_rad;
    /// Prescribed thorax motion: empty for a thorax welded to ground at its description pose
    /// X_GT0 (the thorax's X_TB, normally identity); otherwise six functions of time (s): body-
    /// fixed X-Y-Z rotation angles (rad) and then the translation (m, in the X_GT0 axes) of the
    /// thorax relative to X_GT0 (a Simbody Bushing mobilizer, singular at a middle angle of
    /// +-90 deg). Gravity stays along -Y of ground.
    std::vector<std::shared_ptr<const SimTK::Function>> thoraxMotion;
    PassiveStabilizerParameters passive;
    /// Lower bound of the clavicle's principal moments of inertia about its centre of mass
    /// (kg m^2, >= 0): raised to it by an isotropic inertia added about the centre. The clavicle's
    /// moment about its long axis is tiny (about 5e-6 kg m^2 on the default model), the fastest
    /// mode of the skeleton against the SC and AC capsules; 0 (default) keeps the description's.
    double clavicleMinInertia_kgm2 = 0;
    /// Soft (default) or rigid ball glenohumeral joint; with Ball the translation parameters of
    /// `passive` are unused.
    GlenohumeralJointType glenohumeralJoint = GlenohumeralJointType::Soft;
};

}  // namespace shellmuscle
