#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/GaussLegendreRule.h>
#include <shellmuscle/shell/ShellDeadLoad.h>

#include <Eigen/Geometry>

#include <cmath>

namespace shellmuscle {

void ShellDeadLoad::addControlPointForce(int k, const Eigen::Vector3d& force_N) {
    if (k < 0)
        throw Error("ShellDeadLoad: control point " + std::to_string(k) + " does not exist");
    if (!force_N.allFinite())
        throw Error("ShellDeadLoad: the force on control point " + std::to_string(k) +
                    " is not finite");
    if (k >= static_cast<int>(m_slot.size()))
        m_slot.resize(k + 1, -1);
    if (m_slot[k] < 0) {
        m_slot[k] = static_cast<int>(m_points.size());
        m_points.push_back(k);
        m_forces.push_back(Eigen::Vector3d::Zero());
    }
    m_forces[m_slot[k]] += force_N;
}

void ShellDeadLoad::addPointForce(const ShellModel& model, double u, double v,
                                  const Eigen::Vector3d& force_N) {
    SurfaceBasisValues basis;
    model.getReferenceSurface().calcBasis(u, v, basis);
    for (int c = 0; c < basis.count; ++c)
        if (basis.values(0, c) != 0.0)
            addControlPointForce(basis.controlPoint[c], basis.values(0, c) * force_N);
}

void ShellDeadLoad::addEdgeForce(const ShellModel& model, ShellEdge edge,
                                 const Eigen::Vector3d& forcePerLength_N_per_m) {
    const BSplineSurface& surface = model.getReferenceSurface();
    const bool alongV = (edge == ShellEdge::UMin || edge == ShellEdge::UMax);
    const KnotVector& knots = alongV ? surface.getKnotsV() : surface.getKnotsU();
    const double fixedParameter = edge == ShellEdge::UMin   ? surface.getKnotsU().getDomainStart()
                                  : edge == ShellEdge::UMax ? surface.getKnotsU().getDomainEnd()
                                  : edge == ShellEdge::VMin ? surface.getKnotsV().getDomainStart()
                                                            : surface.getKnotsV().getDomainEnd();
    const GaussLegendreRule rule(knots.getDegree() + 1);
    const std::vector<double> breaks = knots.getBreakpoints();
    SurfaceBasisValues basis;
    for (size_t e = 0; e + 1 < breaks.size(); ++e)
        for (int g = 0; g < rule.getNumPoints(); ++g) {
            const double s = rule.getNode(g, breaks[e], breaks[e + 1]);
            const double w = rule.getWeight(g, breaks[e], breaks[e + 1]);
            const double u = alongV ? fixedParameter : s;
            const double v = alongV ? s : fixedParameter;
            surface.calcBasis(u, v, basis);
            Eigen::Vector3d tangent = Eigen::Vector3d::Zero();
            const int row = alongV ? 2 : 1;
            for (int c = 0; c < basis.count; ++c)
                tangent +=
                    basis.values(row, c) * surface.getControlPoints().col(basis.controlPoint[c]);
            const double ds = w * tangent.norm();
            for (int c = 0; c < basis.count; ++c)
                if (basis.values(0, c) != 0.0)
                    addControlPointForce(basis.controlPoint[c],
                                         (ds * basis.values(0, c)) * forcePerLength_N_per_m);
        }
}

void ShellDeadLoad::addAreaForce(const ShellModel& model,
                                 const Eigen::Vector3d& forcePerArea_N_per_m2) {
    const int nE = model.getNumElementControlPoints();
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q) {
        const ShellQuadraturePoint& point = model.getQuadraturePoint(q);
        const int* cps = model.getElementControlPoints(point.element);
        const auto basis = model.getBasis(q);
        for (int c = 0; c < nE; ++c)
            addControlPointForce(cps[c], (point.area_m2 * basis(0, c)) * forcePerArea_N_per_m2);
    }
}

void ShellDeadLoad::clear() {
    m_points.clear();
    m_forces.clear();
    m_slot.clear();
}

void ShellDeadLoad::scale(double factor) {
    for (auto& f : m_forces)
        f *= factor;
}

Eigen::Vector3d ShellDeadLoad::calcTotalForce() const {
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (const auto& f : m_forces)
        total += f;
    return total;
}

void ShellDeadLoad::addContribution(const ShellTermInput& in, ShellTermOutput& out) const {
    const int numPoints = static_cast<int>(in.x_G.cols());
    double energy = 0;
    for (size_t i = 0; i < m_points.size(); ++i) {
        const int k = m_points[i];
        if (k >= numPoints)
            throw Error("ShellDeadLoad: control point " + std::to_string(k) +
                        " does not exist in a shell of " + std::to_string(numPoints));
        const Eigen::Vector3d f = in.loadFactor * m_forces[i];
        energy -= f.dot(in.x_G.col(k));
        out.addGradient(k, -f);
    }
    out.addEnergy(energy);
}

}  // namespace shellmuscle
