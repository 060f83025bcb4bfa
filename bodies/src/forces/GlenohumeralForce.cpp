#include <shellmuscle/bodies/forces/GlenohumeralForce.h>

#include <cmath>
#include <limits>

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

GlenohumeralForce resolveGlenohumeralForce(const Eigen::Vector3d& f_Sc_N,
                                           const Eigen::Vector3d& p_ScHead_m,
                                           const GlenoidDescription& glenoid) {
    const Eigen::Vector3d n = glenoid.n_ScNormal.normalized();
    const Eigen::Vector3d s = glenoid.e_ScSuperior.normalized();
    const Eigen::Vector3d a = s.cross(n);
    GlenohumeralForce out;
    out.compression_N = f_Sc_N.dot(n);
    out.shearSuperior_N = f_Sc_N.dot(s);
    out.shearAnterior_N = f_Sc_N.dot(a);
    out.deviation_rad = std::atan2(out.getShearMagnitude_N(), std::abs(out.compression_N));
    if (out.compression_N <= 0) {
        out.rimRatio = std::numeric_limits<double>::infinity();
    } else {
        // the humerus pushes on the glenoid with -F through the head centre: where that line
        // meets the glenoid plane
        const Eigen::Vector3d h = p_ScHead_m - glenoid.p_ScCentre_m;
        const Eigen::Vector3d hit = h - (h.dot(n) / out.compression_N) * f_Sc_N;
        out.rimRatio = std::hypot(hit.dot(s) / glenoid.rimRadiusSuperiorInferior_m,
                                  hit.dot(a) / glenoid.rimRadiusAnteriorPosterior_m);
    }
    out.outsideRim = out.rimRatio > 1;
    return out;
}

}  // namespace shellmuscle
