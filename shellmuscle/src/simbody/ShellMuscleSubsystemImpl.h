#pragma once
// Internals of ShellMuscleSubsystem: the Simbody Guts with the per-muscle solvers.

#include <shellmuscle/Error.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/muscle/MuscleShell.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>
#include <shellmuscle/simbody/ShellMuscleSubsystem.h>

#include <simbody/internal/ForceSubsystemGuts.h>

#include "simbody/WorkerPool.h"

#include <memory>
#include <vector>

namespace shellmuscle {

/// A muscle's part of the state under the stepped scheme (ShellMuscleScheme::LinearizedImplicit).
struct ShellMuscleStepState {
    /// False until the first prepareStep() gave the shell its initial (static) shape.
    bool initialized = false;
    /// Shape and velocities of the shell at the end of the last step.
    MuscleShellState shell;
    /// The prepared step's element (invalid between finishStep() and the next prepareStep()).
    MuscleBoneElement element;
    /// Poses of the muscle's bones and time at the start of the prepared step.
    BonePoses X_GB_start;
    double startTime_s = 0;
    /// Identifies the prepared step, so that the muscle's stepper can tell whether it still holds
    /// that step's factorisation (else the step is prepared again, with the same result).
    long long stepId = -1;
    /// The shell at the end of the last step (or the initial equilibrium), for outputs.
    ShellMuscleSolution solution;
};

class ShellMuscleSubsystem::Impl : public SimTK::ForceSubsystem::Guts {
public:
    Impl();
    Impl(const Impl& other);
    Impl* cloneImpl() const override { return new Impl(*this); }

    int addMuscle(const ShellMuscle& muscle);
    void setScheme(ShellMuscleScheme scheme);
    ShellMuscleScheme getScheme() const { return m_scheme; }
    void setCondensedCoupling(bool condensed) { m_condensedCoupling = condensed; }
    bool getCondensedCoupling() const { return m_condensedCoupling; }
    void setNumThreads(int numThreads);
    int getNumThreads() const { return m_numThreads; }
    void prepareStep(SimTK::State& state, double h_s) const;
    void finishStep(SimTK::State& state) const;
    ShellMuscleStepStatistics getStepStatistics() const;
    const ShellMuscleStepState& getStepStateOf(const SimTK::State& state, int m) const {
        return getStepState(state, m);
    }
    const std::vector<SimTK::MobilizedBodyIndex>& getStepBones(int m) const {
        checkIndex(m, "getStepBones");
        if (m_runtime.size() != m_muscles.size())
            throw Error("ShellMuscleSubsystem: realize the topology before asking for bones");
        return m_runtime[m].bones;
    }
    int getNumMuscles() const { return static_cast<int>(m_muscles.size()); }
    const ShellMuscle& getMuscle(int m) const;
    int getMuscleIndex(const std::string& name) const;

    int realizeSubsystemTopologyImpl(SimTK::State& state) const override;
    int realizeSubsystemDynamicsImpl(const SimTK::State& state) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

    void setExcitation(SimTK::State& state, int m, double e) const;
    double getExcitation(const SimTK::State& state, int m) const;
    double getActivation(const SimTK::State& state, int m) const;
    void setActivation(SimTK::State& state, int m, double a) const;
    double getActivationRate(const SimTK::State& state, int m) const;
    void resetWarmStart(SimTK::State& state, int m) const;
    void acceptSolution(SimTK::State& state) const;

    const ShellMuscleSolution& getSolution(const SimTK::State& state, int m) const;
    /// Energies (internal, contact) at the solution; re-assembles.
    std::pair<double, double> calcEnergies(const SimTK::State& state, int m) const;
    std::vector<double> calcFibreStretches(const SimTK::State& state, int m) const;
    std::vector<double> calcFibreStresses(const SimTK::State& state, int m) const;
    double calcLineLength(const Eigen::Matrix3Xd& x_G, int m) const;
    SimTK::Vector calcGeneralizedForces(const SimTK::State& state, int m) const;
    /// The muscle's generalized forces at a copy of `state` with activation a (solved from
    /// state's solution).
    /// d tau / d a of the prepared step's element (stepped scheme).
    SimTK::Vector calcSteppedForcePerUnitActivation(const SimTK::State& state, int m) const;
    SimTK::Vector calcGeneralizedForcesAt(const SimTK::State& state, int m, double a) const;
    const ShellModel& getShellModel(int m) const;
    long long getNumSolves() const { return m_numSolves; }
    long long getNumNewtonIterations() const { return m_numIterations; }
    long long getNumPredictorFallbacks() const { return m_numPredictorFallbacks; }
    const std::string& getLastSolveFailure() const { return m_lastFailure; }

private:
    struct Runtime {
        // the muscle's bones (its attachment bodies, then its other contact bodies), their rest
        // poses, the muscle's shell on them, and the step whose factorisation its stepper holds
        std::vector<SimTK::MobilizedBodyIndex> bones;
        BonePoses X_GB_rest;
        std::unique_ptr<MuscleShell> shell;
        long long preparedStep = -1;
        MuscleStepReport report;
        BonePoses X_now, X_next;
    };
    void checkIndex(int m, const char* where) const;
    void buildRuntime() const;
    MuscleWarmStart makeReferenceWarmStart(int m) const;

public:
    /// Solves muscle m at the bone poses of `state` (Position stage) and activation a, from
    /// `warm`; does not touch the state's cache.
    void solve(const SimTK::State& state, int m, const MuscleWarmStart& warm, double a,
               ShellMuscleSolution& solution) const;
    /// The warm start of a solution (its shape and the poses it was solved at).
    MuscleWarmStart makeWarmStart(int m, const ShellMuscleSolution& s) const;
    double calcLineLengthAfterSolve(const SimTK::State& state, int m, const MuscleWarmStart& warm,
                                    double a) const {
        ShellMuscleSolution s;
        solve(state, m, warm, a, s);
        return calcLineLength(s.x_G, m);
    }

private:
    SimTK::Vector_<SimTK::SpatialVec> makeBodyForces(const SimTK::State& state,
                                                     const ShellMuscleSolution& s) const;
    // stepped scheme
    bool isStepped() const { return m_scheme == ShellMuscleScheme::LinearizedImplicit; }
    const ShellMuscleStepState& getStepState(const SimTK::State& state, int m) const;
    void findBonePoses(const SimTK::State& state, int m, BonePoses& X_GB) const;
    // the muscle's forces at `state` under the stepped scheme, added to `forces` (per body)
    void addSteppedForces(const SimTK::State& state, int m,
                          SimTK::Vector_<SimTK::SpatialVec>& forces) const;
    // loads of the solution from its gradient and the contact term's results at solution.x_G
    void fillLoads(int m, const Eigen::Matrix3Xd& gradient, ShellMuscleSolution& solution) const;
    WorkerPool& updPool() const;

    std::vector<ShellMuscle> m_muscles;
    ShellMuscleScheme m_scheme = ShellMuscleScheme::QuasiStatic;
    int m_numThreads = 1;
    bool m_condensedCoupling = true;

    // Topology-stage indices (written in realizeTopology, hence mutable).
    mutable SimTK::ZIndex m_z0;
    mutable SimTK::DiscreteVariableIndex m_excitationIndex;
    mutable std::vector<SimTK::DiscreteVariableIndex> m_warmIndex;
    mutable std::vector<SimTK::CacheEntryIndex> m_solutionIndex;
    mutable std::vector<SimTK::DiscreteVariableIndex> m_stepIndex;
    mutable SimTK::CacheEntryIndex m_rateIndex;
    // Solvers are scratch: every solve starts from the state's warm start.
    mutable std::vector<Runtime> m_runtime;
    mutable long long m_numSolves = 0, m_numIterations = 0, m_numPredictorFallbacks = 0;
    mutable std::string m_lastFailure;
    mutable long long m_stepCounter = 0;
    mutable ShellMuscleStepStatistics m_stepStatistics;
    mutable std::unique_ptr<WorkerPool> m_pool;
};

}  // namespace shellmuscle
