#pragma once
// A membrane strip between bones for the muscle stepper's tests and the "stepping" verification
// suite: the strip lies along x from 0 to L (width along y, z = 0 at rest), its end u = 0 moves
// with bone 0 and its end u = 1 with bone 1; optionally a cylinder (axis along y) on a bone of
// its own or on bone 1 lies under its middle. Core only: no Simbody.

#include <shellmuscle/contact/CylinderContactSurface.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/MuscleShellMaterial.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/muscle/MuscleShellStepper.h>
#include <shellmuscle/shell/ShellDofMap.h>
#include <shellmuscle/shell/ShellModel.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace shellmuscle::stepping {

struct StripSetup {
    double length_m = 0.1, width_m = 0.02, thickness_m = 5e-3;
    int elementsU = 12, elementsV = 2;
    /// Muscle material with fibres along x (activation used); false: neo-Hookean shearModulus_Pa.
    bool muscle = true;
    double shearModulus_Pa = 1e5;
    /// Rows attached at each end (1: a hinge line of a membrane).
    int attachedRows = 1;
    /// End u = 1 free (a strip hanging from its end u = 0).
    bool freeEnd = false;
    /// Cylinder of this radius under the strip's middle (0: none), on bone 2 or, if
    /// cylinderOnBone1, on bone 1.
    double cylinderRadius_m = 0;
    bool cylinderOnBone1 = false;
    double contactStiffness_Pa_per_m = 1e8;
    double contactSmoothing_m = 1e-5;
    MuscleStepOptions step;
};

class StripRig {
public:
    explicit StripRig(const StripSetup& setup) : m_setup(setup) {
        BSplineSurface surface = makeRectangle(setup.length_m, setup.width_m, 2, 2)
                                     .refine(setup.elementsU, setup.elementsV);
        Eigen::Matrix3Xd X = surface.getControlPoints();
        X.row(1).array() -= 0.5 * setup.width_m;
        surface.setControlPoints(X);
        ShellMaterialParameters parameters;
        parameters.thickness_m = setup.thickness_m;
        std::shared_ptr<const ShellMaterial> material;
        if (setup.muscle)
            material = std::make_shared<MuscleShellMaterial>();
        else
            material = std::make_shared<NeoHookeanShellMaterial>(setup.shearModulus_Pa);
        ShellModelOptions options;
        options.bending = false;
        ShellModel model(surface, material, parameters, options);
        ShellDofMap dofs(model);
        m_numBones = setup.cylinderRadius_m > 0 && !setup.cylinderOnBone1 ? 3 : 2;
        for (int end = 0; end < (setup.freeEnd ? 1 : 2); ++end) {
            MuscleBoneAttachment a;
            a.bone = end;
            for (int row = 0; row < setup.attachedRows; ++row)
                for (int k : model.getEdgeControlPoints(
                         end == 0 ? ShellEdge::UMin : ShellEdge::UMax, row)) {
                    dofs.fix(k);
                    a.controlPoints.push_back(k);
                    a.p_BQ.push_back(X.col(k));
                }
            m_attachments.push_back(a);
        }
        ShellNewtonOptions newton;
        newton.residualTolerance = 1e-11;
        newton.lineSearch = ShellLineSearch::Backtracking;
        newton.maxIterations = 200;
        m_solver = std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs), newton);
        if (setup.cylinderRadius_m > 0) {
            // axis along y at depth R + t/2 under the middle of the strip: the strip's mid-surface
            // touches it at rest
            m_cylinder = std::make_shared<CylinderContactSurface>(
                setup.cylinderRadius_m,
                Eigen::Vector3d(0.5 * setup.length_m, 0,
                                -(setup.cylinderRadius_m + 0.5 * setup.thickness_m)),
                Eigen::Vector3d::UnitY());
            ShellContactOptions contact;
            contact.stiffness_Pa_per_m = setup.contactStiffness_Pa_per_m;
            contact.smoothingWidth_m = setup.contactSmoothing_m;
            m_contact = std::make_shared<ShellContactTerm>(contact);
            m_contact->addBody(m_cylinder.get(), 0.5 * setup.thickness_m, "cylinder");
            m_solver->addTerm(m_contact);
            m_contactBones.push_back(setup.cylinderOnBone1 ? 1 : 2);
        }
        m_stepper = std::make_unique<MuscleShellStepper>(
            m_solver->updModel(), m_solver->getDofMap(), m_solver->getTerms(), m_contact.get(),
            m_attachments, m_contactBones, m_numBones, "strip", setup.step);
    }

    int getNumBones() const { return m_numBones; }
    BonePoses makeRestPoses() const { return BonePoses(m_numBones, Eigen::Isometry3d::Identity()); }
    MuscleShellState makeRestState() const {
        MuscleShellState state;
        state.x_G = m_solver->getModel().getReferenceControlPoints();
        state.v_G.setZero(3, state.x_G.cols());
        return state;
    }
    void setActivation(double a) { MuscleFields::setModelActivation(m_solver->updModel(), a); }
    /// Static equilibrium at bone poses X_GB from the shape x_G (returns the solved shape).
    Eigen::Matrix3Xd solveStatic(const BonePoses& X_GB, const Eigen::Matrix3Xd& x_G, double a) {
        setActivation(a);
        m_solver->setPositions(x_G);
        for (const MuscleBoneAttachment& att : m_attachments)
            for (size_t j = 0; j < att.controlPoints.size(); ++j)
                m_solver->updDofMap().setPrescribedPosition(att.controlPoints[j],
                                                            X_GB[att.bone] * att.p_BQ[j]);
        for (size_t i = 0; i < m_contactBones.size(); ++i)
            m_contact->setBodyPose(static_cast<int>(i), X_GB[m_contactBones[i]].linear(),
                                   X_GB[m_contactBones[i]].translation());
        m_solver->setLoadFactor(1.0);
        m_solver->solve(1.0);
        return m_solver->getPositions();
    }
    /// Force the shell applies to bone b's attachment at a shape whose full energy gradient is g.
    Eigen::Vector3d calcAttachmentForce(int bone, const Eigen::Matrix3Xd& gradient) const {
        Eigen::Vector3d f = Eigen::Vector3d::Zero();
        for (const MuscleBoneAttachment& att : m_attachments)
            if (att.bone == bone)
                for (int k : att.controlPoints)
                    f -= gradient.col(k);
        return f;
    }

    MuscleShellStepper& updStepper() { return *m_stepper; }
    ShellNewtonSolver& updSolver() { return *m_solver; }
    ShellContactTerm* getContact() const { return m_contact.get(); }
    const std::vector<MuscleBoneAttachment>& getAttachments() const { return m_attachments; }
    const std::vector<int>& getContactBones() const { return m_contactBones; }

private:
    StripSetup m_setup;
    int m_numBones = 2;
    std::unique_ptr<ShellNewtonSolver> m_solver;
    std::shared_ptr<const ContactSurface> m_cylinder;
    std::shared_ptr<ShellContactTerm> m_contact;
    std::vector<MuscleBoneAttachment> m_attachments;
    std::vector<int> m_contactBones;
    std::unique_ptr<MuscleShellStepper> m_stepper;
};

/// Pose X moved by the twist (omega, t) about its own origin.
inline Eigen::Isometry3d moveBone(const Eigen::Isometry3d& X, const Eigen::Vector3d& omega,
                                  const Eigen::Vector3d& t) {
    Eigen::Isometry3d moved = X;
    if (omega.norm() > 0)
        moved.linear() = Eigen::AngleAxisd(omega.norm(), omega.normalized()).matrix() * X.linear();
    moved.translation() = X.translation() + t;
    return moved;
}

/// Velocities of the control points that are neither zero nor uniform (m/s), for a step from a
/// moving state.
inline void setVaryingVelocities(MuscleShellState& state) {
    for (int k = 0; k < state.v_G.cols(); ++k)
        state.v_G.col(k) = Eigen::Vector3d(0.01 * std::sin(k), 0.02 * std::cos(2.0 * k), 0.03);
}

/// The rest poses moved: both ends turned and shifted; with three bones the cylinder (bone 2)
/// raised into the strip, with two the end bone (which then carries the cylinder) raised too.
inline BonePoses makeMovedPoses(const BonePoses& rest) {
    BonePoses X = rest;
    X[0] = moveBone(rest[0], Eigen::Vector3d(0.02, -0.03, 0.01), Eigen::Vector3d(0, 0, 1e-3));
    const double raise = X.size() > 2 ? 0.0 : 5e-3;
    X[1] =
        moveBone(rest[1], Eigen::Vector3d(-0.01, 0.05, 0.02), Eigen::Vector3d(-2e-3, 1e-3, raise));
    if (X.size() > 2)
        X[2] = moveBone(rest[2], Eigen::Vector3d(0, 0.01, 0), Eigen::Vector3d(0, 0, 3e-3));
    return X;
}

/// The balance of one step of a strip on two moving bones pressed onto a cylinder on a third, from
/// a moving state, with gravity, Newton iterated to convergence: the forces and moments (about
/// the origin) the shell applies to its bones (attachments and contact) plus its inertial force
/// and weight.
struct StepBalance {
    Eigen::Vector3d force_N = Eigen::Vector3d::Zero(), moment_Nm = Eigen::Vector3d::Zero();
    double forceScale_N = 0;  ///< sum of |force| on the bones
    double length_m = 0;      ///< the strip's length
    double contactForce_N = 0;
    MuscleStepReport report;
};

inline StepBalance calcConvergedStepBalance(double h_s = 0.005) {
    StripSetup setup;
    setup.cylinderRadius_m = 0.02;
    setup.contactStiffness_Pa_per_m = 1e6;
    setup.contactSmoothing_m = 1e-4;
    setup.step.maxIterations = 50;
    setup.step.residualTolerance = 1e-13;
    setup.step.gravity_G = Eigen::Vector3d(0, 0, -9.81);
    StripRig rig(setup);
    MuscleShellState state = rig.makeRestState();
    setVaryingVelocities(state);
    const BonePoses rest = rig.makeRestPoses();
    const BonePoses X = makeMovedPoses(rest);
    MuscleBoneElement element;
    MuscleShellState next;
    StepBalance balance;
    rig.updStepper().prepare(state, rest, X, 0.3, h_s, 0.0, element);
    rig.updStepper().finish(X, 0.3, next, balance.report);
    const Eigen::Matrix3Xd& g = rig.updStepper().getEndGradient();
    const Eigen::VectorXd& m = rig.updStepper().getMasses();
    for (const MuscleBoneAttachment& att : rig.getAttachments())
        for (int k : att.controlPoints) {
            balance.force_N -= g.col(k);  // on the bone
            balance.moment_Nm += next.x_G.col(k).cross(-g.col(k));
            balance.forceScale_N += g.col(k).norm();
        }
    const ShellContactBodyResult& contact = rig.getContact()->getBodyResult(0);
    balance.force_N += contact.force_G_N;
    balance.moment_Nm += contact.moment_G_Nm + X[2].translation().cross(contact.force_G_N);
    balance.forceScale_N += contact.force_G_N.norm();
    balance.contactForce_N = contact.force_G_N.norm();
    for (int k = 0; k < next.x_G.cols(); ++k) {
        // inertial force m a and weight m g of control point k
        const Eigen::Vector3d inertiaAndWeight =
            m[k] * ((next.v_G.col(k) - state.v_G.col(k)) / h_s - setup.step.gravity_G);
        balance.force_N += inertiaAndWeight;
        balance.moment_Nm += next.x_G.col(k).cross(inertiaAndWeight);
    }
    balance.length_m = setup.length_m;
    return balance;
}

/// A strip hanging from a pin line (its end u = 0, the y axis), released at rest from angle
/// `angle_rad` off the vertical (gravity along +x) and stepped with step h_s for duration_s.
struct HangingStripRun {
    /// Time between the first and the third zero crossing of the centre of mass's horizontal
    /// coordinate z: one period (s); -1 with fewer than three crossings.
    double period_s = -1;
    /// z of the centre of mass (m) every sampleInterval_s, from t = 0.
    std::vector<double> centreZ_m;
};

inline HangingStripRun runHangingStrip(double h_s, double angle_rad, double duration_s,
                                       double sampleInterval_s = 0.01, int maxIterations = 1) {
    StripSetup setup;
    setup.muscle = false;
    setup.shearModulus_Pa = 1e5;
    setup.freeEnd = true;
    setup.elementsU = 12;
    setup.elementsV = 1;
    setup.step.gravity_G = Eigen::Vector3d(9.81, 0, 0);
    setup.step.maxIterations = maxIterations;
    // the scheme itself: no sub-steps, so that the error is that of the step h_s
    setup.step.maxSubsteps = 1;
    StripRig rig(setup);
    MuscleShellState state = rig.makeRestState();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(-angle_rad, Eigen::Vector3d::UnitY()).matrix();
    state.x_G = R * state.x_G;  // the pin line (x = z = 0) stays
    const BonePoses X = rig.makeRestPoses();
    const Eigen::VectorXd& m = rig.updStepper().getMasses();
    const auto centre = [&](const Eigen::Matrix3Xd& x) { return (x.row(2) * m)(0) / m.sum(); };
    const long steps = std::lround(duration_s / h_s);
    const long perSample = std::max(1L, std::lround(sampleInterval_s / h_s));
    MuscleBoneElement element;
    MuscleStepReport report;
    std::vector<double> crossings;
    HangingStripRun run;
    double previous = centre(state.x_G);
    run.centreZ_m.push_back(previous);
    for (long n = 0; n < steps; ++n) {
        const double t = n * h_s;
        rig.updStepper().prepare(state, X, X, 0.0, h_s, t, element);
        rig.updStepper().finish(X, 0.0, state, report);
        const double z = centre(state.x_G);
        if ((previous > 0) != (z > 0))
            crossings.push_back(t + h_s * previous / (previous - z));
        if ((n + 1) % perSample == 0)
            run.centreZ_m.push_back(z);
        previous = z;
    }
    if (crossings.size() >= 3)
        run.period_s = crossings[2] - crossings[0];
    return run;
}

}  // namespace shellmuscle::stepping
