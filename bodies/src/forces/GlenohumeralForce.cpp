#include <shellmuscle/bodies/forces/GlenohumeralForce.h>

#include <shellmuscle/simbody/SimbodyEigen.h>

#include <Simbody.h>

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

GlenohumeralForce calcGlenohumeralForceInGlenoid(const Eigen::Vector3d& f_Sc_N,
                                                 const Eigen::Vector3d& p_ScHead_m,
                                                 const Eigen::Vector3d& p_ScSocket_m,
                                                 const GlenoidDescription& glenoid) {
    const SimTK::UnitVec3 n(toVec3(glenoid.n_ScNormal));
    const SimTK::UnitVec3 sup(toVec3(glenoid.e_ScSuperior));
    const SimTK::UnitVec3 ant(SimTK::cross(sup, n));
    const SimTK::Vec3 f_Sc = toVec3(f_Sc_N);
    const SimTK::Vec3 p_ScHead = toVec3(p_ScHead_m);
    GlenohumeralForce out;
    out.compression_N = ~f_Sc * n;
    out.shearSuperior_N = ~f_Sc * sup;
    out.shearAnterior_N = ~f_Sc * ant;
    out.deviation_rad = std::atan2(out.getShearMagnitude_N(), std::abs(out.compression_N));
    const SimTK::Vec3 r_Sc = p_ScHead - toVec3(p_ScSocket_m);
    out.displacement_m = Eigen::Vector3d(~r_Sc * n, ~r_Sc * sup, ~r_Sc * ant);
    if (out.compression_N <= 0) {
        out.rimRatio = std::numeric_limits<double>::infinity();
    } else {
        // The humerus pushes on the glenoid with -F through the head centre; follow that line to
        // the glenoid plane n . (p - centre) = 0.
        const SimTK::Vec3 h_Sc = p_ScHead - toVec3(glenoid.p_ScCentre_m);
        const double t = (~h_Sc * n) / out.compression_N;
        const SimTK::Vec3 hit_Sc = h_Sc - t * f_Sc;
        const double s = (~hit_Sc * sup) / glenoid.rimRadiusSuperiorInferior_m;
        const double a = (~hit_Sc * ant) / glenoid.rimRadiusAnteriorPosterior_m;
        out.rimRatio = std::hypot(s, a);
    }
    out.outsideRim = out.rimRatio > 1;
    return out;
}

}  // namespace shellmuscle
