#pragma once
/// @file
/// Prescribes the single coordinate of a one-dof mobilizer as a function of time.

#include <Simbody.h>

#include <memory>

namespace shellmuscle {

/// Motion::Custom implementation: q(t) = f(t) for a mobilizer with one q (Pin, Slider), with
/// q_dot = f'(t) and q_ddot = f''(t) from the function's derivatives. Used for the elbow
/// flexion, which the motion data prescribe instead of simulating the elbow muscles.
class PrescribedFunctionMotion : public SimTK::Motion::Custom::Implementation {
public:
    /// @param function one argument (time, s), value in the coordinate's unit (rad for a Pin);
    /// must supply first and second derivatives. @throws shellmuscle::Error if null or if its
    /// argument size is not 1.
    explicit PrescribedFunctionMotion(std::shared_ptr<const SimTK::Function> function);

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
    double evaluate(const SimTK::State& state, int nq, int derivativeOrder) const;

    std::shared_ptr<const SimTK::Function> m_function;
};

}  // namespace shellmuscle
