#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/GlenohumeralJointForce.h>

#include <shellmuscle/simbody/SimbodyEigen.h>

#include <cmath>
#include <limits>

namespace shellmuscle {

namespace {
constexpr double kUnitTolerance = 1e-6;
}

GlenohumeralJointForce::GlenohumeralJointForce(const SimTK::SimbodyMatterSubsystem& matter,
                                               SimTK::MobilizedBodyIndex scapula,
                                               const SimTK::Vec3& p_ScSocket_m,
                                               SimTK::MobilizedBodyIndex humerus,
                                               const SimTK::Vec3& p_HHead_m,
                                               const GlenoidDescription& glenoid,
                                               const GlenohumeralTranslationParameters& parameters)
    : m_scapula(scapula),
      m_humerus(humerus),
      m_p_ScSocket(p_ScSocket_m),
      m_p_HHead(p_HHead_m),
      m_glenoid(glenoid),
      m_parameters(parameters),
      m_matter(&matter) {
    if (!(parameters.stiffness_Npm > 0) || !(parameters.damping_Nspm >= 0))
        throw Error("Glenohumeral joint: stiffness must be > 0 and damping >= 0 (got " +
                    std::to_string(parameters.stiffness_Npm) + " N/m, " +
                    std::to_string(parameters.damping_Nspm) + " N s/m)");
    const Eigen::Vector3d& n = glenoid.n_ScNormal;
    const Eigen::Vector3d& s = glenoid.e_ScSuperior;
    if (std::abs(n.norm() - 1) > kUnitTolerance || std::abs(s.norm() - 1) > kUnitTolerance ||
        std::abs(n.dot(s)) > kUnitTolerance)
        throw Error(
            "Glenohumeral joint: the glenoid normal and superior axis must be orthogonal "
            "unit vectors (|n| = " +
            std::to_string(n.norm()) + ", |s| = " + std::to_string(s.norm()) +
            ", n.s = " + std::to_string(n.dot(s)) + ")");
    if (!(glenoid.rimRadiusSuperiorInferior_m > 0) || !(glenoid.rimRadiusAnteriorPosterior_m > 0))
        throw Error("Glenohumeral joint: the glenoid rim radii must be > 0");
}

SimTK::Vec3 GlenohumeralJointForce::calcForceOnHumerus_G(const SimTK::State& state,
                                                         SimTK::Vec3& p_GHead) const {
    const auto& scapula = m_matter->getMobilizedBody(m_scapula);
    const auto& humerus = m_matter->getMobilizedBody(m_humerus);
    p_GHead = humerus.findStationLocationInGround(state, m_p_HHead);
    const SimTK::Vec3 p_GSocket = scapula.findStationLocationInGround(state, m_p_ScSocket);
    SimTK::Vec3 f_G = -m_parameters.stiffness_Npm * (p_GHead - p_GSocket);
    if (m_parameters.damping_Nspm > 0) {
        // Rate of the head centre relative to the scapula: head velocity minus the velocity of
        // the scapula's material point that coincides with it.
        const SimTK::Vec3 p_ScHead = ~scapula.getBodyTransform(state) * p_GHead;
        const SimTK::Vec3 v_GRel = humerus.findStationVelocityInGround(state, m_p_HHead) -
                                   scapula.findStationVelocityInGround(state, p_ScHead);
        f_G -= m_parameters.damping_Nspm * v_GRel;
    }
    return f_G;
}

GlenohumeralForce GlenohumeralJointForce::calcGlenohumeralForce(const SimTK::State& state) const {
    SimTK::Vec3 p_GHead;
    const SimTK::Vec3 f_G = calcForceOnHumerus_G(state, p_GHead);
    const auto& scapula = m_matter->getMobilizedBody(m_scapula);
    const SimTK::Transform& X_GSc = scapula.getBodyTransform(state);
    GlenohumeralForce out = calcGlenohumeralForceInGlenoid(
        toEigen(~X_GSc.R() * f_G), toEigen(~X_GSc * p_GHead), toEigen(m_p_ScSocket), m_glenoid);
    out.f_G_N = toEigen(f_G);
    return out;
}

void GlenohumeralJointForce::calcForce(const SimTK::State& state,
                                       SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                       SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    SimTK::Vec3 p_GHead;
    const SimTK::Vec3 f_G = calcForceOnHumerus_G(state, p_GHead);
    const auto& scapula = m_matter->getMobilizedBody(m_scapula);
    const auto& humerus = m_matter->getMobilizedBody(m_humerus);
    humerus.applyForceToBodyPoint(state, m_p_HHead, f_G, bodyForces);
    scapula.applyForceToBodyPoint(state, ~scapula.getBodyTransform(state) * p_GHead, -f_G,
                                  bodyForces);
}

SimTK::Real GlenohumeralJointForce::calcPotentialEnergy(const SimTK::State& state) const {
    const auto& scapula = m_matter->getMobilizedBody(m_scapula);
    const auto& humerus = m_matter->getMobilizedBody(m_humerus);
    const SimTK::Vec3 r_G = humerus.findStationLocationInGround(state, m_p_HHead) -
                            scapula.findStationLocationInGround(state, m_p_ScSocket);
    return 0.5 * m_parameters.stiffness_Npm * r_G.normSqr();
}

}  // namespace shellmuscle
