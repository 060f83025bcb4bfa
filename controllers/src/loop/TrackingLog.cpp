#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/loop/TrackingLog.h>

#include <cmath>
#include <fstream>
#include <iomanip>

namespace shellmuscle {

const char* toString(StepStatus status) {
    switch (status) {
        case StepStatus::Tracked:
            return "tracked";
        case StepStatus::Saturated:
            return "saturated";
        case StepStatus::SolverFailed:
            return "solver_failed";
        case StepStatus::Prescribed:
            return "prescribed";
    }
    return "unknown";
}

TrackingLog::TrackingLog(std::vector<std::string> landmarkNames,
                         std::vector<std::string> actuatorNames)
    : m_landmarkNames(std::move(landmarkNames)), m_actuatorNames(std::move(actuatorNames)) {}

double TrackingLog::calcError_m(size_t k, int l) const {
    const TrackingStep& s = m_steps.at(k);
    return (s.landmarks_G_m.segment<3>(3 * l) - s.targets_G_m.segment<3>(3 * l)).norm();
}

double TrackingLog::calcRmsError_m(int l, size_t firstStep) const {
    double sum = 0;
    int count = 0;
    for (size_t k = firstStep; k < m_steps.size(); ++k) {
        const double e = calcError_m(k, l);
        if (std::isfinite(e)) {
            sum += e * e;
            ++count;
        }
    }
    return count ? std::sqrt(sum / count) : std::nan("");
}

std::vector<std::string> TrackingLog::columnNames() const {
    std::vector<std::string> c;
    const char* axes[3] = {"_x", "_y", "_z"};
    for (const std::string& l : m_landmarkNames) {
        for (const char* a : axes) {
            c.push_back(l + a);
        }
        for (const char* a : axes) {
            c.push_back(l + "_target" + a);
        }
        c.push_back(l + "_error");
    }
    for (const std::string& n : m_actuatorNames) {
        c.push_back("excitation_" + n);
    }
    for (const std::string& n : m_actuatorNames) {
        c.push_back("activation_" + n);
    }
    c.insert(c.end(), m_extraNames.begin(), m_extraNames.end());
    c.insert(c.end(), {"status", "ipopt_iterations", "solve_ms", "residual_mps2"});
    return c;
}

std::vector<double> TrackingLog::row(const TrackingStep& s) const {
    std::vector<double> r;
    for (size_t l = 0; l < m_landmarkNames.size(); ++l) {
        for (int i = 0; i < 3; ++i) {
            r.push_back(s.landmarks_G_m[3 * l + i]);
        }
        for (int i = 0; i < 3; ++i) {
            r.push_back(s.targets_G_m[3 * l + i]);
        }
        r.push_back((s.landmarks_G_m.segment<3>(3 * l) - s.targets_G_m.segment<3>(3 * l)).norm());
    }
    for (Eigen::Index i = 0; i < s.excitations.size(); ++i) {
        r.push_back(s.excitations[i]);
    }
    for (Eigen::Index i = 0; i < s.activations.size(); ++i) {
        r.push_back(s.activations[i]);
    }
    for (size_t i = 0; i < m_extraNames.size(); ++i) {
        const Eigen::Index j = static_cast<Eigen::Index>(i);
        r.push_back(j < s.extraValues.size() ? s.extraValues[j] : std::nan(""));
    }
    r.push_back(static_cast<double>(static_cast<int>(s.status)));
    r.push_back(s.ipoptIterations);
    r.push_back(s.solveTime_ms);
    r.push_back(s.accelerationResidual_mps2);
    return r;
}

void TrackingLog::writeCsv(const std::string& path) const {
    std::ofstream out(path);
    if (!out) {
        throw Error(path + ": cannot write the tracking CSV");
    }
    const std::vector<std::string> names = columnNames();
    out << "time";
    for (const std::string& n : names) {
        out << "," << n;
    }
    out << "\n" << std::setprecision(10);
    const size_t statusColumn = names.size() - 4;
    for (const TrackingStep& s : m_steps) {
        const std::vector<double> r = row(s);
        out << s.time_s;
        for (size_t i = 0; i < r.size(); ++i) {
            out << ",";
            if (i == statusColumn) {
                out << toString(s.status);
            } else if (std::isfinite(r[i])) {
                out << r[i];
            }  // NaN (no target) as an empty field
        }
        out << "\n";
    }
    if (!out) {
        throw Error(path + ": writing the tracking CSV failed");
    }
}

void TrackingLog::writeSto(const std::string& path, const std::string& name) const {
    std::ofstream out(path);
    if (!out) {
        throw Error(path + ": cannot write the .sto file");
    }
    const std::vector<std::string> names = columnNames();
    out << name << "\nversion=1\nnRows=" << m_steps.size() << "\nnColumns=" << names.size() + 1
        << "\ninDegrees=no\nendheader\ntime";
    for (const std::string& n : names) {
        out << "\t" << n;
    }
    out << "\n" << std::setprecision(10);
    for (const TrackingStep& s : m_steps) {
        out << s.time_s;
        for (double v : row(s)) {
            out << "\t" << (std::isfinite(v) ? v : std::nan(""));
        }
        out << "\n";
    }
    if (!out) {
        throw Error(path + ": writing the .sto file failed");
    }
}

}  // namespace shellmuscle
