#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/ButterworthFilter.h>

#include <cmath>
#include <complex>
#include <sstream>

namespace shellmuscle {

ButterworthFilter::ButterworthFilter(double cutoff_Hz, double sampleRate_Hz)
    : m_sampleRate_Hz(sampleRate_Hz) {
    if (!(sampleRate_Hz > 0) || !(cutoff_Hz > 0) || !(cutoff_Hz < 0.5 * sampleRate_Hz)) {
        std::ostringstream msg;
        msg << "ButterworthFilter: cut-off " << cutoff_Hz << " Hz must lie in (0, "
            << 0.5 * sampleRate_Hz << ") Hz for a sample rate of " << sampleRate_Hz << " Hz";
        throw Error(msg.str());
    }
    const double k = std::tan(M_PI * cutoff_Hz / sampleRate_Hz);
    const double q = std::sqrt(2.0);
    const double norm = 1.0 / (1.0 + q * k + k * k);
    m_b[0] = k * k * norm;
    m_b[1] = 2.0 * m_b[0];
    m_b[2] = m_b[0];
    m_a[0] = 1.0;
    m_a[1] = 2.0 * (k * k - 1.0) * norm;
    m_a[2] = (1.0 - q * k + k * k) * norm;
}

double ButterworthFilter::calcGain(double frequency_Hz) const {
    const std::complex<double> z = std::polar(1.0, -2.0 * M_PI * frequency_Hz / m_sampleRate_Hz);
    const std::complex<double> num = m_b[0] + m_b[1] * z + m_b[2] * z * z;
    const std::complex<double> den = m_a[0] + m_a[1] * z + m_a[2] * z * z;
    return std::abs(num / den);
}

Eigen::VectorXd ButterworthFilter::filterOnce(const Eigen::VectorXd& x) const {
    Eigen::VectorXd y(x.size());
    // start in steady state for the first value, which removes most of the start-up transient
    double x1 = x.size() ? x[0] : 0, x2 = x1, y1 = x1, y2 = x1;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        const double yi = m_b[0] * x[i] + m_b[1] * x1 + m_b[2] * x2 - m_a[1] * y1 - m_a[2] * y2;
        x2 = x1;
        x1 = x[i];
        y2 = y1;
        y1 = yi;
        y[i] = yi;
    }
    return y;
}

Eigen::VectorXd ButterworthFilter::filterForwardBackward(const Eigen::VectorXd& x) const {
    const Eigen::Index n = x.size();
    if (n < 2) {
        return x;
    }
    const Eigen::Index pad = std::min<Eigen::Index>(18, n - 1);
    Eigen::VectorXd ext(n + 2 * pad);
    for (Eigen::Index i = 0; i < pad; ++i) {
        ext[i] = 2.0 * x[0] - x[pad - i];
        ext[n + pad + i] = 2.0 * x[n - 1] - x[n - 2 - i];
    }
    ext.segment(pad, n) = x;
    Eigen::VectorXd forward = filterOnce(ext);
    Eigen::VectorXd backward = filterOnce(forward.reverse()).reverse();
    return backward.segment(pad, n);
}

}  // namespace shellmuscle
