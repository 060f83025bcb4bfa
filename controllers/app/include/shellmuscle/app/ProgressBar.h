#pragma once
/// @file
/// Progress of a long run on a terminal: simulated time, wall time, estimated time left and
/// saturated steps so far.

#include <chrono>
#include <ostream>
#include <string>

namespace shellmuscle::app {

/// On a terminal the bar redraws one line in place ("\r", at most every redrawInterval_s);
/// otherwise (a log file, a pipe, CI) a full line is printed every lineInterval_s. The estimate
/// of the time left is the wall time so far scaled by the simulated time still to go.
class ProgressBar {
public:
    struct Options {
        bool terminal = false;          ///< redraw in place (e.g. isatty(fileno(stderr)))
        double redrawInterval_s = 0.2;  ///< terminal: shortest time between redraws (s)
        double lineInterval_s = 5;      ///< not a terminal: time between lines (s)
        int width = 30;                 ///< characters of the bar
    };

    /// @param total_s simulated time of the whole run (s, > 0)
    ProgressBar(std::ostream& out, std::string label, double total_s, const Options& options);

    /// The run has reached simulated time t_s with `saturated` saturated steps so far; draws if
    /// the interval since the last drawing has passed.
    void update(double t_s, int saturated);
    /// Draws the final state and ends the line.
    void finish(double t_s, int saturated, bool completed);

    /// The text of one drawing (for tests): label, bar, t / total s, wall, ETA, saturated.
    std::string format(double t_s, int saturated, double wall_s) const;

private:
    double calcWall_s() const;

    std::ostream& m_out;
    std::string m_label;
    double m_total_s;
    Options m_options;
    std::chrono::steady_clock::time_point m_start;
    double m_lastDraw_s = -1e300;
    bool m_drawn = false;
};

/// Whether the standard error stream is a terminal.
bool isStderrTerminal();

}  // namespace shellmuscle::app
