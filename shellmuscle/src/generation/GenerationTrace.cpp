#include "GenerationTrace.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace shellmuscle {

GenerationTrace::GenerationTrace(std::string muscleName)
    : m_muscleName(std::move(muscleName)),
      m_on(std::getenv("SHELLMUSCLE_GENERATOR_TRACE") != nullptr) {}

void GenerationTrace::note(const char* format, ...) const {
    if (!m_on)
        return;
    std::fprintf(stderr, "[generator] %s", m_muscleName.c_str());
    va_list args;
    va_start(args, format);
    std::vfprintf(stderr, format, args);
    va_end(args);
    std::fputc('\n', stderr);
}

void GenerationTrace::report(const std::string& what, const ShellNewtonReport& r) const {
    if (!m_on)
        return;
    std::fprintf(stderr,
                 "[generator] %s %s: %d it, %d load steps, %d halvings, %d line-search "
                 "cuts, %d shifted of %d factorisations, |r| %.3g / F %.3g\n",
                 m_muscleName.c_str(), what.c_str(), r.iterations, r.loadSteps, r.stepHalvings,
                 r.lineSearchCuts, r.shiftedFactorizations, r.factorizations, r.residualNorm,
                 r.forceScale);
}

void GenerationTrace::failure(const std::string& what, const ConvergenceError& e) const {
    if (m_on)
        std::fprintf(stderr, "[generator] %s %s FAILED: %s\n", m_muscleName.c_str(), what.c_str(),
                     e.what());
}

}  // namespace shellmuscle
