#include <shellmuscle/Error.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/muscle/MuscleShellStepper.h>
#include <shellmuscle/shell/ShellMass.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace shellmuscle {

namespace {

// Adds the wall time of its scope to `total` (s).
class ScopedTimer {
public:
    explicit ScopedTimer(double& total)
        : m_total(total), m_start(std::chrono::steady_clock::now()) {}
    ~ScopedTimer() {
        m_total +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    }

private:
    double& m_total;
    std::chrono::steady_clock::time_point m_start;
};

// Velocity of a point at r from the bone origin for unit twist component c: rotation about axis
// c (c < 3) or translation along axis c - 3.
Eigen::Vector3d twistField(int c, const Eigen::Vector3d& r) {
    if (c < 3)
        return Eigen::Vector3d::Unit(c).cross(r);
    return Eigen::Vector3d::Unit(c - 3);
}

}  // namespace

void checkMuscleStepOptions(const MuscleStepOptions& options, const std::string& where) {
    if (!(options.density_kg_per_m3 > 0) || !std::isfinite(options.density_kg_per_m3) ||
        !options.gravity_G.allFinite() || options.maxIterations < 1 ||
        !(options.residualTolerance > 0) || options.maxSubsteps < 1 ||
        !(options.maxPenetrationIncrease_m > 0) || !(options.indefiniteShift > 0) ||
        !std::isfinite(options.indefiniteShift))
        throw Error(where +
                    "invalid step options (density > 0, finite gravity, maxIterations >= 1, "
                    "residualTolerance > 0, maxSubsteps >= 1, maxPenetrationIncrease_m > 0, "
                    "indefiniteShift > 0)");
}

// -- MuscleBoneElement ------------------------------------------------------------------------

void MuscleBoneElement::calcWrenches(const BonePoses& X_GB_now, double a,
                                     Eigen::VectorXd& wrenches) const {
    const int numBones = static_cast<int>(X_GB.size());
    Eigen::VectorXd motion(6 * numBones);
    for (int j = 0; j < numBones; ++j)
        motion.segment<6>(6 * j) = calcBoneMotion(X_GB[j], X_GB_now[j]);
    // The twist rotates about the predicted origin and then translates it, so the moment of
    // the affine model is already about the bone's current origin.
    wrenches = wrench - stiffness * motion + (a - activation) * wrenchPerActivation;
}

// -- MuscleShellStepper -----------------------------------------------------------------------

MuscleShellStepper::MuscleShellStepper(ShellModel& model, const ShellDofMap& dofs,
                                       const ShellAssembler::Terms& terms,
                                       ShellContactTerm* contact,
                                       std::vector<MuscleBoneAttachment> attachments,
                                       std::vector<int> contactBones, int numBones,
                                       std::string name, const MuscleStepOptions& options)
    : m_model(model),
      m_dofs(dofs),
      m_contact(contact),
      m_attachments(std::move(attachments)),
      m_contactBones(std::move(contactBones)),
      m_numBones(numBones),
      m_name(std::move(name)),
      m_options(options) {
    const std::string where = "MuscleShellStepper (muscle '" + m_name + "'): ";
    if (numBones < 1)
        throw Error(where + "a muscle needs at least one bone");
    checkMuscleStepOptions(options, where);
    const int numPoints = model.getNumControlPoints();
    for (const MuscleBoneAttachment& a : m_attachments) {
        if (a.bone < 0 || a.bone >= numBones)
            throw Error(where + "attachment bone " + std::to_string(a.bone) + " is not in 0.." +
                        std::to_string(numBones - 1));
        if (a.controlPoints.size() != a.p_BQ.size())
            throw Error(where + "an attachment has " + std::to_string(a.controlPoints.size()) +
                        " control points but " + std::to_string(a.p_BQ.size()) + " stations");
        for (int k : a.controlPoints) {
            if (k < 0 || k >= numPoints)
                throw Error(where + "attached control point " + std::to_string(k) +
                            " out of range");
            for (int c = 0; c < 3; ++c)
                if (!dofs.isFixed(k, c))
                    throw Error(where + "attached control point " + std::to_string(k) +
                                " is free in the dof map");
        }
    }
    const int numContacts = contact ? contact->getNumBodies() : 0;
    if (static_cast<int>(m_contactBones.size()) != numContacts)
        throw Error(where + std::to_string(m_contactBones.size()) + " contact bones for " +
                    std::to_string(numContacts) + " contact bodies");
    for (int bone : m_contactBones)
        if (bone < 0 || bone >= numBones)
            throw Error(where + "contact bone " + std::to_string(bone) + " out of range");
    for (const auto& term : terms)
        if (!term->isSymmetric())
            throw Error(where + "the term '" + term->getName() +
                        "' is not symmetric; the stepper needs a potential");
    m_assembler.initialize(model, dofs, terms, true);
    m_assembler.setTensionOnlyGeometricStiffness(m_options.tensionOnlyGeometricStiffness);

    m_masses = calcLumpedMasses(model, options.density_kg_per_m3);
    for (const MuscleBoneAttachment& a : m_attachments)
        for (int k : a.controlPoints)
            m_masses[k] = 0;
    const int numFree = dofs.getNumFreeDofs();
    m_dofMasses = Eigen::VectorXd::Zero(numFree);
    for (int k = 0; k < numPoints; ++k)
        for (int c = 0; c < 3; ++c) {
            const int d = dofs.getDof(k, c);
            if (d >= 0)
                m_dofMasses[d] += m_masses[k];
        }
    m_gradient.setZero(3, numPoints);
    m_gradient2.setZero(3, numPoints);
    m_field.setZero(3, numPoints);
    m_product.setZero(3, numPoints);
    m_x.setZero(3, numPoints);
    m_endGradient.setZero(3, numPoints);
    m_y.setZero(3, numPoints);
    m_coupling.setZero(numFree, 6 * numBones);
    m_fixedBones.assign(numBones, false);
    m_Z.setZero(numFree, 6 * numBones);
}

void MuscleShellStepper::setFixedBones(const std::vector<bool>& fixed) {
    if (static_cast<int>(fixed.size()) != m_numBones)
        throw Error("MuscleShellStepper (muscle '" + m_name +
                    "'): " + std::to_string(fixed.size()) + " flags for " +
                    std::to_string(m_numBones) + " bones");
    m_fixedBones = fixed;
}

void MuscleShellStepper::fail(const std::string& what, double residual) const {
    std::ostringstream message;
    message << "MuscleShellStepper: muscle '" << m_name << "', step from t = " << m_time
            << " s (h = " << m_h << " s): " << what;
    throw ConvergenceError(message.str(), 0, residual);
}

void MuscleShellStepper::setPoses(const BonePoses& X_GB, Eigen::Matrix3Xd& x) const {
    for (const MuscleBoneAttachment& a : m_attachments) {
        const Eigen::Isometry3d& X = X_GB[a.bone];
        for (size_t j = 0; j < a.controlPoints.size(); ++j)
            x.col(a.controlPoints[j]) = X * a.p_BQ[j];
    }
    for (size_t i = 0; i < m_contactBones.size(); ++i) {
        const Eigen::Isometry3d& X = X_GB[m_contactBones[i]];
        m_contact->setBodyPose(static_cast<int>(i), X.linear(), X.translation());
    }
}

void MuscleShellStepper::setActivation(double a) {
    MuscleFields::setModelActivation(m_model, std::clamp(a, 0.0, 1.0));
}

bool MuscleShellStepper::assembleGradient(const Eigen::Matrix3Xd& x, bool wantTangent,
                                          Eigen::Matrix3Xd& g) {
    ScopedTimer timer(m_timings.assembly_s);
    const ShellAssemblyResult result = m_assembler.assemble(x, 1.0, wantTangent);
    if (!result.valid)
        return false;
    g = m_assembler.getFullGradient();
    if (!m_options.gravity_G.isZero())
        for (int k = 0; k < g.cols(); ++k)
            g.col(k) -= m_masses[k] * m_options.gravity_G;
    return g.allFinite();
}

bool MuscleShellStepper::factorize(double h_s, MuscleStepReport* report) {
    ScopedTimer timer(m_timings.factorization_s);
    m_assembler.addToDiagonal(m_dofMasses / (h_s * h_s));
    const Eigen::SparseMatrix<double>& A = m_assembler.getTangent();
    if (!m_analyzed) {
        m_ldlt.analyzePattern(A);
        m_analyzed = true;
    }
    m_ldlt.setShift(0.0, 1.0);
    m_ldlt.factorize(A);
    if (report)
        ++report->factorizations;
    if (m_ldlt.info() == Eigen::Success && (m_ldlt.vectorD().array() > 0).all()) {
        m_lastShift = 0;
        return true;
    }
    // Hessian modification (Nocedal & Wright 2006, Sec. 3.4): a snapping or wrinkling sheet's
    // tangent can outweigh its inertia; the shifted step is still a descent step of the
    // step's incremental potential.
    const double maxDiagonal = A.diagonal().cwiseAbs().maxCoeff();
    if (!(maxDiagonal > 0) || !std::isfinite(maxDiagonal))
        return false;
    double tau = std::max(m_options.indefiniteShift * maxDiagonal, 0.1 * m_lastShift);
    for (int attempt = 0; attempt < 40; ++attempt, tau *= 10.0) {
        m_ldlt.setShift(tau, 1.0);
        m_ldlt.factorize(A);
        if (m_ldlt.info() == Eigen::Success && (m_ldlt.vectorD().array() > 0).all()) {
            m_lastShift = tau;
            if (report)
                ++report->shiftedFactorizations;
            return true;
        }
    }
    return false;
}

void MuscleShellStepper::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution) {
    ScopedTimer timer(m_timings.solve_s);
    const std::vector<int>& permutation = m_assembler.getPermutation();
    const int n = static_cast<int>(rhs.size());
    m_permuted.resize(n);
    for (int d = 0; d < n; ++d)
        m_permuted[permutation[d]] = rhs[d];
    m_permutedSolution = m_ldlt.solve(m_permuted);
    solution.resize(n);
    for (int d = 0; d < n; ++d)
        solution[d] = m_permutedSolution[permutation[d]];
}

void MuscleShellStepper::calcStepResidual(const MuscleShellState& from, const Eigen::Matrix3Xd& x,
                                          const Eigen::Matrix3Xd& gradient, double h_s,
                                          Eigen::VectorXd& r) const {
    // M ((x - x0) / h - v) / h + dE/dx on the free dofs
    Eigen::Matrix3Xd field = gradient;
    for (int k = 0; k < x.cols(); ++k)
        if (m_masses[k] > 0)
            field.col(k) +=
                m_masses[k] * ((x.col(k) - from.x_G.col(k)) / h_s - from.v_G.col(k)) / h_s;
    m_dofs.reduce(field, r);
}

void MuscleShellStepper::prepare(const MuscleShellState& state, const BonePoses& X_GB_start,
                                 const BonePoses& X_GB_predicted, double activation, double h_s,
                                 double time_s, MuscleBoneElement& element) {
    m_time = time_s;
    m_h = h_s;
    if (!(h_s > 0) || !std::isfinite(h_s))
        fail("the step must be positive and finite", 0);
    if (static_cast<int>(X_GB_start.size()) != m_numBones ||
        static_cast<int>(X_GB_predicted.size()) != m_numBones)
        fail("expected the poses of " + std::to_string(m_numBones) + " bones", 0);
    if (state.x_G.cols() != m_model.getNumControlPoints() ||
        state.v_G.cols() != m_model.getNumControlPoints() || !state.x_G.allFinite() ||
        !state.v_G.allFinite())
        fail("the state does not have finite positions and velocities of every control point", 0);
    if (!std::isfinite(activation))
        fail("the activation is not finite", 0);
    element.step_s = 0;
    m_prepared = false;
    m_start = state;
    m_startPoses = X_GB_start;
    m_predictedPoses = X_GB_predicted;
    m_activation = std::clamp(activation, 0.0, 1.0);

    setActivation(m_activation);
    if (!linearizationShape(state, X_GB_predicted, h_s, m_y, m_gradient))
        fail(
            "the shape at the predicted bone poses is invalid (a folded element or a strain "
            "outside the material's domain)",
            0);
    // the activation derivative: only the strain energy depends on the activation, and its
    // active stress linearly, so a difference of two internal gradients is exact (to rounding)
    m_gradient2 = m_assembler.getFullGradient() - m_assembler.getTermGradient();
    const double a2 = m_activation <= 0.5 ? m_activation + 0.5 : m_activation - 0.5;
    setActivation(a2);
    {
        ScopedTimer timer(m_timings.assembly_s);
        if (!m_assembler.assembleInternalOnly(m_y).valid)
            fail("the shape at the predicted bone poses is invalid at activation " +
                     std::to_string(a2),
                 0);
    }
    setActivation(m_activation);
    m_gradient2 = (m_assembler.getFullGradient() - m_gradient2) / (a2 - m_activation);
    if (!factorize(h_s, nullptr))
        fail("M / h^2 + K could not be factorised", 0);

    // the step at the predicted poses
    setInertialResidual(state, m_y, h_s, m_gradient, m_field);
    m_dofs.reduce(m_field, m_rhs);
    solve(m_rhs, m_dx0);

    // the bones' generalized forces and the coupling E~_f,theta, E~_theta,theta
    const int numB = 6 * m_numBones;
    Eigen::VectorXd gradientTheta = Eigen::VectorXd::Zero(numB);
    Eigen::VectorXd perActivationTheta = Eigen::VectorXd::Zero(numB);
    element.stiffness.setZero(numB, numB);
    Eigen::MatrixXd& Q = element.stiffness;
    // sum over the attached points of twist field (row) . v(k)
    const auto addAttachedRows = [&](const auto& valueAt, int column, bool symmetric) {
        for (const MuscleBoneAttachment& a : m_attachments) {
            if (m_fixedBones[a.bone])
                continue;
            const Eigen::Vector3d o = m_predictedPoses[a.bone].translation();
            for (int k : a.controlPoints) {
                const Eigen::Vector3d v = valueAt(k);
                const Eigen::Vector3d r = m_y.col(k) - o;
                for (int c = 0; c < 6; ++c) {
                    const double value = twistField(c, r).dot(v);
                    Q(6 * a.bone + c, column) += value;
                    if (symmetric)
                        Q(column, 6 * a.bone + c) += value;
                }
            }
        }
    };
    m_coupling.setZero();
    for (int j = 0; j < m_numBones; ++j) {
        if (m_fixedBones[j])
            continue;
        const Eigen::Vector3d o = m_predictedPoses[j].translation();
        for (int c = 0; c < 6; ++c) {
            const int column = 6 * j + c;
            m_field.setZero();
            for (const MuscleBoneAttachment& a : m_attachments)
                if (a.bone == j)
                    for (int k : a.controlPoints)
                        m_field.col(k) = twistField(c, m_y.col(k) - o);
            m_assembler.multiplyFullTangent(m_field, m_product);
            m_dofs.reduce(m_product, m_reduced);
            m_coupling.col(column) = m_reduced;
            addAttachedRows([&](int k) { return Eigen::Vector3d(m_product.col(k)); }, column,
                            false);
        }
    }
    for (const MuscleBoneAttachment& a : m_attachments) {
        if (m_fixedBones[a.bone])
            continue;
        const Eigen::Vector3d o = m_predictedPoses[a.bone].translation();
        for (int k : a.controlPoints) {
            const Eigen::Vector3d r = m_y.col(k) - o;
            const Eigen::Vector3d g = m_gradient.col(k);
            for (int c = 0; c < 6; ++c) {
                gradientTheta[6 * a.bone + c] += twistField(c, r).dot(g);
                perActivationTheta[6 * a.bone + c] += twistField(c, r).dot(m_gradient2.col(k));
            }
            // the stations turn with the bone: g . d2p / d omega^2
            Q.block<3, 3>(6 * a.bone, 6 * a.bone) += 0.5 * (r * g.transpose() + g * r.transpose()) -
                                                     r.dot(g) * Eigen::Matrix3d::Identity();
        }
    }
    for (size_t i = 0; i < m_contactBones.size(); ++i) {
        const int j = m_contactBones[i];
        if (m_fixedBones[j])
            continue;
        {
            ScopedTimer timer(m_timings.assembly_s);
            m_contact->calcBodyMotionDerivatives(m_model, m_y, static_cast<int>(i),
                                                 m_predictedPoses[j].translation(),
                                                 m_contactDerivatives);
        }
        const Eigen::MatrixXd& D = m_contactDerivatives.dGradient_dMotion;
        for (int c = 0; c < 6; ++c) {
            const Eigen::Map<const Eigen::Matrix3Xd> column(D.col(c).data(), 3,
                                                            m_model.getNumControlPoints());
            m_dofs.reduce(column, m_reduced);
            m_coupling.col(6 * j + c) += m_reduced;
            addAttachedRows([&](int k) { return Eigen::Vector3d(column.col(k)); }, 6 * j + c, true);
        }
        Q.block<6, 6>(6 * j, 6 * j) += m_contactDerivatives.hessian;
        gradientTheta.segment<6>(6 * j) += m_contactDerivatives.gradient;
    }
    m_Z.setZero();
    for (int column = 0; column < numB; ++column) {
        if (m_fixedBones[column / 6])
            continue;
        solve(m_coupling.col(column), m_solution);
        m_Z.col(column) = m_solution;
    }
    Q.noalias() -= m_coupling.transpose() * m_Z;
    element.wrench = -gradientTheta - m_coupling.transpose() * m_dx0;
    // The wrench is dual to a rotation about the bone's current orientation; in the twist
    // coordinates (rotation vector about the predicted one) its moment M picks up
    // d/domega (J_l^-T) M = 1/2 [M]x (J_l the left Jacobian of SO(3), I + [omega]x / 2 + ...).
    for (int j = 0; j < m_numBones; ++j) {
        if (m_fixedBones[j])
            continue;
        const Eigen::Vector3d M = element.wrench.segment<3>(6 * j);
        Eigen::Matrix3d C;
        C << 0, -M.z(), M.y(), M.z(), 0, -M.x(), -M.y(), M.x(), 0;
        Q.block<3, 3>(6 * j, 6 * j) += 0.5 * C;
    }

    m_dofs.reduce(m_gradient2, m_reduced);
    solve(-m_reduced, m_dxPerActivation);
    element.wrenchPerActivation = -perActivationTheta - m_coupling.transpose() * m_dxPerActivation;
    for (int j = 0; j < m_numBones; ++j)
        if (m_fixedBones[j]) {
            element.wrench.segment<6>(6 * j).setZero();
            element.wrenchPerActivation.segment<6>(6 * j).setZero();
        }
    element.activation = m_activation;
    element.X_GB = m_predictedPoses;
    element.step_s = h_s;
    m_prepared = true;
}

bool MuscleShellStepper::linearizationShape(const MuscleShellState& from, const BonePoses& X_GB,
                                            double h_s, Eigen::Matrix3Xd& y,
                                            Eigen::Matrix3Xd& gradient) {
    if (m_options.linearizeAtInertialPrediction) {
        y = from.x_G + h_s * from.v_G;
        setPoses(X_GB, y);
        if (assembleGradient(y, true, gradient))
            return true;
        // a shape folded by the extrapolation: the step starts from the start shape instead
    }
    y = from.x_G;
    setPoses(X_GB, y);
    return assembleGradient(y, true, gradient);
}

void MuscleShellStepper::setInertialResidual(const MuscleShellState& from,
                                             const Eigen::Matrix3Xd& y, double h_s,
                                             const Eigen::Matrix3Xd& gradient,
                                             Eigen::Matrix3Xd& field) const {
    // M (x0 + h v0 - y) / h^2 - dE/dx at y; attached control points have no mass
    for (int k = 0; k < field.cols(); ++k)
        field.col(k) =
            (m_masses[k] / (h_s * h_s)) * (from.x_G.col(k) + h_s * from.v_G.col(k) - y.col(k)) -
            gradient.col(k);
}

bool MuscleShellStepper::takeStep(const MuscleShellState& from, const BonePoses& X_GB, double a,
                                  double h_s, Eigen::Matrix3Xd& x, MuscleStepReport& report) {
    setActivation(a);
    ++report.assemblies;
    if (!linearizationShape(from, X_GB, h_s, x, m_gradient) || !factorize(h_s, &report))
        return false;
    setInertialResidual(from, x, h_s, m_gradient, m_field);
    m_dofs.reduce(m_field, m_rhs);
    solve(m_rhs, m_solution);
    m_dofs.addIncrement(m_solution, 1.0, x);
    return true;
}

void MuscleShellStepper::finish(const BonePoses& X_GB, double activation, MuscleShellState& next,
                                MuscleStepReport& report) {
    if (!m_prepared)
        fail("finish() without prepare()", 0);
    if (static_cast<int>(X_GB.size()) != m_numBones)
        fail("expected the poses of " + std::to_string(m_numBones) + " bones", 0);
    if (!std::isfinite(activation))
        fail("the activation at the end of the step is not finite", 0);
    const MuscleShellState& start = m_start;
    const double aEnd = std::clamp(activation, 0.0, 1.0);
    report = MuscleStepReport();
    report.assemblies = 2;
    report.factorizations = 1;

    // the prepared step at the actual poses and activation
    Eigen::VectorXd motion(6 * m_numBones);
    for (int j = 0; j < m_numBones; ++j)
        motion.segment<6>(6 * j) = calcBoneMotion(m_predictedPoses[j], X_GB[j]);
    m_solution = m_dx0 - m_Z * motion + (aEnd - m_activation) * m_dxPerActivation;
    m_x = m_y;
    setPoses(X_GB, m_x);
    m_dofs.addIncrement(m_solution, 1.0, m_x);

    // Check the end state (and, with maxIterations > 1, iterate Newton on the nonlinear
    // backward-Euler equations); sub-step from the start when it is invalid.
    const auto complete = [&](const MuscleShellState& from, const BonePoses& X, double a, double h,
                              Eigen::Matrix3Xd& x) {
        setPoses(X, x);
        setActivation(a);
        for (int iteration = 1;; ++iteration) {
            ++report.assemblies;
            if (!assembleGradient(x, false, m_endGradient))
                return false;
            calcStepResidual(from, x, m_endGradient, h, m_reduced);
            report.residualNorm_N = m_reduced.norm();
            report.forceScale_N = m_endGradient.norm();
            if (iteration >= m_options.maxIterations ||
                report.residualNorm_N <=
                    m_options.residualTolerance * std::max(report.forceScale_N, 1e-300))
                return true;
            // a Newton correction of the nonlinear backward-Euler equations
            ++report.assemblies;
            if (!assembleGradient(x, true, m_endGradient) || !factorize(h, &report))
                return false;
            solve(-m_reduced, m_solution);
            m_dofs.addIncrement(m_solution, 1.0, x);
        }
    };
    // A step is kept when its end state is valid, Newton left the nonlinear residual below the
    // tolerance and no contact point went deeper than maxPenetrationIncrease_m into a bone; else
    // it is taken again in 2, 4, ... sub-steps. At maxSubsteps a valid end state is kept as it is.
    const double startPenetration =
        start.maxPenetration_m >= 0 ? start.maxPenetration_m : calcPenetration(start.x_G);
    double penetration = 0;
    const auto acceptable = [&](const Eigen::Matrix3Xd& x, double fromPenetration) {
        penetration = calcPenetration(x);
        return report.residualNorm_N <=
                   m_options.residualTolerance * std::max(report.forceScale_N, 1e-300) &&
               penetration <= fromPenetration + m_options.maxPenetrationIncrease_m;
    };
    bool valid = complete(start, X_GB, aEnd, m_h, m_x);
    if (valid && (acceptable(m_x, startPenetration) || m_options.maxSubsteps < 2)) {
        if (m_options.maxSubsteps < 2)
            penetration = calcPenetration(m_x);
        next.v_G = (m_x - start.x_G) / m_h;
        next.x_G = m_x;
    } else {
        MuscleShellState substate;
        BonePoses X(m_numBones);
        bool done = false;
        for (int n = 2; n <= m_options.maxSubsteps && !done; n *= 2) {
            report.substeps = n;
            const bool last = 2 * n > m_options.maxSubsteps;
            substate = start;
            substate.maxPenetration_m = startPenetration;
            valid = true;
            bool accepted = true;
            for (int i = 1; i <= n && valid && (accepted || last); ++i) {
                const double s = static_cast<double>(i) / n;
                for (int j = 0; j < m_numBones; ++j)
                    X[j] = interpolatePose(m_startPoses[j], X_GB[j], s);
                const double a = m_activation + s * (aEnd - m_activation);
                valid = takeStep(substate, X, a, m_h / n, m_x, report) &&
                        complete(substate, X, a, m_h / n, m_x);
                if (!valid)
                    break;
                accepted = acceptable(m_x, substate.maxPenetration_m);
                substate.v_G = (m_x - substate.x_G) / (m_h / n);
                substate.x_G = m_x;
                substate.maxPenetration_m = penetration;
            }
            done = valid && (accepted || last);
        }
        if (!done)
            fail(
                "no valid end state (a folded element, a strain outside the material's domain or "
                "a non-finite value) with up to " +
                    std::to_string(m_options.maxSubsteps) + " sub-steps",
                report.residualNorm_N);
        next.v_G = substate.v_G;
        next.x_G = substate.x_G;
    }
    // the accepted state's penetration was the last one evaluated (contact results of next.x_G)
    next.maxPenetration_m = penetration;
    m_prepared = false;
}

double MuscleShellStepper::calcPenetration(const Eigen::Matrix3Xd& x) {
    if (!m_contact)
        return 0;
    ScopedTimer timer(m_timings.assembly_s);
    m_contact->calcResults(m_model, x);
    return m_contact->getMaxPenetration_m();
}

}  // namespace shellmuscle
