#pragma once
/// @file
/// The interface of additional energy terms of a shell (loads, contact with bones, fibre terms):
/// each adds its energy, its gradient and its tangent to the assembled system, so that new terms
/// never touch the assembler.

#include <shellmuscle/shell/ShellCouplingGraph.h>
#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

/// What a term is evaluated at.
struct ShellTermInput {
    const ShellModel& model;
    /// Current control points (3 x N, m, in the frame G of the reference control points).
    const Eigen::Matrix3Xd& x_G;
    /// Load factor of the current load step (dimensionless, 1 = full load); loads scale by it.
    double loadFactor;
    /// Whether the tangent is wanted (a term may skip it when false).
    bool wantTangent;
};

/// Where a term adds its contribution, in Cartesian control-point coordinates (frame G):
/// energy (J), gradient dE/dx_k (N) and tangent blocks d2E/dx_k dx_l (N/m). For a load the
/// "energy" is the potential -f . x, so its gradient is -f.
class ShellTermOutput {
public:
    ShellTermOutput(const ShellCouplingGraph& graph, double& energy, Eigen::Matrix3Xd& gradient,
                    std::vector<Eigen::Matrix3d>& blocks, bool& valid)
        : m_graph(graph),
          m_energy(energy),
          m_gradient(gradient),
          m_blocks(blocks),
          m_valid(valid) {}

    void addEnergy(double energy) { m_energy += energy; }
    /// Adds dE/dx_k.
    void addGradient(int k, const Eigen::Vector3d& g) { m_gradient.col(k) += g; }
    /// Adds d2E/dx_k dx_l. (k, l) must be coupled: same element or declared by appendCouplings().
    /// @throws shellmuscle::Error if the pair is not in the pattern
    void addTangent(int k, int l, const Eigen::Matrix3d& K);
    /// Adds the block of element e between its local control points i and j (fast path).
    void addElementTangent(int e, int i, int j, const Eigen::Matrix3d& K, int numElementPoints) {
        m_blocks[m_graph.getElementPairs(e)[i + numElementPoints * j]] += K;
    }
    /// Marks the configuration as outside the term's domain (energy treated as +infinity).
    void markInvalid() { m_valid = false; }

private:
    const ShellCouplingGraph& m_graph;
    double& m_energy;
    Eigen::Matrix3Xd& m_gradient;
    std::vector<Eigen::Matrix3d>& m_blocks;
    bool& m_valid;
};

/// An energy term of a shell system. Implementations hold their own parameters (a force, a
/// pressure, a bone pose) and may change them between solves.
class ShellEnergyTerm {
public:
    virtual ~ShellEnergyTerm() = default;
    /// Adds energy, gradient and (if in.wantTangent) tangent at the configuration in.x_G.
    virtual void addContribution(const ShellTermInput& in, ShellTermOutput& out) const = 0;
    /// Control-point pairs the term couples beyond those sharing an element (called when the
    /// sparsity pattern is built).
    virtual void appendCouplings(const ShellModel& model,
                                 std::vector<std::pair<int, int>>& pairs) const {}
    /// False if the tangent is not symmetric (follower loads); the solver then uses LU.
    virtual bool isSymmetric() const { return true; }
    /// False if the term has no potential (follower loads): the energy it reports is then not
    /// used by the line search.
    virtual bool isConservative() const { return true; }
    /// Called when the solver accepts a load step at in.x_G (e.g. to update a reference angle).
    virtual void commit(const ShellTermInput& in) {}
    /// Called when a solve starts: remember the committed state so that rollback() can return
    /// to it.
    virtual void checkpoint() {}
    /// Called when a solve fails and the solver returns to its state at the start of the solve.
    virtual void rollback() {}
    /// Short name for messages.
    virtual std::string getName() const = 0;
};

}  // namespace shellmuscle
