#include <shellmuscle/Error.h>
#include <shellmuscle/fields/FibreStretchTracker.h>
#include <shellmuscle/material/MuscleShellMaterial.h>

#include <cmath>
#include <string>

namespace shellmuscle {

void FibreStretchTracker::calcFibreStretches(const ShellModel& model, const Eigen::Matrix3Xd& x_G,
                                             std::vector<double>& stretches) {
    if (x_G.cols() != model.getNumControlPoints())
        throw Error("FibreStretchTracker: " + std::to_string(x_G.cols()) +
                    " control points given for a shell with " +
                    std::to_string(model.getNumControlPoints()));
    stretches.resize(model.getNumQuadraturePoints());
    const int n = model.getNumElementControlPoints();
    ShellSectionState state;
    state.hasBending = false;
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q) {
        const ShellQuadraturePoint& point = model.getQuadraturePoint(q);
        const auto basis = model.getBasis(q);
        const int* cps = model.getElementControlPoints(point.element);
        Eigen::Vector3d a1 = Eigen::Vector3d::Zero(), a2 = Eigen::Vector3d::Zero();
        for (int c = 0; c < n; ++c) {
            a1 += basis(1, c) * x_G.col(cps[c]);
            a2 += basis(2, c) * x_G.col(cps[c]);
        }
        state.A = point.A;
        state.a = Eigen::Vector3d(a1.dot(a1), a2.dot(a2), a1.dot(a2));
        stretches[q] = MuscleShellMaterial::calcFibreStretch(state, model.getParameters(q));
    }
}

void FibreStretchTracker::record(const ShellModel& model, const Eigen::Matrix3Xd& x_G) {
    calcFibreStretches(model, x_G, m_previous);
}

void FibreStretchTracker::updateRates(ShellModel& model, const Eigen::Matrix3Xd& x_G, double dt_s) {
    if (!(dt_s > 0) || !std::isfinite(dt_s))
        throw Error("FibreStretchTracker: the time step must be positive, got " +
                    std::to_string(dt_s) + " s");
    calcFibreStretches(model, x_G, m_current);
    const bool havePrevious = m_previous.size() == m_current.size();
    if (!m_previous.empty() && !havePrevious)
        throw Error("FibreStretchTracker: the model has " + std::to_string(m_current.size()) +
                    " quadrature points but " + std::to_string(m_previous.size()) +
                    " were recorded");
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q)
        model.updParameters(q).fibreStretchRate_per_s =
            havePrevious ? (m_current[q] - m_previous[q]) / dt_s : 0.0;
    m_previous.swap(m_current);
}

}  // namespace shellmuscle
