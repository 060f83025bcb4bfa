#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/PrescribedFunctionMotion.h>

#include <cmath>
#include <utility>

namespace shellmuscle {

PrescribedFunctionMotion::PrescribedFunctionMotion(std::shared_ptr<const SimTK::Function> function)
    : m_function(std::move(function)) {
    if (!m_function)
        throw Error("PrescribedFunctionMotion: no function given");
    if (m_function->getArgumentSize() != 1)
        throw Error(
            "PrescribedFunctionMotion: the function must take one argument (time), it "
            "takes " +
            std::to_string(m_function->getArgumentSize()));
}

double PrescribedFunctionMotion::evaluate(const SimTK::State& state, int nq,
                                          int derivativeOrder) const {
    if (nq != 1)
        throw Error("PrescribedFunctionMotion: the mobilizer has " + std::to_string(nq) +
                    " coordinates, expected 1");
    // A Vector view on a stack value avoids a heap allocation per evaluation.
    const double t = state.getTime();
    const SimTK::Vector x(1, &t, true);
    double value = 0;
    if (derivativeOrder == 0) {
        value = m_function->calcValue(x);
    } else {
        static const SimTK::Array_<int> kFirst(1, 0), kSecond(2, 0);
        value = m_function->calcDerivative(derivativeOrder == 1 ? kFirst : kSecond, x);
    }
    if (!std::isfinite(value))
        throw Error("PrescribedFunctionMotion: the function is not finite at t = " +
                    std::to_string(t) + " s");
    return value;
}

void PrescribedFunctionMotion::calcPrescribedPosition(const SimTK::State& state, int nq,
                                                      SimTK::Real* q) const {
    q[0] = evaluate(state, nq, 0);
}

void PrescribedFunctionMotion::calcPrescribedPositionDot(const SimTK::State& state, int nq,
                                                         SimTK::Real* qdot) const {
    qdot[0] = evaluate(state, nq, 1);
}

void PrescribedFunctionMotion::calcPrescribedPositionDotDot(const SimTK::State& state, int nq,
                                                            SimTK::Real* qdotdot) const {
    qdotdot[0] = evaluate(state, nq, 2);
}

}  // namespace shellmuscle
