#pragma once
/// @file
/// Degrees of freedom of a shell: which control-point coordinates are free, fixed or prescribed,
/// which share a degree of freedom, and in which (rotated) frame each control point's components
/// are taken.

#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Core>

#include <array>
#include <vector>

namespace shellmuscle {

/// Maps the Cartesian control-point coordinates of a shell to its free degrees of freedom.
///
/// Every control point k has a local frame R_GL_k (columns: the local axes in the frame G of the
/// control points; identity by default) and three components c = 0, 1, 2 along those axes. Each
/// component ("slot") is either free or fixed; a fixed slot has a prescribed displacement (0 by
/// default) that can be changed at any time, e.g. to move an attachment with its bone. Slots can be
/// tied: tied slots share one displacement (degenerate poles, symmetry conditions). Positions are
///   x_k = X_k + R_GL_k u_k,
/// with X the reference control points and u_k the local displacement, whose components are free
/// degrees of freedom q_d or prescribed values.
///
/// Changing which slots are fixed or tied, or a frame, changes the topology
/// (getTopologyRevision()); solvers then rebuild their sparsity pattern. Changing a prescribed
/// value does not.
class ShellDofMap {
public:
    /// All control points free, identity frames.
    explicit ShellDofMap(const ShellModel& model);

    int getNumControlPoints() const { return static_cast<int>(m_reference.cols()); }
    const Eigen::Matrix3Xd& getReferenceControlPoints() const { return m_reference; }

    /// Sets the local frame of control point k (orthonormal, right-handed; columns are the local
    /// axes expressed in G). Components of fix/tie calls refer to these axes.
    /// @throws shellmuscle::Error if R_GL is not a rotation
    void setFrame(int k, const Eigen::Matrix3d& R_GL);
    const Eigen::Matrix3d& getFrame(int k) const { return m_frames[k]; }
    bool hasRotatedFrame(int k) const { return m_rotated[k] != 0; }

    /// Fixes component c of control point k (displacement 0 unless prescribed).
    void fix(int k, int c);
    /// Fixes all three components of control point k.
    void fix(int k);
    /// Fixes component c of k and prescribes its displacement along the local axis c (m).
    void setPrescribedDisplacement(int k, int c, double displacement_m);
    /// Fixes all components of k and prescribes its position (m, in G).
    void setPrescribedPosition(int k, const Eigen::Vector3d& p_G);
    /// Ties all three components of kA and kB (they keep their reference offset; both must have
    /// the same frame).
    void tie(int kA, int kB);
    /// Ties component cA of kA to component cB of kB (the two local axes must coincide).
    void tieComponent(int kA, int cA, int kB, int cB);

    /// Clamped edge of a rotation-free shell: all components of the first two rows fixed (the
    /// second row fixes the tangent across the edge).
    void clampEdge(const ShellModel& model, ShellEdge edge);
    /// Fixes the chosen global components (x, y, z) of the first numRows rows of an edge, e.g. a
    /// rigid diaphragm (numRows = 1, the two in-plane components) or a hinge.
    void fixEdge(const ShellModel& model, ShellEdge edge, const std::array<bool, 3>& components,
                 int numRows = 1);
    /// Mirror symmetry about the plane with unit normal normal_G that contains the edge. Row 0
    /// stays in the plane (normal component fixed); with bending, row 1 keeps the tangent across
    /// the edge perpendicular to the plane: its in-plane components are tied to those of row 0 and
    /// only its normal component is free. An axis-aligned normal uses the identity frame,
    /// otherwise both rows get a frame whose first axis is the normal.
    void applySymmetryPlane(const ShellModel& model, ShellEdge edge,
                            const Eigen::Vector3d& normal_G, bool bending = true);
    /// Ties all control points of row 0 of an edge (a degenerate edge such as a pole).
    void tieEdge(const ShellModel& model, ShellEdge edge);

    // -- Queries (resolve the ties on first use after a topology change) ------------------------
    int getNumFreeDofs() const;
    /// Number of distinct fixed displacements (tied fixed slots count once).
    int getNumFixedValues() const;
    /// Free degree of freedom of slot (k, c), or -1 if it is fixed.
    int getDof(int k, int c) const;
    /// Index into the fixed values of slot (k, c), or -1 if it is free.
    int getFixedIndex(int k, int c) const;
    bool isFixed(int k, int c) const { return getDof(k, c) < 0; }
    /// Prescribed displacement (m, local axis) of each fixed value.
    const Eigen::VectorXd& getPrescribedValues() const;
    int getTopologyRevision() const { return m_topologyRevision; }

    // -- Mapping between positions and degrees of freedom ---------------------------------------
    /// x = X + R u with free displacements q and fixed displacements `fixedValues`.
    void calcPositions(const Eigen::VectorXd& q, const Eigen::VectorXd& fixedValues,
                       Eigen::Matrix3Xd& x) const;
    /// The free and fixed displacements of positions x (read at each group's first slot).
    void calcDisplacements(const Eigen::Matrix3Xd& x, Eigen::VectorXd& q,
                           Eigen::VectorXd& fixedValues) const;
    /// x += alpha R dq (free slots only).
    void addIncrement(const Eigen::VectorXd& dq, double alpha, Eigen::Matrix3Xd& x) const;
    /// Reduced vector r = T^T g of a full per-control-point vector g (3 x N, in G).
    void reduce(const Eigen::Matrix3Xd& g, Eigen::VectorXd& r) const;

private:
    int slot(int k, int c) const { return 3 * k + c; }
    void checkPoint(int k, const char* where) const;
    void checkComponent(int c, const char* where) const;
    int findRoot(int s) const;
    void unite(int a, int b);
    void resolve() const;

    Eigen::Matrix3Xd m_reference;
    std::vector<Eigen::Matrix3d> m_frames;
    std::vector<char> m_rotated;
    std::vector<char> m_fixed;          // per slot, as requested
    std::vector<double> m_prescribed;   // per slot, as requested
    std::vector<char> m_hasPrescribed;  // per slot
    mutable std::vector<int> m_parent;  // union-find over slots
    int m_topologyRevision = 0;

    // Resolved state (valid when !m_dirty).
    mutable bool m_dirty = true;
    mutable std::vector<int> m_code;  // per slot: dof >= 0, or -(fixed index + 1)
    mutable int m_numFree = 0;
    mutable Eigen::VectorXd m_fixedValues;
};

}  // namespace shellmuscle
