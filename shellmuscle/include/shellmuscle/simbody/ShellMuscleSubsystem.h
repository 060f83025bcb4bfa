#pragma once
/// @file
/// The Simbody force subsystem that applies surface muscles (massless B-spline shells in static
/// equilibrium) to the bones of a multibody system.

#include <shellmuscle/simbody/ShellMuscle.h>

#include <Simbody.h>
#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// A force and moment one muscle applies to one body, in ground: force_G_N (N) and moment_G_Nm
/// (N m) about the body frame's origin.
struct ShellMuscleBodyLoad {
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 force_G_N{0};
    SimTK::Vec3 moment_G_Nm{0};
};

/// The solved shell of one muscle at one state.
struct ShellMuscleSolution {
    /// Control points in equilibrium (3 x N, m, ground).
    Eigen::Matrix3Xd x_G;
    /// Gradient of the shell's total energy at every control point (3 x N, N); at an attached
    /// control point minus the force the shell applies to its bone.
    Eigen::Matrix3Xd gradient_G;
    /// Loads on the bones through each attachment (same order as ShellMuscle::getAttachments()).
    std::vector<ShellMuscleBodyLoad> attachmentLoads;
    /// Contact loads on each contact body (same order as ShellMuscle::getContactBodies()).
    std::vector<ShellMuscleBodyLoad> contactLoads;
    /// Activation the shell was solved with (the state's, clamped to [0, 1]).
    double activation = 0;
    /// Newton iterations over all continuation steps, continuation steps, final residual (N).
    int iterations = 0;
    int continuationSteps = 0;
    double residualNorm_N = 0;
    /// Contact pressure at every quadrature point (Pa, summed over bodies; empty without contact)
    /// and the largest penetration of the mid-surface offset into a body (m).
    std::vector<double> contactPressure_Pa;
    double maxPenetration_m = 0;
    /// Poses of the attachment bodies, then of the contact bodies, the shell was solved at.
    std::vector<SimTK::Transform> X_GB;
};

/// How the subsystem advances its muscles in time.
enum class ShellMuscleScheme {
    /// Massless shells in static equilibrium at every state: every realization of Dynamics solves
    /// every muscle by Newton to convergence from its last accepted solution. Exact for slow motion
    /// and works under any integrator; the cost per state is unbounded (folds of the equilibrium
    /// path need many iterations). The reference of the stepped scheme.
    QuasiStatic,
    /// Shells with their tissue mass, advanced in steps: prepareStep() linearises each muscle's
    /// backward-Euler step at its bones' predicted poses (one factorisation), the integrator then
    /// sees every muscle as an affine element of its bones' poses and activation (cheap to
    /// evaluate, and stiff where the muscle is), and finishStep() moves the shells to the bones'
    /// actual poses. Fixed cost per step; a fold of the equilibrium path becomes a short dynamic
    /// snap-through.
    LinearizedImplicit,
};

/// Work and time of the stepped scheme since construction (ShellMuscleScheme::
/// LinearizedImplicit), over all muscles.
struct ShellMuscleStepStatistics {
    long long steps = 0;           ///< finishStep() calls that advanced the muscles
    long long assemblies = 0;      ///< shell assemblies (with or without tangent)
    long long factorizations = 0;  ///< sparse factorisations
    long long substeps = 0;        ///< steps taken again in sub-steps (invalid first end state)
    double prepareWall_s = 0;      ///< wall time in prepareStep()
    double finishWall_s = 0;       ///< wall time in finishStep()
    /// Of the muscles' work (summed over muscles, so over threads): assemblies (with contact),
    /// factorisations and back-substitutions (s).
    double assemblyWall_s = 0;
    double factorizationWall_s = 0;
    double solveWall_s = 0;
};

/// A SimTK::ForceSubsystem holding surface muscles (DESIGN.md, "Muscles in Simbody").
///
/// Per state, at Stage::Dynamics, every muscle's attached control points are placed from the
/// current bone poses, and the shell's static equilibrium (internal + contact energy, Newton
/// with line search) is solved, warm-started from the last accepted solution. That solution is
/// an auto-update discrete variable: integrators swap it in at the start of every step, so a
/// solve is a deterministic function of the state (bone poses, activation, warm start) and
/// trial evaluations within a step never change each other. The reactions at the attachments
/// and the contact forces are added to the bones as spatial forces. When an attached control
/// point would move farther than ShellMuscle::getMaxContinuationStep_m() from the warm start,
/// the bone poses are sub-stepped from the warm start's (continuation). A failed solve throws
/// shellmuscle::ConvergenceError (muscle, time, residual); no force is applied from it.
///
/// State: activation a of each muscle is a continuous state variable (Z) with
/// ActivationDynamics; the excitation of each muscle is a discrete variable (set by controllers
/// with setExcitation, default 0, invalidates Dynamics).
///
/// Muscles are added before the system's topology is realized; adding one later invalidates
/// the topology (states made before are invalid).
///
/// The above is the quasi-static scheme (ShellMuscleScheme::QuasiStatic, the default). With
/// setScheme(ShellMuscleScheme::LinearizedImplicit) each muscle's shell keeps its shape and
/// velocities in the state and is advanced by prepareStep() / finishStep() around each step of
/// the skeleton's integrator (MuscleShellStepper); between the two, forces come from the affine
/// element the step made. Before the first prepareStep() a muscle applies its static equilibrium
/// at the state's poses, from which the first step starts (at rest).
class ShellMuscleSubsystem : public SimTK::ForceSubsystem {
public:
    ShellMuscleSubsystem();
    /// Creates the subsystem and adds it to `system`.
    explicit ShellMuscleSubsystem(SimTK::MultibodySystem& system);

    /// Adds a muscle; returns its index.
    /// @throws shellmuscle::Error if the name is taken, the muscle has fewer than two
    ///         attachments, or a body index is not in the system's matter subsystem
    int addMuscle(const ShellMuscle& muscle);
    int getNumMuscles() const;
    const ShellMuscle& getMuscle(int muscle) const;
    /// @throws shellmuscle::Error for an unknown name
    int getMuscleIndex(const std::string& name) const;

    // -- Time scheme -----------------------------------------------------------------------------
    /// Chooses the time scheme; invalidates the topology (call before initializing states).
    void setScheme(ShellMuscleScheme scheme);
    ShellMuscleScheme getScheme() const;
    /// How the skeleton sees a stepped muscle inside a step: true (the default), its element with
    /// the condensed stiffness, so that the muscle resists the bones' motion within the step as
    /// it will at the step's end; false, the element's wrench at the predicted poses held over
    /// the step (an explicit coupling: cheaper to integrate, but a light body pulled by a stiff
    /// muscle overshoots). Changing it invalidates Dynamics of existing states.
    void setCondensedCoupling(bool condensed);
    bool getCondensedCoupling() const;
    /// Threads for the per-muscle work of prepareStep() / finishStep() (>= 1; default 1). The
    /// muscles are independent given their bones' poses, so results are identical for any count.
    /// @throws shellmuscle::Error if not positive
    void setNumThreads(int numThreads);
    int getNumThreads() const;
    /// Starts a step of length h_s (s, > 0) from `state` (realized to Velocity): every muscle's
    /// step is linearised at its bones' poses extrapolated over h_s with their current velocities,
    /// and the muscle's forces become the affine element of that step until finishStep(). A muscle
    /// whose shell has no state yet starts at rest in its static equilibrium at the state's poses.
    /// @throws shellmuscle::Error with the scheme QuasiStatic; shellmuscle::ConvergenceError when a
    ///         muscle's step cannot be linearised (muscle, time); the state is then unchanged
    void prepareStep(SimTK::State& state, double h_s) const;
    /// Ends the step prepared on `state` (advanced by the integrator: its time is the step's end),
    /// moving every muscle's shell to its bones' actual poses and activation.
    /// @throws shellmuscle::Error without a prepared step; shellmuscle::ConvergenceError when no
    ///         sub-stepping gives a valid shell (muscle, time, residual); the state is then
    ///         unchanged
    void finishStep(SimTK::State& state) const;
    /// The element of muscle m's prepared step in `state` (MuscleBoneElement::isValid() false
    /// between steps), with its bones in the order of getStepBones(m).
    /// @throws shellmuscle::Error with the quasi-static scheme
    const MuscleBoneElement& getStepElement(const SimTK::State& state, int muscle) const;
    /// The bodies of muscle m's element: its attachment bodies, then its other contact bodies.
    const std::vector<SimTK::MobilizedBodyIndex>& getStepBones(int muscle) const;
    /// The figures of the stepped scheme so far.
    ShellMuscleStepStatistics getStepStatistics() const;

    // -- State ---------------------------------------------------------------------------------
    /// Excitation (dimensionless; the dynamics clamps it to [minimum activation, 1]).
    /// @throws shellmuscle::Error if not finite or the index is out of range
    void setExcitation(SimTK::State& state, int muscle, double excitation) const;
    double getExcitation(const SimTK::State& state, int muscle) const;
    /// Activation (Z) of a muscle; setting it invalidates Dynamics.
    double getActivation(const SimTK::State& state, int muscle) const;
    void setActivation(SimTK::State& state, int muscle, double activation) const;
    /// Activation rate da/dt (1/s); Dynamics stage.
    double getActivationRate(const SimTK::State& state, int muscle) const;
    /// Replaces the warm start of a muscle by the reference shell at the rest poses (e.g. after
    /// a jump of the state); the next solve uses continuation from there: the bones move to
    /// their poses at the minimum activation, then the activation goes to its value in steps of
    /// at most 0.1.
    void resetWarmStart(SimTK::State& state, int muscle) const;
    /// Makes the solution of `state` the warm start (what an integrator does at the start of a
    /// step). For loops that realize states outside an integrator; Dynamics stage.
    void acceptSolution(SimTK::State& state) const;

    // -- Outputs (Dynamics stage) --------------------------------------------------------------
    /// With the stepped scheme: the shell at the end of the last finished step (or the initial
    /// equilibrium), its loads those of the nonlinear end state; the forces applied while the
    /// integrator is inside a step are the element's.
    const ShellMuscleSolution& getSolution(const SimTK::State& state, int muscle) const;
    /// Load on the origin bone (first attachment) and on the insertion bone (second).
    const ShellMuscleBodyLoad& getOriginLoad(const SimTK::State& state, int muscle) const;
    const ShellMuscleBodyLoad& getInsertionLoad(const SimTK::State& state, int muscle) const;
    /// Strain energy of the shell and energy of its contact terms (J) at the solution.
    double calcStrainEnergy(const SimTK::State& state, int muscle) const;
    double calcContactEnergy(const SimTK::State& state, int muscle) const;
    /// Fibre stretch and total nominal fibre stress (Pa) at every quadrature point.
    std::vector<double> calcFibreStretches(const SimTK::State& state, int muscle) const;
    std::vector<double> calcFibreStresses(const SimTK::State& state, int muscle) const;
    /// Line-equivalent length (m): the length of the mid fibre curve v = (v0 + v1)/2, u0..u1.
    double calcLineLength(const SimTK::State& state, int muscle) const;
    /// Generalized forces (nu) of this muscle alone (with the stepped scheme, of its element at
    /// the state's poses and activation).
    SimTK::Vector calcGeneralizedForces(const SimTK::State& state, int muscle) const;
    /// Moment arms by virtual work (m, one per mobility): the generalized force of the muscle
    /// divided by its tension, the magnitude of the resultant force on the insertion bone.
    /// @throws shellmuscle::Error if the tension is zero
    SimTK::Vector calcMomentArms(const SimTK::State& state, int muscle) const;
    /// Moment arms by excursion, -dL/dq (m per unit of each mobility), L the line length, by a
    /// central difference of step h along each mobility (q moved by h N(q) e_i), with the shell
    /// re-solved from this state's solution. Costs 2 nu solves.
    SimTK::Vector calcExcursionMomentArms(const SimTK::State& state, int muscle,
                                          double h = 1e-5) const;
    /// d tau / d a (N m, or N, per unit activation, one per mobility): the change of the
    /// muscle's generalized forces with its activation at fixed bone poses, by a central
    /// difference of step da in activation (one-sided at the bounds of [0, 1]), the shell
    /// re-solved from this state's solution each time. Truncation error O(da^2). With the
    /// stepped scheme, the exact derivative of the prepared step's element instead (one
    /// back-substitution in prepareStep(), nothing re-solved; `da` unused).
    SimTK::Vector calcGeneralizedForcePerUnitActivation(const SimTK::State& state, int muscle,
                                                        double da = 1e-3) const;
    /// The muscle's shell model (reference, material, parameters sampled from its fields; the
    /// activation is that of the last solve).
    const ShellModel& getShellModel(int muscle) const;
    /// Total Newton iterations and solves since construction (for benchmarks).
    long long getNumSolves() const;
    long long getNumNewtonIterations() const;
    /// Continuation steps whose solve from the predicted start (ShellMuscle::
    /// setFollowBonesPredictor) failed and was repeated from the unpredicted one.
    long long getNumPredictorFallbacks() const;
    /// The message of the most recent muscle solve that found no equilibrium (empty if none
    /// failed). An integrator that catches the failure inside a step reports only that it
    /// could not advance; this says which muscle failed, when and with what residual.
    std::string getLastSolveFailure() const;

    class Impl;

private:
    const Impl& getImpl() const;
    Impl& updImpl();
};

}  // namespace shellmuscle
