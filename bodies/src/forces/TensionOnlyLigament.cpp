#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/TensionOnlyLigament.h>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

TensionOnlyLigament::TensionOnlyLigament(const SimTK::SimbodyMatterSubsystem& matter,
                                         std::string name, SimTK::MobilizedBodyIndex bodyA,
                                         const SimTK::Vec3& p_AO_m, SimTK::MobilizedBodyIndex bodyB,
                                         const SimTK::Vec3& p_BI_m, double slackLength_m,
                                         double stiffness_Npm, double damping_Nspm)
    : m_name(std::move(name)),
      m_bodyA(bodyA),
      m_bodyB(bodyB),
      m_p_AO(p_AO_m),
      m_p_BI(p_BI_m),
      m_slackLength_m(slackLength_m),
      m_stiffness_Npm(stiffness_Npm),
      m_damping_Nspm(damping_Nspm),
      m_matter(&matter) {
    if (!(slackLength_m >= 0) || !(stiffness_Npm >= 0) || !(damping_Nspm >= 0))
        throw Error("Ligament '" + m_name +
                    "': slack length, stiffness and damping must be >= 0 (got " +
                    std::to_string(slackLength_m) + " m, " + std::to_string(stiffness_Npm) +
                    " N/m, " + std::to_string(damping_Nspm) + " N s/m)");
    if (bodyA == bodyB)
        throw Error("Ligament '" + m_name + "': both ends are on the same body");
}

TensionOnlyLigament::Geometry TensionOnlyLigament::calcGeometry(const SimTK::State& state) const {
    Geometry g;
    g.p_GO = m_matter->getMobilizedBody(m_bodyA).findStationLocationInGround(state, m_p_AO);
    g.p_GI = m_matter->getMobilizedBody(m_bodyB).findStationLocationInGround(state, m_p_BI);
    const SimTK::Vec3 r = g.p_GI - g.p_GO;
    g.length_m = r.norm();
    // A zero-length ligament has no direction; it is slack anyway unless l0 = 0.
    g.e_G = g.length_m > 0 ? SimTK::UnitVec3(r / g.length_m, true) : SimTK::UnitVec3(1, 0, 0);
    return g;
}

double TensionOnlyLigament::calcTension_N(const SimTK::State& state, const Geometry& g) const {
    const double stretch_m = g.length_m - m_slackLength_m;
    if (stretch_m <= 0)
        return 0;
    double rate_mps = 0;
    if (m_damping_Nspm > 0) {
        const SimTK::Vec3 v_GO =
            m_matter->getMobilizedBody(m_bodyA).findStationVelocityInGround(state, m_p_AO);
        const SimTK::Vec3 v_GI =
            m_matter->getMobilizedBody(m_bodyB).findStationVelocityInGround(state, m_p_BI);
        rate_mps = ~(v_GI - v_GO) * g.e_G;
    }
    return std::max(0.0, m_stiffness_Npm * stretch_m + m_damping_Nspm * rate_mps);
}

double TensionOnlyLigament::calcLength_m(const SimTK::State& state) const {
    return calcGeometry(state).length_m;
}

double TensionOnlyLigament::calcTension_N(const SimTK::State& state) const {
    return calcTension_N(state, calcGeometry(state));
}

void TensionOnlyLigament::calcForce(const SimTK::State& state,
                                    SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                    SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    const Geometry g = calcGeometry(state);
    const double tension_N = calcTension_N(state, g);
    if (tension_N == 0)
        return;
    const SimTK::Vec3 f_G = tension_N * g.e_G;  // on the origin, towards the insertion
    const auto& a = m_matter->getMobilizedBody(m_bodyA);
    const auto& b = m_matter->getMobilizedBody(m_bodyB);
    a.applyForceToBodyPoint(state, m_p_AO, f_G, bodyForces);
    b.applyForceToBodyPoint(state, m_p_BI, -f_G, bodyForces);
}

SimTK::Real TensionOnlyLigament::calcPotentialEnergy(const SimTK::State& state) const {
    const double stretch_m = calcGeometry(state).length_m - m_slackLength_m;
    return stretch_m > 0 ? 0.5 * m_stiffness_Npm * stretch_m * stretch_m : 0.0;
}

}  // namespace shellmuscle
