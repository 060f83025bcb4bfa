#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/ButterworthFilter.h>
#include <shellmuscle/controllers/motion/MarkerTrajectories.h>

#include <cmath>
#include <set>
#include <sstream>

namespace shellmuscle {

namespace {
bool isValid(const Eigen::Matrix3Xd& p, Eigen::Index j) {
    return p.col(j).allFinite();
}
}  // namespace

MarkerTrajectories::MarkerTrajectories(std::vector<std::string> names, Eigen::VectorXd times_s,
                                       std::vector<Eigen::Matrix3Xd> positions_m,
                                       std::string source)
    : m_names(std::move(names)),
      m_times_s(std::move(times_s)),
      m_positions(std::move(positions_m)),
      m_source(std::move(source)) {
    const std::string where = m_source.empty() ? "marker data" : m_source;
    if (m_names.size() != m_positions.size()) {
        throw Error(where + ": " + std::to_string(m_names.size()) + " marker names but " +
                    std::to_string(m_positions.size()) + " trajectories");
    }
    std::set<std::string> seen;
    for (size_t k = 0; k < m_names.size(); ++k) {
        if (!seen.insert(m_names[k]).second) {
            throw Error(where + ": marker name '" + m_names[k] + "' appears twice");
        }
        if (m_positions[k].cols() != m_times_s.size()) {
            throw Error(where + ": marker '" + m_names[k] + "' has " +
                        std::to_string(m_positions[k].cols()) + " samples for " +
                        std::to_string(m_times_s.size()) + " times");
        }
    }
    for (Eigen::Index j = 1; j < m_times_s.size(); ++j) {
        if (!(m_times_s[j] > m_times_s[j - 1])) {
            std::ostringstream msg;
            msg << where << ": times must increase (frame " << j << " at " << m_times_s[j]
                << " s follows " << m_times_s[j - 1] << " s)";
            throw Error(msg.str());
        }
    }
}

double MarkerTrajectories::calcSampleRate_Hz() const {
    return m_times_s.size() < 2 ? 0.0 : 1.0 / (m_times_s[1] - m_times_s[0]);
}

bool MarkerTrajectories::hasMarker(const std::string& name) const {
    for (const std::string& n : m_names) {
        if (n == name) {
            return true;
        }
    }
    return false;
}

int MarkerTrajectories::getMarkerIndex(const std::string& name) const {
    for (size_t k = 0; k < m_names.size(); ++k) {
        if (m_names[k] == name) {
            return static_cast<int>(k);
        }
    }
    std::ostringstream msg;
    msg << (m_source.empty() ? "marker data" : m_source) << ": no marker named '" << name
        << "' (markers:";
    for (const std::string& n : m_names) {
        msg << " " << n;
    }
    msg << ")";
    throw Error(msg.str());
}

int MarkerTrajectories::countMissing(int k) const {
    int missing = 0;
    for (Eigen::Index j = 0; j < m_positions.at(k).cols(); ++j) {
        missing += isValid(m_positions[k], j) ? 0 : 1;
    }
    return missing;
}

int MarkerTrajectories::fillGaps() {
    int filled = 0;
    const Eigen::Index frames = m_times_s.size();
    for (size_t k = 0; k < m_positions.size(); ++k) {
        Eigen::Matrix3Xd& p = m_positions[k];
        Eigen::Index previous = -1;  // last valid frame
        for (Eigen::Index j = 0; j <= frames; ++j) {
            if (j < frames && !isValid(p, j)) {
                continue;
            }
            // frames previous+1 .. j-1 are missing
            for (Eigen::Index g = previous + 1; g < j; ++g) {
                if (previous < 0 && j == frames) {
                    throw Error((m_source.empty() ? "marker data" : m_source) + ": marker '" +
                                m_names[k] + "' has no valid sample");
                }
                if (previous < 0) {
                    p.col(g) = p.col(j);
                } else if (j == frames) {
                    p.col(g) = p.col(previous);
                } else {
                    const double s =
                        (m_times_s[g] - m_times_s[previous]) / (m_times_s[j] - m_times_s[previous]);
                    p.col(g) = (1.0 - s) * p.col(previous) + s * p.col(j);
                }
                ++filled;
            }
            previous = j;
        }
    }
    return filled;
}

void MarkerTrajectories::lowPassFilter(double cutoff_Hz) {
    const Eigen::Index frames = m_times_s.size();
    if (frames < 3) {
        return;
    }
    const double dt = m_times_s[1] - m_times_s[0];
    for (Eigen::Index j = 2; j < frames; ++j) {
        if (std::abs((m_times_s[j] - m_times_s[j - 1]) - dt) > 1e-6 * dt + 1e-9) {
            std::ostringstream msg;
            msg << (m_source.empty() ? "marker data" : m_source)
                << ": low-pass filtering needs a uniform sample rate (step at frame " << j
                << " differs)";
            throw Error(msg.str());
        }
    }
    const ButterworthFilter filter(cutoff_Hz, 1.0 / dt);
    for (size_t k = 0; k < m_positions.size(); ++k) {
        if (countMissing(static_cast<int>(k)) > 0) {
            throw Error((m_source.empty() ? "marker data" : m_source) + ": marker '" + m_names[k] +
                        "' has missing samples; call fillGaps() before lowPassFilter()");
        }
        for (int r = 0; r < 3; ++r) {
            const Eigen::VectorXd row = m_positions[k].row(r).transpose();
            m_positions[k].row(r) = filter.filterForwardBackward(row).transpose();
        }
    }
}

void MarkerTrajectories::transform(const Eigen::Matrix3d& R, const Eigen::Vector3d& p_offset_m) {
    for (Eigen::Matrix3Xd& p : m_positions) {
        p = (R * p).colwise() + p_offset_m;  // NaN columns stay NaN
    }
}

}  // namespace shellmuscle
