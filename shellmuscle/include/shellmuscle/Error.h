#pragma once
/// @file
/// The exception type of shellmuscle: every error the library reports is a shellmuscle::Error whose
/// message names what was wrong and where (file and line, muscle, body, time).

#include <stdexcept>
#include <string>

namespace shellmuscle {

/// Thrown for invalid input (malformed files, bad parameters) and failed computations
/// (non-converging solves). The message is meant for the user and says where the problem is.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Thrown when an iterative solve does not converge; the solver's previous state is kept.
class ConvergenceError : public Error {
public:
    ConvergenceError(const std::string& message, int iterations, double residualNorm)
        : Error(message), m_iterations(iterations), m_residualNorm(residualNorm) {}
    /// Newton iterations spent before giving up.
    int getIterations() const { return m_iterations; }
    /// Norm of the residual when the solver gave up (units of the residual, N for forces).
    double getResidualNorm() const { return m_residualNorm; }

private:
    int m_iterations;
    double m_residualNorm;
};

}  // namespace shellmuscle
