#pragma once
/// @file
/// Dead loads on a shell: forces that keep their direction and magnitude as the shell deforms
/// (point forces, line loads on an edge, loads per area such as self-weight).

#include <shellmuscle/shell/ShellEnergyTerm.h>

#include <Eigen/Core>

#include <vector>

namespace shellmuscle {

/// A set of constant forces on control points, scaled by the load factor: potential
/// E = -loadFactor sum_k f_k . x_k. Loads given at parametric points, along edges or per area are
/// turned into the consistent control-point forces f_k = int R_k f dA at construction.
class ShellDeadLoad : public ShellEnergyTerm {
public:
    ShellDeadLoad() = default;

    /// Adds force f (N, in G) on control point k.
    void addControlPointForce(int k, const Eigen::Vector3d& force_N);
    /// Adds force f (N) at the surface point (u, v), distributed as R_k(u, v) f.
    void addPointForce(const ShellModel& model, double u, double v, const Eigen::Vector3d& force_N);
    /// Adds a force per unit reference length (N/m) along an edge, integrated with the edge's
    /// own Gauss rule (degree + 1 points per element).
    void addEdgeForce(const ShellModel& model, ShellEdge edge,
                      const Eigen::Vector3d& forcePerLength_N_per_m);
    /// Adds a force per unit reference area (N/m^2), e.g. self-weight rho g t, integrated on the
    /// model's quadrature points.
    void addAreaForce(const ShellModel& model, const Eigen::Vector3d& forcePerArea_N_per_m2);
    /// Removes all forces.
    void clear();
    /// Multiplies all forces by a factor.
    void scale(double factor);

    /// Control points with forces and their full-load forces (N).
    const std::vector<int>& getControlPoints() const { return m_points; }
    const std::vector<Eigen::Vector3d>& getForces() const { return m_forces; }
    /// Sum of all forces at full load (N).
    Eigen::Vector3d calcTotalForce() const;

    void addContribution(const ShellTermInput& in, ShellTermOutput& out) const override;
    std::string getName() const override { return "dead load"; }

private:
    std::vector<int> m_points;
    std::vector<Eigen::Vector3d> m_forces;
    std::vector<int> m_slot;  // control point -> index in m_points, -1 if none (grows on demand)
};

}  // namespace shellmuscle
