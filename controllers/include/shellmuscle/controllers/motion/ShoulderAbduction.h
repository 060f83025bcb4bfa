#pragma once
/// @file
/// Epicondyle (EM, EL) targets for arm abduction on a ReducedShoulderModel: a synthetic
/// minimum-jerk rotation in the scapular plane, or a motion-capture trial (.trc) registered to
/// the model.

#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>
#include <shellmuscle/controllers/motion/RigidRegistration.h>

#include <Simbody.h>
#include <Eigen/Dense>

#include <string>
#include <vector>

namespace shellmuscle {

/// Minimum-jerk angle th(t) = A (10 s^3 - 15 s^4 + 6 s^5), s = (t - start) / duration clamped to
/// [0, 1]: zero rate and acceleration at both ends, held before and after.
struct MinimumJerkAngle {
    double amplitude_rad = 0;
    double start_s = 0;
    double duration_s = 1;
    /// Angle (rad), rate (rad/s) and angular acceleration (rad/s^2) at time t (s).
    void calc(double t_s, double& angle_rad, double& rate_radps, double& accel_radps2) const;
};

/// A point p0 rotated about a fixed unit axis through `centre` by a minimum-jerk angle:
/// p(t) = c + R(axis, th(t)) (p0 - c), with its exact velocity and acceleration (m, ground).
class RotatedPointTarget : public TargetTrajectory {
public:
    /// @throws shellmuscle::Error for a zero axis or a non-positive duration
    RotatedPointTarget(const Eigen::Vector3d& centre_G_m, const Eigen::Vector3d& axis_G,
                       const Eigen::Vector3d& p0_G_m, const MinimumJerkAngle& angle);
    void calcTarget(double time_s, Eigen::Vector3d& p_G_m, Eigen::Vector3d& v_G_mps,
                    Eigen::Vector3d& a_G_mps2) const override;

private:
    Eigen::Vector3d m_centre, m_axis, m_r0;
    MinimumJerkAngle m_angle;
};

/// Landmarks EM and EL of the humerus of `model` (for targets and logs).
std::vector<Landmark> makeEpicondyleLandmarks(const ReducedShoulderModel& model);

/// The scapular-plane abduction of a ReducedShoulderModel.
struct ScapularPlaneAbduction {
    /// Rotation centre (the ball joint's, m) and unit axis in ground: the normal of the plane
    /// through the scapula's AA, TS and AI at rest, signed so that a positive rotation lifts the
    /// elbow laterally (away from the thorax's midline, for either side).
    Eigen::Vector3d centre_G_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis_G = Eigen::Vector3d::UnitZ();
    /// Angle between the scapular plane and the thorax's frontal plane (deg): the angle between
    /// the horizontal part of the axis and the thorax's anterior (x) axis.
    double planeAngleFromFrontal_deg = 0;
    MinimumJerkAngle angle;
    /// EM and EL following their rest positions rotated by `angle` (weight 1 each).
    std::vector<LandmarkTarget> targets;
};

/// EM and EL of the rest posture rotated about the scapular-plane normal through the GH centre
/// by a minimum-jerk angle 0 -> angle_rad from start_s over duration_s.
/// @throws shellmuscle::Error for a degenerate scapular plane or a non-positive duration
ScapularPlaneAbduction makeScapularPlaneAbduction(const ReducedShoulderModel& model,
                                                  double angle_rad, double duration_s,
                                                  double start_s = 0);

/// Settings of makeMarkerAbduction().
struct MarkerAbductionOptions {
    /// Markers: thorax (registration), humerus.
    std::string ij = "ij", ijc7 = "centijc7", pxt8 = "centpxt8";
    std::string glenohumeral = "gu", elbowCentre = "centelbow", lateralEpicondyle = "EpL";
    /// Frames averaged for the thorax registration (from the first).
    int registrationFrames = 10;
    /// Zero-lag low-pass cut-off before the splines (Hz; <= 0: none).
    double cutoff_Hz = 6;
    /// The model's ball joint is fixed, the subject's GH centre moves with the scapula, so the
    /// humerus markers are taken relative to the measured GH centre (`gu`) and placed at the
    /// model's: EM_T = c + s (EM - gu), same for EL. False: the registered markers as they are.
    bool relativeToGlenohumeral = true;
    /// s: the model's humerus length over the subject's (GH to epicondyle midpoint, mean of the
    /// registration frames); false: s = 1.
    bool scaleToModel = true;
    /// True: per frame, the rotation that best maps the model's rest EM - c, EL - c onto the
    /// measured EM - gu, EL - gu (Kabsch) is applied to the model's own EM and EL, so the targets
    /// follow the subject's humerus orientation on the model's geometry (reachable by a rigid
    /// humerus). False: the markers themselves (mapped as above).
    bool modelLandmarks = false;
    /// True: each frame's humerus markers are taken in that frame's thorax (its own thorax
    /// markers registered onto the model's, after the registration of the whole trial), so that
    /// the subject's trunk motion does not become humerus motion on a model whose thorax is
    /// ground. False: the one registration of the first frames for the whole trial.
    bool thoraxPerFrame = false;
    /// Time window of the trial to track (s); the targets are shifted to start at 0.
    double start_s = 0, end_s = 1e300;
};

/// A motion-capture abduction on a ReducedShoulderModel.
struct MarkerAbduction {
    /// Thorax registration (markers -> model): IJ, the IJ-C7 and PX-T8 midpoints.
    RigidTransform registration;
    double scale = 1;       ///< s (see MarkerAbductionOptions)
    double duration_s = 0;  ///< end - start of the tracked window
    /// Rotation of the humerus about the GH centre (ground) that puts the model's EM and EL
    /// closest to their first targets (Kabsch on EM - c, EL - c), and its residual (m, RMS).
    Eigen::Matrix3d R_initial = Eigen::Matrix3d::Identity();
    double initialFitResidual_m = 0;
    /// Thoracohumeral elevation of the target (deg, angle of GH -> epicondyle midpoint from the
    /// thorax's -y axis), at the start and its largest value in the window.
    double startElevation_deg = 0, maxElevation_deg = 0;
    std::vector<LandmarkTarget> targets;  ///< EM, EL
};

/// Reads a .trc trial, fills gaps, filters, registers the thorax markers onto the model's IJ,
/// (IJ + C7)/2 and (PX + T8)/2, builds EM = 2 centelbow - EpL and EL = EpL, maps them as the
/// options say and returns spline targets over [start_s, end_s] shifted to time 0.
/// @throws shellmuscle::Error for a missing file or marker, or a window without frames
MarkerAbduction makeMarkerAbduction(const ReducedShoulderModel& model, const std::string& trcPath,
                                    const MarkerAbductionOptions& options = {});

/// The same from marker trajectories already read (e.g. model markers computed from a `.mot`
/// file by forward kinematics); `source` names them in messages.
/// @throws shellmuscle::Error for a missing marker, or a window without frames
MarkerAbduction makeMarkerAbduction(const ReducedShoulderModel& model, MarkerTrajectories markers,
                                    const std::string& source,
                                    const MarkerAbductionOptions& options = {});

/// Sets the humerus' ball so that the humerus is rotated by R_G (about the GH centre, ground)
/// from its rest orientation. Invalidates Position.
void setHumerusRotation(const ReducedShoulderModel& model, SimTK::State& state,
                        const Eigen::Matrix3d& R_G);

}  // namespace shellmuscle
