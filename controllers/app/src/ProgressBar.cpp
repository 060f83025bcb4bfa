#include <shellmuscle/app/ProgressBar.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace shellmuscle::app {

namespace {
std::string formatDuration(double s) {
    if (!std::isfinite(s) || s < 0)
        return "--";
    std::ostringstream o;
    const long total = std::lround(s);
    if (total >= 3600)
        o << total / 3600 << "h" << (total % 3600) / 60 << "m";
    else if (total >= 60)
        o << total / 60 << "m" << total % 60 << "s";
    else
        o << total << "s";
    return o.str();
}
}  // namespace

ProgressBar::ProgressBar(std::ostream& out, std::string label, double total_s,
                         const Options& options)
    : m_out(out),
      m_label(std::move(label)),
      m_total_s(total_s > 0 ? total_s : 1),
      m_options(options),
      m_start(std::chrono::steady_clock::now()) {}

double ProgressBar::calcWall_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
}

std::string ProgressBar::format(double t_s, int saturated, double wall_s) const {
    const double f = std::clamp(t_s / m_total_s, 0.0, 1.0);
    const int filled = static_cast<int>(std::lround(f * m_options.width));
    std::ostringstream o;
    o.setf(std::ios::fixed);
    o.precision(2);
    o << m_label << " [" << std::string(filled, '#') << std::string(m_options.width - filled, '.')
      << "] " << t_s << " / " << m_total_s << " s simulated, wall " << formatDuration(wall_s)
      << ", ETA " << (f > 0 ? formatDuration(wall_s * (1 - f) / f) : std::string("--"))
      << ", saturated " << saturated;
    return o.str();
}

void ProgressBar::update(double t_s, int saturated) {
    const double wall = calcWall_s();
    const double interval =
        m_options.terminal ? m_options.redrawInterval_s : m_options.lineInterval_s;
    if (wall - m_lastDraw_s < interval)
        return;
    m_lastDraw_s = wall;
    if (m_options.terminal)
        m_out << "\r" << format(t_s, saturated, wall) << "\x1b[K" << std::flush;
    else
        m_out << format(t_s, saturated, wall) << "\n" << std::flush;
    m_drawn = true;
}

void ProgressBar::finish(double t_s, int saturated, bool completed) {
    const std::string text =
        format(t_s, saturated, calcWall_s()) + (completed ? ", done" : ", STOPPED");
    if (m_options.terminal)
        m_out << "\r" << text << "\x1b[K\n" << std::flush;
    else
        m_out << text << "\n" << std::flush;
}

bool isStderrTerminal() {
    return isatty(fileno(stderr)) != 0;
}

}  // namespace shellmuscle::app
