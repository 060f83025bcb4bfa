#pragma once
// Contact of a shell with rigid bones as used by MuscleGenerator: a quadratic penalty on the
// shell's quadrature points against each bone's signed-distance field. Internal to the generator
// until the general shell-bone contact term (ShellContactTerm) is available.

#include <shellmuscle/ContactSurface.h>
#include <shellmuscle/ShellEnergyTerm.h>

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace shellmuscle {

/// E = k/2 sum_q A_q max(0, g - d_q)^2 with d_q the signed distance of quadrature point q to the
/// closest of the obstacles (each a ContactSurface at pose X_GB), A_q its reference area,
/// k (Pa/m) the penalty stiffness and g (m) the gap at which contact engages. Gradient exact; the
/// tangent keeps the k A_q R_k R_l n n^T part and drops the curvature of the distance field
/// (Gauss–Newton), which is small against it wherever the penetration is small.
class GenerationContactPenalty : public ShellEnergyTerm {
public:
    struct Obstacle {
        std::shared_ptr<const ContactSurface> surface;
        Eigen::Isometry3d X_GB;
    };

    GenerationContactPenalty(std::vector<Obstacle> obstacles, double stiffness_Pa_per_m,
                             double gap_m);

    double getStiffness_Pa_per_m() const { return m_stiffness; }
    void setStiffness_Pa_per_m(double stiffness) { m_stiffness = stiffness; }

    void addContribution(const ShellTermInput& in, ShellTermOutput& out) const override;
    std::string getName() const override { return "generation contact penalty"; }

private:
    std::vector<Obstacle> m_obstacles;
    std::vector<Eigen::Isometry3d> m_X_BG;
    double m_stiffness, m_gap;
};

}  // namespace shellmuscle
