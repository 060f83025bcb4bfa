#include <shellmuscle/Error.h>
#include <shellmuscle/shell/ShellMass.h>

#include <cmath>
#include <string>

namespace shellmuscle {

Eigen::VectorXd calcLumpedMasses(const ShellModel& model, double density_kg_per_m3) {
    if (!(density_kg_per_m3 > 0) || !std::isfinite(density_kg_per_m3))
        throw Error("calcLumpedMasses: the density must be positive and finite, got " +
                    std::to_string(density_kg_per_m3) + " kg/m^3");
    Eigen::VectorXd masses = Eigen::VectorXd::Zero(model.getNumControlPoints());
    const int nE = model.getNumElementControlPoints();
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q) {
        const ShellQuadraturePoint& point = model.getQuadraturePoint(q);
        const double mass = density_kg_per_m3 * model.getParameters(q).thickness_m * point.area_m2;
        const int* cps = model.getElementControlPoints(point.element);
        const auto basis = model.getBasis(q);
        for (int i = 0; i < nE; ++i)
            masses[cps[i]] += mass * basis(0, i);
    }
    return masses;
}

}  // namespace shellmuscle
