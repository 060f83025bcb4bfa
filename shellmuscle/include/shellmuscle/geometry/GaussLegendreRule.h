#pragma once
/// @file
/// Gauss–Legendre quadrature rules on an interval.

#include <vector>

namespace shellmuscle {

/// An n-point Gauss–Legendre rule: exact for polynomials of degree 2n - 1. Nodes are computed by
/// Newton iteration on the Legendre polynomial (accurate to about 1e-15).
class GaussLegendreRule {
public:
    /// @param numPoints  1 <= numPoints <= 64
    /// @throws shellmuscle::Error if numPoints is out of range
    explicit GaussLegendreRule(int numPoints);

    int getNumPoints() const { return static_cast<int>(m_nodes.size()); }
    /// Nodes on [-1, 1], increasing.
    const std::vector<double>& getNodes() const { return m_nodes; }
    /// Weights on [-1, 1] (they sum to 2).
    const std::vector<double>& getWeights() const { return m_weights; }
    /// Node i mapped to [a, b].
    double getNode(int i, double a, double b) const {
        return 0.5 * (a + b) + 0.5 * (b - a) * m_nodes[i];
    }
    /// Weight i for the interval [a, b].
    double getWeight(int i, double a, double b) const { return 0.5 * (b - a) * m_weights[i]; }

private:
    std::vector<double> m_nodes, m_weights;
};

}  // namespace shellmuscle
