#pragma once
/// @file
/// The soft glenohumeral ball-and-socket: a stiff translational spring-damper.

#include <shellmuscle/bodies/forces/GlenohumeralForce.h>
#include <shellmuscle/bodies/forces/PassiveStabilizerParameters.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>

#include <Simbody.h>

namespace shellmuscle {

/// Force::Custom implementation of the soft glenohumeral joint. The humerus moves on a Free
/// mobilizer relative to the scapula; this force pulls the humeral head centre H0 (fixed on the
/// humerus) towards its socket location S0 (fixed on the scapula, where the head centre sits in
/// the rest posture) with the law of GlenohumeralTranslationParameters. The reaction acts on the
/// scapula at the head centre's current location, so the pair gets no net force or moment.
/// Rotational stiffness of the capsule is a separate JointCapsuleSpring.
class GlenohumeralJointForce : public SimTK::Force::Custom::Implementation {
public:
    /// @param p_ScSocket_m socket location in the scapula frame (m).
    /// @param p_HHead_m humeral head centre in the humerus frame (m).
    /// @param glenoid glenoid face and rim in the scapula frame (for reporting only).
    /// @throws shellmuscle::Error for a non-positive stiffness, negative damping, a glenoid
    /// normal or superior axis that is not a unit vector, non-orthogonal axes, or rim radii <= 0.
    GlenohumeralJointForce(const SimTK::SimbodyMatterSubsystem& matter,
                           SimTK::MobilizedBodyIndex scapula, const SimTK::Vec3& p_ScSocket_m,
                           SimTK::MobilizedBodyIndex humerus, const SimTK::Vec3& p_HHead_m,
                           const GlenoidDescription& glenoid,
                           const GlenohumeralTranslationParameters& parameters);

    const GlenohumeralTranslationParameters& getParameters() const { return m_parameters; }
    const SimTK::Vec3& getSocketLocationInScapula_m() const { return m_p_ScSocket; }

    /// The force on the humerus resolved in the glenoid frame; Velocity stage (the damping part
    /// needs velocities).
    GlenohumeralForce calcGlenohumeralForce(const SimTK::State& state) const;

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

private:
    // Force on the humerus (N, ground) and the head centre location in ground.
    SimTK::Vec3 calcForceOnHumerus_G(const SimTK::State& state, SimTK::Vec3& p_GHead) const;

    SimTK::MobilizedBodyIndex m_scapula, m_humerus;
    SimTK::Vec3 m_p_ScSocket, m_p_HHead;
    // Glenoid face and rim in Sc (for reporting the force).
    GlenoidDescription m_glenoid;
    GlenohumeralTranslationParameters m_parameters;
    const SimTK::SimbodyMatterSubsystem* m_matter;
};

}  // namespace shellmuscle
