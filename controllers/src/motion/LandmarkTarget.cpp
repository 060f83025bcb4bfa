#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <algorithm>
#include <sstream>

namespace shellmuscle {

MarkerTargetTrajectory::MarkerTargetTrajectory(const MarkerTrajectories& trajectories,
                                               int markerIndex) {
    const std::string& name = trajectories.getMarkerNames().at(markerIndex);
    if (trajectories.countMissing(markerIndex) > 0) {
        throw Error(trajectories.getSource() + ": marker '" + name + "' has " +
                    std::to_string(trajectories.countMissing(markerIndex)) +
                    " missing samples; call fillGaps() first");
    }
    const int frames = trajectories.getNumFrames();
    if (frames < 4) {
        throw Error(trajectories.getSource() + ": marker '" + name +
                    "' needs at least 4 frames for a cubic spline");
    }
    SimTK::Vector x(frames);
    SimTK::Vector_<SimTK::Vec3> y(frames);
    const Eigen::Matrix3Xd& p = trajectories.getPositions_m(markerIndex);
    for (int j = 0; j < frames; ++j) {
        x[j] = trajectories.getTimes_s()[j];
        y[j] = toVec3(p.col(j));
    }
    m_spline = SimTK::SplineFitter<SimTK::Vec3>::fitForSmoothingParameter(3, x, y, 0.0).getSpline();
    m_start_s = x[0];
    m_end_s = x[frames - 1];
}

void MarkerTargetTrajectory::calcTarget(double time_s, Eigen::Vector3d& p, Eigen::Vector3d& v,
                                        Eigen::Vector3d& a) const {
    const bool outside = time_s < m_start_s || time_s > m_end_s;
    const double t = std::clamp(time_s, m_start_s, m_end_s);
    const SimTK::Vec3 pv = m_spline.calcValue(t);
    p = toEigen(pv);
    if (outside) {
        v.setZero();
        a.setZero();
        return;
    }
    const SimTK::Vec3 vv = m_spline.calcDerivative(1, t);
    const SimTK::Vec3 av = m_spline.calcDerivative(2, t);
    v = toEigen(vv);
    a = toEigen(av);
}

const Landmark& findLandmark(const std::vector<Landmark>& landmarks, const std::string& name,
                             const std::string& caller) {
    for (auto l = landmarks.rbegin(); l != landmarks.rend(); ++l)
        if (l->name == name)
            return *l;
    std::ostringstream msg;
    msg << caller << ": no landmark named '" << name << "' (landmarks:";
    for (const Landmark& l : landmarks)
        msg << " " << l.name;
    msg << ")";
    throw Error(msg.str());
}

std::vector<LandmarkTarget> makeMarkerTargets(
    const MarkerTrajectories& trajectories, const std::vector<Landmark>& landmarks,
    const std::vector<std::pair<std::string, std::string>>& pairs) {
    std::vector<LandmarkTarget> targets;
    for (const auto& [landmarkName, markerName] : pairs) {
        const Landmark* found = &findLandmark(landmarks, landmarkName, "makeMarkerTargets");
        const int k = trajectories.getMarkerIndex(markerName);  // throws for unknown markers
        LandmarkTarget t;
        t.landmark = *found;
        t.target = std::make_shared<MarkerTargetTrajectory>(trajectories, k);
        targets.push_back(std::move(t));
    }
    return targets;
}

}  // namespace shellmuscle
