#include "GenerationContactPenalty.h"

#include <shellmuscle/Error.h>

#include <cmath>

namespace shellmuscle {

GenerationContactPenalty::GenerationContactPenalty(std::vector<Obstacle> obstacles,
                                                   double stiffness_Pa_per_m, double gap_m)
    : m_obstacles(std::move(obstacles)), m_stiffness(stiffness_Pa_per_m), m_gap(gap_m) {
    for (const auto& o : m_obstacles) {
        if (!o.surface)
            throw Error("GenerationContactPenalty: null contact surface");
        m_X_BG.push_back(o.X_GB.inverse());
    }
}

void GenerationContactPenalty::addContribution(const ShellTermInput& in,
                                               ShellTermOutput& out) const {
    const ShellModel& model = in.model;
    const int nen = model.getNumElementControlPoints();
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q) {
        const ShellQuadraturePoint& qp = model.getQuadraturePoint(q);
        const int* ctrl = model.getElementControlPoints(qp.element);
        const auto basis = model.getBasis(q);
        Eigen::Vector3d x = Eigen::Vector3d::Zero();
        for (int i = 0; i < nen; ++i)
            x += basis(0, i) * in.x_G.col(ctrl[i]);
        for (size_t o = 0; o < m_obstacles.size(); ++o) {
            const ContactQuery c = m_obstacles[o].surface->findSignedDistance(m_X_BG[o] * x);
            const double pen = m_gap - c.distance_m;
            if (pen <= 0)
                continue;
            if (!std::isfinite(pen)) {
                out.markInvalid();
                return;
            }
            const Eigen::Vector3d n = m_obstacles[o].X_GB.linear() * c.n_B;
            const double kA = m_stiffness * qp.area_m2;
            out.addEnergy(0.5 * kA * pen * pen);
            for (int i = 0; i < nen; ++i)
                out.addGradient(ctrl[i], (-kA * pen * basis(0, i)) * n);
            if (!in.wantTangent)
                continue;
            const Eigen::Matrix3d nn = kA * n * n.transpose();
            for (int j = 0; j < nen; ++j)
                for (int i = 0; i < nen; ++i)
                    out.addElementTangent(qp.element, i, j, (basis(0, i) * basis(0, j)) * nn, nen);
        }
    }
}

}  // namespace shellmuscle
