#pragma once
/// @file
/// Scapular-plane elevation targets for the full shoulder (FullShoulderModel: free clavicle and
/// scapula): the epicondyles EM and EL and the scapula's AA, TS and AI, with the scapula gliding
/// on the thorax as it rotates upward.

#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>

#include <Simbody.h>
#include <Eigen/Dense>

#include <memory>
#include <vector>

namespace shellmuscle {

/// The scapular plane of a full shoulder in a state: the glenohumeral centre (m, ground) and
/// the unit normal of the plane through the scapula's AA, TS and AI, signed so that a positive
/// rotation about it lifts the elbow laterally (for either side).
struct FullShoulderScapularPlane {
    Eigen::Vector3d centre_G_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis_G = Eigen::Vector3d::UnitZ();
};

/// @throws shellmuscle::Error when AA, TS and AI are collinear
FullShoulderScapularPlane calcFullShoulderScapularPlane(const FullShoulderModel& model,
                                                        const SimTK::State& state);

/// The scapula's upward rotation with the tilt that keeps it on the thorax. A rotation about
/// the scapular-plane normal through AC alone presses the upper medial border into the ribs and
/// lifts the inferior angle off them (the thorax curves away from the plane), a pose the contact
/// does not allow. At each upward rotation theta about `axis` through the AC ball's centre o,
/// the two rotations about the axes normal to it (alpha about e1, beta about e2, applied after
/// the upward rotation, all in ground) are those that keep the scapula's contact points at
/// their distances from the thorax in the fitting state (Gauss-Newton on a grid of theta every
/// 0.5 deg, warm-started), fitted by polynomials of degree 4 in theta so that targets built on
/// it have smooth accelerations.
class ScapulaGlide {
public:
    /// Fits the glide of `model`'s scapula from its pose in `state` (realized to Position) for
    /// upward rotations 0 ... maxTheta_rad about axis_G.
    /// @throws shellmuscle::Error for a model without scapulothoracic contact points, an axis
    /// that is zero or not finite, or maxTheta_rad not finite and > 0
    ScapulaGlide(const FullShoulderModel& model, const SimTK::State& state,
                 const Eigen::Vector3d& axis_G, double maxTheta_rad);

    /// The scapula's rotation (ground) after an upward rotation theta (rad).
    Eigen::Matrix3d calcRotation(double theta_rad) const;
    /// Where a point of the scapula (m, ground, in the fitting state) goes at theta (rad).
    Eigen::Vector3d move(double theta_rad, const Eigen::Vector3d& p_G_m) const;

    /// Tilt alpha and rotation beta (rad) at the largest theta of the fit.
    double getFinalTilt_rad() const { return m_finalTilt_rad; }
    double getFinalRotation_rad() const { return m_finalRotation_rad; }
    /// Largest difference of the polynomials from the fitted grid values (rad).
    double getWorstFitError_rad() const { return m_worstFitError_rad; }
    /// Largest change of a contact point's distance to the thorax over the grid (m), with the
    /// glide and with the rotation about AC alone.
    double getWorstDistanceChange_m() const { return m_worstDistanceChange_m; }
    double getWorstPlaneDistanceChange_m() const { return m_worstPlaneDistanceChange_m; }

private:
    Eigen::Vector3d m_o_G, m_axis_G, m_e1_G, m_e2_G;
    Eigen::VectorXd m_alphaCoefficients, m_betaCoefficients;  // in powers of theta (rad)
    double m_finalTilt_rad = 0, m_finalRotation_rad = 0, m_worstFitError_rad = 0;
    double m_worstDistanceChange_m = 0, m_worstPlaneDistanceChange_m = 0;
};

/// A point carried by the scapula's glide (at scapulaShare times the elevation) plus an offset
/// turned about the plane's axis by the whole elevation: for the humerus' landmarks the offset
/// from the GH centre (which rides on the scapula), for the scapula's own landmarks zero.
/// Velocity and acceleration by central differences of the position (step 1e-4 s).
class GlidingPointTarget : public TargetTrajectory {
public:
    GlidingPointTarget(std::shared_ptr<const ScapulaGlide> glide, const Eigen::Vector3d& axis_G,
                       const Eigen::Vector3d& onScapula_G_m, const Eigen::Vector3d& offset_G_m,
                       const MinimumJerkAngle& elevation, double scapulaShare);
    void calcTarget(double time_s, Eigen::Vector3d& p_G_m, Eigen::Vector3d& v_G_mps,
                    Eigen::Vector3d& a_G_mps2) const override;

private:
    Eigen::Vector3d calcPosition(double time_s) const;
    std::shared_ptr<const ScapulaGlide> m_glide;
    Eigen::Vector3d m_axis, m_onScapula, m_offset;
    MinimumJerkAngle m_elevation;
    double m_scapulaShare;
};

/// What makeFullShoulderElevation builds.
struct FullShoulderElevationOptions {
    double angle_rad = M_PI / 3;  ///< humerothoracic elevation of the motion (rad)
    double duration_s = 3;        ///< minimum-jerk duration (s), > 0
    double start_s = 0;           ///< start of the motion (s); held before
    /// Share of the elevation taken by the scapula's upward rotation, in [0, 1): a third, the
    /// 2:1 glenohumeral-to-scapulothoracic ratio (Inman et al. 1944).
    double scapulaShare = 1.0 / 3;
    /// Weight of the AA, TS and AI targets relative to EM and EL (weight 1); 0: no scapula
    /// targets.
    double scapulaWeight = 0.3;
};

/// The targets of a scapular-plane elevation of the full shoulder.
struct FullShoulderElevation {
    FullShoulderScapularPlane plane;
    MinimumJerkAngle angle;
    std::shared_ptr<const ScapulaGlide> glide;
    /// EM and EL (weight 1), then AA, TS and AI (scapulaWeight) when that is > 0.
    std::vector<LandmarkTarget> targets;
};

/// EM and EL turned about the scapular-plane normal by the whole elevation around the GH centre
/// carried by the scapula, which glides on the thorax (ScapulaGlide) by scapulaShare of the
/// elevation; the scapula's AA, TS and AI carried by the same glide. Everything starts from
/// the pose in `state` (realized to Position; e.g. after a passive settling).
/// @throws shellmuscle::Error for options out of range, a degenerate scapular plane or a model
/// without scapulothoracic contact
FullShoulderElevation makeFullShoulderElevation(const FullShoulderModel& model,
                                                const SimTK::State& state,
                                                const FullShoulderElevationOptions& options);

}  // namespace shellmuscle
