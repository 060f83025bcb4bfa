#pragma once
/// @file
/// Landmarks on bodies and the trajectories they should follow.

#include <shellmuscle/controllers/motion/MarkerTrajectories.h>

#include <Simbody.h>
#include <Eigen/Dense>

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

/// A point fixed on a body: station p_BL_m (m) in the frame of body `body`, named as ISB does for
/// bony landmarks (IJ, PX, C7, T8, SC, AC, AA, TS, AI, PC, GH, EM, EL) or freely in test models.
struct Landmark {
    std::string name;
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 p_BL_m{0};
};

/// The landmark named `name` (the last of that name).
/// @throws shellmuscle::Error naming `caller`, the name and every landmark if there is none
const Landmark& findLandmark(const std::vector<Landmark>& landmarks, const std::string& name,
                             const std::string& caller);

/// A target position in ground over time with its first two derivatives (m, m/s, m/s^2).
class TargetTrajectory {
public:
    virtual ~TargetTrajectory() = default;
    virtual void calcTarget(double time_s, Eigen::Vector3d& p_G_m, Eigen::Vector3d& v_G_mps,
                            Eigen::Vector3d& a_G_mps2) const = 0;
};

/// A marker trajectory through its sample points: an interpolating cubic spline per coordinate
/// (SimTK::SplineFitter with smoothing 0); before the first and after the last sample the end
/// position is held with zero velocity and acceleration.
class MarkerTargetTrajectory : public TargetTrajectory {
public:
    /// @throws shellmuscle::Error when the marker has missing samples (fill or drop them first)
    /// or fewer than 4 frames.
    MarkerTargetTrajectory(const MarkerTrajectories& trajectories, int markerIndex);
    void calcTarget(double time_s, Eigen::Vector3d& p_G_m, Eigen::Vector3d& v_G_mps,
                    Eigen::Vector3d& a_G_mps2) const override;

private:
    SimTK::Spline_<SimTK::Vec3> m_spline;
    double m_start_s, m_end_s;
};

/// A target given by a function (analytic test trajectories).
class FunctionTargetTrajectory : public TargetTrajectory {
public:
    using Function =
        std::function<void(double, Eigen::Vector3d&, Eigen::Vector3d&, Eigen::Vector3d&)>;
    explicit FunctionTargetTrajectory(Function f) : m_function(std::move(f)) {}
    void calcTarget(double time_s, Eigen::Vector3d& p_G_m, Eigen::Vector3d& v_G_mps,
                    Eigen::Vector3d& a_G_mps2) const override {
        m_function(time_s, p_G_m, v_G_mps, a_G_mps2);
    }

private:
    Function m_function;
};

/// A landmark, what it should follow, and the weight w_l of its squared acceleration error in the
/// controller's objective (s^4/m^2; default 1).
struct LandmarkTarget {
    Landmark landmark;
    std::shared_ptr<const TargetTrajectory> target;
    double weight = 1.0;
};

/// Pairs landmarks with markers: `pairs` holds (landmark name, marker name). Each pair becomes a
/// LandmarkTarget following a MarkerTargetTrajectory with weight 1.
/// @throws shellmuscle::Error for a landmark name not in `landmarks` or a marker name not in the
/// trajectories (the message lists the known names and the file).
std::vector<LandmarkTarget> makeMarkerTargets(
    const MarkerTrajectories& trajectories, const std::vector<Landmark>& landmarks,
    const std::vector<std::pair<std::string, std::string>>& pairs);

}  // namespace shellmuscle
