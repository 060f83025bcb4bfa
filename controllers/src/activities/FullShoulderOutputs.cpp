#include <shellmuscle/controllers/activities/FullShoulderOutputs.h>
#include <shellmuscle/controllers/activities/IsbJointAngles.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <cmath>

namespace shellmuscle {

namespace {
constexpr double kDegPerRad = 180 / M_PI;
}  // namespace

std::vector<std::string> getShoulderJointColumnNames() {
    return {"gh_force_N",
            "gh_compression_N",
            "gh_shear_superior_N",
            "gh_shear_anterior_N",
            "gh_angle_deg",
            "gh_rim_ratio",
            "gh_outside_rim",
            "humerus_plane_of_elevation_deg",
            "humerus_elevation_deg",
            "humerus_axial_rotation_deg",
            "scapula_protraction_deg",
            "scapula_lateral_rotation_deg",
            "scapula_tilt_deg"};
}

void appendShoulderJointValues(const GlenohumeralForce& gh, const HumerothoracicAngles& humerus,
                               const ScapulothoracicAngles& scapula, std::vector<double>& values) {
    values.insert(values.end(),
                  {gh.getMagnitude_N(), gh.compression_N, gh.shearSuperior_N, gh.shearAnterior_N,
                   gh.deviation_rad * kDegPerRad, gh.rimRatio, gh.outsideRim ? 1.0 : 0.0,
                   humerus.planeOfElevation_rad * kDegPerRad, humerus.elevation_rad * kDegPerRad,
                   humerus.axialRotation_rad * kDegPerRad, scapula.protraction_rad * kDegPerRad,
                   scapula.lateralRotation_rad * kDegPerRad, scapula.tilt_rad * kDegPerRad});
}

FullShoulderOutputs::FullShoulderOutputs(const FullShoulderModel& model) : m_model(model) {
    m_names = getShoulderJointColumnNames();
    for (const char* name :
         {"clavicle_protraction_deg", "clavicle_elevation_deg", "clavicle_axial_rotation_deg"})
        m_names.push_back(name);
    const ShellMuscleSubsystem& muscles = model.getMuscles();
    for (int m = 0; m < muscles.getNumMuscles(); ++m)
        m_names.push_back("force_" + muscles.getMuscle(m).getName() + "_N");
    // the thorax frame's z points to the right: a shoulder on the -z side is a left one
    const ShoulderModelDescription& d = model.getDescription();
    m_left = (d.getBone("humerus").X_TB * d.humeralHead.p_HCentre_m).z() < 0;
}

Eigen::VectorXd FullShoulderOutputs::calc(const SimTK::State& state) const {
    const SimTK::SimbodyMatterSubsystem& matter = m_model.getMatterSubsystem();
    const GlenohumeralForce gh = m_model.calcGlenohumeralForce(state);
    auto rotation = [&](const char* bone) {
        Eigen::Matrix3d R =
            toEigen(matter.getMobilizedBody(m_model.getBodyIndex(bone)).getBodyRotation(state));
        return m_left ? mirrorToRightShoulder(R) : R;
    };
    const HumerothoracicAngles ht = calcHumerothoracicAngles(rotation("humerus"));
    const ScapulothoracicAngles st = calcScapulothoracicAngles(rotation("scapula"));
    // the clavicle's ISB sequence is Y-X-Z too; about x a positive rotation lowers the lateral
    // end (z), about z a positive one turns the front (x) upwards
    const ScapulothoracicAngles ct = calcScapulothoracicAngles(rotation("clavicle"));
    std::vector<double> v;
    v.reserve(m_names.size());
    appendShoulderJointValues(gh, ht, st, v);
    v.insert(v.end(), {ct.protraction_rad * kDegPerRad, -ct.lateralRotation_rad * kDegPerRad,
                       ct.tilt_rad * kDegPerRad});
    const ShellMuscleSubsystem& muscles = m_model.getMuscles();
    for (int m = 0; m < muscles.getNumMuscles(); ++m)
        v.push_back(muscles.getInsertionLoad(state, m).force_G_N.norm());
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace shellmuscle
