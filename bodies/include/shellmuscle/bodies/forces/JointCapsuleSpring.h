#pragma once
/// @file
/// A joint capsule as a rotational spring-damper between two bodies.

#include <shellmuscle/bodies/forces/PassiveStabilizerParameters.h>

#include <Simbody.h>

#include <string>

namespace shellmuscle {

/// Force::Custom implementation of a joint capsule: a pure couple between a parent body P and a
/// child body C that depends only on their relative rotation and angular velocity (see
/// JointCapsuleParameters for the law). The rest orientation is given by a frame F fixed on P
/// and a frame M fixed on C that coincide in orientation in the rest posture; the rotation
/// R_FM = R_PF^T R_GP^T R_GC R_CM is measured from identity. Being a couple, it creates no net
/// force and no net moment on the pair.
class JointCapsuleSpring : public SimTK::Force::Custom::Implementation {
public:
    /// The matter subsystem must outlive this force.
    /// @throws shellmuscle::Error naming the capsule for negative parameters or a neutral zone
    /// outside [0, pi).
    JointCapsuleSpring(const SimTK::SimbodyMatterSubsystem& matter, std::string name,
                       SimTK::MobilizedBodyIndex parent, const SimTK::Rotation& R_PF,
                       SimTK::MobilizedBodyIndex child, const SimTK::Rotation& R_CM,
                       const JointCapsuleParameters& parameters);

    const std::string& getName() const { return m_name; }
    const JointCapsuleParameters& getParameters() const { return m_parameters; }

    /// Rotation angle of the child from its rest orientation (rad, in [0, pi]); Position stage.
    double calcRotationAngle_rad(const SimTK::State& state) const;
    /// Torque on the child (N m, in ground); Velocity stage. The parent gets the opposite.
    SimTK::Vec3 calcTorqueOnChild_G(const SimTK::State& state) const;

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

private:
    struct RelativeRotation {
        SimTK::Rotation R_GF;
        SimTK::Vec3 theta_F;  // rotation vector phi a of R_FM, in F (= in M: it is the axis)
    };
    RelativeRotation calcRelativeRotation(const SimTK::State& state) const;

    std::string m_name;
    SimTK::MobilizedBodyIndex m_parent, m_child;
    SimTK::Rotation m_R_PF, m_R_CM;
    JointCapsuleParameters m_parameters;
    const SimTK::SimbodyMatterSubsystem* m_matter;
};

}  // namespace shellmuscle
