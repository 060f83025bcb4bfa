#pragma once
/// @file
/// Sampled 3-D marker trajectories (motion capture) in metres, with missing samples as NaN.

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace shellmuscle {

/// Marker positions at increasing sample times. positions[k] is 3 x F (m) for marker k over the F
/// frames; a missing sample is NaN in all three rows. Frame of the positions: the lab frame of the
/// file until transform() maps them into the model's ground frame.
class MarkerTrajectories {
public:
    MarkerTrajectories() = default;
    /// @throws shellmuscle::Error when sizes disagree, names repeat or times do not increase.
    MarkerTrajectories(std::vector<std::string> names, Eigen::VectorXd times_s,
                       std::vector<Eigen::Matrix3Xd> positions_m, std::string source = "");

    int getNumMarkers() const { return static_cast<int>(m_names.size()); }
    int getNumFrames() const { return static_cast<int>(m_times_s.size()); }
    const std::vector<std::string>& getMarkerNames() const { return m_names; }
    const Eigen::VectorXd& getTimes_s() const { return m_times_s; }
    /// Where the data came from (file name), used in error messages.
    const std::string& getSource() const { return m_source; }
    /// Sample rate from the first two times (Hz); 0 with fewer than two frames.
    double calcSampleRate_Hz() const;

    /// Index of `name`; @throws shellmuscle::Error naming the source and the known markers.
    int getMarkerIndex(const std::string& name) const;
    bool hasMarker(const std::string& name) const;
    /// 3 x F positions of marker k (m).
    const Eigen::Matrix3Xd& getPositions_m(int k) const { return m_positions.at(k); }
    /// Number of missing (NaN) samples of marker k.
    int countMissing(int k) const;

    /// Fills interior gaps by linear interpolation in time and leading/trailing gaps by the
    /// nearest valid sample; returns the number of samples filled.
    /// @throws shellmuscle::Error when a marker has no valid sample at all.
    int fillGaps();
    /// Zero-lag low-pass: a 2nd-order Butterworth filter run forward and backward (4th order
    /// overall, cut-off `cutoff_Hz` at -6 dB). Needs gap-free data (fillGaps() first).
    /// @throws shellmuscle::Error for missing samples, a cut-off outside (0, rate/2) or a
    /// non-uniform sample rate.
    void lowPassFilter(double cutoff_Hz);
    /// p <- R p + p_offset for every sample (a rigid registration into the model's frame).
    void transform(const Eigen::Matrix3d& R, const Eigen::Vector3d& p_offset_m);

private:
    std::vector<std::string> m_names;
    Eigen::VectorXd m_times_s;
    std::vector<Eigen::Matrix3Xd> m_positions;
    std::string m_source;
};

}  // namespace shellmuscle
