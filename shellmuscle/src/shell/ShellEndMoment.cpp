#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/GaussLegendreRule.h>
#include <shellmuscle/shell/ShellEndMoment.h>

#include <Eigen/Geometry>

#include <cmath>

namespace shellmuscle {

ShellEndMoment::ShellEndMoment(const ShellModel& model, ShellEdge edge,
                               const Eigen::Vector3d& axis_G, double moment_Nm)
    : m_moment_Nm(moment_Nm) {
    const double length = axis_G.norm();
    if (!(length > 0) || !std::isfinite(length))
        throw Error("ShellEndMoment: the rotation axis must be a non-zero vector");
    m_axis = axis_G / length;
    m_outer = model.getEdgeControlPoints(edge, 0);
    m_inner = model.getEdgeControlPoints(edge, 1);

    // Edge weights w_j = int R_j ds / int ds along the edge (parametric measure).
    const BSplineSurface& surface = model.getReferenceSurface();
    const bool alongV = (edge == ShellEdge::UMin || edge == ShellEdge::UMax);
    const KnotVector& knots = alongV ? surface.getKnotsV() : surface.getKnotsU();
    const double fixedParameter = edge == ShellEdge::UMin   ? surface.getKnotsU().getDomainStart()
                                  : edge == ShellEdge::UMax ? surface.getKnotsU().getDomainEnd()
                                  : edge == ShellEdge::VMin ? surface.getKnotsV().getDomainStart()
                                                            : surface.getKnotsV().getDomainEnd();
    m_weights.assign(m_outer.size(), 0.0);
    const GaussLegendreRule rule(knots.getDegree() + 1);
    const std::vector<double> breaks = knots.getBreakpoints();
    SurfaceBasisValues basis;
    double total = 0;
    for (size_t e = 0; e + 1 < breaks.size(); ++e)
        for (int g = 0; g < rule.getNumPoints(); ++g) {
            const double s = rule.getNode(g, breaks[e], breaks[e + 1]);
            const double w = rule.getWeight(g, breaks[e], breaks[e + 1]);
            surface.calcBasis(alongV ? fixedParameter : s, alongV ? s : fixedParameter, basis);
            for (int c = 0; c < basis.count; ++c)
                for (size_t j = 0; j < m_outer.size(); ++j)
                    if (basis.controlPoint[c] == m_outer[j])
                        m_weights[j] += w * basis.values(0, c);
            total += w;
        }
    for (double& w : m_weights)
        w /= total;

    const Eigen::Matrix3Xd& X = model.getReferenceControlPoints();
    m_direction.resize(m_outer.size());
    m_angle.assign(m_outer.size(), 0.0);
    for (size_t j = 0; j < m_outer.size(); ++j) {
        const Eigen::Vector3d full = X.col(m_outer[j]) - X.col(m_inner[j]);
        const Eigen::Vector3d d = project(full);
        if (!(d.norm() > 1e-9 * full.norm()))
            throw Error("ShellEndMoment: the edge tangent at control point " +
                        std::to_string(m_outer[j]) + " is parallel to the moment axis");
        m_direction[j] = d.normalized();
    }
    checkpoint();
}

double ShellEndMoment::calcAngle(const Eigen::Matrix3Xd& x_G, int j) const {
    const Eigen::Vector3d d = x_G.col(m_outer[j]) - x_G.col(m_inner[j]);
    const Eigen::Vector3d& r = m_direction[j];
    const double s = m_axis.cross(r).dot(d);
    const double c = r.dot(d);
    return m_angle[j] + std::atan2(s, c);
}

double ShellEndMoment::calcMeanAngle(const Eigen::Matrix3Xd& x_G) const {
    double angle = 0;
    for (size_t j = 0; j < m_outer.size(); ++j)
        angle += m_weights[j] * calcAngle(x_G, static_cast<int>(j));
    return angle;
}

void ShellEndMoment::addContribution(const ShellTermInput& in, ShellTermOutput& out) const {
    double energy = 0;
    for (size_t j = 0; j < m_outer.size(); ++j) {
        const double factor = -in.loadFactor * m_moment_Nm * m_weights[j];
        if (factor == 0.0)
            continue;
        const Eigen::Vector3d d = in.x_G.col(m_outer[j]) - in.x_G.col(m_inner[j]);
        const Eigen::Vector3d& gc = m_direction[j];
        const Eigen::Vector3d gs = m_axis.cross(gc);
        const double s = gs.dot(d), c = gc.dot(d);
        const double rho = s * s + c * c;
        if (!(rho > 0)) {
            out.markInvalid();
            continue;
        }
        energy += factor * (m_angle[j] + std::atan2(s, c));
        // theta = atan2(s, c): grad = (c gs - s gc) / rho.
        const Eigen::Vector3d grad = (c * gs - s * gc) / rho;
        out.addGradient(m_outer[j], factor * grad);
        out.addGradient(m_inner[j], -factor * grad);
        if (!in.wantTangent)
            continue;
        const Eigen::Matrix3d H = (gs * gc.transpose() - gc * gs.transpose()) / rho -
                                  grad * (2.0 * (s * gs + c * gc)).transpose() / rho;
        const Eigen::Matrix3d K = factor * H;
        out.addTangent(m_outer[j], m_outer[j], K);
        out.addTangent(m_inner[j], m_inner[j], K);
        out.addTangent(m_outer[j], m_inner[j], -K);
        out.addTangent(m_inner[j], m_outer[j], -K);
    }
    out.addEnergy(energy);
}

void ShellEndMoment::appendCouplings(const ShellModel& model,
                                     std::vector<std::pair<int, int>>& pairs) const {
    for (size_t j = 0; j < m_outer.size(); ++j)
        pairs.emplace_back(m_outer[j], m_inner[j]);
}

void ShellEndMoment::commit(const ShellTermInput& in) {
    for (size_t j = 0; j < m_outer.size(); ++j) {
        const double angle = calcAngle(in.x_G, static_cast<int>(j));
        const Eigen::Vector3d d = project(in.x_G.col(m_outer[j]) - in.x_G.col(m_inner[j]));
        if (d.norm() > 0) {
            m_direction[j] = d.normalized();
            m_angle[j] = angle;
        }
    }
}

void ShellEndMoment::checkpoint() {
    m_savedDirection = m_direction;
    m_savedAngle = m_angle;
}

void ShellEndMoment::rollback() {
    m_direction = m_savedDirection;
    m_angle = m_savedAngle;
}

}  // namespace shellmuscle
