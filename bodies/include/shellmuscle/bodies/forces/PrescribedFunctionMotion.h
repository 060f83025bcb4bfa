#pragma once
/// @file
/// Prescribes the coordinates of a mobilizer as functions of time.

#include <Simbody.h>

#include <memory>
#include <vector>

namespace shellmuscle {

/// Motion::Custom implementation: q_i(t) = f_i(t) for every coordinate of a mobilizer whose
/// q are its u (Pin, Slider, Bushing, ...), with q_dot = f'(t) and q_ddot = f''(t) from the
/// functions' derivatives. Used for the elbow flexion, which the motion data prescribe instead of
/// simulating the elbow muscles, and for an optional thorax motion.
class PrescribedFunctionMotion : public SimTK::Motion::Custom::Implementation {
public:
    /// @param functions one per coordinate, each of one argument (time, s), value in the
    /// coordinate's unit (rad or m); each must supply first and second derivatives.
    /// @throws shellmuscle::Error if empty, if one is null or takes other than one argument.
    explicit PrescribedFunctionMotion(
        std::vector<std::shared_ptr<const SimTK::Function>> functions);
    /// A single coordinate (e.g. a Pin).
    explicit PrescribedFunctionMotion(std::shared_ptr<const SimTK::Function> function)
        : PrescribedFunctionMotion(
              std::vector<std::shared_ptr<const SimTK::Function>>{std::move(function)}) {}

    Implementation* clone() const override { return new PrescribedFunctionMotion(*this); }
    SimTK::Motion::Level getLevel(const SimTK::State&) const override {
        return SimTK::Motion::Position;
    }
    void calcPrescribedPosition(const SimTK::State& state, int nq, SimTK::Real* q) const override;
    void calcPrescribedPositionDot(const SimTK::State& state, int nq,
                                   SimTK::Real* qdot) const override;
    void calcPrescribedPositionDotDot(const SimTK::State& state, int nq,
                                      SimTK::Real* qdotdot) const override;

private:
    void calcDerivative(const SimTK::State& state, int nq, int derivativeOrder,
                        SimTK::Real* out) const;

    std::vector<std::shared_ptr<const SimTK::Function>> m_functions;
};

}  // namespace shellmuscle
