#include "simbody/ShellMuscleSubsystemImpl.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/fields/FibreStretchTracker.h>

#include <Eigen/Geometry>

#include <algorithm>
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

namespace {

Eigen::Vector3d toEigen(const Vec3& v) {
    return {v[0], v[1], v[2]};
}
Vec3 toVec3(const Eigen::Vector3d& v) {
    return {v[0], v[1], v[2]};
}
Eigen::Matrix3d toEigen(const SimTK::Rotation& R) {
    Eigen::Matrix3d M;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            M(r, c) = R.asMat33()(r, c);
    return M;
}

// Pose a fraction s of the way from X0 to X1: straight line for the origin, rotation about the
// fixed axis of R0^T R1.
Transform interpolate(const Transform& X0, const Transform& X1, double s) {
    if (s >= 1.0)
        return X1;
    const SimTK::Rotation R01 = ~X0.R() * X1.R();
    const SimTK::Vec4 angleAxis = R01.convertRotationToAngleAxis();
    SimTK::Rotation R = X0.R();
    if (std::abs(angleAxis[0]) > 0)
        R = X0.R() * SimTK::Rotation(s * angleAxis[0],
                                     SimTK::UnitVec3(angleAxis[1], angleAxis[2], angleAxis[3]));
    return Transform(R, X0.p() + s * (X1.p() - X0.p()));
}

const int kMaxContinuationSteps = 256;
// Largest activation change of one continuation step of a solve from the reference.
const double kMaxActivationStep = 0.1;
// Newton iterations a solve from the predicted start gets before it falls back (see solveFrom):
// warm-started muscle solves of the abduction take 3-16, the hard ones hundreds.
const int kPredictedTryIterations = 100;

}  // namespace

// ---------------------------------------------------------------------------------------------
// Impl

ShellMuscleSubsystem::Impl::Impl() : SimTK::ForceSubsystem::Guts("ShellMuscleSubsystem", "0.1") {}

ShellMuscleSubsystem::Impl::Impl(const Impl& other)
    : SimTK::ForceSubsystem::Guts(other), m_muscles(other.m_muscles) {}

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
        ShellModel model(muscle.getReferenceSurface(), muscle.getMaterial(),
                         ShellMaterialParameters{}, muscle.getShellOptions());
        muscle.getFields().applyTo(model);
        ShellDofMap dofs(model);
        for (const ShellMuscleAttachment& a : muscle.getAttachments())
            for (int k : a.controlPoints)
                dofs.fix(k);
        m_runtime[m].solver = std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs),
                                                                  muscle.getNewtonOptions());
        m_runtime[m].followWeights =
            muscle.getFollowBonesPredictor() ? calcFollowWeights(muscle) : Eigen::MatrixXd();
        if (!muscle.getContactBodies().empty()) {
            // the surfaces are kept alive by the muscle description held here
            auto term = std::make_shared<ShellContactTerm>(muscle.getContactOptions());
            for (const ShellMuscleContactBody& c : muscle.getContactBodies())
                term->addBody(c.surface.get(), muscle.getContactOffset_m(), c.name);
            m_runtime[m].solver->addTerm(term);
            m_runtime[m].contact = term;
        }
    }
}

ShellMuscleWarmStart ShellMuscleSubsystem::Impl::makeReferenceWarmStart(int m) const {
    const ShellMuscle& muscle = m_muscles[m];
    ShellMuscleWarmStart warm;
    warm.x_G = muscle.getReferenceSurface().getControlPoints();
    for (const ShellMuscleAttachment& a : muscle.getAttachments())
        warm.X_GB.push_back(a.X_GB_rest);
    warm.X_GB.resize(muscle.getAttachments().size() + muscle.getContactBodies().size());
    warm.haveContactPoses = false;
    warm.isReference = true;
    return warm;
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
            state, Stage::Dynamics, new Value<ShellMuscleWarmStart>(makeReferenceWarmStart(m)),
            Stage::Dynamics);
        m_solutionIndex[m] =
            allocateCacheEntry(state, Stage::Dynamics, new Value<ShellMuscleSolution>());
    }
    m_rateIndex = allocateCacheEntry(state, Stage::Dynamics, new Value<Vector>(Vector(n, 0.0)));
    return 0;
}

void ShellMuscleSubsystem::Impl::solve(const State& state, int m, const ShellMuscleWarmStart& warm,
                                       double activation, ShellMuscleSolution& solution) const {
    const ShellMuscle& muscle = m_muscles[m];
    ShellNewtonSolver& solver = *m_runtime[m].solver;
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    if (!std::isfinite(activation))
        throw Error("ShellMuscleSubsystem: muscle '" + muscle.getName() +
                    "': activation is not finite at t = " + std::to_string(state.getTime()) + " s");
    const double a = std::clamp(activation, 0.0, 1.0);
    // From the stress-free reference the bones move first at the minimum activation (a taut sheet
    // is easier to move than a slack or a strongly contracting one), then the activation goes to
    // its value in steps of at most kMaxActivationStep.
    const double startActivation =
        warm.isReference ? muscle.getActivationDynamics().getParameters().minimumActivation : a;
    MuscleFields::setModelActivation(solver.updModel(), startActivation);

    const auto& attachments = muscle.getAttachments();
    const size_t numAttachments = attachments.size();
    const size_t numBodies = numAttachments + muscle.getContactBodies().size();
    solution.X_GB.resize(numBodies);
    for (size_t i = 0; i < numAttachments; ++i)
        solution.X_GB[i] = matter.getMobilizedBody(attachments[i].body).getBodyTransform(state);
    for (size_t c = 0; c < muscle.getContactBodies().size(); ++c)
        solution.X_GB[numAttachments + c] =
            matter.getMobilizedBody(muscle.getContactBodies()[c].body).getBodyTransform(state);

    // continuation: no Newton solve starts farther than the step from its target
    double maxMove_m = 0;
    for (size_t i = 0; i < numAttachments; ++i) {
        const ShellMuscleAttachment& att = attachments[i];
        for (size_t j = 0; j < att.controlPoints.size(); ++j) {
            const Eigen::Vector3d target = toEigen(solution.X_GB[i] * att.stations_B[j]);
            maxMove_m = std::max(maxMove_m, (target - warm.x_G.col(att.controlPoints[j])).norm());
        }
    }
    const size_t numContacts = muscle.getContactBodies().size();
    if (warm.haveContactPoses) {
        for (size_t c = 0; c < numContacts; ++c) {
            const Transform X01 =
                solution.X_GB[numAttachments + c] * ~warm.X_GB[numAttachments + c];
            for (int k = 0; k < warm.x_G.cols(); ++k) {
                const Eigen::Vector3d x = warm.x_G.col(k);
                maxMove_m = std::max(maxMove_m, (toEigen(X01 * toVec3(x)) - x).norm());
            }
        }
    }
    const int steps = std::min(
        kMaxContinuationSteps,
        std::max(1, static_cast<int>(std::ceil(maxMove_m / muscle.getMaxContinuationStep_m()))));

    solver.setPositions(warm.x_G);
    solver.setLoadFactor(1.0);
    ShellDofMap& dofs = solver.updDofMap();
    solution.iterations = 0;
    solution.continuationSteps = steps;
    solution.activation = a;
    const int activationSteps =
        startActivation != a ? std::max(1, static_cast<int>(std::ceil(
                                               std::abs(a - startActivation) / kMaxActivationStep)))
                             : 0;
    Runtime& runtime = m_runtime[m];
    for (int step = 1; step <= steps + activationSteps; ++step) {
        const double s = std::min(1.0, static_cast<double>(step) / steps);
        if (step > steps)
            MuscleFields::setModelActivation(
                solver.updModel(),
                startActivation + (a - startActivation) * (step - steps) / activationSteps);
        bool predict = false;
        if (step <= steps && runtime.followWeights.size() > 0) {
            predict =
                predictFollowingBones(m, warm, solution, static_cast<double>(step - 1) / steps, s);
        }
        for (size_t i = 0; i < numAttachments; ++i) {
            const ShellMuscleAttachment& att = attachments[i];
            const Transform X = interpolate(warm.X_GB[i], solution.X_GB[i], s);
            for (size_t j = 0; j < att.controlPoints.size(); ++j)
                dofs.setPrescribedPosition(att.controlPoints[j], toEigen(X * att.stations_B[j]));
        }
        for (size_t c = 0; c < numContacts; ++c) {
            const Transform& target = solution.X_GB[numAttachments + c];
            const Transform X = warm.haveContactPoses
                                    ? interpolate(warm.X_GB[numAttachments + c], target, s)
                                    : target;
            setContactPose(m, static_cast<int>(c), X);
        }
        try {
            const ShellNewtonReport report = solveFrom(solver, predict, runtime, solution);
            solution.residualNorm_N = report.residualNorm;
        } catch (const ConvergenceError& e) {
            std::ostringstream message;
            message << "ShellMuscleSubsystem: muscle '" << muscle.getName()
                    << "': no static equilibrium at t = " << state.getTime()
                    << " s (continuation step " << step << " of " << steps + activationSteps
                    << ", activation " << a << "), residual " << e.getResidualNorm() << " N after "
                    << e.getIterations() << " iterations: " << e.what();
            m_lastFailure = message.str();
            throw ConvergenceError(message.str(), e.getIterations(), e.getResidualNorm());
        }
    }
    ++m_numSolves;
    if (solver.getNumFreeDofs() == 0)
        solver.assemble(false);
    solution.x_G = solver.getPositions();
    solution.gradient_G = solver.getFullGradient();

    // reactions: minus the gradient at the attached control points, moments about body origins
    solution.attachmentLoads.resize(numAttachments);
    for (size_t i = 0; i < numAttachments; ++i) {
        const ShellMuscleAttachment& att = attachments[i];
        const Eigen::Vector3d origin = toEigen(solution.X_GB[i].p());
        Eigen::Vector3d f = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
        for (int k : att.controlPoints) {
            const Eigen::Vector3d fk = -solution.gradient_G.col(k);
            f += fk;
            moment += (solution.x_G.col(k) - origin).cross(fk);
        }
        solution.attachmentLoads[i] = {att.body, toVec3(f), toVec3(moment)};
    }
    solution.contactLoads.resize(numContacts);
    solution.maxPenetration_m = 0;
    solution.contactPressure_Pa.clear();
    if (numContacts > 0) {
        ShellContactTerm& contact = *m_runtime[m].contact;
        contact.calcResults(solver.getModel(), solution.x_G);
        for (size_t c = 0; c < numContacts; ++c) {
            const ShellContactBodyResult& r = contact.getBodyResult(static_cast<int>(c));
            solution.contactLoads[c] = {muscle.getContactBodies()[c].body, toVec3(r.force_G_N),
                                        toVec3(r.moment_G_Nm)};
        }
        solution.maxPenetration_m = contact.getMaxPenetration_m();
        solution.contactPressure_Pa = contact.getPressures_Pa();
    }
}

Eigen::MatrixXd ShellMuscleSubsystem::Impl::calcFollowWeights(const ShellMuscle& muscle) {
    const Eigen::Matrix3Xd& x = muscle.getReferenceSurface().getControlPoints();
    const auto& attachments = muscle.getAttachments();
    Eigen::MatrixXd w =
        Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(attachments.size()), x.cols());
    if (attachments.empty())
        return w;
    for (int k = 0; k < x.cols(); ++k) {
        for (size_t i = 0; i < attachments.size(); ++i) {
            double d2 = std::numeric_limits<double>::infinity();
            for (int c : attachments[i].controlPoints)
                d2 = std::min(d2, (x.col(k) - x.col(c)).squaredNorm());
            // an attached point (d = 0) follows its own attachment only
            w(static_cast<Eigen::Index>(i), k) = d2 > 0 ? 1.0 / d2 : 1e300;
        }
        w.col(k) /= w.col(k).sum();
    }
    return w;
}

bool ShellMuscleSubsystem::Impl::predictFollowingBones(int m, const ShellMuscleWarmStart& warm,
                                                       const ShellMuscleSolution& solution,
                                                       double from, double to) const {
    // every control point moves by the blend of the attachment bones' rigid motions between the
    // continuation fractions `from` and `to`
    const auto& attachments = m_muscles[m].getAttachments();
    bool moved = false;
    for (size_t i = 0; i < attachments.size() && !moved; ++i)
        moved = warm.X_GB[i].p() != solution.X_GB[i].p() ||
                warm.X_GB[i].R().asMat33() != solution.X_GB[i].R().asMat33();
    if (!moved)  // e.g. the dtau/da re-solves at the accepted poses: nothing to predict
        return false;
    Runtime& runtime = m_runtime[m];
    ShellNewtonSolver& solver = *runtime.solver;
    const Eigen::Matrix3Xd& x = solver.getPositions();
    // same sizes every time: no allocation after the first solve
    runtime.unpredicted = x;  // the start of the fallback solve
    runtime.predicted = x;
    for (size_t i = 0; i < attachments.size(); ++i) {
        const Transform motion = interpolate(warm.X_GB[i], solution.X_GB[i], to) *
                                 ~interpolate(warm.X_GB[i], solution.X_GB[i], from);
        const Eigen::Matrix3d R = toEigen(motion.R());
        const Eigen::Vector3d p = toEigen(motion.p());
        const Eigen::Index row = static_cast<Eigen::Index>(i);
        for (Eigen::Index k = 0; k < x.cols(); ++k) {
            const double w = runtime.followWeights(row, k);
            if (w > 0)
                runtime.predicted.col(k) += w * (R * x.col(k) + p - x.col(k));
        }
    }
    solver.setPositions(runtime.predicted);
    return true;
}

ShellNewtonReport ShellMuscleSubsystem::Impl::solveFrom(ShellNewtonSolver& solver, bool predicted,
                                                        Runtime& runtime,
                                                        ShellMuscleSolution& solution) const {
    const auto count = [&](int iterations) {
        solution.iterations += iterations;
        m_numIterations += iterations;
    };
    if (predicted) {
        // The predicted start can be worse than the last solution: blended bone motions kink a
        // slack strip whose ends turn about a joint between them, and carry a wrapped sheet
        // into its obstacle. So it gets a short try (no step halvings, kPredictedTryIterations)
        // and, failing that, the solve starts again from the shape the prediction started from.
        struct RestoreOptions {  // also when solve() throws something else
            ShellNewtonOptions& options;
            const ShellNewtonOptions full;
            ~RestoreOptions() { options = full; }
        } restore{solver.updOptions(), solver.getOptions()};
        restore.options.maxIterations =
            std::min(restore.full.maxIterations, kPredictedTryIterations);
        restore.options.maxStepHalvings = 0;
        try {
            const ShellNewtonReport report = solver.solve(1.0);
            count(report.iterations);
            return report;
        } catch (const ConvergenceError& e) {
            count(e.getIterations());
            ++m_numPredictorFallbacks;
        }
        restore.options = restore.full;
        solver.setPositions(runtime.unpredicted);
    }
    const ShellNewtonReport report = solver.solve(1.0);
    count(report.iterations);
    return report;
}

void ShellMuscleSubsystem::Impl::setContactPose(int m, int c, const Transform& X_GB) const {
    m_runtime[m].contact->setBodyPose(c, toEigen(X_GB.R()), toEigen(X_GB.p()));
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
        const ShellMuscleWarmStart& warm =
            getDiscreteVariable(state, m_warmIndex[m]).getValue<ShellMuscleWarmStart>();
        ShellMuscleSolution& solution =
            updCacheEntry(state, m_solutionIndex[m]).updValue<ShellMuscleSolution>();
        solve(state, m, warm, z[m_z0 + m], solution);
        markCacheValueRealized(state, m_solutionIndex[m]);

        ShellMuscleWarmStart& next =
            updDiscreteVarUpdateValue(state, m_warmIndex[m]).updValue<ShellMuscleWarmStart>();
        next.x_G = solution.x_G;
        next.X_GB = solution.X_GB;
        next.haveContactPoses = true;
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
    updDiscreteVariable(state, m_warmIndex[m]).updValue<ShellMuscleWarmStart>() =
        makeReferenceWarmStart(m);
}

void ShellMuscleSubsystem::Impl::acceptSolution(State& state) const {
    getMultibodySystem().realize(state, Stage::Dynamics);
    state.autoUpdateDiscreteVariables();
}

const ShellMuscleSolution& ShellMuscleSubsystem::Impl::getSolution(const State& state,
                                                                   int m) const {
    checkIndex(m, "getSolution");
    if (!isCacheValueRealized(state, m_solutionIndex[m]))
        throw Error("ShellMuscleSubsystem: the solution of muscle '" + m_muscles[m].getName() +
                    "' is not realized: realize the state to Stage::Dynamics first");
    return getCacheEntry(state, m_solutionIndex[m]).getValue<ShellMuscleSolution>();
}

std::pair<double, double> ShellMuscleSubsystem::Impl::calcEnergies(const State& state,
                                                                   int m) const {
    const ShellMuscleSolution& s = getSolution(state, m);
    ShellNewtonSolver& solver = *m_runtime[m].solver;
    MuscleFields::setModelActivation(solver.updModel(), s.activation);
    solver.setPositions(s.x_G);
    solver.setLoadFactor(1.0);
    const size_t numAttachments = m_muscles[m].getAttachments().size();
    for (size_t c = 0; c < m_muscles[m].getContactBodies().size(); ++c)
        setContactPose(m, static_cast<int>(c), s.X_GB[numAttachments + c]);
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
    getMultibodySystem().getMatterSubsystem().multiplyBySystemJacobianTranspose(
        state, makeBodyForces(state, getSolution(state, m)), tau);
    return tau;
}

SimTK::Vector ShellMuscleSubsystem::Impl::calcGeneralizedForcesAt(const State& state, int m,
                                                                  double a) const {
    const ShellMuscleSolution& current = getSolution(state, m);
    ShellMuscleWarmStart warm;
    warm.x_G = current.x_G;
    warm.X_GB = current.X_GB;
    warm.haveContactPoses = true;
    ShellMuscleSolution perturbed;
    solve(state, m, warm, a, perturbed);
    Vector tau;
    getMultibodySystem().getMatterSubsystem().multiplyBySystemJacobianTranspose(
        state, makeBodyForces(state, perturbed), tau);
    return tau;
}

const ShellModel& ShellMuscleSubsystem::Impl::getShellModel(int m) const {
    checkIndex(m, "getShellModel");
    if (m_runtime.size() != m_muscles.size())
        throw Error("ShellMuscleSubsystem: realize the topology before asking for shell models");
    return m_runtime[m].solver->getModel();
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
            ShellMuscleWarmStart warm;
            warm.x_G = current.x_G;
            warm.X_GB = current.X_GB;
            warm.haveContactPoses = true;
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
