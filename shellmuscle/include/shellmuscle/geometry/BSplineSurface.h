#pragma once
/// @file
/// Tensor-product B-spline and NURBS surfaces x(u, v) = sum_k R_k(u, v) P_k (The NURBS Book,
/// ch. 3–5), the geometry of every shell and muscle in shellmuscle.

#include <shellmuscle/geometry/BSplineBasis.h>
#include <shellmuscle/geometry/KnotVector.h>

#include <Eigen/Core>

#include <array>
#include <utility>
#include <vector>

namespace shellmuscle {

/// Maximum number of control points that influence one point of a surface.
constexpr int kMaxSurfaceSupport = (kMaxBSplineDegree + 1) * (kMaxBSplineDegree + 1);

/// Rational basis functions that are non-zero at one parametric point (u, v), with first and
/// second parametric derivatives. Fixed maximum size: filling it never allocates.
struct SurfaceBasisValues {
    int spanU = 0;  ///< knot span in u
    int spanV = 0;  ///< knot span in v
    int count = 0;  ///< number of non-zero functions, (p+1)(q+1)
    /// Control point index k = i + numU * j of each non-zero function, first `count` used.
    std::array<int, kMaxSurfaceSupport> controlPoint{};
    /// Row 0: R, 1: dR/du, 2: dR/dv, 3: d2R/du2, 4: d2R/dudv, 5: d2R/dv2; one column per function.
    Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxSurfaceSupport> values;
};

/// Position and parametric derivatives of a surface at (u, v) (units of the control points, m).
struct SurfaceDerivatives {
    Eigen::Vector3d x, xu, xv, xuu, xuv, xvv;
};

/// A tensor-product B-spline surface with optional rational weights.
/// Control point (i, j), i < numU along u, j < numV along v, has flat index k = i + numU * j and is
/// column k of getControlPoints(). Surfaces are values: refinement returns a new surface.
class BSplineSurface {
public:
    /// Non-rational surface. controlPoints is 3 x (numBasisU * numBasisV).
    /// @throws shellmuscle::Error if the number of control points does not match the knots
    BSplineSurface(KnotVector knotsU, KnotVector knotsV, Eigen::Matrix3Xd controlPoints);
    /// Rational (NURBS) surface; weights must be positive, one per control point. Weights that are
    /// all equal describe a polynomial surface: they are replaced by ones and isRational() is
    /// false.
    /// @throws shellmuscle::Error on size mismatch or non-positive weights
    BSplineSurface(KnotVector knotsU, KnotVector knotsV, Eigen::Matrix3Xd controlPoints,
                   Eigen::VectorXd weights);

    const BSplineBasis& getBasisU() const { return m_basisU; }
    const BSplineBasis& getBasisV() const { return m_basisV; }
    const KnotVector& getKnotsU() const { return m_basisU.getKnots(); }
    const KnotVector& getKnotsV() const { return m_basisV.getKnots(); }
    int getDegreeU() const { return m_basisU.getDegree(); }
    int getDegreeV() const { return m_basisV.getDegree(); }
    int getNumU() const { return m_basisU.getNumBasis(); }
    int getNumV() const { return m_basisV.getNumBasis(); }
    int getNumControlPoints() const { return getNumU() * getNumV(); }
    int index(int i, int j) const { return i + getNumU() * j; }

    const Eigen::Matrix3Xd& getControlPoints() const { return m_controlPoints; }
    Eigen::Matrix3Xd& updControlPoints() { return m_controlPoints; }
    void setControlPoints(const Eigen::Matrix3Xd& controlPoints);
    Eigen::Vector3d getControlPoint(int i, int j) const { return m_controlPoints.col(index(i, j)); }

    bool isRational() const { return m_rational; }
    /// Weights, all 1 for a non-rational surface.
    const Eigen::VectorXd& getWeights() const { return m_weights; }

    /// Rational basis functions and derivatives at (u, v); allocation-free. Column c = a + (p+1) b
    /// belongs to control point (spanU - p + a, spanV - q + b). Parameters outside the domain are
    /// clamped to it.
    /// @throws shellmuscle::Error if u or v is not finite
    void calcBasis(double u, double v, SurfaceBasisValues& out) const;
    /// Point on the surface.
    Eigen::Vector3d calcPoint(double u, double v) const;
    /// Point and first and second parametric derivatives, with the given control points (same
    /// layout as getControlPoints(); lets a deformed configuration reuse this basis).
    SurfaceDerivatives calcDerivatives(double u, double v) const;
    SurfaceDerivatives calcDerivatives(double u, double v,
                                       const Eigen::Matrix3Xd& controlPoints) const;

    /// Knot insertion (Boehm, in homogeneous coordinates w P, w): inserts u `times` times into
    /// the u (or v) knot vector. The surface is geometrically unchanged.
    /// @throws shellmuscle::Error if u is not strictly inside the domain, times < 0, or the knot
    /// would be repeated more than the degree
    BSplineSurface insertKnotU(double u, int times = 1) const;
    BSplineSurface insertKnotV(double u, int times = 1) const;
    /// h-refinement: splits every element into `divisionsU` x `divisionsV` equal parts (knot
    /// insertion of the interior points).
    /// @throws shellmuscle::Error if a division count is below 1
    BSplineSurface refine(int divisionsU, int divisionsV) const;
    /// Degree elevation by `times` in u (or v); geometry unchanged, continuity kept: every
    /// distinct knot value of the domain gets `times` more copies (knots outside the domain of an
    /// unclamped vector are kept). The new homogeneous control points are the exact solution of
    /// a collocation problem in the elevated space, which contains the original surface.
    /// @throws shellmuscle::Error if times < 0 or the degree would exceed kMaxBSplineDegree
    BSplineSurface elevateDegreeU(int times = 1) const;
    BSplineSurface elevateDegreeV(int times = 1) const;

    /// Least-squares fit of a non-rational surface with the given knots to a grid of points. The
    /// tensor-product problem separates into a u and a v least-squares problem (solved by
    /// pivoted QR, which is the normal-equation solution without squaring the condition number).
    /// @param points   3 x (numPointsU * numPointsV), point (a, b) in column a + numPointsU * b
    /// @param paramsU  parameter of each grid column a (within the u domain), likewise paramsV
    /// @throws shellmuscle::Error if the grid is too small for the basis or the fit is singular
    static BSplineSurface fitLeastSquares(const Eigen::Matrix3Xd& points,
                                          const std::vector<double>& paramsU,
                                          const std::vector<double>& paramsV, KnotVector knotsU,
                                          KnotVector knotsV);
    /// Averaged chord-length parameters of a point grid on [0, 1] (The NURBS Book eq. 9.5), for
    /// fitting: first the u parameters (along a), then the v parameters (along b).
    static std::pair<std::vector<double>, std::vector<double>> chordLengthParameters(
        const Eigen::Matrix3Xd& points, int numPointsU, int numPointsV);

private:
    BSplineBasis m_basisU, m_basisV;
    Eigen::Matrix3Xd m_controlPoints;
    Eigen::VectorXd m_weights;
    bool m_rational = false;
};

}  // namespace shellmuscle
