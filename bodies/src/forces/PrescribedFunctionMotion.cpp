#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/PrescribedFunctionMotion.h>

#include <cmath>
#include <utility>

namespace shellmuscle {

PrescribedFunctionMotion::PrescribedFunctionMotion(
    std::vector<std::shared_ptr<const SimTK::Function>> functions)
    : m_functions(std::move(functions)) {
    if (m_functions.empty())
        throw Error("PrescribedFunctionMotion: no function given");
    for (std::size_t i = 0; i < m_functions.size(); ++i) {
        if (!m_functions[i])
            throw Error("PrescribedFunctionMotion: function " + std::to_string(i) + " is null");
        if (m_functions[i]->getArgumentSize() != 1)
            throw Error("PrescribedFunctionMotion: function " + std::to_string(i) +
                        " must take one argument (time), it takes " +
                        std::to_string(m_functions[i]->getArgumentSize()));
    }
}

void PrescribedFunctionMotion::calcDerivative(const SimTK::State& state, int nq,
                                              int derivativeOrder, SimTK::Real* out) const {
    if (nq != static_cast<int>(m_functions.size()))
        throw Error("PrescribedFunctionMotion: the mobilizer has " + std::to_string(nq) +
                    " coordinates but " + std::to_string(m_functions.size()) +
                    " functions are given");
    // A Vector view on a stack value avoids a heap allocation per evaluation.
    const double t = state.getTime();
    const SimTK::Vector x(1, &t, true);
    static const SimTK::Array_<int> kFirst(1, 0), kSecond(2, 0);
    for (int i = 0; i < nq; ++i) {
        const SimTK::Function& f = *m_functions[i];
        const double value = derivativeOrder == 0   ? f.calcValue(x)
                             : derivativeOrder == 1 ? f.calcDerivative(kFirst, x)
                                                    : f.calcDerivative(kSecond, x);
        if (!std::isfinite(value))
            throw Error("PrescribedFunctionMotion: function " + std::to_string(i) +
                        " is not finite at t = " + std::to_string(t) + " s");
        out[i] = value;
    }
}

void PrescribedFunctionMotion::calcPrescribedPosition(const SimTK::State& state, int nq,
                                                      SimTK::Real* q) const {
    calcDerivative(state, nq, 0, q);
}

void PrescribedFunctionMotion::calcPrescribedPositionDot(const SimTK::State& state, int nq,
                                                         SimTK::Real* qdot) const {
    calcDerivative(state, nq, 1, qdot);
}

void PrescribedFunctionMotion::calcPrescribedPositionDotDot(const SimTK::State& state, int nq,
                                                            SimTK::Real* qdotdot) const {
    calcDerivative(state, nq, 2, qdotdot);
}

}  // namespace shellmuscle
