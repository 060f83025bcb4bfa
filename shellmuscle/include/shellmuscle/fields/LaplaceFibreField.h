#pragma once
/// @file
/// Fibre directions from a Laplace problem on the surface between the origin and insertion edges,
/// as is done for volumetric muscle models (e.g. Choi & Blemker 2013, IEEE TNSRE 21:8), here on
/// the shell's own B-spline basis (isogeometric Laplace–Beltrami problem).

#include <shellmuscle/geometry/BSplineSurface.h>
#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Core>

namespace shellmuscle {

/// The harmonic potential phi on a B-spline surface with phi = -1 on the origin edge, +1 on the
/// insertion edge and no flux through the other edges: the weak Laplace–Beltrami problem
///   int_S A^ab phi_,a psi_,b dA = 0   for all psi vanishing on the two edges,
/// discretised with the surface's own (rational) basis, Gauss–Legendre quadrature (degree + 1
/// points per element and direction) and a sparse Cholesky solve. The fibre direction is the
/// normalised surface gradient grad phi = A^ab phi_,b A_a, which lies in the tangent plane by
/// construction and points from origin to insertion.
///
/// The Dirichlet values are imposed on the edge row of control points, which is exact for an open
/// knot vector across the edge. If the two edges are adjacent, their shared corner control point
/// takes the value 0.
class LaplaceFibreField {
public:
    /// Solves the Laplace problem on `surface` (reference configuration).
    /// @throws shellmuscle::Error if the edges coincide, the knot vector across an edge is not
    /// open, the surface is degenerate at a quadrature point, or the solve fails
    LaplaceFibreField(BSplineSurface surface, ShellEdge originEdge, ShellEdge insertionEdge);

    const BSplineSurface& getSurface() const { return m_surface; }
    ShellEdge getOriginEdge() const { return m_origin; }
    ShellEdge getInsertionEdge() const { return m_insertion; }
    /// Coefficient of phi at every control point (index as BSplineSurface::index).
    const Eigen::VectorXd& getCoefficients() const { return m_phi; }

    /// phi(u, v) (dimensionless, in [-1, 1]).
    double calcPotential(double u, double v) const;
    /// Parametric gradient [phi_,u, phi_,v].
    Eigen::Vector2d calcParametricGradient(double u, double v) const;
    /// Fibre direction as contravariant components (f^1, f^2) in the reference basis (A1, A2),
    /// unit length in the reference metric: f^a = A^ab phi_,b / |grad phi|.
    /// @throws shellmuscle::Error if the gradient vanishes or the surface is degenerate at (u, v)
    Eigen::Vector2d calcDirection(double u, double v) const;
    /// The same direction as a unit vector in the frame of the control points.
    Eigen::Vector3d calcDirection_G(double u, double v) const;

private:
    void solve();

    BSplineSurface m_surface;
    ShellEdge m_origin, m_insertion;
    Eigen::VectorXd m_phi;
};

}  // namespace shellmuscle
