#include "simbody/ShellMuscleSubsystemImpl.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/fields/FibreStretchTracker.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace shellmuscle {

using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using SimTK::Transform;
using SimTK::Value;
using SimTK::Vec3;
using SimTK::Vector;

// ---------------------------------------------------------------------------------------------
// Impl

ShellMuscleSubsystem::Impl::Impl() : SimTK::ForceSubsystem::Guts("ShellMuscleSubsystem", "0.1") {}

ShellMuscleSubsystem::Impl::Impl(const Impl& other)
    : SimTK::ForceSubsystem::Guts(other),
      m_muscles(other.m_muscles),
      m_scheme(other.m_scheme),
      m_numThreads(other.m_numThreads),
      m_condensedCoupling(other.m_condensedCoupling) {}

void ShellMuscleSubsystem::Impl::setScheme(ShellMuscleScheme scheme) {
    m_scheme = scheme;
    invalidateSubsystemTopologyCache();
}

void ShellMuscleSubsystem::Impl::setNumThreads(int numThreads) {
    if (numThreads < 1)
        throw Error("ShellMuscleSubsystem::setNumThreads: needs at least one thread, got " +
                    std::to_string(numThreads));
    m_numThreads = numThreads;
    m_pool.reset();
}

WorkerPool& ShellMuscleSubsystem::Impl::updPool() const {
    if (!m_pool || m_pool->getNumThreads() != m_numThreads)
        m_pool = std::make_unique<WorkerPool>(m_numThreads);
    return *m_pool;
}

void ShellMuscleSubsystem::Impl::checkIndex(int m, const char* where) const {
    if (m < 0 || m >= getNumMuscles())
        throw Error(std::string("ShellMuscleSubsystem::") + where + ": muscle index " +
                    std::to_string(m) + " out of range (" + std::to_string(getNumMuscles()) +
                    " muscles)");
}

int ShellMuscleSubsystem::Impl::addMuscle(const ShellMuscle& muscle) {
    for (const ShellMuscle& other : m_muscles)
        if (other.getName() == muscle.getName())
            throw Error("ShellMuscleSubsystem: a muscle named '" + muscle.getName() +
                        "' was already added");
    if (muscle.getAttachments().size() < 2)
        throw Error("ShellMuscleSubsystem: muscle '" + muscle.getName() +
                    "' needs an origin and an insertion attachment, it has " +
                    std::to_string(muscle.getAttachments().size()));
    m_muscles.push_back(muscle);
    invalidateSubsystemTopologyCache();
    return getNumMuscles() - 1;
}

const ShellMuscle& ShellMuscleSubsystem::Impl::getMuscle(int m) const {
    checkIndex(m, "getMuscle");
    return m_muscles[m];
}

int ShellMuscleSubsystem::Impl::getMuscleIndex(const std::string& name) const {
    for (int m = 0; m < getNumMuscles(); ++m)
        if (m_muscles[m].getName() == name)
            return m;
    throw Error("ShellMuscleSubsystem: no muscle named '" + name + "'");
}

void ShellMuscleSubsystem::Impl::buildRuntime() const {
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    m_runtime.clear();
    m_runtime.resize(m_muscles.size());
    for (size_t m = 0; m < m_muscles.size(); ++m) {
        const ShellMuscle& muscle = m_muscles[m];
        auto checkBody = [&](SimTK::MobilizedBodyIndex b, const std::string& what) {
            if (b < 0 || b >= matter.getNumBodies())
                throw Error("ShellMuscleSubsystem: muscle '" + muscle.getName() + "': " + what +
                            " body index " + std::to_string(int(b)) + " is not in the system (" +
                            std::to_string(matter.getNumBodies()) + " bodies)");
        };
        for (const ShellMuscleAttachment& a : muscle.getAttachments())
            checkBody(a.body, "attachment");
        for (const ShellMuscleContactBody& c : muscle.getContactBodies())
            checkBody(c.body, "contact '" + c.name + "'");
        // the muscle's bones: its attachment bodies, then its other contact bodies
        Runtime& runtime = m_runtime[m];
        const auto boneOf = [&](SimTK::MobilizedBodyIndex body) {
            const auto it = std::find(runtime.bones.begin(), runtime.bones.end(), body);
            if (it != runtime.bones.end())
                return static_cast<int>(it - runtime.bones.begin());
            runtime.bones.push_back(body);
            runtime.X_GB_rest.push_back(Eigen::Isometry3d::Identity());
            return static_cast<int>(runtime.bones.size()) - 1;
        };
        std::vector<MuscleBoneAttachment> attachments;
        for (const ShellMuscleAttachment& a : muscle.getAttachments()) {
            MuscleBoneAttachment attachment;
            attachment.bone = boneOf(a.body);
            runtime.X_GB_rest[attachment.bone] = toEigen(a.X_GB_rest);
            attachment.controlPoints = a.controlPoints;
            for (const Vec3& p : a.stations_B)
                attachment.p_BQ.push_back(toEigen(p));
            attachments.push_back(std::move(attachment));
        }
        std::vector<MuscleContactBody> contacts;
        for (const ShellMuscleContactBody& c : muscle.getContactBodies())
            contacts.push_back({boneOf(c.body), c.surface, c.name});
        MuscleShellOptions options;
        options.newton = muscle.getNewtonOptions();
        options.contact = muscle.getContactOptions();
        options.contactOffset_m = muscle.getContactOffset_m();
        options.maxContinuationStep_m = muscle.getMaxContinuationStep_m();
        options.followBonesPredictor = muscle.getFollowBonesPredictor();
        options.minimumActivation =
            muscle.getActivationDynamics().getParameters().minimumActivation;
        options.step = muscle.getStepOptions();
        runtime.shell = std::make_unique<MuscleShell>(
            muscle.getName(), muscle.getReferenceSurface(), muscle.getMaterial(),
            muscle.getFields(), muscle.getShellOptions(), static_cast<int>(runtime.bones.size()),
            std::move(attachments), std::move(contacts), options);
        runtime.X_now.resize(runtime.bones.size());
        runtime.X_next.resize(runtime.bones.size());
        if (!isStepped())
            continue;
        // bones welded to ground never move: the element needs no coupling to them
        std::vector<bool> fixed;
        for (SimTK::MobilizedBodyIndex b : runtime.bones) {
            const SimTK::MobilizedBody* body = &matter.getMobilizedBody(b);
            while (!body->isGround() && SimTK::MobilizedBody::Weld::isInstanceOf(*body))
                body = &body->getParentMobilizedBody();
            fixed.push_back(body->isGround());
        }
        runtime.shell->updStepper().setFixedBones(fixed);
    }
}

MuscleWarmStart ShellMuscleSubsystem::Impl::makeWarmStart(int m,
                                                          const ShellMuscleSolution& s) const {
    const MuscleShell& shell = *m_runtime[m].shell;
    MuscleWarmStart warm;
    warm.x_G = s.x_G;
    warm.X_GB.assign(shell.getNumBones(), Eigen::Isometry3d::Identity());
    const size_t numAttachments = shell.getAttachments().size();
    for (size_t i = 0; i < numAttachments; ++i)
        warm.X_GB[shell.getAttachments()[i].bone] = toEigen(s.X_GB[i]);
    for (size_t c = 0; c < shell.getContacts().size(); ++c)
        warm.X_GB[shell.getContacts()[c].bone] = toEigen(s.X_GB[numAttachments + c]);
    warm.haveContactPoses = true;
    warm.isReference = false;
    return warm;
}

MuscleWarmStart ShellMuscleSubsystem::Impl::makeReferenceWarmStart(int m) const {
    return m_runtime[m].shell->makeReferenceStart(m_runtime[m].X_GB_rest);
}

int ShellMuscleSubsystem::Impl::realizeSubsystemTopologyImpl(State& state) const {
    buildRuntime();
    const int n = getNumMuscles();
    Vector z(n);
    for (int m = 0; m < n; ++m)
        z[m] = m_muscles[m].getDefaultActivation();
    m_z0 = allocateZ(state, z);
    m_excitationIndex =
        allocateDiscreteVariable(state, Stage::Dynamics, new Value<Vector>(Vector(n, 0.0)));
    m_warmIndex.assign(n, SimTK::DiscreteVariableIndex());
    m_solutionIndex.assign(n, SimTK::CacheEntryIndex());
    for (int m = 0; m < n; ++m) {
        m_warmIndex[m] = allocateAutoUpdateDiscreteVariable(
            state, Stage::Dynamics, new Value<MuscleWarmStart>(makeReferenceWarmStart(m)),
            Stage::Dynamics);
        m_solutionIndex[m] =
            allocateCacheEntry(state, Stage::Dynamics, new Value<ShellMuscleSolution>());
    }
    m_rateIndex = allocateCacheEntry(state, Stage::Dynamics, new Value<Vector>(Vector(n, 0.0)));
    m_stepIndex.assign(isStepped() ? n : 0, SimTK::DiscreteVariableIndex());
    for (size_t m = 0; m < m_stepIndex.size(); ++m)
        m_stepIndex[m] =
            allocateDiscreteVariable(state, Stage::Dynamics, new Value<ShellMuscleStepState>());
    return 0;
}

void ShellMuscleSubsystem::Impl::solve(const State& state, int m, const MuscleWarmStart& warm,
                                       double activation, ShellMuscleSolution& solution) const {
    const ShellMuscle& muscle = m_muscles[m];
    Runtime& runtime = m_runtime[m];
    MuscleShell& shell = *runtime.shell;
    findBonePoses(state, m, runtime.X_now);
    const long long iterations0 = shell.getNumNewtonIterations(),
                    fallbacks0 = shell.getNumPredictorFallbacks();
    MuscleStaticReport report;
    try {
        report = shell.solveStatic(runtime.X_now, warm, activation, state.getTime());
    } catch (const ConvergenceError& e) {
        m_numIterations += shell.getNumNewtonIterations() - iterations0;
        m_numPredictorFallbacks += shell.getNumPredictorFallbacks() - fallbacks0;
        m_lastFailure = std::string("ShellMuscleSubsystem: ") + e.what();
        throw ConvergenceError(m_lastFailure, e.getIterations(), e.getResidualNorm());
    }
    ++m_numSolves;
    m_numIterations += shell.getNumNewtonIterations() - iterations0;
    m_numPredictorFallbacks += shell.getNumPredictorFallbacks() - fallbacks0;
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    solution.X_GB.clear();
    for (const ShellMuscleAttachment& a : muscle.getAttachments())
        solution.X_GB.push_back(matter.getMobilizedBody(a.body).getBodyTransform(state));
    for (const ShellMuscleContactBody& c : muscle.getContactBodies())
        solution.X_GB.push_back(matter.getMobilizedBody(c.body).getBodyTransform(state));
    solution.activation = std::clamp(activation, 0.0, 1.0);
    solution.iterations = report.iterations;
    solution.continuationSteps = report.continuationSteps;
    solution.residualNorm_N = report.residualNorm_N;
    solution.x_G = shell.getSolver().getPositions();
    solution.gradient_G = shell.getSolver().getFullGradient();
    fillLoads(m, solution.gradient_G, solution);
}

void ShellMuscleSubsystem::Impl::fillLoads(int m, const Eigen::Matrix3Xd& gradient,
                                           ShellMuscleSolution& solution) const {
    // reactions: minus the gradient at the attached control points, moments about body origins
    const ShellMuscle& muscle = m_muscles[m];
    const auto& attachments = muscle.getAttachments();
    const size_t numAttachments = attachments.size();
    const size_t numContacts = muscle.getContactBodies().size();
    solution.attachmentLoads.resize(numAttachments);
    for (size_t i = 0; i < numAttachments; ++i) {
        const ShellMuscleAttachment& att = attachments[i];
        const Eigen::Vector3d origin = toEigen(solution.X_GB[i].p());
        Eigen::Vector3d f = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
        for (int k : att.controlPoints) {
            const Eigen::Vector3d fk = -gradient.col(k);
            f += fk;
            moment += (solution.x_G.col(k) - origin).cross(fk);
        }
        solution.attachmentLoads[i] = {att.body, toVec3(f), toVec3(moment)};
    }
    solution.contactLoads.resize(numContacts);
    solution.maxPenetration_m = 0;
    solution.contactPressure_Pa.clear();
    if (numContacts > 0) {
        // the caller has evaluated the contact term's results at solution.x_G
        const ShellContactTerm& contact = *m_runtime[m].shell->getContact();
        for (size_t c = 0; c < numContacts; ++c) {
            const ShellContactBodyResult& r = contact.getBodyResult(static_cast<int>(c));
            solution.contactLoads[c] = {muscle.getContactBodies()[c].body, toVec3(r.force_G_N),
                                        toVec3(r.moment_G_Nm)};
        }
        solution.maxPenetration_m = contact.getMaxPenetration_m();
        solution.contactPressure_Pa = contact.getPressures_Pa();
    }
}

SimTK::Vector_<SpatialVec> ShellMuscleSubsystem::Impl::makeBodyForces(
    const State& state, const ShellMuscleSolution& s) const {
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    SimTK::Vector_<SpatialVec> forces(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    for (const ShellMuscleBodyLoad& load : s.attachmentLoads)
        forces[load.body] += SpatialVec(load.moment_G_Nm, load.force_G_N);
    for (const ShellMuscleBodyLoad& load : s.contactLoads)
        forces[load.body] += SpatialVec(load.moment_G_Nm, load.force_G_N);
    return forces;
}

int ShellMuscleSubsystem::Impl::realizeSubsystemDynamicsImpl(const State& state) const {
    const SimTK::MultibodySystem& system = getMultibodySystem();
    SimTK::Vector_<SpatialVec>& bodyForces = system.updRigidBodyForces(state, Stage::Dynamics);
    const Vector& z = getZ(state);
    const Vector& excitation = getDiscreteVariable(state, m_excitationIndex).getValue<Vector>();
    Vector& rates = updCacheEntry(state, m_rateIndex).updValue<Vector>();
    Vector& zdot = updZDot(state);
    for (int m = 0; m < getNumMuscles(); ++m) {
        if (isStepped() && getStepState(state, m).initialized) {
            addSteppedForces(state, m, bodyForces);
            rates[m] =
                m_muscles[m].getActivationDynamics().calcActivationRate(excitation[m], z[m_z0 + m]);
            zdot[m_z0 + m] = rates[m];
            continue;
        }
        // quasi-static, or stepped before the first step: the static equilibrium
        const MuscleWarmStart& warm =
            getDiscreteVariable(state, m_warmIndex[m]).getValue<MuscleWarmStart>();
        ShellMuscleSolution& solution =
            updCacheEntry(state, m_solutionIndex[m]).updValue<ShellMuscleSolution>();
        solve(state, m, warm, z[m_z0 + m], solution);
        markCacheValueRealized(state, m_solutionIndex[m]);

        MuscleWarmStart& next =
            updDiscreteVarUpdateValue(state, m_warmIndex[m]).updValue<MuscleWarmStart>();
        next.x_G = solution.x_G;
        next.X_GB = m_runtime[m].X_now;  // the poses solve() solved at
        next.haveContactPoses = true;
        next.isReference = false;
        markDiscreteVarUpdateValueRealized(state, m_warmIndex[m]);

        for (const ShellMuscleBodyLoad& load : solution.attachmentLoads)
            bodyForces[load.body] += SpatialVec(load.moment_G_Nm, load.force_G_N);
        for (const ShellMuscleBodyLoad& load : solution.contactLoads)
            bodyForces[load.body] += SpatialVec(load.moment_G_Nm, load.force_G_N);

        rates[m] =
            m_muscles[m].getActivationDynamics().calcActivationRate(excitation[m], z[m_z0 + m]);
        zdot[m_z0 + m] = rates[m];
    }
    markCacheValueRealized(state, m_rateIndex);
    return 0;
}

// ---------------------------------------------------------------------------------------------
// Stepped scheme

const ShellMuscleStepState& ShellMuscleSubsystem::Impl::getStepState(const State& state,
                                                                     int m) const {
    return getDiscreteVariable(state, m_stepIndex[m]).getValue<ShellMuscleStepState>();
}

void ShellMuscleSubsystem::Impl::findBonePoses(const State& state, int m, BonePoses& X_GB) const {
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    const std::vector<SimTK::MobilizedBodyIndex>& bones = m_runtime[m].bones;
    X_GB.resize(bones.size());
    for (size_t j = 0; j < bones.size(); ++j) {
        X_GB[j] = toEigen(matter.getMobilizedBody(bones[j]).getBodyTransform(state));
    }
}

void ShellMuscleSubsystem::Impl::addSteppedForces(const State& state, int m,
                                                  SimTK::Vector_<SpatialVec>& forces) const {
    const ShellMuscleStepState& step = getStepState(state, m);
    if (!step.element.isValid()) {
        // between steps: the loads of the shell's current (nonlinear) state
        for (const ShellMuscleBodyLoad& load : step.solution.attachmentLoads)
            forces[load.body] += SpatialVec(load.moment_G_Nm, load.force_G_N);
        for (const ShellMuscleBodyLoad& load : step.solution.contactLoads)
            forces[load.body] += SpatialVec(load.moment_G_Nm, load.force_G_N);
        return;
    }
    // inside a step: the step's affine element at the bodies' poses and the activation
    thread_local BonePoses X;
    thread_local Eigen::VectorXd wrenches;
    findBonePoses(state, m, X);
    const double a = getZ(state)[m_z0 + m];
    if (m_condensedCoupling) {
        step.element.calcWrenches(X, a, wrenches);
    } else {
        // the wrench at the predicted poses, its moments taken about the current origins
        const MuscleBoneElement& e = step.element;
        wrenches = e.wrench + (a - e.activation) * e.wrenchPerActivation;
        for (size_t j = 0; j < X.size(); ++j)
            wrenches.segment<3>(6 * j) +=
                (e.X_GB[j].translation() - X[j].translation())
                    .cross(Eigen::Vector3d(wrenches.segment<3>(6 * j + 3)));
    }
    const std::vector<SimTK::MobilizedBodyIndex>& bones = m_runtime[m].bones;
    for (size_t j = 0; j < bones.size(); ++j)
        forces[bones[j]] +=
            SpatialVec(toVec3(wrenches.segment<3>(6 * j)), toVec3(wrenches.segment<3>(6 * j + 3)));
}

void ShellMuscleSubsystem::Impl::prepareStep(State& state, double h_s) const {
    if (!isStepped())
        throw Error(
            "ShellMuscleSubsystem::prepareStep: the subsystem uses the quasi-static "
            "scheme (setScheme(ShellMuscleScheme::LinearizedImplicit) to step)");
    if (!(h_s > 0) || !std::isfinite(h_s))
        throw Error(
            "ShellMuscleSubsystem::prepareStep: the step must be positive and finite, got " +
            std::to_string(h_s) + " s");
    const auto wallStart = std::chrono::steady_clock::now();
    const SimTK::MultibodySystem& system = getMultibodySystem();
    const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    system.realize(state, Stage::Velocity);
    const int n = getNumMuscles();
    const double t = state.getTime();
    const Vector& z = getZ(state);
    // a muscle without a shell state starts at rest in its static equilibrium here
    std::vector<ShellMuscleStepState> initial(n);
    for (int m = 0; m < n; ++m) {
        if (getStepState(state, m).initialized)
            continue;
        ShellMuscleStepState& step = initial[m];
        solve(state, m, makeReferenceWarmStart(m), z[m_z0 + m], step.solution);
        step.shell.x_G = step.solution.x_G;
        step.shell.v_G.setZero(3, step.shell.x_G.cols());
        step.initialized = true;
    }
    // inputs of every muscle's step, then the steps in parallel, each into its own results
    std::vector<MuscleBoneElement> elements(n);
    for (int m = 0; m < n; ++m) {
        Runtime& runtime = m_runtime[m];
        findBonePoses(state, m, runtime.X_now);
        for (size_t j = 0; j < runtime.bones.size(); ++j) {
            const SimTK::MobilizedBody& body = matter.getMobilizedBody(runtime.bones[j]);
            runtime.X_next[j] =
                extrapolatePose(runtime.X_now[j], toEigen(body.getBodyAngularVelocity(state)),
                                toEigen(body.getBodyOriginVelocity(state)), h_s);
        }
    }
    updPool().run(n, [&](int m) {
        const ShellMuscleStepState& step =
            initial[m].initialized ? initial[m] : getStepState(state, m);
        Runtime& runtime = m_runtime[m];
        runtime.preparedStep = -1;
        runtime.shell->updStepper().prepare(step.shell, runtime.X_now, runtime.X_next, z[m_z0 + m],
                                            h_s, t, elements[m]);
    });
    for (int m = 0; m < n; ++m) {
        ShellMuscleStepState& step =
            updDiscreteVariable(state, m_stepIndex[m]).updValue<ShellMuscleStepState>();
        if (initial[m].initialized)
            step = std::move(initial[m]);
        step.element = std::move(elements[m]);
        step.X_GB_start = m_runtime[m].X_now;
        step.startTime_s = t;
        step.stepId = ++m_stepCounter;
        m_runtime[m].preparedStep = step.stepId;
    }
    m_stepStatistics.prepareWall_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
}

void ShellMuscleSubsystem::Impl::finishStep(State& state) const {
    if (!isStepped())
        throw Error("ShellMuscleSubsystem::finishStep: the subsystem uses the quasi-static scheme");
    const auto wallStart = std::chrono::steady_clock::now();
    const SimTK::MultibodySystem& system = getMultibodySystem();
    system.realize(state, Stage::Position);
    const int n = getNumMuscles();
    const Vector& z = getZ(state);
    for (int m = 0; m < n; ++m)
        if (!getStepState(state, m).element.isValid())
            throw Error("ShellMuscleSubsystem::finishStep: muscle '" + m_muscles[m].getName() +
                        "' has no prepared step at t = " + std::to_string(state.getTime()) +
                        " s (call prepareStep first)");
    std::vector<ShellMuscleStepState> next(n);
    updPool().run(n, [&](int m) {
        const ShellMuscleStepState& step = getStepState(state, m);
        Runtime& runtime = m_runtime[m];
        MuscleBoneElement element;
        if (runtime.preparedStep != step.stepId)  // the stepper holds another step: redo this one
            runtime.shell->updStepper().prepare(step.shell, step.X_GB_start, step.element.X_GB,
                                                step.element.activation, step.element.step_s,
                                                step.startTime_s, element);
        runtime.preparedStep = -1;
        findBonePoses(state, m, runtime.X_now);
        ShellMuscleStepState& result = next[m];
        result.initialized = true;
        runtime.shell->updStepper().finish(runtime.X_now, z[m_z0 + m], result.shell,
                                           runtime.report);
        ShellMuscleSolution& solution = result.solution;
        solution.x_G = result.shell.x_G;
        solution.gradient_G = runtime.shell->updStepper().getEndGradient();
        solution.activation = std::clamp(z[m_z0 + m], 0.0, 1.0);
        solution.iterations = runtime.report.factorizations;
        solution.continuationSteps = runtime.report.substeps;
        solution.residualNorm_N = runtime.report.residualNorm_N;
        const ShellMuscle& muscle = m_muscles[m];
        const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
        solution.X_GB.clear();
        for (const ShellMuscleAttachment& a : muscle.getAttachments())
            solution.X_GB.push_back(matter.getMobilizedBody(a.body).getBodyTransform(state));
        for (const ShellMuscleContactBody& c : muscle.getContactBodies())
            solution.X_GB.push_back(matter.getMobilizedBody(c.body).getBodyTransform(state));
        fillLoads(m, solution.gradient_G, solution);
    });
    for (int m = 0; m < n; ++m) {
        ShellMuscleStepState& step =
            updDiscreteVariable(state, m_stepIndex[m]).updValue<ShellMuscleStepState>();
        step.shell = std::move(next[m].shell);
        step.solution = std::move(next[m].solution);
        step.element = MuscleBoneElement();
        step.stepId = -1;
        const MuscleStepReport& report = m_runtime[m].report;
        m_stepStatistics.assemblies += report.assemblies;
        m_stepStatistics.factorizations += report.factorizations;
        m_stepStatistics.substeps += report.substeps > 1 ? 1 : 0;
    }
    ++m_stepStatistics.steps;
    m_stepStatistics.finishWall_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
}

ShellMuscleStepStatistics ShellMuscleSubsystem::Impl::getStepStatistics() const {
    ShellMuscleStepStatistics statistics = m_stepStatistics;
    for (const Runtime& runtime : m_runtime)
        if (runtime.shell && isStepped()) {
            const MuscleStepTimings& t = runtime.shell->updStepper().getTimings();
            statistics.assemblyWall_s += t.assembly_s;
            statistics.factorizationWall_s += t.factorization_s;
            statistics.solveWall_s += t.solve_s;
        }
    return statistics;
}

SimTK::Real ShellMuscleSubsystem::Impl::calcPotentialEnergy(const State& state) const {
    double energy = 0;
    for (int m = 0; m < getNumMuscles(); ++m) {
        const auto e = calcEnergies(state, m);
        energy += e.first + e.second;
    }
    return energy;
}

void ShellMuscleSubsystem::Impl::setExcitation(State& state, int m, double e) const {
    checkIndex(m, "setExcitation");
    if (!std::isfinite(e))
        throw Error("ShellMuscleSubsystem::setExcitation: excitation of muscle '" +
                    m_muscles[m].getName() + "' is not finite");
    updDiscreteVariable(state, m_excitationIndex).updValue<Vector>()[m] = e;
}

double ShellMuscleSubsystem::Impl::getExcitation(const State& state, int m) const {
    checkIndex(m, "getExcitation");
    return getDiscreteVariable(state, m_excitationIndex).getValue<Vector>()[m];
}

double ShellMuscleSubsystem::Impl::getActivation(const State& state, int m) const {
    checkIndex(m, "getActivation");
    return getZ(state)[m_z0 + m];
}

void ShellMuscleSubsystem::Impl::setActivation(State& state, int m, double a) const {
    checkIndex(m, "setActivation");
    if (!std::isfinite(a))
        throw Error("ShellMuscleSubsystem::setActivation: activation of muscle '" +
                    m_muscles[m].getName() + "' is not finite");
    updZ(state)[m_z0 + m] = a;
}

double ShellMuscleSubsystem::Impl::getActivationRate(const State& state, int m) const {
    checkIndex(m, "getActivationRate");
    return getCacheEntry(state, m_rateIndex).getValue<Vector>()[m];
}

void ShellMuscleSubsystem::Impl::resetWarmStart(State& state, int m) const {
    checkIndex(m, "resetWarmStart");
    updDiscreteVariable(state, m_warmIndex[m]).updValue<MuscleWarmStart>() =
        makeReferenceWarmStart(m);
}

void ShellMuscleSubsystem::Impl::acceptSolution(State& state) const {
    getMultibodySystem().realize(state, Stage::Dynamics);
    state.autoUpdateDiscreteVariables();
}

const ShellMuscleSolution& ShellMuscleSubsystem::Impl::getSolution(const State& state,
                                                                   int m) const {
    checkIndex(m, "getSolution");
    if (isStepped() && getStepState(state, m).initialized)
        return getStepState(state, m).solution;
    if (!isCacheValueRealized(state, m_solutionIndex[m]))
        throw Error("ShellMuscleSubsystem: the solution of muscle '" + m_muscles[m].getName() +
                    "' is not realized: realize the state to Stage::Dynamics first");
    return getCacheEntry(state, m_solutionIndex[m]).getValue<ShellMuscleSolution>();
}

std::pair<double, double> ShellMuscleSubsystem::Impl::calcEnergies(const State& state,
                                                                   int m) const {
    const ShellMuscleSolution& s = getSolution(state, m);
    MuscleShell& shell = *m_runtime[m].shell;
    ShellNewtonSolver& solver = shell.updSolver();
    MuscleFields::setModelActivation(solver.updModel(), s.activation);
    solver.setPositions(s.x_G);
    solver.setLoadFactor(1.0);
    shell.setContactPoses(makeWarmStart(m, s).X_GB);
    const ShellAssemblyResult result = solver.assemble(false);
    return {result.internalEnergy, result.energy - result.internalEnergy};
}

std::vector<double> ShellMuscleSubsystem::Impl::calcFibreStretches(const State& state,
                                                                   int m) const {
    std::vector<double> stretches;
    FibreStretchTracker::calcFibreStretches(getShellModel(m), getSolution(state, m).x_G, stretches);
    return stretches;
}

std::vector<double> ShellMuscleSubsystem::Impl::calcFibreStresses(const State& state, int m) const {
    const ShellMuscleSolution& s = getSolution(state, m);
    const ShellModel& model = getShellModel(m);
    std::vector<double> stresses = calcFibreStretches(state, m);
    const MuscleShellMaterial& material = *m_muscles[m].getMaterial();
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q) {
        ShellMaterialParameters p = model.getParameters(q);
        p.activation = s.activation;
        stresses[q] = material.calcFibreStress(stresses[q], p).total;
    }
    return stresses;
}

double ShellMuscleSubsystem::Impl::calcLineLength(const Eigen::Matrix3Xd& x_G, int m) const {
    const BSplineSurface& surface = m_muscles[m].getReferenceSurface();
    const double u0 = surface.getKnotsU().getDomainStart(), u1 = surface.getKnotsU().getDomainEnd();
    const double v =
        0.5 * (surface.getKnotsV().getDomainStart() + surface.getKnotsV().getDomainEnd());
    // 3-point Gauss on every knot span (the curve is polynomial per span)
    static const double kNodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
    static const double kWeights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    std::vector<double> breaks;
    const KnotVector& knots = surface.getKnotsU();
    for (int i = 0; i < knots.size(); ++i) {
        const double t = knots[i];
        if (t >= u0 && t <= u1 && (breaks.empty() || t > breaks.back()))
            breaks.push_back(t);
    }
    double length = 0;
    const int sub = 4;  // rational or curved pieces: a few sub-intervals per span
    for (size_t b = 0; b + 1 < breaks.size(); ++b) {
        const double h = (breaks[b + 1] - breaks[b]) / sub;
        for (int s = 0; s < sub; ++s) {
            const double c = breaks[b] + (s + 0.5) * h;
            for (int g = 0; g < 3; ++g) {
                const double u = c + 0.5 * h * kNodes[g];
                length += 0.5 * h * kWeights[g] * surface.calcDerivatives(u, v, x_G).xu.norm();
            }
        }
    }
    return length;
}

SimTK::Vector ShellMuscleSubsystem::Impl::calcGeneralizedForces(const State& state, int m) const {
    Vector tau;
    if (isStepped() && getStepState(state, m).initialized) {
        const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
        SimTK::Vector_<SpatialVec> forces(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
        addSteppedForces(state, m, forces);
        matter.multiplyBySystemJacobianTranspose(state, forces, tau);
        return tau;
    }
    getMultibodySystem().getMatterSubsystem().multiplyBySystemJacobianTranspose(
        state, makeBodyForces(state, getSolution(state, m)), tau);
    return tau;
}

SimTK::Vector ShellMuscleSubsystem::Impl::calcGeneralizedForcesAt(const State& state, int m,
                                                                  double a) const {
    const MuscleWarmStart warm = makeWarmStart(m, getSolution(state, m));
    ShellMuscleSolution perturbed;
    solve(state, m, warm, a, perturbed);
    Vector tau;
    getMultibodySystem().getMatterSubsystem().multiplyBySystemJacobianTranspose(
        state, makeBodyForces(state, perturbed), tau);
    return tau;
}

SimTK::Vector ShellMuscleSubsystem::Impl::calcSteppedForcePerUnitActivation(const State& state,
                                                                            int m) const {
    checkIndex(m, "calcGeneralizedForcePerUnitActivation");
    const ShellMuscleStepState& step = getStepState(state, m);
    if (!step.element.isValid())
        throw Error("ShellMuscleSubsystem::calcGeneralizedForcePerUnitActivation: muscle '" +
                    m_muscles[m].getName() +
                    "' has no prepared step at t = " + std::to_string(state.getTime()) +
                    " s (the stepped scheme takes it from the step: call prepareStep first)");
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    SimTK::Vector_<SpatialVec> forces(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    const std::vector<SimTK::MobilizedBodyIndex>& bones = m_runtime[m].bones;
    const Eigen::VectorXd& w = step.element.wrenchPerActivation;
    for (size_t j = 0; j < bones.size(); ++j)
        forces[bones[j]] +=
            SpatialVec(toVec3(w.segment<3>(6 * j)), toVec3(w.segment<3>(6 * j + 3)));
    Vector tau;
    matter.multiplyBySystemJacobianTranspose(state, forces, tau);
    return tau;
}

const ShellModel& ShellMuscleSubsystem::Impl::getShellModel(int m) const {
    checkIndex(m, "getShellModel");
    if (m_runtime.size() != m_muscles.size())
        throw Error("ShellMuscleSubsystem: realize the topology before asking for shell models");
    return m_runtime[m].shell->getSolver().getModel();
}

// ---------------------------------------------------------------------------------------------
// Handle

ShellMuscleSubsystem::ShellMuscleSubsystem() {
    adoptSubsystemGuts(new Impl());
}

ShellMuscleSubsystem::ShellMuscleSubsystem(SimTK::MultibodySystem& system) {
    adoptSubsystemGuts(new Impl());
    system.addForceSubsystem(*this);
}

const ShellMuscleSubsystem::Impl& ShellMuscleSubsystem::getImpl() const {
    return static_cast<const Impl&>(getSubsystemGuts());
}
ShellMuscleSubsystem::Impl& ShellMuscleSubsystem::updImpl() {
    return static_cast<Impl&>(updSubsystemGuts());
}

int ShellMuscleSubsystem::addMuscle(const ShellMuscle& muscle) {
    return updImpl().addMuscle(muscle);
}
void ShellMuscleSubsystem::setScheme(ShellMuscleScheme scheme) {
    updImpl().setScheme(scheme);
}
ShellMuscleScheme ShellMuscleSubsystem::getScheme() const {
    return getImpl().getScheme();
}
void ShellMuscleSubsystem::setCondensedCoupling(bool condensed) {
    updImpl().setCondensedCoupling(condensed);
}
bool ShellMuscleSubsystem::getCondensedCoupling() const {
    return getImpl().getCondensedCoupling();
}
void ShellMuscleSubsystem::setNumThreads(int numThreads) {
    updImpl().setNumThreads(numThreads);
}
int ShellMuscleSubsystem::getNumThreads() const {
    return getImpl().getNumThreads();
}
void ShellMuscleSubsystem::prepareStep(State& state, double h_s) const {
    getImpl().prepareStep(state, h_s);
}
void ShellMuscleSubsystem::finishStep(State& state) const {
    getImpl().finishStep(state);
}
const MuscleBoneElement& ShellMuscleSubsystem::getStepElement(const State& state, int m) const {
    const Impl& impl = getImpl();
    if (impl.getScheme() != ShellMuscleScheme::LinearizedImplicit)
        throw Error(
            "ShellMuscleSubsystem::getStepElement: the subsystem uses the quasi-static "
            "scheme");
    impl.getMuscle(m);  // checks the index
    return impl.getStepStateOf(state, m).element;
}
const std::vector<SimTK::MobilizedBodyIndex>& ShellMuscleSubsystem::getStepBones(int m) const {
    return getImpl().getStepBones(m);
}
ShellMuscleStepStatistics ShellMuscleSubsystem::getStepStatistics() const {
    return getImpl().getStepStatistics();
}
int ShellMuscleSubsystem::getNumMuscles() const {
    return getImpl().getNumMuscles();
}
const ShellMuscle& ShellMuscleSubsystem::getMuscle(int m) const {
    return getImpl().getMuscle(m);
}
int ShellMuscleSubsystem::getMuscleIndex(const std::string& name) const {
    return getImpl().getMuscleIndex(name);
}
void ShellMuscleSubsystem::setExcitation(State& state, int m, double e) const {
    getImpl().setExcitation(state, m, e);
}
double ShellMuscleSubsystem::getExcitation(const State& state, int m) const {
    return getImpl().getExcitation(state, m);
}
double ShellMuscleSubsystem::getActivation(const State& state, int m) const {
    return getImpl().getActivation(state, m);
}
void ShellMuscleSubsystem::setActivation(State& state, int m, double a) const {
    getImpl().setActivation(state, m, a);
}
double ShellMuscleSubsystem::getActivationRate(const State& state, int m) const {
    return getImpl().getActivationRate(state, m);
}
void ShellMuscleSubsystem::resetWarmStart(State& state, int m) const {
    getImpl().resetWarmStart(state, m);
}
void ShellMuscleSubsystem::acceptSolution(State& state) const {
    getImpl().acceptSolution(state);
}
const ShellMuscleSolution& ShellMuscleSubsystem::getSolution(const State& state, int m) const {
    return getImpl().getSolution(state, m);
}
const ShellMuscleBodyLoad& ShellMuscleSubsystem::getOriginLoad(const State& state, int m) const {
    return getImpl().getSolution(state, m).attachmentLoads[0];
}
const ShellMuscleBodyLoad& ShellMuscleSubsystem::getInsertionLoad(const State& state, int m) const {
    return getImpl().getSolution(state, m).attachmentLoads[1];
}
double ShellMuscleSubsystem::calcStrainEnergy(const State& state, int m) const {
    return getImpl().calcEnergies(state, m).first;
}
double ShellMuscleSubsystem::calcContactEnergy(const State& state, int m) const {
    return getImpl().calcEnergies(state, m).second;
}
std::vector<double> ShellMuscleSubsystem::calcFibreStretches(const State& state, int m) const {
    return getImpl().calcFibreStretches(state, m);
}
std::vector<double> ShellMuscleSubsystem::calcFibreStresses(const State& state, int m) const {
    return getImpl().calcFibreStresses(state, m);
}
double ShellMuscleSubsystem::calcLineLength(const State& state, int m) const {
    return getImpl().calcLineLength(getImpl().getSolution(state, m).x_G, m);
}
SimTK::Vector ShellMuscleSubsystem::calcGeneralizedForces(const State& state, int m) const {
    return getImpl().calcGeneralizedForces(state, m);
}

SimTK::Vector ShellMuscleSubsystem::calcMomentArms(const State& state, int m) const {
    const double tension = getInsertionLoad(state, m).force_G_N.norm();
    if (!(tension > 0))
        throw Error("ShellMuscleSubsystem::calcMomentArms: muscle '" + getMuscle(m).getName() +
                    "' carries no force at t = " + std::to_string(state.getTime()) + " s");
    return calcGeneralizedForces(state, m) / tension;
}

SimTK::Vector ShellMuscleSubsystem::calcExcursionMomentArms(const State& state, int m,
                                                            double h) const {
    const Impl& impl = getImpl();
    const ShellMuscleSolution& current = impl.getSolution(state, m);
    const SimTK::MultibodySystem& system = impl.getMultibodySystem();
    const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    const int nu = state.getNU();
    Vector arms(nu, 0.0);
    for (int i = 0; i < nu; ++i) {
        Vector e(nu, 0.0), dq;
        e[i] = 1.0;
        matter.multiplyByN(state, false, e, dq);
        double length[2];
        for (int side = 0; side < 2; ++side) {
            State perturbed = state;
            perturbed.updQ() += (side == 0 ? h : -h) * dq;
            system.realize(perturbed, Stage::Position);
            // the perturbed solve starts from this state's solution
            const MuscleWarmStart warm = impl.makeWarmStart(m, current);
            length[side] = impl.calcLineLengthAfterSolve(perturbed, m, warm, current.activation);
        }
        arms[i] = -(length[0] - length[1]) / (2 * h);
    }
    return arms;
}

SimTK::Vector ShellMuscleSubsystem::calcGeneralizedForcePerUnitActivation(const State& state, int m,
                                                                          double da) const {
    if (!(da > 0 && da < 0.5))
        throw Error(
            "ShellMuscleSubsystem::calcGeneralizedForcePerUnitActivation: step must be "
            "in (0, 0.5), got " +
            std::to_string(da));
    const Impl& impl = getImpl();
    if (impl.getScheme() == ShellMuscleScheme::LinearizedImplicit)
        return impl.calcSteppedForcePerUnitActivation(state, m);
    const double a = getImpl().getSolution(state, m).activation;
    const double hi = std::min(1.0, a + da), lo = std::max(0.0, a - da);
    return (getImpl().calcGeneralizedForcesAt(state, m, hi) -
            getImpl().calcGeneralizedForcesAt(state, m, lo)) /
           (hi - lo);
}

const ShellModel& ShellMuscleSubsystem::getShellModel(int m) const {
    return getImpl().getShellModel(m);
}
long long ShellMuscleSubsystem::getNumSolves() const {
    return getImpl().getNumSolves();
}
long long ShellMuscleSubsystem::getNumNewtonIterations() const {
    return getImpl().getNumNewtonIterations();
}

long long ShellMuscleSubsystem::getNumPredictorFallbacks() const {
    return getImpl().getNumPredictorFallbacks();
}
std::string ShellMuscleSubsystem::getLastSolveFailure() const {
    return getImpl().getLastSolveFailure();
}

}  // namespace shellmuscle
