#include <shellmuscle/bodies/forces/GlenohumeralForce.h>

#include <cmath>

namespace shellmuscle {

double GlenohumeralForce::getShearMagnitude_N() const {
    return std::hypot(shearSuperior_N, shearAnterior_N);
}

double GlenohumeralForce::getMagnitude_N() const {
    return std::hypot(compression_N, getShearMagnitude_N());
}

const std::vector<std::string>& GlenohumeralForce::getCsvColumnNames() {
    static const std::vector<std::string> names = {"compression_N",
                                                   "shear_superior_N",
                                                   "shear_anterior_N",
                                                   "magnitude_N",
                                                   "deviation_deg",
                                                   "rim_ratio",
                                                   "outside_rim",
                                                   "displacement_normal_mm",
                                                   "displacement_superior_mm",
                                                   "displacement_anterior_mm"};
    return names;
}

std::vector<double> GlenohumeralForce::getCsvValues() const {
    constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
    return {compression_N,
            shearSuperior_N,
            shearAnterior_N,
            getMagnitude_N(),
            deviation_rad * kDegPerRad,
            rimRatio,
            outsideRim ? 1.0 : 0.0,
            1e3 * displacement_m.x(),
            1e3 * displacement_m.y(),
            1e3 * displacement_m.z()};
}

}  // namespace shellmuscle
