#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/skeleton/StaticEquilibriumSolver.h>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace shellmuscle {

namespace {

// Generalized forces with u = 0 (gravity, springs; dampers give nothing), on the free u.
void calcFreeGeneralizedForces(const SimTK::MultibodySystem& system, SimTK::State& state,
                               const SimTK::Array_<SimTK::UIndex>& freeU, SimTK::Vector& work,
                               Eigen::VectorXd& f) {
    const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    system.realize(state, SimTK::Stage::Dynamics);
    matter.multiplyBySystemJacobianTranspose(
        state, system.getRigidBodyForces(state, SimTK::Stage::Dynamics), work);
    work += system.getMobilityForces(state, SimTK::Stage::Dynamics);
    f.resize(freeU.size());
    for (unsigned i = 0; i < freeU.size(); ++i)
        f[i] = work[freeU[i]];
}

void zeroFreeSpeeds(SimTK::State& state, const SimTK::Array_<SimTK::UIndex>& freeU) {
    for (const SimTK::UIndex i : freeU)
        state.updU()[i] = 0;
}

}  // namespace

StaticEquilibriumSolver::StaticEquilibriumSolver(const SimTK::MultibodySystem& system,
                                                 const Options& options)
    : m_system(&system), m_options(options) {
    if (!(options.settleTime_s >= 0) || !(options.settleAccuracy > 0) || !(options.tolerance > 0) ||
        options.maxIterations < 1 || !(options.finiteDifferenceStep > 0))
        throw Error(
            "StaticEquilibriumSolver: invalid options (settle time >= 0, accuracy > 0, "
            "tolerance > 0, iterations >= 1, finite-difference step > 0)");
}

double StaticEquilibriumSolver::calcResidualNorm(const SimTK::State& state) const {
    SimTK::State s = state;
    m_system->realize(s, SimTK::Stage::Time);
    m_system->prescribe(s);
    const auto& freeU = m_system->getMatterSubsystem().getFreeUIndex(s);
    zeroFreeSpeeds(s, freeU);
    SimTK::Vector work;
    Eigen::VectorXd f;
    calcFreeGeneralizedForces(*m_system, s, freeU, work, f);
    return f.size() ? f.cwiseAbs().maxCoeff() : 0.0;
}

StaticEquilibriumSolver::Result StaticEquilibriumSolver::solve(SimTK::State& state) const {
    const SimTK::MultibodySystem& system = *m_system;
    const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    if (matter.getNumConstraints() > 0)
        throw Error("StaticEquilibriumSolver: systems with constraints are not supported");

    // damped settling from wherever the state is
    if (m_options.settleTime_s > 0) {
        SimTK::RungeKuttaMersonIntegrator integrator(system);
        integrator.setAccuracy(m_options.settleAccuracy);
        SimTK::TimeStepper stepper(system, integrator);
        const double t0 = state.getTime();
        stepper.initialize(state);
        stepper.stepTo(t0 + m_options.settleTime_s);
        state = integrator.getState();
        state.setTime(t0);  // prescribed motions are evaluated at the caller's time
    }

    // Newton on Euler-angle q: nq = nu for every mobilizer
    SimTK::State s;
    matter.convertToEulerAngles(state, s);
    system.realize(s, SimTK::Stage::Time);
    system.prescribe(s);
    const SimTK::Array_<SimTK::QIndex> freeQ = matter.getFreeQIndex(s);
    const SimTK::Array_<SimTK::UIndex> freeU = matter.getFreeUIndex(s);
    if (freeQ.size() != freeU.size())
        throw Error(
            "StaticEquilibriumSolver: free q and u differ in number after conversion to "
            "Euler angles (" +
            std::to_string(freeQ.size()) + " vs " + std::to_string(freeU.size()) + ")");
    zeroFreeSpeeds(s, freeU);
    const int n = static_cast<int>(freeQ.size());

    SimTK::Vector work;
    Eigen::VectorXd f, fPlus, fMinus;
    calcFreeGeneralizedForces(system, s, freeU, work, f);
    Result result;
    result.initialResidualNorm = n ? f.cwiseAbs().maxCoeff() : 0.0;
    double residual = result.initialResidualNorm;
    Eigen::MatrixXd jacobian(n, n);
    const double h = m_options.finiteDifferenceStep;

    while (residual > m_options.tolerance && result.iterations < m_options.maxIterations) {
        ++result.iterations;
        for (int j = 0; j < n; ++j) {
            const double q0 = s.getQ()[freeQ[j]];
            s.updQ()[freeQ[j]] = q0 + h;
            calcFreeGeneralizedForces(system, s, freeU, work, fPlus);
            s.updQ()[freeQ[j]] = q0 - h;
            calcFreeGeneralizedForces(system, s, freeU, work, fMinus);
            s.updQ()[freeQ[j]] = q0;
            jacobian.col(j) = (fPlus - fMinus) / (2 * h);
        }
        const Eigen::VectorXd step = jacobian.fullPivLu().solve(-f);
        if (!step.allFinite())
            break;
        // backtracking on the residual's 2-norm
        std::vector<double> q0(n);
        for (int j = 0; j < n; ++j)
            q0[j] = s.getQ()[freeQ[j]];
        const double norm0 = f.norm();
        double alpha = 1;
        bool accepted = false;
        for (int trial = 0; trial < 30; ++trial, alpha *= 0.5) {
            for (int j = 0; j < n; ++j)
                s.updQ()[freeQ[j]] = q0[j] + alpha * step[j];
            calcFreeGeneralizedForces(system, s, freeU, work, fPlus);
            if (fPlus.allFinite() && fPlus.norm() < (1 - 1e-4 * alpha) * norm0) {
                accepted = true;
                break;
            }
        }
        if (!accepted) {
            for (int j = 0; j < n; ++j)
                s.updQ()[freeQ[j]] = q0[j];
            calcFreeGeneralizedForces(system, s, freeU, work, f);
            break;
        }
        f = fPlus;
        residual = f.cwiseAbs().maxCoeff();
    }
    result.residualNorm = n ? f.cwiseAbs().maxCoeff() : 0.0;

    SimTK::State out;
    matter.convertToQuaternions(s, out);
    system.realize(out, SimTK::Stage::Time);
    system.prescribe(out);
    zeroFreeSpeeds(out, matter.getFreeUIndex(out));
    // realize after the copy: a copied State does not carry every cache entry over as valid
    state = out;
    system.realize(state, SimTK::Stage::Dynamics);
    if (result.residualNorm > m_options.tolerance)
        throw ConvergenceError(
            "StaticEquilibriumSolver: no equilibrium within " + std::to_string(result.iterations) +
                " Newton iterations; residual " + std::to_string(result.residualNorm) +
                " (N or N m), tolerance " + std::to_string(m_options.tolerance),
            result.iterations, result.residualNorm);
    return result;
}

}  // namespace shellmuscle
