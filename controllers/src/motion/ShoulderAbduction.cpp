#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/controllers/motion/TrcFile.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace shellmuscle {

namespace {

Eigen::Vector3d restLandmark(const ReducedShoulderModel& model, const std::string& bone,
                             const std::string& name) {
    return model.getDescription().getBone(bone).X_TB *
           toEigen(model.getLandmarkStation(bone, name));
}

Eigen::Matrix3d thoraxAxes_G(const ReducedShoulderModel& model) {
    return model.getDescription().getBone(bone::kThorax).X_TB.linear();
}

double elevation_deg(const Eigen::Vector3d& arm_G, const Eigen::Vector3d& up_G) {
    return std::acos(std::clamp(-arm_G.normalized().dot(up_G), -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

void MinimumJerkAngle::calc(double t_s, double& angle_rad, double& rate_radps,
                            double& accel_radps2) const {
    const double T = duration_s;
    const double s = std::clamp((t_s - start_s) / T, 0.0, 1.0);
    const bool moving = t_s > start_s && t_s < start_s + T;
    angle_rad = amplitude_rad * s * s * s * (10 - 15 * s + 6 * s * s);
    rate_radps = moving ? amplitude_rad / T * s * s * (30 - 60 * s + 30 * s * s) : 0;
    accel_radps2 = moving ? amplitude_rad / (T * T) * s * (60 - 180 * s + 120 * s * s) : 0;
}

RotatedPointTarget::RotatedPointTarget(const Eigen::Vector3d& centre_G_m,
                                       const Eigen::Vector3d& axis_G, const Eigen::Vector3d& p0_G_m,
                                       const MinimumJerkAngle& angle)
    : m_centre(centre_G_m), m_axis(axis_G), m_r0(p0_G_m - centre_G_m), m_angle(angle) {
    if (!(axis_G.norm() > 0) || !axis_G.allFinite())
        throw Error("RotatedPointTarget: the axis must be finite and non-zero");
    if (!(angle.duration_s > 0))
        throw Error("RotatedPointTarget: the duration must be positive");
    m_axis.normalize();
}

void RotatedPointTarget::calcTarget(double time_s, Eigen::Vector3d& p_G_m, Eigen::Vector3d& v_G_mps,
                                    Eigen::Vector3d& a_G_mps2) const {
    double th, w, al;
    m_angle.calc(time_s, th, w, al);
    const Eigen::Vector3d r = Eigen::AngleAxisd(th, m_axis) * m_r0;
    const Eigen::Vector3d nxr = m_axis.cross(r);
    p_G_m = m_centre + r;
    v_G_mps = w * nxr;
    a_G_mps2 = al * nxr + w * w * m_axis.cross(nxr);
}

std::vector<Landmark> makeEpicondyleLandmarks(const ReducedShoulderModel& model) {
    const SimTK::MobilizedBodyIndex h = model.getHumerusIndex();
    return {Landmark{"EM", h, model.getLandmarkStation(bone::kHumerus, "EM")},
            Landmark{"EL", h, model.getLandmarkStation(bone::kHumerus, "EL")}};
}

ScapularPlaneAbduction makeScapularPlaneAbduction(const ReducedShoulderModel& model,
                                                  double angle_rad, double duration_s,
                                                  double start_s) {
    if (!(duration_s > 0))
        throw Error("scapular-plane abduction: the duration must be positive");
    ScapularPlaneAbduction out;
    out.centre_G_m = model.getGlenohumeralCentre_G_m();
    const Eigen::Vector3d aa = restLandmark(model, bone::kScapula, "AA");
    const Eigen::Vector3d ts = restLandmark(model, bone::kScapula, "TS");
    const Eigen::Vector3d ai = restLandmark(model, bone::kScapula, "AI");
    Eigen::Vector3d n = (aa - ts).cross(ai - ts);
    if (!(n.norm() > 1e-6))
        throw Error("scapular-plane abduction: AA, TS and AI are collinear");
    n.normalize();
    const Eigen::Vector3d em = restLandmark(model, bone::kHumerus, "EM");
    const Eigen::Vector3d el = restLandmark(model, bone::kHumerus, "EL");
    const Eigen::Vector3d arm = 0.5 * (em + el) - out.centre_G_m;
    // lateral: along the thorax's z axis, towards the side the shoulder is on
    const Eigen::Matrix3d T = thoraxAxes_G(model);
    const Eigen::Vector3d ijToGh = out.centre_G_m - restLandmark(model, bone::kThorax, "IJ");
    const Eigen::Vector3d lateral = T.col(2) * (T.col(2).dot(ijToGh) >= 0 ? 1.0 : -1.0);
    if (n.cross(arm).dot(lateral) < 0)
        n = -n;
    out.axis_G = n;
    const Eigen::Vector3d horizontal = n - n.dot(T.col(1)) * T.col(1);
    out.planeAngleFromFrontal_deg =
        std::acos(std::clamp(std::abs(horizontal.normalized().dot(T.col(0))), 0.0, 1.0)) * 180 /
        M_PI;
    out.angle = MinimumJerkAngle{angle_rad, start_s, duration_s};
    const std::vector<Landmark> landmarks = makeEpicondyleLandmarks(model);
    for (const Landmark& l : landmarks) {
        const Eigen::Vector3d p0 = restLandmark(model, bone::kHumerus, l.name);
        out.targets.push_back(LandmarkTarget{
            l, std::make_shared<RotatedPointTarget>(out.centre_G_m, n, p0, out.angle), 1.0});
    }
    return out;
}

MarkerAbduction makeMarkerAbduction(const ReducedShoulderModel& model, const std::string& trcPath,
                                    const MarkerAbductionOptions& options) {
    return makeMarkerAbduction(model, readTrcFile(trcPath), trcPath, options);
}

MarkerAbduction makeMarkerAbduction(const ReducedShoulderModel& model, MarkerTrajectories markers,
                                    const std::string& trcPath,
                                    const MarkerAbductionOptions& options) {
    markers.fillGaps();
    if (options.cutoff_Hz > 0)
        markers.lowPassFilter(options.cutoff_Hz);
    const Eigen::Vector3d ij = restLandmark(model, bone::kThorax, "IJ");
    const Eigen::Vector3d c7 = restLandmark(model, bone::kThorax, "C7");
    const Eigen::Vector3d px = restLandmark(model, bone::kThorax, "PX");
    const Eigen::Vector3d t8 = restLandmark(model, bone::kThorax, "T8");
    MarkerAbduction out;
    out.registration =
        registerToModel(markers, {options.ij, options.ijc7, options.pxt8},
                        {ij, 0.5 * (ij + c7), 0.5 * (px + t8)}, 0, options.registrationFrames);
    const Eigen::Matrix3Xd& gu =
        markers.getPositions_m(markers.getMarkerIndex(options.glenohumeral));
    const Eigen::Matrix3Xd& ce =
        markers.getPositions_m(markers.getMarkerIndex(options.elbowCentre));
    const Eigen::Matrix3Xd& epl =
        markers.getPositions_m(markers.getMarkerIndex(options.lateralEpicondyle));
    const Eigen::Matrix3Xd& ijMarker = markers.getPositions_m(markers.getMarkerIndex(options.ij));
    const Eigen::Matrix3Xd& ijc7Marker =
        markers.getPositions_m(markers.getMarkerIndex(options.ijc7));
    const Eigen::Matrix3Xd& pxt8Marker =
        markers.getPositions_m(markers.getMarkerIndex(options.pxt8));
    const std::vector<Eigen::Vector3d> thoraxModel = {ij, 0.5 * (ij + c7), 0.5 * (px + t8)};
    const Eigen::Vector3d c = model.getGlenohumeralCentre_G_m();
    const Eigen::Vector3d em0 = restLandmark(model, bone::kHumerus, "EM");
    const Eigen::Vector3d el0 = restLandmark(model, bone::kHumerus, "EL");
    if (options.scaleToModel) {
        const int n = std::min(options.registrationFrames, markers.getNumFrames());
        double subject = 0;
        for (int k = 0; k < n; ++k)
            subject += (ce.col(k) - gu.col(k)).norm() / n;
        out.scale = (0.5 * (em0 + el0) - c).norm() / subject;
    }
    const Eigen::VectorXd& times = markers.getTimes_s();
    std::vector<int> frames;
    for (int k = 0; k < markers.getNumFrames(); ++k)
        if (times[k] >= options.start_s - 1e-9 && times[k] <= options.end_s + 1e-9)
            frames.push_back(k);
    if (frames.size() < 4)
        throw Error("marker abduction: '" + trcPath + "' has fewer than 4 frames in [" +
                    std::to_string(options.start_s) + ", " + std::to_string(options.end_s) + "] s");
    const int F = static_cast<int>(frames.size());
    Eigen::VectorXd t(F);
    Eigen::Matrix3Xd em(3, F), el(3, F);
    const Eigen::Vector3d up = thoraxAxes_G(model).col(1);
    out.maxElevation_deg = -1;
    for (int i = 0; i < F; ++i) {
        const int k = frames[i];
        t[i] = times[k] - times[frames[0]];
        Eigen::Vector3d pem = 2 * ce.col(k) - epl.col(k);
        Eigen::Vector3d pel = epl.col(k);
        Eigen::Vector3d pgu = gu.col(k);
        if (options.thoraxPerFrame) {
            const RigidTransform X = calcRigidRegistration(
                {ijMarker.col(k), ijc7Marker.col(k), pxt8Marker.col(k)}, thoraxModel);
            pem = X.R * pem + X.p_offset_m;
            pel = X.R * pel + X.p_offset_m;
            pgu = X.R * pgu + X.p_offset_m;
        }
        const Eigen::Vector3d origin = options.relativeToGlenohumeral ? pgu : c;
        em.col(i) = c + out.scale * (pem - origin);
        el.col(i) = c + out.scale * (pel - origin);
        if (options.modelLandmarks) {
            const Eigen::Matrix3d R =
                calcRotationAboutOrigin({em0 - c, el0 - c}, {em.col(i) - c, el.col(i) - c});
            em.col(i) = c + R * (em0 - c);
            el.col(i) = c + R * (el0 - c);
        }
        const double e = elevation_deg(0.5 * (em.col(i) + el.col(i)) - c, up);
        if (i == 0)
            out.startElevation_deg = e;
        out.maxElevation_deg = std::max(out.maxElevation_deg, e);
    }
    out.duration_s = t[F - 1];
    const MarkerTrajectories targets({"EM", "EL"}, t, {em, el}, trcPath);
    const std::vector<Landmark> landmarks = makeEpicondyleLandmarks(model);
    out.targets.push_back(
        LandmarkTarget{landmarks[0], std::make_shared<MarkerTargetTrajectory>(targets, 0), 1.0});
    out.targets.push_back(
        LandmarkTarget{landmarks[1], std::make_shared<MarkerTargetTrajectory>(targets, 1), 1.0});
    const std::vector<Eigen::Vector3d> a = {em0 - c, el0 - c};
    const std::vector<Eigen::Vector3d> b = {em.col(0) - c, el.col(0) - c};
    out.R_initial = calcRotationAboutOrigin(a, b);
    out.initialFitResidual_m = std::sqrt(0.5 * ((out.R_initial * a[0] - b[0]).squaredNorm() +
                                                (out.R_initial * a[1] - b[1]).squaredNorm()));
    return out;
}

void setHumerusRotation(const ReducedShoulderModel& model, SimTK::State& state,
                        const Eigen::Matrix3d& R_G) {
    const Eigen::Matrix3d R_GH = model.getDescription().getBone(bone::kHumerus).X_TB.linear();
    const Eigen::Matrix3d R_FM = R_GH.transpose() * R_G * R_GH;
    model.getMatterSubsystem()
        .getMobilizedBody(model.getHumerusIndex())
        .setQToFitRotation(state, toRotation(R_FM));
}

}  // namespace shellmuscle
