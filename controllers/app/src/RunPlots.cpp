#include <shellmuscle/Error.h>
#include <shellmuscle/app/RunPlots.h>

#include <plplot/plplot.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>

namespace shellmuscle::app {

namespace {

// a palette that stays apart on white (Okabe-Ito, then darker shades)
constexpr std::array<std::array<int, 3>, 10> kColours = {{{0, 114, 178},
                                                          {213, 94, 0},
                                                          {0, 158, 115},
                                                          {204, 121, 167},
                                                          {230, 159, 0},
                                                          {86, 180, 233},
                                                          {120, 120, 120},
                                                          {0, 0, 0},
                                                          {150, 50, 50},
                                                          {50, 50, 150}}};

void drawPlot(const std::string& device, const std::string& path, const std::string& title,
              const std::string& xLabel, const std::string& yLabel, const std::vector<double>& x,
              const std::vector<PlotSeries>& series) {
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
    double ymin = xmin, ymax = -xmin;
    for (double v : x) {
        xmin = std::min(xmin, v);
        xmax = std::max(xmax, v);
    }
    for (const PlotSeries& s : series)
        for (double v : s.y)
            if (std::isfinite(v)) {
                ymin = std::min(ymin, v);
                ymax = std::max(ymax, v);
            }
    if (!std::isfinite(ymin)) {
        ymin = 0;
        ymax = 1;
    }
    if (xmax <= xmin)
        xmax = xmin + 1;
    const double margin = ymax > ymin ? 0.05 * (ymax - ymin) : std::max(1.0, std::abs(ymax));
    ymin -= margin;
    ymax += margin;

    plsdev(device.c_str());
    plsfnam(path.c_str());
    plspage(0, 0, 960, 600, 0, 0);
    plscolbg(255, 255, 255);
    plscmap0n(16);
    plinit();
    plscol0(1, 0, 0, 0);
    plcol0(1);
    plenv(xmin, xmax, ymin, ymax, 0, 2);  // box, ticks, grid
    pllab(xLabel.c_str(), yLabel.c_str(), title.c_str());
    const int n = static_cast<int>(series.size());
    std::vector<PLINT> optArray(n, PL_LEGEND_LINE), colours(n), styles(n, 1);
    std::vector<PLFLT> widths(n, 2.0);
    std::vector<const char*> texts(n);
    for (int i = 0; i < n; ++i) {
        const std::array<int, 3>& c = kColours[i % kColours.size()];
        plscol0(2 + i % 14, c[0], c[1], c[2]);
        colours[i] = 2 + i % 14;
        texts[i] = series[i].label.c_str();
        plcol0(colours[i]);
        plwidth(2.0);
        // a curve broken where values are not finite
        std::vector<PLFLT> px, py;
        auto flush = [&]() {
            if (px.size() > 1)
                plline(static_cast<PLINT>(px.size()), px.data(), py.data());
            px.clear();
            py.clear();
        };
        const size_t m = std::min(x.size(), series[i].y.size());
        for (size_t k = 0; k < m; ++k) {
            if (std::isfinite(series[i].y[k])) {
                px.push_back(x[k]);
                py.push_back(series[i].y[k]);
            } else {
                flush();
            }
        }
        flush();
    }
    plwidth(1.0);
    PLFLT legendWidth = 0, legendHeight = 0;
    std::vector<PLINT> textColours(n, 1);
    pllegend(&legendWidth, &legendHeight, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             PL_POSITION_RIGHT | PL_POSITION_TOP | PL_POSITION_INSIDE, 0.02, 0.02, 0.08, 0, 1, 1, 0,
             0, n, optArray.data(), 1.0, 0.8, 2.0, 0.0, textColours.data(), texts.data(), nullptr,
             nullptr, nullptr, nullptr, colours.data(), styles.data(), widths.data(), nullptr,
             nullptr, nullptr, nullptr);
    plend();
    if (!std::filesystem::exists(path) || std::filesystem::file_size(path) == 0)
        throw Error(path + ": PLplot (" + device + ") did not write the plot");
}

std::vector<double> column(const TrackingLog& log, const std::string& name) {
    const std::vector<std::string>& extra = log.getExtraColumnNames();
    const auto it = std::find(extra.begin(), extra.end(), name);
    std::vector<double> v;
    if (it == extra.end())
        return v;
    const Eigen::Index j = it - extra.begin();
    for (const TrackingStep& s : log.getSteps())
        v.push_back(j < s.extraValues.size() ? s.extraValues[j] : std::nan(""));
    return v;
}

}  // namespace

void writeLinePlot(const std::string& stem, const std::string& title, const std::string& xLabel,
                   const std::string& yLabel, const std::vector<double>& x,
                   const std::vector<PlotSeries>& series) {
    if (series.empty() || x.empty())
        throw Error(stem + ": a plot needs at least one curve and one point");
    drawPlot("pngcairo", stem + ".png", title, xLabel, yLabel, x, series);
    drawPlot("svgcairo", stem + ".svg", title, xLabel, yLabel, x, series);
}

std::vector<std::string> writeRunPlots(const TrackingLog& log, const std::string& directory) {
    std::filesystem::create_directories(directory);
    std::vector<std::string> files;
    std::vector<double> t;
    for (const TrackingStep& s : log.getSteps())
        t.push_back(s.time_s);
    if (t.empty())
        return files;
    auto plot = [&](const std::string& stem, const std::string& title, const std::string& yLabel,
                    const std::vector<PlotSeries>& series) {
        std::vector<PlotSeries> present;
        for (const PlotSeries& s : series)
            if (!s.y.empty())
                present.push_back(s);
        if (present.empty())
            return;
        writeLinePlot(directory + "/" + stem, title, "time (s)", yLabel, t, present);
        files.push_back(stem + ".png");
        files.push_back(stem + ".svg");
    };
    std::vector<PlotSeries> errors;
    for (size_t l = 0; l < log.getLandmarkNames().size(); ++l) {
        PlotSeries s{log.getLandmarkNames()[l], {}};
        for (size_t k = 0; k < log.getSteps().size(); ++k)
            s.y.push_back(1e3 * log.calcError_m(k, static_cast<int>(l)));
        errors.push_back(s);
    }
    plot("landmark_error", "Landmark distance from its target", "error (mm)", errors);
    std::vector<PlotSeries> activations;
    for (size_t m = 0; m < log.getActuatorNames().size(); ++m) {
        PlotSeries s{log.getActuatorNames()[m], {}};
        for (const TrackingStep& step : log.getSteps())
            s.y.push_back(step.activations[static_cast<Eigen::Index>(m)]);
        activations.push_back(s);
    }
    plot("activations", "Muscle activations", "activation", activations);
    plot("gh_force", "Glenohumeral force on the humerus, glenoid axes", "force (N)",
         {{"magnitude", column(log, "gh_force_N")},
          {"compression", column(log, "gh_compression_N")},
          {"superior shear", column(log, "gh_shear_superior_N")},
          {"anterior shear", column(log, "gh_shear_anterior_N")}});
    plot("gh_angle", "Glenohumeral force: angle to the glenoid normal", "angle (deg)",
         {{"angle", column(log, "gh_angle_deg")}});
    plot("joint_angles", "Humerothoracic and scapulothoracic angles (ISB)", "angle (deg)",
         {{"humerus plane of elevation", column(log, "humerus_plane_of_elevation_deg")},
          {"humerus elevation", column(log, "humerus_elevation_deg")},
          {"humerus axial rotation", column(log, "humerus_axial_rotation_deg")},
          {"scapula protraction", column(log, "scapula_protraction_deg")},
          {"scapula lateral rotation", column(log, "scapula_lateral_rotation_deg")},
          {"scapula tilt", column(log, "scapula_tilt_deg")}});
    return files;
}

}  // namespace shellmuscle::app
