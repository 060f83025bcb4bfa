#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/TrcFile.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace shellmuscle {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Physical ranges of marker data: a marker farther than this from the laboratory's origin, or a
// time beyond this, is a corrupt value or a file whose units are not what its header says.
constexpr double kMaxCoordinate_m = 100;
constexpr double kMaxTime_s = 1e7;

std::string trim(const std::string& s) {
    const size_t b = s.find_first_not_of(" \r\n");
    if (b == std::string::npos) {
        return "";
    }
    const size_t e = s.find_last_not_of(" \r\n");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line, char separator) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, separator)) {
        fields.push_back(trim(field));
    }
    if (!line.empty() && line.back() == separator) {
        fields.push_back("");
    }
    return fields;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
    throw Error(path + ":" + std::to_string(line) + ": " + what);
}

// a number, or NaN for an empty field
double parseNumber(const std::string& field, const std::string& path, int line,
                   const std::string& what) {
    if (field.empty()) {
        return kNaN;
    }
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(field.c_str(), &end);
    if (end == field.c_str() || *end != '\0' || errno == ERANGE) {
        fail(path, line, "cannot read " + what + " from '" + field + "'");
    }
    if (!std::isfinite(v)) {
        fail(path, line,
             "cannot read " + what + " from '" + field +
                 "' (not a finite number; a missing sample is an empty field)");
    }
    return v;
}

// A coordinate in file units, scaled to metres and checked against the physical range.
double parseCoordinate(const std::string& field, double scale_m, const std::string& path,
                       int line) {
    const double v = parseNumber(field, path, line, "a coordinate");
    if (std::abs(scale_m * v) > kMaxCoordinate_m) {
        std::ostringstream msg;
        msg << "coordinate " << field << " is " << scale_m * v << " m from the origin (at most "
            << kMaxCoordinate_m << " m: a corrupt value, or units other than the file declares?)";
        fail(path, line, msg.str());
    }
    return v;
}

// A time in s, finite and within the physical range (an empty field is missing: NaN).
double parseTime(const std::string& field, const std::string& path, int line) {
    const double t = parseNumber(field, path, line, "time");
    if (std::abs(t) > kMaxTime_s) {
        fail(path, line, "time " + field + " s is beyond the range of a recording");
    }
    return t;
}

// A count of the header (NumFrames, NumMarkers): an integer from 0 to a billion.
int parseCount(const std::string& field, const std::string& path, int line,
               const std::string& what) {
    const double v = parseNumber(field, path, line, what);
    if (!(v >= 0 && v <= 1e9) || v != std::floor(v)) {
        fail(path, line, what + " must be an integer from 0 to 1e9, got '" + field + "'");
    }
    return static_cast<int>(v);
}

double unitScale(const std::string& units, const std::string& path, int line) {
    if (units == "mm") {
        return 1e-3;
    }
    if (units == "cm") {
        return 1e-2;
    }
    if (units == "m") {
        return 1.0;
    }
    fail(path, line, "unknown units '" + units + "' (expected mm, cm or m)");
}

struct Table {
    std::vector<double> times;
    std::vector<std::vector<double>> coordinates;  // per frame, 3 per marker
};

MarkerTrajectories makeTrajectories(const std::vector<std::string>& names, const Table& table,
                                    double scale, const std::string& path) {
    const Eigen::Index frames = static_cast<Eigen::Index>(table.times.size());
    std::vector<Eigen::Matrix3Xd> positions(names.size(), Eigen::Matrix3Xd(3, frames));
    for (Eigen::Index j = 0; j < frames; ++j) {
        for (size_t k = 0; k < names.size(); ++k) {
            Eigen::Vector3d p;
            for (int r = 0; r < 3; ++r) {
                p[r] = table.coordinates[j][3 * k + r];
            }
            // a marker with any coordinate missing is missing
            positions[k].col(j) =
                p.allFinite() ? Eigen::Vector3d(scale * p) : Eigen::Vector3d::Constant(kNaN);
        }
    }
    Eigen::VectorXd times = Eigen::Map<const Eigen::VectorXd>(table.times.data(), frames);
    return MarkerTrajectories(names, times, std::move(positions), path);
}

}  // namespace

MarkerTrajectories readTrcFile(const std::string& path, TrcHeader* headerOut) {
    std::ifstream in(path);
    if (!in) {
        throw Error(path + ": cannot open the .trc file");
    }
    std::string lines[5];
    for (int i = 0; i < 5; ++i) {
        if (!std::getline(in, lines[i])) {
            fail(path, i + 1, "file ends inside the five header lines of a .trc file");
        }
    }
    if (split(lines[0], '\t').empty() || split(lines[0], '\t')[0] != "PathFileType") {
        fail(path, 1, "not a .trc file (the first line must start with PathFileType)");
    }
    // line 2 names the header values of line 3
    const std::vector<std::string> keys = split(lines[1], '\t');
    const std::vector<std::string> values = split(lines[2], '\t');
    TrcHeader header;
    bool haveUnits = false;
    for (size_t i = 0; i < keys.size() && i < values.size(); ++i) {
        const std::string& key = keys[i];
        if (key == "DataRate") {
            header.dataRate_Hz = parseNumber(values[i], path, 3, "DataRate");
        } else if (key == "CameraRate") {
            header.cameraRate_Hz = parseNumber(values[i], path, 3, "CameraRate");
        } else if (key == "NumFrames") {
            header.numFrames = parseCount(values[i], path, 3, "NumFrames");
        } else if (key == "NumMarkers") {
            header.numMarkers = parseCount(values[i], path, 3, "NumMarkers");
        } else if (key == "Units") {
            header.units = values[i];
            haveUnits = true;
        }
    }
    if (!haveUnits) {
        fail(path, 3, "no Units value in the header");
    }
    const double scale = unitScale(header.units, path, 3);

    // line 4: Frame#, Time, then each marker name followed by two empty fields
    const std::vector<std::string> nameFields = split(lines[3], '\t');
    if (nameFields.size() < 2 || nameFields[0] != "Frame#") {
        fail(path, 4, "expected 'Frame#<tab>Time<tab><marker names>'");
    }
    std::vector<std::string> names;
    for (size_t i = 2; i < nameFields.size(); ++i) {
        if (nameFields[i].empty()) {
            continue;
        }
        if ((i - 2) % 3 != 0) {
            fail(path, 4,
                 "marker name '" + nameFields[i] + "' is not in the first of its 3 columns");
        }
        names.push_back(nameFields[i]);
    }
    if (names.empty()) {
        fail(path, 4, "no marker names");
    }

    Table table;
    const size_t width = 2 + 3 * names.size();
    std::string line;
    int lineNumber = 5;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (trim(line).empty()) {
            continue;  // the blank line some writers put after the header, or at the end
        }
        std::vector<std::string> fields = split(line, '\t');
        while (fields.size() > width && fields.back().empty()) {
            fields.pop_back();
        }
        if (fields.size() > width) {
            fail(path, lineNumber,
                 std::to_string(fields.size()) + " fields for " + std::to_string(names.size()) +
                     " markers (at most " + std::to_string(width) + ")");
        }
        const double t = parseTime(fields.size() > 1 ? fields[1] : "", path, lineNumber);
        if (!std::isfinite(t)) {
            fail(path, lineNumber, "missing time");
        }
        std::vector<double> row(3 * names.size(), kNaN);
        for (size_t i = 2; i < fields.size(); ++i) {
            row[i - 2] = parseCoordinate(fields[i], scale, path, lineNumber);
        }
        if (!table.times.empty() && !(t > table.times.back())) {
            fail(path, lineNumber, "time " + fields[1] + " s does not increase");
        }
        table.times.push_back(t);
        table.coordinates.push_back(std::move(row));
    }
    if (table.times.empty()) {
        fail(path, lineNumber, "no data rows");
    }
    if (headerOut) {
        *headerOut = header;
    }
    return makeTrajectories(names, table, scale, path);
}

MarkerTrajectories readMarkerCsvFile(const std::string& path, double unitScale_m) {
    std::ifstream in(path);
    if (!in) {
        throw Error(path + ": cannot open the marker CSV file");
    }
    std::string line;
    if (!std::getline(in, line)) {
        fail(path, 1, "empty file");
    }
    const std::vector<std::string> columns = split(line, ',');
    if (columns.empty() || columns[0] != "time" || (columns.size() - 1) % 3 != 0 ||
        columns.size() < 4) {
        fail(path, 1, "expected a header 'time,<name>_x,<name>_y,<name>_z,...'");
    }
    std::vector<std::string> names;
    const char* axes[3] = {"_x", "_y", "_z"};
    for (size_t i = 1; i < columns.size(); i += 3) {
        const std::string& c = columns[i];
        if (c.size() < 3 || c.compare(c.size() - 2, 2, axes[0]) != 0) {
            fail(path, 1, "column '" + c + "' should be <name>_x");
        }
        const std::string name = c.substr(0, c.size() - 2);
        for (int r = 1; r < 3; ++r) {
            if (columns[i + r] != name + axes[r]) {
                fail(path, 1, "column '" + columns[i + r] + "' should be " + name + axes[r]);
            }
        }
        names.push_back(name);
    }
    Table table;
    int lineNumber = 1;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (trim(line).empty()) {
            continue;
        }
        const std::vector<std::string> fields = split(line, ',');
        if (fields.size() != columns.size()) {
            fail(path, lineNumber,
                 std::to_string(fields.size()) + " fields, expected " +
                     std::to_string(columns.size()));
        }
        const double t = parseTime(fields[0], path, lineNumber);
        if (!std::isfinite(t) || (!table.times.empty() && !(t > table.times.back()))) {
            fail(path, lineNumber, "missing or non-increasing time");
        }
        std::vector<double> row(fields.size() - 1);
        for (size_t i = 1; i < fields.size(); ++i) {
            row[i - 1] = parseCoordinate(fields[i], unitScale_m, path, lineNumber);
        }
        table.times.push_back(t);
        table.coordinates.push_back(std::move(row));
    }
    if (table.times.empty()) {
        fail(path, lineNumber, "no data rows");
    }
    return makeTrajectories(names, table, unitScale_m, path);
}

}  // namespace shellmuscle
