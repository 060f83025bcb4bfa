#include <shellmuscle/Error.h>
#include <shellmuscle/shell/ShellPressureLoad.h>

#include <Eigen/Geometry>

namespace shellmuscle {

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
    return S;
}
}  // namespace

template <class Visit>
void ShellPressureLoad::forEachQuadraturePoint(const ShellModel& model, const Eigen::Matrix3Xd& x_G,
                                               Visit&& visit) const {
    const int nE = model.getNumElementControlPoints();
    if (m_kinematics.getNumControlPoints() != nE) {
        m_kinematics.resize(nE);
        m_elementX.resize(3, nE);
    }
    for (int e = 0; e < model.getNumElements(); ++e) {
        const int* cps = model.getElementControlPoints(e);
        for (int i = 0; i < nE; ++i)
            m_elementX.col(i) = x_G.col(cps[i]);
        const int first = model.getElementFirstQuadraturePoint(e);
        for (int q = first; q < first + model.getNumQuadraturePointsPerElement(); ++q) {
            const auto basis = model.getBasis(q);
            const double w = model.getQuadraturePoint(q).weight;
            m_kinematics.calc(basis, m_elementX, false);
            const ShellPointGeometry& g = m_kinematics.getGeometry();
            const Eigen::Vector3d t = g.a1.cross(g.a2);
            visit(e, cps, basis, w, g, t);
        }
    }
}

Eigen::Matrix3Xd ShellPressureLoad::calcControlPointForces(const ShellModel& model,
                                                           const Eigen::Matrix3Xd& x_G) const {
    if (x_G.cols() != model.getNumControlPoints() || !x_G.allFinite())
        throw Error("ShellPressureLoad::calcControlPointForces: expected " +
                    std::to_string(model.getNumControlPoints()) + " finite control points, got " +
                    std::to_string(x_G.cols()));
    const int nE = model.getNumElementControlPoints();
    Eigen::Matrix3Xd forces = Eigen::Matrix3Xd::Zero(3, x_G.cols());
    forEachQuadraturePoint(model, x_G,
                           [&](int, const int* cps, const auto& basis, double w,
                               const ShellPointGeometry&, const Eigen::Vector3d& t) {
                               for (int k = 0; k < nE; ++k)
                                   forces.col(cps[k]) += (m_pressure_Pa * w * basis(0, k)) * t;
                           });
    return forces;
}

void ShellPressureLoad::addContribution(const ShellTermInput& in, ShellTermOutput& out) const {
    const ShellModel& model = in.model;
    const int nE = model.getNumElementControlPoints();
    const double p = in.loadFactor * m_pressure_Pa;
    double volume = 0;
    forEachQuadraturePoint(model, in.x_G,
                           [&](int e, const int* cps, const auto& basis, double w,
                               const ShellPointGeometry& g, const Eigen::Vector3d& t) {
                               volume += w * g.x.dot(t) / 3.0;
                               for (int k = 0; k < nE; ++k)
                                   out.addGradient(cps[k], (-p * w * basis(0, k)) * t);
                               if (!in.wantTangent)
                                   return;
                               // d t / d x_l = R_l,v [a1]x - R_l,u [a2]x.
                               const Eigen::Matrix3d S1 = skew(g.a1), S2 = skew(g.a2);
                               for (int l = 0; l < nE; ++l) {
                                   const Eigen::Matrix3d T = basis(2, l) * S1 - basis(1, l) * S2;
                                   for (int k = 0; k < nE; ++k)
                                       out.addElementTangent(e, k, l, (-p * w * basis(0, k)) * T,
                                                             nE);
                               }
                           });
    out.addEnergy(-p * volume);
}

}  // namespace shellmuscle
