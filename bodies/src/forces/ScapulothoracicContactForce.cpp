#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/ScapulothoracicContactForce.h>

#include <shellmuscle/simbody/SimbodyEigen.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace shellmuscle {

ScapulothoracicContactForce::ScapulothoracicContactForce(
    const SimTK::SimbodyMatterSubsystem& matter, SimTK::MobilizedBodyIndex thorax,
    std::shared_ptr<const ContactSurface> thoraxSurface, SimTK::MobilizedBodyIndex scapula,
    std::vector<SimTK::Vec3> p_ScPoints_m, const ScapulothoracicContactParameters& parameters)
    : m_thorax(thorax),
      m_scapula(scapula),
      m_surface(std::move(thoraxSurface)),
      m_p_ScPoints(std::move(p_ScPoints_m)),
      m_parameters(parameters),
      m_matter(&matter) {
    if (!m_surface)
        throw Error("Scapulothoracic contact: the thorax has no ContactSurface");
    if (!(parameters.stiffness_Npm1p5 > 0) || !(parameters.dissipation_spm >= 0))
        throw Error("Scapulothoracic contact: stiffness must be > 0 and dissipation >= 0 (got " +
                    std::to_string(parameters.stiffness_Npm1p5) + " N/m^1.5, " +
                    std::to_string(parameters.dissipation_spm) + " s/m)");
    if (thorax == scapula)
        throw Error("Scapulothoracic contact: thorax and scapula are the same body");
}

ScapulothoracicContactForce::PointContact ScapulothoracicContactForce::calcPointContact(
    const SimTK::State& state, int i, bool withForce) const {
    const auto& thorax = m_matter->getMobilizedBody(m_thorax);
    const auto& scapula = m_matter->getMobilizedBody(m_scapula);
    PointContact c;
    c.p_GQ = scapula.findStationLocationInGround(state, m_p_ScPoints[i]);
    const SimTK::Transform& X_GT = thorax.getBodyTransform(state);
    const SimTK::Vec3 p_TQ = ~X_GT * c.p_GQ;
    const ContactQuery query = m_surface->findSignedDistance(toEigen(p_TQ));
    if (!std::isfinite(query.distance_m))
        throw Error(
            "Scapulothoracic contact: the thorax surface returned a non-finite distance "
            "for scapula contact point " +
            std::to_string(i));
    c.distance_m = query.distance_m;
    c.n_G = SimTK::UnitVec3(X_GT.R() * toVec3(query.n_B));
    c.forceOnScapula_N = 0;
    if (!withForce || c.distance_m >= 0)
        return c;
    const double penetration_m = -c.distance_m;
    double rate_mps = 0;  // penetration rate, > 0 while the point moves into the thorax
    if (m_parameters.dissipation_spm > 0) {
        const SimTK::Vec3 v_GQ = scapula.findStationVelocityInGround(state, m_p_ScPoints[i]);
        // Velocity of the thorax material point at Q (the thorax may be prescribed later).
        const SimTK::Vec3 v_GT = thorax.findStationVelocityInGround(state, p_TQ);
        rate_mps = -(~(v_GQ - v_GT) * c.n_G);
    }
    const double elastic_N =
        m_parameters.stiffness_Npm1p5 * penetration_m * std::sqrt(penetration_m);
    c.forceOnScapula_N = std::max(0.0, elastic_N * (1 + m_parameters.dissipation_spm * rate_mps));
    return c;
}

double ScapulothoracicContactForce::calcSignedDistance_m(const SimTK::State& state, int i) const {
    if (i < 0 || i >= getNumPoints())
        throw Error("Scapulothoracic contact: point index " + std::to_string(i) +
                    " out of range (" + std::to_string(getNumPoints()) + " points)");
    return calcPointContact(state, i, false).distance_m;
}

double ScapulothoracicContactForce::calcMaxPenetration_m(const SimTK::State& state) const {
    double maxPenetration_m = 0;
    for (int i = 0; i < getNumPoints(); ++i)
        maxPenetration_m =
            std::max(maxPenetration_m, -calcPointContact(state, i, false).distance_m);
    return maxPenetration_m;
}

int ScapulothoracicContactForce::calcNumPointsInContact(const SimTK::State& state) const {
    int n = 0;
    for (int i = 0; i < getNumPoints(); ++i)
        if (calcPointContact(state, i, false).distance_m < 0)
            ++n;
    return n;
}

SimTK::Vec3 ScapulothoracicContactForce::calcTotalForceOnScapula_G(
    const SimTK::State& state) const {
    SimTK::Vec3 total_G(0);
    for (int i = 0; i < getNumPoints(); ++i) {
        const PointContact c = calcPointContact(state, i, true);
        total_G += c.forceOnScapula_N * c.n_G;
    }
    return total_G;
}

void ScapulothoracicContactForce::calcForce(const SimTK::State& state,
                                            SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                            SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    const auto& thorax = m_matter->getMobilizedBody(m_thorax);
    const auto& scapula = m_matter->getMobilizedBody(m_scapula);
    const SimTK::Transform& X_GT = thorax.getBodyTransform(state);
    for (int i = 0; i < getNumPoints(); ++i) {
        const PointContact c = calcPointContact(state, i, true);
        if (c.forceOnScapula_N == 0)
            continue;
        const SimTK::Vec3 f_G = c.forceOnScapula_N * c.n_G;
        scapula.applyForceToBodyPoint(state, m_p_ScPoints[i], f_G, bodyForces);
        thorax.applyForceToBodyPoint(state, ~X_GT * c.p_GQ, -f_G, bodyForces);
    }
}

SimTK::Real ScapulothoracicContactForce::calcPotentialEnergy(const SimTK::State& state) const {
    double energy_J = 0;
    for (int i = 0; i < getNumPoints(); ++i) {
        const double d_m = calcPointContact(state, i, false).distance_m;
        if (d_m < 0)
            energy_J += m_parameters.stiffness_Npm1p5 * std::pow(-d_m, 2.5) / 2.5;
    }
    return energy_J;
}

}  // namespace shellmuscle
