#pragma once
/// @file
/// Plots of a run's per-step record as PNG and SVG, drawn with PLplot (cairo drivers).

#include <shellmuscle/controllers/loop/TrackingLog.h>

#include <string>
#include <vector>

namespace shellmuscle::app {

/// One curve of a plot.
struct PlotSeries {
    std::string label;
    std::vector<double> y;
};

/// Writes `<stem>.png` and `<stem>.svg`: the curves over `x` with axes, labels and a legend.
/// Non-finite values break a curve.
/// @throws shellmuscle::Error if PLplot cannot write a file, or with no curve or no point
void writeLinePlot(const std::string& stem, const std::string& title, const std::string& xLabel,
                   const std::string& yLabel, const std::vector<double>& x,
                   const std::vector<PlotSeries>& series);

/// The plots of a run in `directory` (stems; each as .png and .svg): landmark_error (mm per
/// landmark), activations (per muscle), gh_force (compression, shears, magnitude in N) and
/// gh_angle (deviation from the glenoid normal, deg), joint_angles (humerothoracic and
/// scapulothoracic ISB angles, deg). Columns the log lacks are left out. Returns the files
/// written, relative to `directory`.
std::vector<std::string> writeRunPlots(const TrackingLog& log, const std::string& directory);

}  // namespace shellmuscle::app
