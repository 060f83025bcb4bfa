#pragma once
/// @file
/// Activities of daily living as joint-angle trajectories: a sequence of postures (ISB
/// humerothoracic angles and elbow flexion) joined by minimum-jerk blends, and the built-in
/// library of them (docs/shellmuscle-command.md lists each with its source).

#include <array>
#include <string>
#include <vector>

namespace shellmuscle {

/// The degrees of freedom of an activity, in this order in every array below.
enum class ActivityDof { PlaneOfElevation = 0, Elevation = 1, AxialRotation = 2, ElbowFlexion = 3 };
constexpr int kNumActivityDofs = 4;

/// "plane_of_elevation", "elevation", "axial_rotation", "elbow_flexion".
const char* toString(ActivityDof dof);

/// One posture of an activity at a fraction of its duration (deg; ISB humerothoracic Y-X-Y
/// angles with axial rotation positive internal, and elbow flexion, 0 = extended).
struct ActivityPosture {
    double timeFraction = 0;  ///< in [0, 1], increasing along the keyframes
    std::array<double, kNumActivityDofs> angles_deg{0, 0, 0, 0};
};

/// Range of motion (deg) that a degree of freedom may take in any activity: the anatomical
/// limits the library stays within (plane of elevation [-90, 150], elevation [0, 180], axial
/// rotation [-90, 90], elbow flexion [0, 150]).
struct ActivityRange {
    double min_deg = 0, max_deg = 0;
};
const std::array<ActivityRange, kNumActivityDofs>& getAnatomicalActivityRanges();

/// An activity's definition.
struct ShoulderActivityDefinition {
    std::string name;         ///< command-line name, e.g. "comb_hair"
    std::string title;        ///< e.g. "combing hair"
    std::string description;  ///< the motion in a sentence
    std::string reference;    ///< the published description its postures follow
    /// Keyframes from timeFraction 0 (the arm at the side, all angles 0) to 1.
    std::vector<ActivityPosture> keyframes;
    double defaultDuration_s = 4;
    /// The scapular-plane abduction of the reduced model (ShoulderAbduction.h): the rotation
    /// about the model's own scapular-plane normal, the plane angle below being nominal.
    bool scapularPlaneAbduction = false;

    /// Smallest and largest angle of each degree of freedom over the keyframes (deg): the range
    /// the activity documents (amplitude 1).
    std::array<ActivityRange, kNumActivityDofs> calcRanges() const;
    /// Whether the activity moves a degree of freedom at all.
    bool usesDof(ActivityDof dof) const;
};

/// The built-in activities, in a fixed order.
const std::vector<ShoulderActivityDefinition>& getBuiltInActivities();
/// @throws shellmuscle::Error naming `name` and every built-in activity if there is none
const ShoulderActivityDefinition& findBuiltInActivity(const std::string& name);

/// An activity played over a duration with an amplitude: between consecutive keyframes each
/// angle follows the minimum-jerk blend q = q_k + (q_(k+1) - q_k)(10 s^3 - 15 s^4 + 6 s^5)
/// (Flash and Hogan 1985), so angle, rate and acceleration are continuous and the rate and
/// acceleration are zero at every keyframe; the posture is held before 0 and after the
/// duration. The amplitude scales every angle (the keyframes start from zero).
class ShoulderActivity {
public:
    /// @throws shellmuscle::Error for fewer than two keyframes, fractions not increasing from 0
    ///         to 1, a first posture other than zero, a non-positive duration or an amplitude
    ///         outside (0, 1.5]
    ShoulderActivity(ShoulderActivityDefinition definition, double duration_s,
                     double amplitude = 1);

    const ShoulderActivityDefinition& getDefinition() const { return m_definition; }
    double getDuration_s() const { return m_duration_s; }
    double getAmplitude() const { return m_amplitude; }

    /// Angles (rad), rates (rad/s) and accelerations (rad/s^2) at time t (s).
    void calcAngles(double time_s, std::array<double, kNumActivityDofs>& q_rad,
                    std::array<double, kNumActivityDofs>& qd_radps,
                    std::array<double, kNumActivityDofs>& qdd_radps2) const;

private:
    ShoulderActivityDefinition m_definition;
    double m_duration_s;
    double m_amplitude;
};

}  // namespace shellmuscle
