#include <shellmuscle/controllers/activities/ActivityTargets.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>

#include <Eigen/Geometry>

#include <cmath>
#include <memory>

namespace shellmuscle {

namespace {

// an elementary rotation about a unit axis by theta(t) and its first two time derivatives:
// d/dt R = theta' R K, d2/dt2 R = theta'' R K + theta'^2 R K^2 (K the axis' cross matrix)
struct RotationWithRates {
    Eigen::Matrix3d R, dR, ddR;
};

RotationWithRates calcRotation(const Eigen::Vector3d& axis, double q, double qd, double qdd) {
    Eigen::Matrix3d K;
    K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
    RotationWithRates r;
    r.R = Eigen::AngleAxisd(q, axis).toRotationMatrix();
    r.dR = qd * r.R * K;
    r.ddR = qdd * r.R * K + qd * qd * r.R * K * K;
    return r;
}

Eigen::Vector3d restLandmark_G(const ReducedShoulderModel& model, const std::string& name) {
    const BoneDescription& b = model.getDescription().getBone(bone::kHumerus);
    return b.X_TB * b.landmarks_B_m.at(name);
}

}  // namespace

HumerusActivityTarget::HumerusActivityTarget(const ShoulderActivity& activity,
                                             const Eigen::Vector3d& centre_G_m,
                                             const Eigen::Vector3d& p0_G_m, bool leftShoulder)
    : m_activity(activity), m_centre(centre_G_m), m_r0(p0_G_m - centre_G_m), m_left(leftShoulder) {}

void HumerusActivityTarget::calcTarget(double time_s, Eigen::Vector3d& p_G_m,
                                       Eigen::Vector3d& v_G_mps, Eigen::Vector3d& a_G_mps2) const {
    std::array<double, kNumActivityDofs> q, qd, qdd;
    m_activity.calcAngles(time_s, q, qd, qdd);
    const int plane = static_cast<int>(ActivityDof::PlaneOfElevation);
    const int elevation = static_cast<int>(ActivityDof::Elevation);
    const int axial = static_cast<int>(ActivityDof::AxialRotation);
    // R = Ry(plane) Rx(-elevation) Ry(axial), as calcHumerothoracicRotation
    const RotationWithRates A =
        calcRotation(Eigen::Vector3d::UnitY(), q[plane], qd[plane], qdd[plane]);
    const RotationWithRates B =
        calcRotation(Eigen::Vector3d::UnitX(), -q[elevation], -qd[elevation], -qdd[elevation]);
    const RotationWithRates C =
        calcRotation(Eigen::Vector3d::UnitY(), q[axial], qd[axial], qdd[axial]);
    const Eigen::Matrix3d R = A.R * B.R * C.R;
    const Eigen::Matrix3d dR = A.dR * B.R * C.R + A.R * B.dR * C.R + A.R * B.R * C.dR;
    const Eigen::Matrix3d ddR = A.ddR * B.R * C.R + A.R * B.ddR * C.R + A.R * B.R * C.ddR +
                                2 * (A.dR * B.dR * C.R + A.dR * B.R * C.dR + A.R * B.dR * C.dR);
    const Eigen::Matrix3d S = m_left ? Eigen::Matrix3d(Eigen::Vector3d(1, 1, -1).asDiagonal())
                                     : Eigen::Matrix3d::Identity();
    p_G_m = m_centre + S * R * S * m_r0;
    v_G_mps = S * dR * S * m_r0;
    a_G_mps2 = S * ddR * S * m_r0;
}

bool isLeftShoulder(const ReducedShoulderModel& model) {
    return model.getGlenohumeralCentre_G_m().z() < 0;
}

std::vector<LandmarkTarget> makeActivityTargets(const ReducedShoulderModel& model,
                                                const ShoulderActivity& activity,
                                                std::vector<std::string>* notes) {
    const ShoulderActivityDefinition& d = activity.getDefinition();
    std::string driven;
    for (int k = 0; k < kNumActivityDofs; ++k) {
        const ActivityDof dof = static_cast<ActivityDof>(k);
        if (dof != ActivityDof::ElbowFlexion && d.usesDof(dof))
            driven += (driven.empty() ? "" : ", ") + std::string(toString(dof));
    }
    if (notes) {
        notes->push_back("activity '" + d.name + "' drives the humerus (" + driven +
                         ") with the girdle welded");
        if (d.usesDof(ActivityDof::ElbowFlexion))
            notes->push_back(
                "the reduced model's elbow is welded at its rest angle: the "
                "activity's elbow flexion is not driven");
    }
    if (d.scapularPlaneAbduction) {
        const double elevation_deg = d.keyframes.back().angles_deg[1];
        return makeScapularPlaneAbduction(model,
                                          activity.getAmplitude() * elevation_deg * M_PI / 180,
                                          activity.getDuration_s())
            .targets;
    }
    const Eigen::Vector3d c = model.getGlenohumeralCentre_G_m();
    const bool left = isLeftShoulder(model);
    std::vector<LandmarkTarget> targets;
    for (const Landmark& l : makeEpicondyleLandmarks(model))
        targets.push_back(LandmarkTarget{l,
                                         std::make_shared<HumerusActivityTarget>(
                                             activity, c, restLandmark_G(model, l.name), left),
                                         1.0});
    return targets;
}

}  // namespace shellmuscle
