#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/MotFile.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace shellmuscle {

namespace {

// Times beyond this are corrupt values (the limit of the .trc and excitation readers, 116 days).
constexpr double kMaxTime_s = 1e7;

std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> fields;
    std::istringstream in(line);
    for (std::string f; in >> f;)
        fields.push_back(f);
    return fields;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

}  // namespace

int MotTable::findColumn(const std::string& label) const {
    for (size_t i = 0; i < labels.size(); ++i)
        if (labels[i] == label)
            return static_cast<int>(i);
    return -1;
}

MotTable readMotFile(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw Error(path + ": cannot open the motion file");
    MotTable table;
    table.path = path;
    std::string line;
    int lineNumber = 0;
    bool header = true;
    while (header && std::getline(in, line)) {
        ++lineNumber;
        const std::string l = lower(line);
        if (l.find("endheader") != std::string::npos) {
            header = false;
        } else if (l.rfind("indegrees", 0) == 0) {
            table.inDegrees = l.find("yes") != std::string::npos;
        }
    }
    if (header)
        throw Error(path + ": no 'endheader' line (not an OpenSim .mot/.sto file)");
    // the label row: the first non-empty line after the header
    std::vector<std::string> labels;
    while (labels.empty() && std::getline(in, line)) {
        ++lineNumber;
        labels = splitFields(line);
    }
    if (labels.empty() || lower(labels.front()) != "time")
        throw Error(path + ":" + std::to_string(lineNumber) +
                    ": expected a row of column labels starting with 'time'");
    table.labels.assign(labels.begin() + 1, labels.end());
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        ++lineNumber;
        const std::vector<std::string> fields = splitFields(line);
        if (fields.empty())
            continue;
        if (fields.size() != labels.size())
            throw Error(path + ":" + std::to_string(lineNumber) + ": " +
                        std::to_string(fields.size()) + " fields, the labels name " +
                        std::to_string(labels.size()));
        std::vector<double> row(fields.size());
        for (size_t i = 0; i < fields.size(); ++i) {
            size_t used = 0;
            try {
                row[i] = std::stod(fields[i], &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != fields[i].size())
                throw Error(path + ":" + std::to_string(lineNumber) + ": '" + fields[i] +
                            "' in column '" + labels[i] + "' is not a number");
            // a coordinate or time that is NaN or infinite would make every target of the run
            // non-finite; a storage file has no notation for a missing sample
            if (!std::isfinite(row[i]))
                throw Error(path + ":" + std::to_string(lineNumber) + ": '" + fields[i] +
                            "' in column '" + labels[i] + "' is not a finite number");
        }
        if (std::abs(row[0]) > kMaxTime_s)
            throw Error(path + ":" + std::to_string(lineNumber) + ": time " + fields[0] +
                        " s is beyond the range of a recording (1e7 s)");
        if (!rows.empty() && row[0] < rows.back()[0])
            throw Error(path + ":" + std::to_string(lineNumber) + ": time " + fields[0] +
                        " s is before the previous row's");
        rows.push_back(std::move(row));
    }
    table.times_s.resize(static_cast<Eigen::Index>(rows.size()));
    table.values.resize(static_cast<Eigen::Index>(rows.size()),
                        static_cast<Eigen::Index>(table.labels.size()));
    for (size_t r = 0; r < rows.size(); ++r) {
        table.times_s[static_cast<Eigen::Index>(r)] = rows[r][0];
        for (size_t c = 0; c < table.labels.size(); ++c)
            table.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
                rows[r][c + 1];
    }
    return table;
}

}  // namespace shellmuscle
