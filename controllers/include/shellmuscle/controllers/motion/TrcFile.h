#pragma once
/// @file
/// Reader of motion-capture marker files in the `.trc` format (Motion Analysis; OpenSim's
/// marker format): five header lines, then one tab-separated row per frame.

#include <shellmuscle/controllers/motion/MarkerTrajectories.h>

#include <string>

namespace shellmuscle {

/// The values a `.trc` file declares in its header (line 3), kept as written.
struct TrcHeader {
    double dataRate_Hz = 0;
    double cameraRate_Hz = 0;
    int numFrames = 0;
    int numMarkers = 0;
    std::string units;  ///< "mm", "cm" or "m"
};

/// Reads `path` into marker trajectories in metres (positions scaled by the declared units).
/// Any number of markers; an empty or missing coordinate field makes that sample missing (NaN);
/// rows may be shorter than the header (trailing markers missing). The frame count and rate of
/// the result come from the data rows themselves, not from the header, so the two can be compared.
/// @throws shellmuscle::Error naming the file and line for unreadable files, unknown units,
/// malformed or non-finite numbers ("NaN", "inf"), a marker more than 100 m from the origin or a
/// time beyond 1e7 s (corrupt values, or wrong units), rows with too many fields, or a header
/// without marker names.
MarkerTrajectories readTrcFile(const std::string& path, TrcHeader* header = nullptr);

/// Reads a CSV marker file: a header `time,<name>_x,<name>_y,<name>_z,...` (any number of markers,
/// columns per marker in x, y, z order), then one row per frame with times in s and positions in
/// `unitScale_m` metres per file unit (1 for m, 1e-3 for mm). Empty fields are missing samples.
/// @throws shellmuscle::Error naming the file and line for malformed content, non-finite or
/// physically absurd values (as readTrcFile).
MarkerTrajectories readMarkerCsvFile(const std::string& path, double unitScale_m = 1.0);

}  // namespace shellmuscle
