#include <shellmuscle/Error.h>
#include <shellmuscle/muscle/MuscleShell.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace shellmuscle {

namespace {

const int kMaxContinuationSteps = 256;
// Largest activation change of one continuation step of a solve from the reference.
const double kMaxActivationStep = 0.1;

}  // namespace

MuscleShell::MuscleShell(std::string name, const BSplineSurface& reference,
                         std::shared_ptr<const MuscleShellMaterial> material,
                         const MuscleFields& fields, const ShellModelOptions& shellOptions,
                         int numBones, std::vector<MuscleBoneAttachment> attachments,
                         std::vector<MuscleContactBody> contacts, const MuscleShellOptions& options)
    : m_name(std::move(name)),
      m_numBones(numBones),
      m_attachments(std::move(attachments)),
      m_contacts(std::move(contacts)),
      m_options(options) {
    const std::string where = "MuscleShell '" + m_name + "': ";
    if (numBones < 1)
        throw Error(where + "a muscle needs at least one bone");
    if (!(options.maxContinuationStep_m > 0) || !std::isfinite(options.maxContinuationStep_m))
        throw Error(where + "the continuation step must be positive");
    if (options.predictorTryIterations < 1)
        throw Error(where + "the predictor's try needs at least one iteration");
    ShellModel model(reference, material, ShellMaterialParameters{}, shellOptions);
    fields.applyTo(model);
    ShellDofMap dofs(model);
    for (const MuscleBoneAttachment& a : m_attachments) {
        if (a.bone < 0 || a.bone >= numBones)
            throw Error(where + "attachment bone " + std::to_string(a.bone) + " out of range");
        for (int k : a.controlPoints)
            dofs.fix(k);
    }
    m_solver =
        std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs), options.newton);
    if (options.followBonesPredictor)
        m_followWeights = calcFollowWeights(reference.getControlPoints(), m_attachments);
    if (!m_contacts.empty()) {
        m_contact = std::make_shared<ShellContactTerm>(options.contact);
        for (const MuscleContactBody& c : m_contacts) {
            if (c.bone < 0 || c.bone >= numBones)
                throw Error(where + "contact bone " + std::to_string(c.bone) + " out of range");
            m_contact->addBody(c.surface.get(), options.contactOffset_m, c.name);
        }
        m_solver->addTerm(m_contact);
    }
}

MuscleShellStepper& MuscleShell::updStepper() {
    if (!m_stepper) {
        std::vector<int> contactBones;
        for (const MuscleContactBody& c : m_contacts)
            contactBones.push_back(c.bone);
        m_stepper = std::make_unique<MuscleShellStepper>(
            m_solver->updModel(), m_solver->getDofMap(), m_solver->getTerms(), m_contact.get(),
            m_attachments, std::move(contactBones), m_numBones, m_name, m_options.step);
    }
    return *m_stepper;
}

MuscleWarmStart MuscleShell::makeReferenceStart(const BonePoses& X_GB_rest) const {
    MuscleWarmStart start;
    start.x_G = m_solver->getModel().getReferenceControlPoints();
    start.X_GB = X_GB_rest;
    start.haveContactPoses = false;
    start.isReference = true;
    return start;
}

void MuscleShell::setContactPoses(const BonePoses& X_GB) {
    for (size_t c = 0; c < m_contacts.size(); ++c) {
        const Eigen::Isometry3d& X = X_GB[m_contacts[c].bone];
        m_contact->setBodyPose(static_cast<int>(c), X.linear(), X.translation());
    }
}

Eigen::MatrixXd MuscleShell::calcFollowWeights(
    const Eigen::Matrix3Xd& x, const std::vector<MuscleBoneAttachment>& attachments) {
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

bool MuscleShell::predictFollowingBones(const MuscleWarmStart& start, const BonePoses& X_GB,
                                        double from, double to) {
    // every control point moves by the blend of the attachment bones' rigid motions between the
    // continuation fractions `from` and `to`
    bool moved = false;
    for (size_t i = 0; i < m_attachments.size() && !moved; ++i) {
        const int b = m_attachments[i].bone;
        moved = !start.X_GB[b].isApprox(X_GB[b], 0.0);
    }
    if (!moved)  // e.g. re-solves at the accepted poses: nothing to predict
        return false;
    const Eigen::Matrix3Xd& x = m_solver->getPositions();
    // same sizes every time: no allocation after the first solve
    m_unpredicted = x;  // the start of the fallback solve
    m_predicted = x;
    for (size_t i = 0; i < m_attachments.size(); ++i) {
        const int b = m_attachments[i].bone;
        const Eigen::Isometry3d motion = interpolatePose(start.X_GB[b], X_GB[b], to) *
                                         interpolatePose(start.X_GB[b], X_GB[b], from).inverse();
        const Eigen::Matrix3d R = motion.linear();
        const Eigen::Vector3d p = motion.translation();
        const Eigen::Index row = static_cast<Eigen::Index>(i);
        for (Eigen::Index k = 0; k < x.cols(); ++k) {
            const double w = m_followWeights(row, k);
            if (w > 0)
                m_predicted.col(k) += w * (R * x.col(k) + p - x.col(k));
        }
    }
    m_solver->setPositions(m_predicted);
    return true;
}

ShellNewtonReport MuscleShell::solveFrom(bool predicted, MuscleStaticReport& report) {
    const auto count = [&](int iterations) {
        report.iterations += iterations;
        m_numIterations += iterations;
    };
    ShellNewtonSolver& solver = *m_solver;
    if (predicted) {
        // The predicted start can be worse than the last solution: blended bone motions kink a
        // slack strip whose ends turn about a joint between them, and carry a wrapped sheet
        // into its obstacle. So it gets a short try (no step halvings, predictorTryIterations)
        // and, failing that, the solve starts again from the shape the prediction started from.
        struct RestoreOptions {  // also when solve() throws something else
            ShellNewtonOptions& options;
            const ShellNewtonOptions full;
            ~RestoreOptions() { options = full; }
        } restore{solver.updOptions(), solver.getOptions()};
        restore.options.maxIterations =
            std::min(restore.full.maxIterations, m_options.predictorTryIterations);
        restore.options.maxStepHalvings = 0;
        try {
            const ShellNewtonReport result = solver.solve(1.0);
            count(result.iterations);
            return result;
        } catch (const ConvergenceError& e) {
            count(e.getIterations());
            ++m_numPredictorFallbacks;
        }
        restore.options = restore.full;
        solver.setPositions(m_unpredicted);
    }
    const ShellNewtonReport result = solver.solve(1.0);
    count(result.iterations);
    return result;
}

MuscleStaticReport MuscleShell::solveStatic(const BonePoses& X_GB, const MuscleWarmStart& start,
                                            double activation, double time_s) {
    if (!std::isfinite(activation))
        throw Error("MuscleShell '" + m_name +
                    "': activation is not finite at t = " + std::to_string(time_s) + " s");
    if (static_cast<int>(X_GB.size()) != m_numBones ||
        static_cast<int>(start.X_GB.size()) != m_numBones)
        throw Error("MuscleShell '" + m_name + "': expected the poses of " +
                    std::to_string(m_numBones) + " bones");
    ShellNewtonSolver& solver = *m_solver;
    const double a = std::clamp(activation, 0.0, 1.0);
    // From the stress-free reference the bones move first at the minimum activation (a taut sheet
    // is easier to move than a slack or a strongly contracting one), then the activation goes to
    // its value in steps of at most kMaxActivationStep.
    const double startActivation = start.isReference ? m_options.minimumActivation : a;
    MuscleFields::setModelActivation(solver.updModel(), startActivation);

    // continuation: no Newton solve starts farther than the step from its target
    double maxMove_m = 0;
    for (const MuscleBoneAttachment& att : m_attachments)
        for (size_t j = 0; j < att.controlPoints.size(); ++j) {
            const Eigen::Vector3d target = X_GB[att.bone] * att.p_BQ[j];
            maxMove_m = std::max(maxMove_m, (target - start.x_G.col(att.controlPoints[j])).norm());
        }
    if (start.haveContactPoses)
        for (const MuscleContactBody& c : m_contacts) {
            const Eigen::Isometry3d X01 = X_GB[c.bone] * start.X_GB[c.bone].inverse();
            for (int k = 0; k < start.x_G.cols(); ++k) {
                const Eigen::Vector3d x = start.x_G.col(k);
                maxMove_m = std::max(maxMove_m, (X01 * x - x).norm());
            }
        }
    const int steps = std::min(
        kMaxContinuationSteps,
        std::max(1, static_cast<int>(std::ceil(maxMove_m / m_options.maxContinuationStep_m))));

    solver.setPositions(start.x_G);
    solver.setLoadFactor(1.0);
    ShellDofMap& dofs = solver.updDofMap();
    MuscleStaticReport report;
    report.continuationSteps = steps;
    const int activationSteps =
        startActivation != a ? std::max(1, static_cast<int>(std::ceil(
                                               std::abs(a - startActivation) / kMaxActivationStep)))
                             : 0;
    for (int step = 1; step <= steps + activationSteps; ++step) {
        const double s = std::min(1.0, static_cast<double>(step) / steps);
        if (step > steps)
            MuscleFields::setModelActivation(
                solver.updModel(),
                startActivation + (a - startActivation) * (step - steps) / activationSteps);
        bool predict = false;
        if (step <= steps && m_followWeights.size() > 0)
            predict = predictFollowingBones(start, X_GB, static_cast<double>(step - 1) / steps, s);
        for (const MuscleBoneAttachment& att : m_attachments) {
            const Eigen::Isometry3d X = interpolatePose(start.X_GB[att.bone], X_GB[att.bone], s);
            for (size_t j = 0; j < att.controlPoints.size(); ++j)
                dofs.setPrescribedPosition(att.controlPoints[j], X * att.p_BQ[j]);
        }
        for (size_t c = 0; c < m_contacts.size(); ++c) {
            const int b = m_contacts[c].bone;
            const Eigen::Isometry3d X =
                start.haveContactPoses ? interpolatePose(start.X_GB[b], X_GB[b], s) : X_GB[b];
            m_contact->setBodyPose(static_cast<int>(c), X.linear(), X.translation());
        }
        try {
            report.residualNorm_N = solveFrom(predict, report).residualNorm;
        } catch (const ConvergenceError& e) {
            std::ostringstream message;
            message << "muscle '" << m_name << "': no static equilibrium at t = " << time_s
                    << " s (continuation step " << step << " of " << steps + activationSteps
                    << ", activation " << a << "), residual " << e.getResidualNorm() << " N after "
                    << e.getIterations() << " iterations: " << e.what();
            throw ConvergenceError(message.str(), e.getIterations(), e.getResidualNorm());
        }
    }
    ++m_numSolves;
    if (solver.getNumFreeDofs() == 0)
        solver.assemble(false);
    if (m_contact)
        m_contact->calcResults(solver.getModel(), solver.getPositions());
    return report;
}

}  // namespace shellmuscle
