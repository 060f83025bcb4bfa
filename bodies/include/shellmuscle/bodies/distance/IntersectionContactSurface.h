#pragma once
/// @file
/// The intersection of two solids as a ContactSurface (e.g. the thorax stand-in for muscle
/// generation, ThoraxEllipsoidStandIn::muscleSurface).

#include <shellmuscle/contact/ContactSurface.h>

#include <memory>

namespace shellmuscle {

/// The solid inside both `a` and `b` (same body frame B). The signed distance is
/// max(d_a, d_b), with the normal, gradient norm and closest point of the larger one. That is
/// exact inside the intersection and on its surface away from the crease where the two surfaces
/// meet; outside, near the crease, it is a lower bound of the true distance (never hides a
/// penetration, may report a point as nearer than it is). The normal jumps across the crease.
class IntersectionContactSurface : public ContactSurface {
public:
    /// @throws shellmuscle::Error if either surface is null.
    IntersectionContactSurface(std::shared_ptr<const ContactSurface> a,
                               std::shared_ptr<const ContactSurface> b);

    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const override;
    /// The smaller of the two exact bands.
    double getExactBand_m() const override;
    /// The Hessian of the surface whose distance is the larger at p_BQ (it jumps across the
    /// crease).
    Eigen::Matrix3d calcDistanceHessian(const Eigen::Vector3d& p_BQ,
                                        const ContactQuery& query) const override;

private:
    std::shared_ptr<const ContactSurface> m_a, m_b;
};

}  // namespace shellmuscle
