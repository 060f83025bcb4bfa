#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/forward/ForwardController.h>

#include "loop/ControlLoop.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace shellmuscle {

ExcitationTable::ExcitationTable(std::vector<std::string> names, Eigen::VectorXd times_s,
                                 Eigen::MatrixXd values)
    : m_names(std::move(names)), m_times_s(std::move(times_s)), m_values(std::move(values)) {
    if (m_values.rows() != static_cast<Eigen::Index>(m_names.size()) ||
        m_values.cols() != m_times_s.size() || m_times_s.size() < 1) {
        throw Error("ExcitationTable: needs one row of values per name and one column per time");
    }
    for (Eigen::Index j = 1; j < m_times_s.size(); ++j) {
        if (!(m_times_s[j] > m_times_s[j - 1])) {
            throw Error("ExcitationTable: times must increase (at " + std::to_string(m_times_s[j]) +
                        " s)");
        }
    }
    if (!m_values.allFinite() || m_values.minCoeff() < 0 || m_values.maxCoeff() > 1) {
        throw Error("ExcitationTable: excitations must lie in [0, 1]");
    }
}

ExcitationTable ExcitationTable::readCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw Error(path + ": cannot open the excitation table");
    }
    auto split = [](const std::string& line) {
        std::vector<std::string> f;
        std::string s;
        std::istringstream ss(line);
        while (std::getline(ss, s, ',')) {
            while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) {
                s.pop_back();
            }
            f.push_back(s);
        }
        return f;
    };
    std::string line;
    if (!std::getline(in, line)) {
        throw Error(path + ":1: empty file");
    }
    std::vector<std::string> header = split(line);
    if (header.size() < 2 || header[0] != "time") {
        throw Error(path + ":1: expected a header 'time,<actuator>,...'");
    }
    std::vector<std::string> names(header.begin() + 1, header.end());
    std::vector<double> times;
    std::vector<std::vector<double>> rows;
    int lineNumber = 1;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (line.find_first_not_of(" \r") == std::string::npos) {
            continue;
        }
        const std::vector<std::string> f = split(line);
        if (f.size() != header.size()) {
            throw Error(path + ":" + std::to_string(lineNumber) + ": " + std::to_string(f.size()) +
                        " fields, expected " + std::to_string(header.size()));
        }
        const std::string where = path + ":" + std::to_string(lineNumber) + ": ";
        std::vector<double> row;
        for (size_t c = 0; c < f.size(); ++c) {
            const std::string& field = f[c];
            char* end = nullptr;
            const double v = std::strtod(field.c_str(), &end);
            if (field.empty() || *end != '\0' || !std::isfinite(v)) {
                throw Error(where + "cannot read a finite number from '" + field + "' (column " +
                            header[c] + ")");
            }
            // an excitation is a fraction of full excitation; a time beyond 1e7 s is corrupt
            if (c == 0 ? !(std::abs(v) <= 1e7) : !(v >= 0 && v <= 1)) {
                throw Error(where + header[c] + " " + field + " is out of range (" +
                            (c == 0 ? "|time| <= 1e7 s" : "an excitation lies in [0, 1]") + ")");
            }
            row.push_back(v);
        }
        times.push_back(row[0]);
        rows.push_back(std::vector<double>(row.begin() + 1, row.end()));
    }
    Eigen::VectorXd t(times.size());
    Eigen::MatrixXd v(names.size(), times.size());
    for (size_t j = 0; j < times.size(); ++j) {
        t[j] = times[j];
        for (size_t i = 0; i < names.size(); ++i) {
            v(i, j) = rows[j][i];
        }
    }
    try {
        return ExcitationTable(names, t, v);
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
}

double ExcitationTable::calcExcitation(int c, double time_s) const {
    const Eigen::Index n = m_times_s.size();
    if (time_s <= m_times_s[0]) {
        return m_values(c, 0);
    }
    if (time_s >= m_times_s[n - 1]) {
        return m_values(c, n - 1);
    }
    const Eigen::Index j =
        std::upper_bound(m_times_s.data(), m_times_s.data() + n, time_s) - m_times_s.data();
    const double s = (time_s - m_times_s[j - 1]) / (m_times_s[j] - m_times_s[j - 1]);
    return (1.0 - s) * m_values(c, j - 1) + s * m_values(c, j);
}

ForwardController::ForwardController(const SimTK::MultibodySystem& system,
                                     const ActuatorModel& actuators, ExcitationTable table,
                                     std::vector<Landmark> recordedLandmarks, double rate_Hz,
                                     double integratorAccuracy)
    : m_system(system),
      m_actuators(actuators),
      m_table(std::move(table)),
      m_columnOfActuator(actuators.getNumActuators(), -1),
      m_landmarks(std::move(recordedLandmarks)),
      m_rate_Hz(rate_Hz),
      m_accuracy(integratorAccuracy) {
    ControlLoop::checkSettings("ForwardController", rate_Hz, integratorAccuracy);
    for (size_t c = 0; c < m_table.getNames().size(); ++c) {
        bool found = false;
        for (int i = 0; i < actuators.getNumActuators(); ++i) {
            if (actuators.getActuatorName(i) == m_table.getNames()[c]) {
                m_columnOfActuator[i] = static_cast<int>(c);
                found = true;
            }
        }
        if (!found) {
            throw Error("ForwardController: excitation table column '" + m_table.getNames()[c] +
                        "' names no actuator of the model");
        }
    }
}

void ForwardController::setMaxBodyAngularSpeed(double maxAngularSpeed_radps) {
    ControlLoop::checkMaxBodyAngularSpeed("ForwardController", maxAngularSpeed_radps);
    m_maxAngularSpeed_radps = maxAngularSpeed_radps;
}

ControlRunResult ForwardController::run(SimTK::State& state, double endTime_s) {
    std::vector<std::string> names;
    for (const Landmark& l : m_landmarks) {
        names.push_back(l.name);
    }
    const SimTK::SimbodyMatterSubsystem& matter = m_system.getMatterSubsystem();
    const int n = m_actuators.getNumActuators();
    Eigen::VectorXd e(n);
    auto step = [&](SimTK::State& s, double) {
        TrackingStep r;
        r.time_s = s.getTime();
        r.status = StepStatus::Prescribed;
        for (int i = 0; i < n; ++i) {
            e[i] = m_columnOfActuator[i] < 0
                       ? 0.0
                       : m_table.calcExcitation(m_columnOfActuator[i], r.time_s);
        }
        m_actuators.setExcitations(s, e);
        m_system.realize(s, SimTK::Stage::Position);
        const int L = static_cast<int>(m_landmarks.size());
        r.landmarks_G_m.resize(3 * L);
        r.targets_G_m = Eigen::VectorXd::Constant(3 * L, std::nan(""));
        for (int l = 0; l < L; ++l) {
            const SimTK::Vec3 p = matter.getMobilizedBody(m_landmarks[l].body)
                                      .findStationLocationInGround(s, m_landmarks[l].p_BL_m);
            for (int k = 0; k < 3; ++k) {
                r.landmarks_G_m[3 * l + k] = p[k];
            }
        }
        r.excitations = e;
        m_actuators.getActivations(s, r.activations);
        return r;
    };
    ControlLoop loop(m_system, m_actuators, m_rate_Hz, m_accuracy);
    loop.setBodyNames(m_bodyNames);
    loop.setMaxBodyAngularSpeed(m_maxAngularSpeed_radps);
    loop.setIntegrator(m_integrator);
    return loop.run(state, endTime_s, std::move(names), step, [](const ControlEvent&, int) {});
}

}  // namespace shellmuscle
