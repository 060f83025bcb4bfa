#pragma once
/// @file
/// Fixed-cost implicit time stepping of one muscle's shell between its bones: the shell has its
/// tissue mass, its free control points are state, and one step is linearised backward Euler
/// with one factorisation. The step's response to the bones is condensed onto them (a Schur
/// complement), so that a skeleton integrator sees the muscle as a linear element over the step.

#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/muscle/BoneMotion.h>
#include <shellmuscle/shell/ShellAssembler.h>
#include <shellmuscle/shell/ShellDofMap.h>
#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include <string>
#include <vector>

namespace shellmuscle {

/// Control points of a shell that move with one bone.
struct MuscleBoneAttachment {
    /// The bone, an index into the muscle's BonePoses.
    int bone = 0;
    /// Control-point indices; all three components of each are fixed in the shell's dof map.
    std::vector<int> controlPoints;
    /// Station of each control point in the bone's frame, p_BQ (m).
    std::vector<Eigen::Vector3d> p_BQ;
};

/// Settings of MuscleShellStepper.
struct MuscleStepOptions {
    /// Tissue density (kg/m^3), > 0. Default 1060 (skeletal muscle, Mendez & Keys 1960).
    double density_kg_per_m3 = 1060;
    /// Gravity on the shell's own mass (m/s^2, G). Default zero: in a musculoskeletal model the
    /// segments' masses usually include the soft tissue, so the muscle's weight would count twice;
    /// its mass still gives the step its inertia.
    Eigen::Vector3d gravity_G = Eigen::Vector3d::Zero();
    /// Linear solves (each an assembly and a factorisation) per step at most, >= 1. The first is
    /// the linearised backward-Euler step; when its end state leaves a residual of the nonlinear
    /// backward-Euler equations above residualTolerance times the force scale (a contact that
    /// opened or closed within the step, a snap-through), Newton corrects the shape at the
    /// bones' actual poses, up to this many solves in all. Default 3: most steps take one, and
    /// the cost of a step stays bounded. A tight tolerance with many iterations converges each
    /// step (the reference, in which forces and moments balance to round-off).
    int maxIterations = 3;
    /// Relative residual of the nonlinear backward-Euler equations (of the force scale: the norm
    /// of every control point's energy gradient, reactions included) below which a step needs no
    /// correction (dimensionless, > 0). Default 0.05.
    double residualTolerance = 0.05;
    /// A step whose end state is invalid (a folded element, a strain outside the material's
    /// domain, a non-finite value), whose residual stays above residualTolerance after its
    /// Newton corrections, or in which a contact point goes more than maxPenetrationIncrease_m
    /// deeper into a bone is taken again in 2, 4, ... equal sub-steps with the bone poses and the
    /// activation interpolated, up to this many (>= 1). At the limit a valid end state is kept
    /// (its residual reported); an invalid one fails the step. Default 16.
    int maxSubsteps = 16;
    /// Largest growth of the deepest penetration of the shell into its bones over one step (m,
    /// > 0): a linear step does not see a contact that is not active at its start, so a sheet
    /// that a jump in activation pulls fast could pass into a bone. Default 1 mm.
    double maxPenetrationIncrease_m = 1e-3;
    /// When M / h^2 + K is not positive definite (a compressed, wrinkling or snapping sheet),
    /// tau I is added with tau growing tenfold from indefiniteShift * max diag until it is
    /// (dimensionless, > 0). Default 1e-8.
    double indefiniteShift = 1e-8;
    /// The step's matrix takes the geometric stiffness of the membrane's tension only
    /// (ShellAssembler::setTensionOnlyGeometricStiffness). Where a sheet is compressed (a slack
    /// tendon, a wrinkling belly) the exact M / h^2 + K is indefinite, and the shift above, once
    /// large enough, also keeps the step from relaxing the rows next to the moved attachments:
    /// the element's wrench at the predicted poses then carries their unrelaxed strain, many
    /// times the muscle's force, and the skeleton can run away within one step. The residual
    /// stays exact, so the corrections and the end state are the nonlinear step's, and the
    /// element is the exact linearisation wherever the sheet is in tension. Default true; false
    /// for the exact tangent.
    bool tensionOnlyGeometricStiffness = true;
    /// Where the step is linearised: true (default), at the inertial prediction x0 + h v0 of the
    /// free control points, with the attached ones at the bones' predicted poses (both
    /// extrapolated with their velocities, so the rows next to the attachments keep their
    /// strain); false, at the start shape x0 with only the attached points moved, which strains
    /// those rows by the whole step's motion relative to the bones. That strain enters the
    /// tangent, and on a moving sheet turns the element's stiffness along a rigid turn of its
    /// bones negative, many times the muscle's force times its length (docs/results.md, "The
    /// linearisation point of the muscle step"). A prediction that folds an element falls back
    /// to the start shape.
    bool linearizeAtInertialPrediction = true;
};

/// Throws shellmuscle::Error, its message starting with `where`, if an option is out of range
/// (density > 0, finite gravity, maxIterations >= 1, residualTolerance > 0, maxSubsteps >= 1,
/// maxPenetrationIncrease_m > 0, indefiniteShift > 0).
void checkMuscleStepOptions(const MuscleStepOptions& options, const std::string& where);

/// The kinematic state of a muscle's shell between steps.
struct MuscleShellState {
    /// Control points (3 x N, m, G); attached ones at their bones' poses.
    Eigen::Matrix3Xd x_G;
    /// Velocities of the control points (3 x N, m/s, G).
    Eigen::Matrix3Xd v_G;
    /// Deepest penetration of the shell's contact points into its bones (m; < 0: not known yet).
    double maxPenetration_m = -1;
};

/// The wrench a muscle applies to each of its bones at the end of a step, affine in the bones'
/// motion from their predicted poses and in the activation:
///   W(X, a) = wrench - stiffness * motion(X_predicted -> X) + wrenchPerActivation * (a -
///   activation),
/// with motion(.) the twists of calcBoneMotion (6 per bone) and W the (moment about the bone's
/// origin (N m), force (N)) on each bone, in G; stiffness is minus the derivative of that physical
/// wrench along the twist. The stiffness is
/// the Schur complement of the step's system onto the bones: it includes the muscle's inertia
/// over the step, so it is what the skeleton's integrator needs to stay stable at the step.
struct MuscleBoneElement {
    /// Length of the step the element was made for (s); 0 = no element.
    double step_s = 0;
    /// Activation the step was linearised at.
    double activation = 0;
    /// Predicted poses of the bones at the end of the step.
    BonePoses X_GB;
    /// Wrenches at the predicted poses and activation (6 per bone: N m, N).
    Eigen::VectorXd wrench;
    /// d wrench / d motion (6 nB x 6 nB; N m/rad, N/m, N).
    Eigen::MatrixXd stiffness;
    /// d wrench / d activation (6 per bone).
    Eigen::VectorXd wrenchPerActivation;

    bool isValid() const { return step_s > 0; }
    /// Wrenches (6 per bone) at bone poses X_GB and activation a, with the moments about each
    /// bone's origin at X_GB, as a rigid-body force is applied.
    void calcWrenches(const BonePoses& X_GB, double a, Eigen::VectorXd& wrenches) const;
};

/// What one step did.
struct MuscleStepReport {
    int assemblies = 0;
    int factorizations = 0;
    /// Sub-steps the step was taken in (1 unless its first try ended in an invalid state).
    int substeps = 1;
    /// Factorisations whose matrix needed the indefinite shift.
    int shiftedFactorizations = 0;
    /// Residual of the nonlinear backward-Euler equations at the end of the step (N) and the
    /// force scale it compares with (N): the linearisation error of a one-solve step.
    double residualNorm_N = 0;
    double forceScale_N = 0;
};

/// Wall time a stepper spent in its parts since construction (s).
struct MuscleStepTimings {
    double assembly_s = 0;       ///< residual and tangent assemblies (contact included)
    double factorization_s = 0;  ///< sparse factorisations
    double solve_s = 0;          ///< back-substitutions
};

/// Linearised backward Euler for the free control points x of a shell with lumped masses M,
///   (M / h^2 + K) dx = M (x0 + h v0 - y) / h^2 - dE/dx,   x+ = y + dx,   v+ = (x+ - x0) / h,
/// where E is the shell's potential (strain, contact with its bones, gravity) and K its tangent,
/// both at the linearisation shape y: the inertial prediction x0 + h v0 (or the start shape x0,
/// MuscleStepOptions::linearizeAtInertialPrediction) with the attached control points at the
/// bones' predicted poses (Baraff & Witkin 1998 linearise at x0; the attached points are
/// prescribed, as ArtiSynth and SOFA prescribe attached nodes). One step costs one assembly with
/// tangent, one residual assembly for the activation derivative, one factorisation and 2 + 6 nB
/// back-substitutions in prepare(); finish() places the result at the bones' actual poses with a
/// dense product and checks the end state with one residual assembly.
///
/// The bones (nB of them) act through the attached control points and through the contact bodies
/// of the shell's ShellContactTerm. prepare() condenses the step onto the bones' motion: with
/// E~(x_f, theta) the potential as a function of the free dofs and the bones' twists,
///   A = M / h^2 + E~_ff,  dx(theta) = A^-1 (M (x0 + h v0 - y) / h^2 - E~_f - E~_f,theta theta),
///   W(theta) = -E~_theta - E~_theta,f dx = W0 - (E~_theta,theta - E~_theta,f A^-1 E~_f,theta)
///   theta,
/// which is MuscleBoneElement. The activation enters the same way (the active stress is linear in
/// it). The potential's second derivatives in theta include the rotation of the attachment
/// stations and of the contact gradient (geometric stiffness), so the element is the exact
/// linearisation of the step.
///
/// The stepper works on a model, dof map and terms owned elsewhere (a static solver of the same
/// muscle): they must outlive it and keep their topology. It sets the model's activation and the
/// contact bodies' poses. Not thread-safe; different muscles' steppers are independent.
class MuscleShellStepper {
public:
    /// @param model        the shell (per-point parameters as the muscle's fields made them)
    /// @param dofs         its dof map, with every attached control point fixed
    /// @param terms        its energy terms (contact among them, if any)
    /// @param contact      the contact term among `terms`, or null
    /// @param attachments  control points fixed in bones
    /// @param contactBones the bone of each body of `contact`
    /// @param numBones     nB, the size of the BonePoses passed in
    /// @param name         the muscle's name, for messages
    /// @throws shellmuscle::Error on inconsistent sizes or indices, or invalid options
    MuscleShellStepper(ShellModel& model, const ShellDofMap& dofs,
                       const ShellAssembler::Terms& terms, ShellContactTerm* contact,
                       std::vector<MuscleBoneAttachment> attachments, std::vector<int> contactBones,
                       int numBones, std::string name, const MuscleStepOptions& options = {});
    MuscleShellStepper(const MuscleShellStepper&) = delete;
    MuscleShellStepper& operator=(const MuscleShellStepper&) = delete;

    const MuscleStepOptions& getOptions() const { return m_options; }
    /// Marks bones that never move (e.g. welded to ground): their motion is not coupled into the
    /// element (saving its back-substitutions) and their rows of the element are zero.
    /// @throws shellmuscle::Error unless there is one flag per bone
    void setFixedBones(const std::vector<bool>& fixed);
    int getNumBones() const { return m_numBones; }
    /// Lumped mass of each control point (kg); attached ones are 0 (their tissue moves with the
    /// bone and belongs to it).
    const Eigen::VectorXd& getMasses() const { return m_masses; }

    /// Starts the step of length h_s (s, > 0) from `state`, with the bones at X_GB_start now and
    /// predicted at X_GB_predicted at its end, at activation a: assembles, factorises and fills
    /// `element` (the start state is copied).
    /// @throws shellmuscle::ConvergenceError if the start state is invalid or the system cannot be
    /// factorised (message with the muscle's name and time_s)
    void prepare(const MuscleShellState& state, const BonePoses& X_GB_start,
                 const BonePoses& X_GB_predicted, double activation, double h_s, double time_s,
                 MuscleBoneElement& element);
    /// Ends the prepared step with the bones at their actual poses X_GB and activation a at its
    /// end, writing the new shape and velocities to `next` (which may be the state passed to
    /// prepare()). On failure `next` is not changed.
    /// @throws shellmuscle::ConvergenceError when no sub-stepping gives a valid end state (muscle,
    /// time, residual in the message)
    void finish(const BonePoses& X_GB, double activation, MuscleShellState& next,
                MuscleStepReport& report);
    /// The full energy gradient (3 x N, N) at the end state of the last finish(): at an attached
    /// control point, minus the force the shell applies to its bone. Contact results of the end
    /// state are in the contact term (ShellContactTerm::calcResults is called).
    const Eigen::Matrix3Xd& getEndGradient() const { return m_endGradient; }
    const MuscleStepTimings& getTimings() const { return m_timings; }

private:
    void setPoses(const BonePoses& X_GB, Eigen::Matrix3Xd& x) const;
    void setActivation(double a);
    // full gradient plus gravity at x (bones as set); false if invalid
    bool assembleGradient(const Eigen::Matrix3Xd& x, bool wantTangent, Eigen::Matrix3Xd& g);
    bool factorize(double h_s, MuscleStepReport* report);
    // the shape y a step from `from` to the bone poses X_GB is linearised at
    // (linearizeAtInertialPrediction), with the energy gradient and tangent there; false if
    // neither shape is valid
    bool linearizationShape(const MuscleShellState& from, const BonePoses& X_GB, double h_s,
                            Eigen::Matrix3Xd& y, Eigen::Matrix3Xd& gradient);
    // right-hand side of the linearised backward-Euler step at y (3 x N)
    void setInertialResidual(const MuscleShellState& from, const Eigen::Matrix3Xd& y, double h_s,
                             const Eigen::Matrix3Xd& gradient, Eigen::Matrix3Xd& field) const;
    void solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution);
    // residual of the nonlinear backward-Euler equations at x (free dofs) from `from` over h
    void calcStepResidual(const MuscleShellState& from, const Eigen::Matrix3Xd& x,
                          const Eigen::Matrix3Xd& gradient, double h_s, Eigen::VectorXd& r) const;
    // one whole step from `from` at the bones' poses X_GB and activation a, Newton iterations as
    // the options say; false if the end state is invalid
    bool takeStep(const MuscleShellState& from, const BonePoses& X_GB, double a, double h_s,
                  Eigen::Matrix3Xd& x, MuscleStepReport& report);
    // deepest penetration at x (contact results of x left in the contact term); 0 without contact
    double calcPenetration(const Eigen::Matrix3Xd& x);
    [[noreturn]] void fail(const std::string& what, double residual) const;

    ShellModel& m_model;
    const ShellDofMap& m_dofs;
    ShellContactTerm* m_contact;
    std::vector<MuscleBoneAttachment> m_attachments;
    std::vector<int> m_contactBones;
    int m_numBones;
    std::string m_name;
    MuscleStepOptions m_options;
    ShellAssembler m_assembler;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>
        m_ldlt;
    bool m_analyzed = false;
    double m_lastShift = 0;
    Eigen::VectorXd m_masses;     // per control point (kg)
    Eigen::VectorXd m_dofMasses;  // per free dof (kg)

    // the prepared step
    bool m_prepared = false;
    MuscleShellState m_start;
    BonePoses m_startPoses, m_predictedPoses;
    double m_h = 0, m_time = 0, m_activation = 0;
    Eigen::Matrix3Xd m_y;   // start shape with the attached points at the predicted poses
    Eigen::VectorXd m_dx0;  // the step at the predicted poses (free dofs)
    Eigen::MatrixXd m_Z;    // A^-1 E~_f,theta (free dofs x 6 nB)
    Eigen::VectorXd m_dxPerActivation;

    // workspace (sized once)
    Eigen::Matrix3Xd m_gradient, m_gradient2, m_field, m_product, m_x, m_endGradient;
    Eigen::MatrixXd m_coupling;  // E~_f,theta
    Eigen::VectorXd m_rhs, m_solution, m_reduced, m_permuted, m_permutedSolution;
    ShellContactMotionDerivatives m_contactDerivatives;
    MuscleStepTimings m_timings;
    std::vector<bool> m_fixedBones;
};

}  // namespace shellmuscle
