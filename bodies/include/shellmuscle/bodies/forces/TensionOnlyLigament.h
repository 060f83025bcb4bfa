#pragma once
/// @file
/// A ligament as a tension-only linear spring-damper between two points on two bodies.

#include <Simbody.h>

#include <string>

namespace shellmuscle {

/// Force::Custom implementation of a tension-only ligament (e.g. conoid, trapezoid). With length
/// l between the origin point O (on body A) and the insertion point I (on body B), its rate
/// l_dot, slack length l0, stiffness k and damping c, the tension is
///     T = max(0, k (l - l0) + c l_dot)  for l > l0,   T = 0 otherwise,
/// pulling O and I towards each other along the line OI. Potential energy k (l - l0)^2 / 2 for
/// l > l0. The damping acts only while taut and can never push.
class TensionOnlyLigament : public SimTK::Force::Custom::Implementation {
public:
    /// The matter subsystem must outlive this force (both belong to the same system).
    /// @param p_AO_m origin in body A's frame (m); @param p_BI_m insertion in body B's frame (m).
    /// @throws shellmuscle::Error naming the ligament for a negative length, stiffness or
    /// damping, or for both ends on the same body.
    TensionOnlyLigament(const SimTK::SimbodyMatterSubsystem& matter, std::string name,
                        SimTK::MobilizedBodyIndex bodyA, const SimTK::Vec3& p_AO_m,
                        SimTK::MobilizedBodyIndex bodyB, const SimTK::Vec3& p_BI_m,
                        double slackLength_m, double stiffness_Npm, double damping_Nspm);

    const std::string& getName() const { return m_name; }
    double getSlackLength_m() const { return m_slackLength_m; }

    /// Current length (m), from Position stage.
    double calcLength_m(const SimTK::State& state) const;
    /// Current tension (N, >= 0), from Velocity stage.
    double calcTension_N(const SimTK::State& state) const;

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

private:
    struct Geometry {
        SimTK::Vec3 p_GO, p_GI;  // end points in ground (m)
        SimTK::UnitVec3 e_G;     // from O to I
        double length_m = 0;
    };
    Geometry calcGeometry(const SimTK::State& state) const;
    double calcTension_N(const SimTK::State& state, const Geometry& g) const;

    std::string m_name;
    SimTK::MobilizedBodyIndex m_bodyA, m_bodyB;
    SimTK::Vec3 m_p_AO, m_p_BI;
    double m_slackLength_m, m_stiffness_Npm, m_damping_Nspm;
    const SimTK::SimbodyMatterSubsystem* m_matter;
};

}  // namespace shellmuscle
