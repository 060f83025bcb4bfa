#pragma once
/// @file
/// An end moment on an edge of a rotation-free shell, exact for large rotations.

#include <shellmuscle/shell/ShellEnergyTerm.h>

#include <Eigen/Core>

#include <vector>

namespace shellmuscle {

/// Moment M (N m, about a fixed unit axis e) on an edge, as the conservative potential
///   E = -loadFactor M sum_j w_j theta_j,
/// where theta_j is the rotation about e of d_j = x(row 0, j) - x(row 1, j), the vector between
/// the edge control point j and its neighbour in the second row (parallel to the surface tangent
/// across the edge, since the basis is open), and w_j = int N_j ds / int ds are the edge basis
/// weights (sum 1). theta_j is unwrapped continuously from the reference configuration (each
/// accepted load step updates the reference direction through commit()), so rotations of several
/// turns are exact. d_j is projected on the plane normal to e.
class ShellEndMoment : public ShellEnergyTerm {
public:
    /// @param axis_G     rotation axis (normalised here); positive M turns d_j counter-clockwise
    ///                   about it (right-hand rule)
    /// @param moment_Nm  full-load moment (N m)
    /// @throws shellmuscle::Error for a zero axis or an edge vector parallel to the axis
    ShellEndMoment(const ShellModel& model, ShellEdge edge, const Eigen::Vector3d& axis_G,
                   double moment_Nm);

    double getMoment_Nm() const { return m_moment_Nm; }
    void setMoment_Nm(double moment_Nm) { m_moment_Nm = moment_Nm; }
    /// Rotation angle (rad) of pair j at x_G (continuous from the last committed state).
    double calcAngle(const Eigen::Matrix3Xd& x_G, int j) const;
    /// Weighted mean rotation sum_j w_j theta_j (rad).
    double calcMeanAngle(const Eigen::Matrix3Xd& x_G) const;

    void addContribution(const ShellTermInput& in, ShellTermOutput& out) const override;
    void appendCouplings(const ShellModel& model,
                         std::vector<std::pair<int, int>>& pairs) const override;
    void commit(const ShellTermInput& in) override;
    void checkpoint() override;
    void rollback() override;
    std::string getName() const override { return "end moment"; }

private:
    Eigen::Vector3d project(const Eigen::Vector3d& d) const { return d - m_axis * m_axis.dot(d); }

    Eigen::Vector3d m_axis;
    double m_moment_Nm;
    std::vector<int> m_outer, m_inner;
    std::vector<double> m_weights;
    // Committed reference: unit in-plane direction and its unwrapped angle, per pair.
    std::vector<Eigen::Vector3d> m_direction, m_savedDirection;
    std::vector<double> m_angle, m_savedAngle;
};

}  // namespace shellmuscle
