#pragma once
/// @file
/// Second-order low-pass Butterworth filter and its zero-lag forward-backward application.

#include <Eigen/Dense>

namespace shellmuscle {

/// Biquad low-pass from the bilinear transform with frequency pre-warping (Butterworth, Q =
/// 1/sqrt2).
class ButterworthFilter {
public:
    /// @throws shellmuscle::Error unless 0 < cutoff_Hz < sampleRate_Hz / 2.
    ButterworthFilter(double cutoff_Hz, double sampleRate_Hz);

    /// Filters `x` forward then backward (filtfilt): no phase lag, squared magnitude response.
    /// The ends are padded by odd reflection (3 x 6 samples, or less for short signals) so that
    /// the start-up transients fall outside the data.
    Eigen::VectorXd filterForwardBackward(const Eigen::VectorXd& x) const;

    /// Magnitude of the single-pass response at `frequency_Hz`.
    double calcGain(double frequency_Hz) const;

private:
    Eigen::VectorXd filterOnce(const Eigen::VectorXd& x) const;
    double m_b[3];
    double m_a[3];
    double m_sampleRate_Hz;
};

}  // namespace shellmuscle
