#pragma once
/// @file
/// Follower pressure on a shell: a load per current area along the current normal.

#include <shellmuscle/shell/ShellEnergyTerm.h>
#include <shellmuscle/shell/ShellKinematics.h>

namespace shellmuscle {

/// Pressure p (Pa) acting along the current unit normal a3 = a1 x a2 / |a1 x a2| on the current
/// area: f_k = loadFactor p int R_k (a1 x a2) du dv. Its tangent d f_k / d x_l is not symmetric
/// in general, so the solver switches to LU. The reported energy is -loadFactor p V with
/// V = 1/3 int x . (a1 x a2) du dv, the enclosed volume for closed surfaces (or surfaces closed by
/// symmetry planes through the origin); the term is marked non-conservative because that holds
/// only for such surfaces.
class ShellPressureLoad : public ShellEnergyTerm {
public:
    /// @param pressure_Pa  full-load pressure (Pa); positive pushes along +a3
    explicit ShellPressureLoad(double pressure_Pa) : m_pressure_Pa(pressure_Pa) {}

    double getPressure_Pa() const { return m_pressure_Pa; }
    void setPressure_Pa(double pressure_Pa) { m_pressure_Pa = pressure_Pa; }

    /// The consistent control-point forces of the full pressure on the configuration x_G
    /// (3 x N, N): f_k = p int R_k (a1 x a2) du dv, what addContribution() applies at load factor
    /// 1. Frozen into a ShellDeadLoad they give a conservative load (symmetric tangent) equal to
    /// the follower pressure at x_G.
    Eigen::Matrix3Xd calcControlPointForces(const ShellModel& model,
                                            const Eigen::Matrix3Xd& x_G) const;

    void addContribution(const ShellTermInput& in, ShellTermOutput& out) const override;
    bool isSymmetric() const override { return false; }
    bool isConservative() const override { return false; }
    std::string getName() const override { return "follower pressure"; }

private:
    /// Calls visit(e, cps, basis, w, g, t) at every quadrature point of the configuration x_G:
    /// element e, its control points cps, the basis values and derivatives there, the weight w,
    /// the point geometry g and t = a1 x a2. The one element/quadrature loop of both methods.
    template <class Visit>
    void forEachQuadraturePoint(const ShellModel& model, const Eigen::Matrix3Xd& x_G,
                                Visit&& visit) const;

    double m_pressure_Pa;
    mutable ShellKinematics m_kinematics;
    mutable Eigen::Matrix3Xd m_elementX;
};

}  // namespace shellmuscle
