#pragma once
/// @file
/// Knot vectors of B-spline bases (Piegl & Tiller, The NURBS Book, 2nd ed., ch. 2).

#include <string>
#include <vector>

namespace shellmuscle {

/// A validated, non-decreasing knot vector of a degree-p B-spline basis with n = size - p - 1
/// basis functions. Open (clamped: first and last knots repeated p+1 times), uniform and
/// non-uniform vectors are all accepted; the parametric domain is [knot(p), knot(n)].
///
/// Invalid input (degree < 1, too few knots, decreasing or non-finite knots, interior
/// multiplicity above p, empty domain) throws shellmuscle::Error saying which knot is wrong.
class KnotVector {
public:
    /// @param degree  polynomial degree p >= 1 (dimensionless)
    /// @param knots   the knots, non-decreasing, at least 2(p+1) of them
    /// @throws shellmuscle::Error if the knot vector is invalid
    KnotVector(int degree, std::vector<double> knots);

    /// Open (clamped) knot vector with numElements equal spans on [start, end].
    static KnotVector openUniform(int degree, int numElements, double start = 0.0,
                                  double end = 1.0);
    /// Unclamped uniform knot vector for numBasis functions (knots 0, 1, 2, ... scaled so that the
    /// domain is [0, 1]).
    static KnotVector uniform(int degree, int numBasis);

    int getDegree() const { return m_degree; }
    int getNumBasis() const { return static_cast<int>(m_knots.size()) - m_degree - 1; }
    const std::vector<double>& getKnots() const { return m_knots; }
    double operator[](int i) const { return m_knots[i]; }
    int size() const { return static_cast<int>(m_knots.size()); }

    /// First and last parameter values of the domain, knot(p) and knot(n).
    double getDomainStart() const { return m_knots[m_degree]; }
    double getDomainEnd() const { return m_knots[getNumBasis()]; }
    /// True if the first and last knots are repeated p+1 times (the curve interpolates its end
    /// control points).
    bool isOpen() const;

    /// Index i of the knot span with knot(i) <= u < knot(i+1), p <= i < n; the domain end maps to
    /// the last non-empty span. Values outside the domain are clamped to it.
    int findSpan(double u) const;

    /// Distinct knot values inside the domain, in order: element boundaries.
    std::vector<double> getBreakpoints() const;
    /// Number of non-empty spans (elements) in the domain.
    int getNumElements() const { return static_cast<int>(getBreakpoints().size()) - 1; }
    /// Multiplicity of the knot value u (0 if u is not a knot).
    int getMultiplicity(double u) const;
    /// Greville abscissae (averages of p consecutive knots), one per basis function.
    std::vector<double> getGrevilleAbscissae() const;

    /// Human-readable form, e.g. "degree 2 [0 0 0 0.5 1 1 1]".
    std::string toString() const;

private:
    int m_degree;
    std::vector<double> m_knots;
};

}  // namespace shellmuscle
