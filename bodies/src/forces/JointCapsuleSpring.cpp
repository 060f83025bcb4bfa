#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/JointCapsuleSpring.h>

#include <cmath>
#include <utility>

namespace shellmuscle {

JointCapsuleSpring::JointCapsuleSpring(const SimTK::SimbodyMatterSubsystem& matter,
                                       std::string name, SimTK::MobilizedBodyIndex parent,
                                       const SimTK::Rotation& R_PF, SimTK::MobilizedBodyIndex child,
                                       const SimTK::Rotation& R_CM,
                                       const JointCapsuleParameters& parameters)
    : m_name(std::move(name)),
      m_parent(parent),
      m_child(child),
      m_R_PF(R_PF),
      m_R_CM(R_CM),
      m_parameters(parameters),
      m_matter(&matter) {
    const auto& p = parameters;
    if (!(p.stiffness_Nmprad >= 0) || !(p.damping_Nmsprad >= 0) || !(p.neutralZone_rad >= 0) ||
        !(p.neutralZone_rad < SimTK::Pi))
        throw Error("Joint capsule '" + m_name +
                    "': stiffness and damping must be >= 0 and the neutral zone in [0, pi) (got " +
                    std::to_string(p.stiffness_Nmprad) + " N m/rad, " +
                    std::to_string(p.damping_Nmsprad) + " N m s/rad, " +
                    std::to_string(p.neutralZone_rad) + " rad)");
    if (parent == child)
        throw Error("Joint capsule '" + m_name + "': parent and child are the same body");
}

JointCapsuleSpring::RelativeRotation JointCapsuleSpring::calcRelativeRotation(
    const SimTK::State& state) const {
    const SimTK::Rotation& R_GP = m_matter->getMobilizedBody(m_parent).getBodyRotation(state);
    const SimTK::Rotation& R_GC = m_matter->getMobilizedBody(m_child).getBodyRotation(state);
    RelativeRotation out{R_GP * m_R_PF, SimTK::Vec3(0)};
    const SimTK::Rotation R_FM = ~out.R_GF * (R_GC * m_R_CM);
    SimTK::Quaternion q = R_FM.convertRotationToQuaternion();
    // q and -q are the same rotation; w >= 0 picks the angle in [0, pi].
    double w = q[0];
    SimTK::Vec3 v(q[1], q[2], q[3]);
    if (w < 0) {
        w = -w;
        v = -v;
    }
    const double s = v.norm();
    const double angle_rad = 2 * std::atan2(s, w);
    // angle/s -> 2 as s -> 0 (small-angle limit of 2 atan(s/w)/s with w -> 1).
    const double scale = s > 1e-12 ? angle_rad / s : 2.0 / w;
    out.theta_F = scale * v;
    return out;
}

double JointCapsuleSpring::calcRotationAngle_rad(const SimTK::State& state) const {
    return calcRelativeRotation(state).theta_F.norm();
}

SimTK::Vec3 JointCapsuleSpring::calcTorqueOnChild_G(const SimTK::State& state) const {
    const RelativeRotation rotation = calcRelativeRotation(state);
    const SimTK::Vec3& theta_F = rotation.theta_F;
    const double angle_rad = theta_F.norm();
    SimTK::Vec3 torque_G(0);
    const double excess_rad = angle_rad - m_parameters.neutralZone_rad;
    if (excess_rad > 0 && m_parameters.stiffness_Nmprad > 0)
        torque_G -=
            rotation.R_GF * ((m_parameters.stiffness_Nmprad * excess_rad / angle_rad) * theta_F);
    if (m_parameters.damping_Nmsprad > 0) {
        const SimTK::Vec3& w_GP =
            m_matter->getMobilizedBody(m_parent).getBodyAngularVelocity(state);
        const SimTK::Vec3& w_GC = m_matter->getMobilizedBody(m_child).getBodyAngularVelocity(state);
        torque_G -= m_parameters.damping_Nmsprad * (w_GC - w_GP);
    }
    return torque_G;
}

void JointCapsuleSpring::calcForce(const SimTK::State& state,
                                   SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    const SimTK::Vec3 torque_G = calcTorqueOnChild_G(state);
    m_matter->getMobilizedBody(m_child).applyBodyTorque(state, torque_G, bodyForces);
    m_matter->getMobilizedBody(m_parent).applyBodyTorque(state, -torque_G, bodyForces);
}

SimTK::Real JointCapsuleSpring::calcPotentialEnergy(const SimTK::State& state) const {
    const double excess_rad = calcRotationAngle_rad(state) - m_parameters.neutralZone_rad;
    return excess_rad > 0 ? 0.5 * m_parameters.stiffness_Nmprad * excess_rad * excess_rad : 0.0;
}

}  // namespace shellmuscle
