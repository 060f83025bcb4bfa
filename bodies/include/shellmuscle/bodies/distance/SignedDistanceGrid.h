#pragma once
/// @file
/// Signed distance of a closed mesh precomputed on a sparse regular grid near the surface, with
/// C1 tricubic interpolation and its analytic gradient.

#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/mesh/TriangleMesh.h>
#include <shellmuscle/contact/ContactSurface.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace shellmuscle {

/// Options of SignedDistanceGrid.
struct SignedDistanceGridOptions {
    /// Grid spacing h (m, > 0): the interpolation error scales with h^2 times the surface
    /// curvature, plus a fraction of h near sharp edges.
    double spacing_m = 1e-3;
    /// Half width of the band around the surface answered from the grid (m, >= 2 spacing_m):
    /// every point with |distance| <= bandWidth_m is interpolated from exact node values;
    /// farther points go to the fallback (some just beyond the band are interpolated too).
    double bandWidth_m = 3e-3;
    /// Outside the band: true = exact query of the mesh (always correct, slower); false = a
    /// cheap lower bound of |distance| with the sign and an approximate normal (see
    /// ContactSurface::getExactBand_m).
    bool exactOutsideBand = true;
    /// Accuracy check of each cell at build time, as a fraction of spacing_m: where the
    /// interpolated distance at a cell's centre differs from the exact one by more than this,
    /// queries in that cell are answered exactly instead (sharp edges, thin plates or narrow
    /// gaps that the grid cannot resolve). <= 0 disables the check (and halves the build time).
    double cellTolerance_h = 0.1;
    /// Threads used to fill the grid (0 = all hardware threads).
    int numThreads = 0;
};

/// Signed distance stored at the nodes of a regular grid (spacing h) in blocks of 8^3 cells,
/// allocated only where the block can hold points within the band of the surface. Each block
/// carries a one-node apron, so the 4 x 4 x 4 nodes a query needs always lie in one block.
/// Node values are exact mesh distances wherever a query in the band can need them; nodes
/// provably farther than band + 2 sqrt(3) h hold a lower bound instead, and cells that would
/// use one are flagged so that their queries go to the fallback.
///
/// Values are interpolated with the tensor product of Catmull-Rom cubics (interpolating, C1
/// across cells, exact for quadratics) and differentiated analytically: the normal is the
/// normalised gradient and the closest point Q - d n. Because the field is C1, contact forces
/// built from it vary smoothly, unlike the exact mesh distance whose gradient jumps across the
/// bisector planes of mesh edges.
///
/// Node values are exact mesh distances (MeshSignedDistance). Queries outside the allocated
/// blocks go to that exact query (or return a bound, per the options), and so do queries in
/// cells that failed the build-time accuracy check (cellTolerance_h). Queries are const, do not
/// allocate and may run concurrently.
class SignedDistanceGrid : public ContactSurface {
public:
    /// Builds the grid for `exact`'s mesh (kept alive by the shared pointer for fallback queries).
    /// @throws shellmuscle::Error on a null query, non-positive spacing, or a band narrower than
    /// the spacing
    SignedDistanceGrid(std::shared_ptr<const MeshSignedDistance> exact,
                       const SignedDistanceGridOptions& options = {});
    /// Builds the exact query of `mesh` first.
    /// @throws shellmuscle::Error as MeshSignedDistance or for bad options
    SignedDistanceGrid(const TriangleMesh& mesh, const SignedDistanceGridOptions& options = {});

    /// Interpolated signed distance (m), unit normal and closest point at p_BQ (m, in B).
    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const override;
    /// 1e300 with exactOutsideBand, else the band width (m).
    double getExactBand_m() const override;
    /// As findSignedDistance, except that a point outside the mesh and beyond the band gets the
    /// cheap lower bound of exactOutsideBand = false (distance <= the exact one, approximate
    /// normal) whatever the options. Points inside the mesh and within the band are answered as
    /// by findSignedDistance. For contact solves, where a point far outside exerts no force but
    /// one deep inside must be pushed out along the true normal (see OutsideBoundedGridView).
    ContactQuery findSignedDistanceBoundedOutside(const Eigen::Vector3d& p_BQ) const;

    /// Whether p_BQ is answered from the grid (true) or by the fallback (false).
    bool isInterpolated(const Eigen::Vector3d& p_BQ) const;
    /// Cells checked at build time, and those of them answered exactly because interpolation
    /// missed the tolerance there.
    long getNumCheckedCells() const { return m_numCheckedCells; }
    long getNumInaccurateCells() const { return m_numInaccurateCells; }
    double getSpacing_m() const { return m_h; }
    double getBandWidth_m() const { return m_options.bandWidth_m; }
    int getNumActiveBlocks() const { return m_numActiveBlocks; }
    int getNumBlocks() const { return static_cast<int>(m_blockSlot.size()); }
    /// Memory held by the grid values and tables (bytes).
    size_t calcMemoryBytes() const;
    const MeshSignedDistance& getExactQuery() const { return *m_exact; }

    /// Cells per block edge.
    static constexpr int kBlockCells = 8;

private:
    static constexpr int kBlockNodes = kBlockCells + 3;  // nodes per block edge, with apron
    static constexpr int kBlockSize = kBlockNodes * kBlockNodes * kBlockNodes;

    struct BlockInfo {
        float centreDistance_m;  // exact signed distance at the block centre
        float n[3];              // exact normal there (for the bound fallback)
    };

    void buildGrid();
    ContactQuery query(const Eigen::Vector3d& p_BQ, bool boundOutside) const;
    /// The fallback beyond the band: the exact query, or the bound when the options ask for it or
    /// `boundOutside` and the point is outside.
    ContactQuery findOutsideBand(const Eigen::Vector3d& p_BQ, int block, int slot,
                                 const int local[3], bool boundOutside) const;

    std::shared_ptr<const MeshSignedDistance> m_exact;
    SignedDistanceGridOptions m_options;
    double m_h = 0, m_invH = 0;
    Eigen::Vector3d m_origin_B = Eigen::Vector3d::Zero();  // position of node (0, 0, 0)
    int m_numCells[3] = {0, 0, 0};                         // cells per axis (multiple of 8)
    int m_numBlocks[3] = {0, 0, 0};
    double m_blockHalfDiagonal_m = 0;
    int m_numActiveBlocks = 0;
    std::vector<int> m_blockSlot;  // per block: index into m_values / kBlockSize, or -1
    std::vector<BlockInfo> m_blockInfo;
    std::vector<float> m_values;  // signed distances (m) of active blocks' nodes
    /// Per active block, 512 bits: cell c (x fastest) has a stencil of exact node distances
    /// (m_cellExact), and passed the accuracy check at its centre (m_cellAccurate).
    std::vector<std::uint64_t> m_cellExact, m_cellAccurate;
    long m_numCheckedCells = 0, m_numInaccurateCells = 0;
};

}  // namespace shellmuscle
