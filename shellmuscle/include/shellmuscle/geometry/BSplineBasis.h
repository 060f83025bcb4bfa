#pragma once
/// @file
/// Univariate B-spline basis functions and their derivatives (Cox–de Boor recursion; The NURBS
/// Book algorithms A2.2 and A2.3).

#include <shellmuscle/geometry/KnotVector.h>

#include <Eigen/Core>

#include <vector>

namespace shellmuscle {

/// Largest polynomial degree supported by the fixed-size evaluation buffers.
constexpr int kMaxBSplineDegree = 8;
/// Highest derivative order evaluated by the basis (what Kirchhoff–Love shells need).
constexpr int kMaxBasisDerivative = 2;

/// Values and derivatives of the p+1 basis functions that are non-zero on one knot span.
/// Row k holds the k-th derivative (k = 0..kMaxBasisDerivative), column j the function
/// N_{span-p+j}. Fixed maximum size: evaluating never allocates.
using BasisDerivatives = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                       kMaxBasisDerivative + 1, kMaxBSplineDegree + 1>;

/// The B-spline basis of a knot vector. Cheap to copy; evaluation is allocation-free.
class BSplineBasis {
public:
    explicit BSplineBasis(KnotVector knots);

    const KnotVector& getKnots() const { return m_knots; }
    int getDegree() const { return m_knots.getDegree(); }
    int getNumBasis() const { return m_knots.getNumBasis(); }

    /// Non-zero basis functions at u and their derivatives up to order numDerivatives
    /// (<= kMaxBasisDerivative, derivatives of order > p are zero).
    /// @param[out] span  knot span index; the functions are N_{span-p} .. N_{span}
    /// @param[out] ders  (numDerivatives+1) x (p+1)
    void calcNonZero(double u, int numDerivatives, int& span, BasisDerivatives& ders) const;

    /// All n basis functions (or their derivativeOrder-th derivative) at u, zeros included.
    /// Allocates: for tests and tools, not for inner loops.
    std::vector<double> calcAll(double u, int derivativeOrder) const;

private:
    KnotVector m_knots;
};

}  // namespace shellmuscle
