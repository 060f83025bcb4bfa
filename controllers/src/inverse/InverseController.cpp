#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include "loop/ControlLoop.h"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

namespace shellmuscle {

void appendControlRun(ControlRunResult& all, const ControlRunResult& next) {
    for (const TrackingStep& s : next.log.getSteps())
        all.log.append(s);
    all.steps += next.steps;
    all.saturatedSteps += next.saturatedSteps;
    all.solverFailedSteps += next.solverFailedSteps;
    all.events.insert(all.events.end(), next.events.begin(), next.events.end());
    all.minActivation = std::min(all.minActivation, next.minActivation);
    all.maxActivation = std::max(all.maxActivation, next.maxActivation);
    all.wallTime_s += next.wallTime_s;
    all.solveWallTime_s += next.solveWallTime_s;
    all.integratorWallTime_s += next.integratorWallTime_s;
    all.intervalWallTime_s += next.intervalWallTime_s;
    all.integratorSteps += next.integratorSteps;
    all.maxIntegratorStepsPerInterval =
        std::max(all.maxIntegratorStepsPerInterval, next.maxIntegratorStepsPerInterval);
    all.completed = next.completed;
    all.stopReason = next.stopReason;
}

class InverseController::Impl {
public:
    Impl(const SimTK::MultibodySystem& s, const ActuatorModel& a, std::vector<LandmarkTarget> t,
         const Options& o)
        : system(s),
          matter(s.getMatterSubsystem()),
          actuators(a),
          targets(std::move(t)),
          options(o),
          solver(o.solver) {}

    // buffers sized on the first step and reused (no allocation per step afterwards)
    void resize(int nu) {
        const int n = actuators.getNumActuators();
        const int rows = 3 * static_cast<int>(targets.size());
        if (problem.A.rows() == rows && problem.A.cols() == n && T.rows() == nu) {
            return;
        }
        problem.A.resize(rows, n);
        problem.d.resize(rows);
        problem.rowWeights.resize(rows);
        problem.lower.resize(n);
        problem.upper.resize(n);
        problem.previous.resize(n);
        MinvT.resize(nu, n);
        column.resize(nu);
        MinvColumn.resize(nu);
        JS.resize(3, nu);
        haveActivationHistory = false;
    }

    // Generalized applied forces minus the velocity-dependent inertial forces at `s`:
    // f = M udot when nothing is constrained.
    void calcAppliedForces(const SimTK::State& s, Eigen::VectorXd& f) {
        system.realize(s, SimTK::Stage::Dynamics);
        matter.calcResidualForceIgnoringConstraints(
            s, system.getMobilityForces(s, SimTK::Stage::Dynamics),
            system.getRigidBodyForces(s, SimTK::Stage::Dynamics), zeroUdot, residual);
        f.resize(s.getNU());
        for (int j = 0; j < s.getNU(); ++j)
            f[j] = -residual[j];
    }

    // Prediction::ImplicitStep: MinvT = A^-1 T and delta0 = -h A^-1 (C udot + K (u + h udot))
    // on the free mobilities (zero rows for prescribed ones), A = M + h C + h^2 K.
    void calcImplicitStep(const SimTK::State& state, double h) {
        const int nu = state.getNU();
        freeU.clear();
        for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
            const SimTK::MobilizedBody& body = matter.getMobilizedBody(b);
            if (body.getUDotMotionMethod(state) != SimTK::Motion::Free)
                continue;
            for (int k = 0; k < body.getNumU(state); ++k)
                freeU.push_back(body.getFirstUIndex(state) + k);
        }
        const int nf = static_cast<int>(freeU.size());
        zeroUdot.resize(nu);
        zeroUdot = 0;
        calcAppliedForces(state, f0);
        matter.calcM(state, M);
        K.resize(nu, nf);
        C.resize(nu, nf);
        work = state;
        unit.resize(nu);
        dq.resize(state.getNQ());
        const double eps = options.differenceStep;
        for (int c = 0; c < nf; ++c) {
            const int j = freeU[c];
            unit = 0;
            unit[j] = 1;
            matter.multiplyByN(state, false, unit, dq);
            work.updQ() = state.getQ() + eps * dq;
            calcAppliedForces(work, fj);
            K.col(c) = -(fj - f0) / eps;
            work.updQ() = state.getQ();
            work.updU()[j] = state.getU()[j] + eps;
            calcAppliedForces(work, fj);
            C.col(c) = -(fj - f0) / eps;
            work.updU()[j] = state.getU()[j];
        }
        A.resize(nf, nf);
        Eigen::VectorXd rhs(nf);
        const SimTK::Vector& u = state.getU();
        const SimTK::Vector& udot = state.getUDot();
        for (int r = 0; r < nf; ++r) {
            double sum = 0;
            for (int c = 0; c < nf; ++c) {
                const int i = freeU[r], j = freeU[c];
                A(r, c) = M(i, j) + h * C(i, c) + h * h * K(i, c);
                sum += C(i, c) * udot[j] + K(i, c) * (u[j] + h * udot[j]);
            }
            rhs[r] = -h * sum;
        }
        lu.compute(A);
        const Eigen::VectorXd d = lu.solve(rhs);
        delta0 = Eigen::VectorXd::Zero(nu);
        for (int r = 0; r < nf; ++r)
            delta0[freeU[r]] = d[r];
        const int n = actuators.getNumActuators();
        Eigen::MatrixXd Tf(nf, n);
        for (int r = 0; r < nf; ++r)
            Tf.row(r) = T.row(freeU[r]);
        const Eigen::MatrixXd X = lu.solve(Tf);
        MinvT.setZero(nu, n);
        for (int r = 0; r < nf; ++r)
            MinvT.row(freeU[r]) = X.row(r);
    }

    const SimTK::MultibodySystem& system;
    const SimTK::SimbodyMatterSubsystem& matter;
    const ActuatorModel& actuators;
    std::vector<LandmarkTarget> targets;
    Options options;
    ActivationQpSolver solver;

    ActivationQpProblem problem;
    Eigen::MatrixXd T, MinvT;
    SimTK::Vector column, MinvColumn;
    SimTK::Matrix JS;
    Eigen::VectorXd aNow, ePrevious, eNext, accNow;
    AccelerationModel model;
    // Prediction::ImplicitStep
    std::vector<int> freeU;
    SimTK::State work;
    SimTK::Matrix M;
    SimTK::Vector zeroUdot, residual, unit, dq;
    Eigen::MatrixXd K, C, A;
    Eigen::VectorXd f0, fj, delta0;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
    bool haveActivationHistory = false;
    int warningsIssued = 0;
};

InverseController::InverseController(const SimTK::MultibodySystem& system,
                                     const ActuatorModel& actuators,
                                     std::vector<LandmarkTarget> targets)
    : InverseController(system, actuators, std::move(targets), Options()) {}

InverseController::InverseController(const SimTK::MultibodySystem& system,
                                     const ActuatorModel& actuators,
                                     std::vector<LandmarkTarget> targets, const Options& options)
    : m_options(options) {
    if (targets.empty()) {
        throw Error("InverseController: no landmark targets");
    }
    for (const LandmarkTarget& t : targets) {
        if (!t.target || !(t.weight >= 0)) {
            throw Error("InverseController: landmark '" + t.landmark.name +
                        "' needs a target trajectory and a weight >= 0");
        }
    }
    ControlLoop::checkSettings("InverseController", options.rate_Hz, options.integratorAccuracy);
    const auto require = [](bool valid, const char* name, double value, const char* range) {
        if (!valid) {
            std::ostringstream msg;
            msg << "InverseController: Options::" << name << " must be " << range << ", got "
                << value;
            throw Error(msg.str());
        }
    };
    const auto finite = [](double x) { return std::isfinite(x); };
    require(options.naturalFrequency_radps > 0 && finite(options.naturalFrequency_radps),
            "naturalFrequency_radps", options.naturalFrequency_radps, "finite and > 0");
    require(options.dampingRatio >= 0 && finite(options.dampingRatio), "dampingRatio",
            options.dampingRatio, "finite and >= 0");
    require(finite(options.lookAhead_s), "lookAhead_s", options.lookAhead_s, "finite");
    require(options.maxPositionError_m > 0, "maxPositionError_m", options.maxPositionError_m,
            "> 0");
    require(options.regularization >= 0 && finite(options.regularization), "regularization",
            options.regularization, "finite and >= 0");
    require(options.smoothness >= 0 && finite(options.smoothness), "smoothness", options.smoothness,
            "finite and >= 0");
    require(options.saturationResidual_mps2 >= 0, "saturationResidual_mps2",
            options.saturationResidual_mps2, ">= 0");
    require(options.differenceStep > 0 && finite(options.differenceStep), "differenceStep",
            options.differenceStep, "finite and > 0");
    require(options.maxIntegratorStepsPerInterval >= 1, "maxIntegratorStepsPerInterval",
            options.maxIntegratorStepsPerInterval, ">= 1");
    require(options.maxBodyAngularSpeed_radps > 0, "maxBodyAngularSpeed_radps",
            options.maxBodyAngularSpeed_radps, "> 0 (infinity for no limit)");
    if (actuators.getNumActuators() < 1) {
        throw Error("InverseController: the actuator model has no actuators");
    }
    if (!m_options.warn) {
        m_options.warn = [](const std::string& m) { std::cerr << "warning: " << m << "\n"; };
    }
    m_impl = std::make_unique<Impl>(system, actuators, std::move(targets), m_options);
}

InverseController::~InverseController() = default;

TrackingStep InverseController::calcAndSetExcitations(SimTK::State& state) {
    return solveStep(state, false, 1.0 / m_options.rate_Hz);
}

TrackingStep InverseController::initializeActivations(SimTK::State& state) {
    // stepped actuators give dtau/da only for a prepared interval
    m_impl->actuators.beginInterval(state, 1.0 / m_options.rate_Hz);
    return solveStep(state, true, 1.0 / m_options.rate_Hz);
}

void InverseController::buildAccelerationModel(SimTK::State& state, double h) {
    Impl& c = *m_impl;
    const int n = c.actuators.getNumActuators();
    const int nu = state.getNU();
    const int L = static_cast<int>(c.targets.size());
    c.resize(nu);
    c.system.realize(state, SimTK::Stage::Acceleration);
    c.actuators.getActivations(state, c.aNow);

    // actuator accelerations M^-1 T (or the interval's A^-1 T), one column per actuator
    c.actuators.calcGeneralizedForcesPerUnitActivation(state, c.T);
    const bool implicit = m_options.prediction == Prediction::ImplicitStep;
    if (implicit) {
        c.calcImplicitStep(state, h);
    } else {
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < nu; ++j) {
                c.column[j] = c.T(j, i);
            }
            c.matter.multiplyByMInv(state, c.column, c.MinvColumn);
            for (int j = 0; j < nu; ++j) {
                c.MinvT(j, i) = c.MinvColumn[j];
            }
        }
    }
    c.model.A.resize(3 * L, n);
    c.model.b.resize(3 * L);
    for (int l = 0; l < L; ++l) {
        const LandmarkTarget& t = c.targets[l];
        const SimTK::MobilizedBody& body = c.matter.getMobilizedBody(t.landmark.body);
        const SimTK::Vec3 acc = body.findStationAccelerationInGround(state, t.landmark.p_BL_m);
        c.matter.calcStationJacobian(state, t.landmark.body, t.landmark.p_BL_m, c.JS);
        for (int r = 0; r < 3; ++r) {
            // the (interval's mean) acceleration at the current activations
            double accelNow = acc[r];
            if (implicit)
                for (int j = 0; j < nu; ++j)
                    accelNow += c.JS(r, j) * c.delta0[j];
            double dot = 0;
            for (int i = 0; i < n; ++i) {
                double s = 0;
                for (int j = 0; j < nu; ++j) {
                    s += c.JS(r, j) * c.MinvT(j, i);
                }
                c.model.A(3 * l + r, i) = s;
                dot += s * c.aNow[i];
            }
            c.model.b[3 * l + r] = accelNow - dot;
        }
    }
}

InverseController::AccelerationModel InverseController::calcAccelerationModel(SimTK::State& state,
                                                                              double h_s) {
    if (!(h_s > 0))
        throw Error("InverseController::calcAccelerationModel: the interval must be > 0 s");
    buildAccelerationModel(state, h_s);
    return m_impl->model;
}

TrackingStep InverseController::solveStep(SimTK::State& state, bool initial, double h) {
    Impl& c = *m_impl;
    const Options& o = m_options;
    const int n = c.actuators.getNumActuators();
    const int L = static_cast<int>(c.targets.size());
    buildAccelerationModel(state, h);

    TrackingStep step;
    step.time_s = state.getTime();
    step.landmarks_G_m.resize(3 * L);
    step.targets_G_m.resize(3 * L);
    c.actuators.getExcitations(state, c.ePrevious);
    step.activations = c.aNow;

    const double kp = o.naturalFrequency_radps * o.naturalFrequency_radps;
    const double kv = 2.0 * o.dampingRatio * o.naturalFrequency_radps;
    for (int l = 0; l < L; ++l) {
        const LandmarkTarget& t = c.targets[l];
        const SimTK::MobilizedBody& body = c.matter.getMobilizedBody(t.landmark.body);
        const SimTK::Vec3 p = body.findStationLocationInGround(state, t.landmark.p_BL_m);
        const SimTK::Vec3 v = body.findStationVelocityInGround(state, t.landmark.p_BL_m);
        Eigen::Vector3d pT, vT, aT;
        t.target->calcTarget(step.time_s + o.lookAhead_s, pT, vT, aT);
        if (!pT.allFinite() || !vT.allFinite() || !aT.allFinite()) {
            std::ostringstream msg;
            msg << "InverseController: target of landmark '" << t.landmark.name
                << "' is not finite at t = " << step.time_s << " s";
            throw Error(msg.str());
        }
        Eigen::Vector3d positionError = pT - toEigen(p);
        const double errorNorm = positionError.norm();
        if (errorNorm > o.maxPositionError_m) {
            positionError *= o.maxPositionError_m / errorNorm;
        }
        for (int r = 0; r < 3; ++r) {
            step.landmarks_G_m[3 * l + r] = p[r];
            step.targets_G_m[3 * l + r] = pT[r];
            const double wanted = aT[r] + kv * (vT[r] - v[r]) + kp * positionError[r];
            c.problem.A.row(3 * l + r) = c.model.A.row(3 * l + r);
            c.problem.d[3 * l + r] = wanted - c.model.b[3 * l + r];
            c.problem.rowWeights[3 * l + r] = t.weight;
        }
    }

    // bounds: what the activation dynamics can reach in one step, within [0, 1]
    for (int i = 0; i < n; ++i) {
        double lo, hi;
        const ActivationDynamics& dynamics = c.actuators.getActivationDynamics(i);
        if (initial) {
            lo = dynamics.getParameters().minimumActivation;
            hi = 1.0;
        } else {
            dynamics.calcReachableActivationRange(c.aNow[i], h, lo, hi);
        }
        c.problem.lower[i] = std::clamp(lo, 0.0, 1.0);
        c.problem.upper[i] = std::clamp(hi, c.problem.lower[i], 1.0);
    }
    c.problem.regularization = o.regularization;
    c.problem.smoothness = o.smoothness;
    c.problem.previous = c.aNow;

    const auto start = std::chrono::steady_clock::now();
    const ActivationQpSolver::Result& r = c.solver.solve(c.problem);
    step.solveTime_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    step.ipoptIterations = r.iterations;

    if (!r.succeeded) {
        step.status = StepStatus::SolverFailed;
        step.excitations = c.ePrevious;  // keep the last (feasible) excitations
        step.accelerationResidual_mps2 = std::nan("");
        return step;
    }
    // residual of the wanted accelerations and whether bounds limit the solution
    double residual2 = 0;
    for (int k = 0; k < 3 * L; ++k) {
        const double e = c.problem.A.row(k).dot(r.activations) - c.problem.d[k];
        residual2 += e * e;
    }
    step.accelerationResidual_mps2 = std::sqrt(residual2 / L);
    c.eNext.resize(n);
    for (int i = 0; i < n; ++i) {
        const ActivationDynamics& dynamics = c.actuators.getActivationDynamics(i);
        const double a = r.activations[i];
        const double aMin = dynamics.getParameters().minimumActivation;
        c.eNext[i] = initial ? (a - aMin) / (1.0 - aMin)
                             : dynamics.calcExcitationForActivation(c.aNow[i], a, h);
    }
    step.status = step.accelerationResidual_mps2 > o.saturationResidual_mps2 ? StepStatus::Saturated
                                                                             : StepStatus::Tracked;
    c.actuators.setExcitations(state, c.eNext);
    if (initial) {
        c.actuators.setActivations(state, r.activations);
        step.activations = r.activations;
        c.solver.resetWarmStart();  // the bounds of the run differ from these
    }
    step.excitations = c.eNext;
    return step;
}

ControlRunResult InverseController::run(SimTK::State& state, double endTime_s) {
    std::vector<std::string> landmarkNames;
    for (const LandmarkTarget& t : m_impl->targets) {
        landmarkNames.push_back(t.landmark.name);
    }
    ControlLoop loop(m_impl->system, m_impl->actuators, m_options.rate_Hz,
                     m_options.integratorAccuracy);
    loop.setObserver(m_options.observeStep, m_options.extraColumnNames);
    loop.setBodyNames(m_options.bodyNames);
    loop.setMaxIntegratorStepsPerInterval(m_options.maxIntegratorStepsPerInterval);
    loop.setMaxBodyAngularSpeed(m_options.maxBodyAngularSpeed_radps);
    loop.setIntegrator(m_options.integrator);
    ControlRunResult result = loop.run(
        state, endTime_s, std::move(landmarkNames),
        [this](SimTK::State& s, double h) { return solveStep(s, false, h); },
        [this](const ControlEvent& e, int count) {
            if (count <= m_options.maxWarnings) {
                m_options.warn(e.message);
            }
        });
    if (!result.completed)
        m_options.warn(result.stopReason);
    if (!result.events.empty()) {
        std::ostringstream msg;
        msg << "inverse control summary: " << result.saturatedSteps << " saturated and "
            << result.solverFailedSteps << " failed steps of " << result.steps;
        if (static_cast<int>(result.events.size()) > m_options.maxWarnings) {
            msg << " (" << result.events.size() - m_options.maxWarnings
                << " step warnings not shown)";
        }
        m_options.warn(msg.str());
    }
    return result;
}

}  // namespace shellmuscle
