#pragma once
// Diagnostic trace of the generation solves of one muscle: with the environment variable
// SHELLMUSCLE_GENERATOR_TRACE set, every solve of the inflation, settling and release prints a
// line to stderr; otherwise nothing is printed. Private to the generation layer.

#include <shellmuscle/Error.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <string>

namespace shellmuscle {

class GenerationTrace {
public:
    explicit GenerationTrace(std::string muscleName);

    bool isOn() const { return m_on; }
    // One line "[generator] <muscle><format>" with printf arguments (nothing when off).
    void note(const char* format, ...) const __attribute__((format(printf, 2, 3)));
    // What a solve did.
    void report(const std::string& what, const ShellNewtonReport& r) const;
    // Why a solve failed.
    void failure(const std::string& what, const ConvergenceError& e) const;

private:
    std::string m_muscleName;
    bool m_on = false;
};

}  // namespace shellmuscle
