#include "support/PlanarArmModel.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shellmuscle {

namespace {
SimTK::Body::Rigid rod(double mass_kg, double length_m) {
    // uniform rod along x from the proximal joint: centre at L/2, I = m L^2 / 12 about the centre
    const SimTK::Vec3 com(0.5 * length_m, 0, 0);
    const double I = mass_kg * length_m * length_m / 12.0;
    const SimTK::Inertia central(1e-4 * I, I, I);
    return SimTK::Body::Rigid(
        SimTK::MassProperties(mass_kg, com, central.shiftFromMassCenter(com, mass_kg)));
}
}  // namespace

PlanarArmModel::PlanarArmModel(const Options& options)
    : m_options(options), m_matter(m_system), m_forces(m_system) {
    if (options.numMuscles < 1 || !(options.upperArmLength_m > 0) ||
        !(options.forearmLength_m > 0) || !(options.maxForceScale > 0)) {
        throw Error("PlanarArmModel: needs >= 1 muscle, positive lengths and force scale");
    }
    const double L1 = options.upperArmLength_m;
    const double L2 = options.forearmLength_m;
    if (options.gravity) {
        SimTK::Force::Gravity(m_forces, m_matter, SimTK::Vec3(0, -9.81, 0));
    }
    if (!(options.shoulderTranslationStiffness_Npm >= 0) ||
        !(options.shoulderTranslationDamping_Nspm >= 0)) {
        throw Error("PlanarArmModel: shoulder stiffness and damping must be >= 0");
    }
    SimTK::MobilizedBody upper;
    if (options.shoulderTranslationStiffness_Npm > 0) {
        // q = (angle, x, y): Simbody's Planar mobilizer turns about z and slides in x-y
        SimTK::MobilizedBody::Planar planar(m_matter.Ground(), SimTK::Transform(),
                                            rod(options.upperArmMass_kg, L1), SimTK::Transform());
        for (int k = 1; k <= 2; ++k) {
            SimTK::Force::MobilityLinearSpring(m_forces, planar, SimTK::MobilizerQIndex(k),
                                               options.shoulderTranslationStiffness_Npm, 0);
            if (options.shoulderTranslationDamping_Nspm > 0)
                SimTK::Force::MobilityLinearDamper(m_forces, planar, SimTK::MobilizerUIndex(k),
                                                   options.shoulderTranslationDamping_Nspm);
        }
        upper = planar;
        m_elbowQ = 3;
    } else {
        upper = SimTK::MobilizedBody::Pin(m_matter.Ground(), SimTK::Transform(),
                                          rod(options.upperArmMass_kg, L1), SimTK::Transform());
    }
    SimTK::MobilizedBody::Pin fore(upper, SimTK::Transform(SimTK::Vec3(L1, 0, 0)),
                                   rod(options.forearmMass_kg, L2), SimTK::Transform());
    m_upperArm = upper.getMobilizedBodyIndex();
    m_forearm = fore.getMobilizedBodyIndex();
    m_actuators = std::make_unique<LineMuscleActuatorModel>(m_matter, m_forces);

    const SimTK::MobilizedBodyIndex ground = SimTK::GroundIndex;
    const ActivationDynamics dynamics(options.activation);
    const double F = options.maxForceScale;
    // base set: (name, origin body, origin, insertion body, insertion, max force)
    struct Template {
        const char* name;
        SimTK::MobilizedBodyIndex a;
        SimTK::Vec3 pa;
        SimTK::MobilizedBodyIndex b;
        SimTK::Vec3 pb;
        double force;
    };
    const Template base[6] = {
        {"shoulder_flexor", ground, {-0.04, 0.07, 0}, m_upperArm, {0.4 * L1, 0.02, 0}, 800 * F},
        {"shoulder_extensor", ground, {-0.04, -0.07, 0}, m_upperArm, {0.4 * L1, -0.02, 0}, 800 * F},
        {"elbow_flexor", m_upperArm, {0.5 * L1, 0.03, 0}, m_forearm, {0.15 * L2, 0.02, 0}, 600 * F},
        {"elbow_extensor", m_upperArm, {0.5 * L1, -0.03, 0}, m_forearm, {-0.03, -0.02, 0}, 600 * F},
        {"biarticular_flexor", ground, {0.02, 0.06, 0}, m_forearm, {0.2 * L2, 0.02, 0}, 700 * F},
        {"biarticular_extensor", ground, {0.02, -0.06, 0}, m_forearm, {-0.03, -0.025, 0}, 700 * F},
    };
    for (int i = 0; i < options.numMuscles; ++i) {
        const Template& t = base[i % 6];
        const int copy = i / 6;
        LineMuscle m;
        std::ostringstream name;
        name << t.name;
        if (copy > 0) {
            name << "_" << copy;
        }
        m.name = name.str();
        m.originBody = t.a;
        m.insertionBody = t.b;
        // copies move their points along the segment (or away from the shoulder in ground)
        const double shift = 0.012 * copy;
        m.p_AO_m = t.pa + SimTK::Vec3(t.a == ground ? -shift : shift, 0, 0);
        m.p_BI_m = t.pb + SimTK::Vec3(shift, 0, 0);
        m.maxForce_N = t.force / (1 + copy / 2);
        m.dynamics = dynamics;
        m_actuators->addMuscle(m);
    }
    m_system.realizeTopology();
}

Landmark PlanarArmModel::getHandLandmark() const {
    return Landmark{"HAND", m_forearm, SimTK::Vec3(m_options.forearmLength_m, 0, 0)};
}

SimTK::State PlanarArmModel::makeState() const {
    if (!m_system.systemTopologyHasBeenRealized())  // forces added through updForces()
        m_system.realizeTopology();
    SimTK::State state = m_system.getDefaultState();
    return state;
}

void PlanarArmModel::setHandState(SimTK::State& state, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& v) const {
    const double L1 = m_options.upperArmLength_m;
    const double L2 = m_options.forearmLength_m;
    const double r2 = p[0] * p[0] + p[1] * p[1];
    const double c2 = (r2 - L1 * L1 - L2 * L2) / (2 * L1 * L2);
    if (!(c2 < 1) || !(c2 > -1)) {
        std::ostringstream msg;
        msg << "PlanarArmModel::setHandState: hand position (" << p.transpose()
            << ") m is out of reach";
        throw Error(msg.str());
    }
    const double q2 = std::acos(c2);
    const double q1 =
        std::atan2(p[1], p[0]) - std::atan2(L2 * std::sin(q2), L1 + L2 * std::cos(q2));
    // hand velocity = J qdot, J of the 2-link chain
    Eigen::Matrix2d J;
    J << -L1 * std::sin(q1) - L2 * std::sin(q1 + q2), -L2 * std::sin(q1 + q2),
        L1 * std::cos(q1) + L2 * std::cos(q1 + q2), L2 * std::cos(q1 + q2);
    const Eigen::Vector2d qdot = J.partialPivLu().solve(v.head<2>());
    state.updQ()[0] = q1;
    state.updQ()[m_elbowQ] = q2;
    state.updU()[0] = qdot[0];
    state.updU()[m_elbowQ] = qdot[1];
}

Eigen::Vector3d PlanarArmModel::findShoulderTranslation(const SimTK::State& state) const {
    if (m_elbowQ == 1)
        return Eigen::Vector3d::Zero();
    return Eigen::Vector3d(state.getQ()[1], state.getQ()[2], 0);
}

Eigen::Vector3d PlanarArmModel::findHandLocation(const SimTK::State& state) const {
    const Landmark hand = getHandLandmark();
    return toEigen(
        m_matter.getMobilizedBody(hand.body).findStationLocationInGround(state, hand.p_BL_m));
}

double PlanarArmModel::calcLargestAngularSpeed_radps(const SimTK::State& state) const {
    m_system.realize(state, SimTK::Stage::Velocity);
    double largest = 0;
    for (SimTK::MobilizedBodyIndex b(1); b < m_matter.getNumBodies(); ++b)
        largest =
            std::max(largest, m_matter.getMobilizedBody(b).getBodyAngularVelocity(state).norm());
    return largest;
}

}  // namespace shellmuscle
