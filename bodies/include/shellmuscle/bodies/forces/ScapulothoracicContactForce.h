#pragma once
/// @file
/// Compliant frictionless contact between points of the scapula and the thorax surface.

#include <shellmuscle/bodies/forces/PassiveStabilizerParameters.h>
#include <shellmuscle/contact/ContactSurface.h>

#include <Simbody.h>

#include <memory>
#include <vector>

namespace shellmuscle {

/// Force::Custom implementation of the scapulothoracic contact: each contact point Q of the
/// scapula (frame Sc) is located in the thorax frame T, the thorax ContactSurface gives its signed
/// distance d and outward normal n, and for d < 0 the Hunt–Crossley force of
/// ScapulothoracicContactParameters pushes Q out along n; the thorax receives the opposite force
/// at the same spatial point. No friction: the scapula glides freely on the thorax. This replaces
/// the ellipsoid constraint and regression rhythms of line-segment models.
class ScapulothoracicContactForce : public SimTK::Force::Custom::Implementation {
public:
    /// @param p_ScPoints_m contact points in the scapula frame (m).
    /// @param thoraxSurface signed-distance query of the thorax in its frame T; must not be null.
    /// @throws shellmuscle::Error for a null surface or invalid parameters.
    ScapulothoracicContactForce(const SimTK::SimbodyMatterSubsystem& matter,
                                SimTK::MobilizedBodyIndex thorax,
                                std::shared_ptr<const ContactSurface> thoraxSurface,
                                SimTK::MobilizedBodyIndex scapula,
                                std::vector<SimTK::Vec3> p_ScPoints_m,
                                const ScapulothoracicContactParameters& parameters);

    int getNumPoints() const { return static_cast<int>(m_p_ScPoints.size()); }
    const ScapulothoracicContactParameters& getParameters() const { return m_parameters; }

    /// Signed distance of contact point i to the thorax surface (m, < 0 when penetrating);
    /// Position stage.
    double calcSignedDistance_m(const SimTK::State& state, int i) const;
    /// Largest penetration over all points (m, >= 0; 0 when none touches); Position stage.
    double calcMaxPenetration_m(const SimTK::State& state) const;
    /// Number of points in contact (d < 0); Position stage.
    int calcNumPointsInContact(const SimTK::State& state) const;
    /// Total contact force on the scapula (N, in ground); Velocity stage.
    SimTK::Vec3 calcTotalForceOnScapula_G(const SimTK::State& state) const;

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

private:
    struct PointContact {
        double distance_m = 0;
        SimTK::Vec3 p_GQ;         // contact point in ground
        SimTK::UnitVec3 n_G;      // thorax outward normal
        double forceOnScapula_N;  // along n_G, >= 0
    };
    // Geometry of point i; the force only when `withForce` (needs Velocity stage).
    PointContact calcPointContact(const SimTK::State& state, int i, bool withForce) const;

    SimTK::MobilizedBodyIndex m_thorax, m_scapula;
    std::shared_ptr<const ContactSurface> m_surface;
    std::vector<SimTK::Vec3> m_p_ScPoints;
    ScapulothoracicContactParameters m_parameters;
    const SimTK::SimbodyMatterSubsystem* m_matter;
};

}  // namespace shellmuscle
