#pragma once
/// @file
/// Landmark targets that make the humerus of a ReducedShoulderModel perform a ShoulderActivity.

#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>
#include <shellmuscle/controllers/activities/ShoulderActivity.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// A humerus point p0 (ground, rest posture) moved with the activity's humerothoracic angles:
/// p(t) = c + S R(q(t)) S (p0 - c), R = calcHumerothoracicRotation, c the GH centre, S the
/// mirror diag(1, 1, -1) for a left shoulder (identity for a right one), in the thorax frame
/// (the reduced model's ground); velocity and acceleration are exact (product rule on the three
/// elementary rotations). The motion is relative to the model's rest posture.
class HumerusActivityTarget : public TargetTrajectory {
public:
    HumerusActivityTarget(const ShoulderActivity& activity, const Eigen::Vector3d& centre_G_m,
                          const Eigen::Vector3d& p0_G_m, bool leftShoulder);
    void calcTarget(double time_s, Eigen::Vector3d& p_G_m, Eigen::Vector3d& v_G_mps,
                    Eigen::Vector3d& a_G_mps2) const override;

private:
    ShoulderActivity m_activity;
    Eigen::Vector3d m_centre, m_r0;
    bool m_left;
};

/// The targets of an activity on the reduced shoulder (girdle welded): the epicondyles EM and EL
/// follow the humerus' rotation (weight 1 each). The scapular-plane abduction is the reduced
/// model's own (makeScapularPlaneAbduction, elevation times the amplitude). The elbow is welded
/// in the reduced model, so elbow flexion is not driven; `notes` (if given) says which degrees
/// of freedom are.
std::vector<LandmarkTarget> makeActivityTargets(const ReducedShoulderModel& model,
                                                const ShoulderActivity& activity,
                                                std::vector<std::string>* notes = nullptr);

/// True when the model's humerus lies on the thorax' -z side (a left shoulder in ISB frames).
bool isLeftShoulder(const ReducedShoulderModel& model);

}  // namespace shellmuscle
