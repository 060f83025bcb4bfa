#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <thread>

namespace shellmuscle {

namespace {

// Catmull-Rom weights of nodes i-1, i, i+1, i+2 at fraction t in [0, 1) and their t-derivatives.
inline void catmullRom(double t, double w[4], double dw[4]) {
    const double t2 = t * t, t3 = t2 * t;
    w[0] = 0.5 * (-t3 + 2 * t2 - t);
    w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
    w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
    w[3] = 0.5 * (t3 - t2);
    dw[0] = 0.5 * (-3 * t2 + 4 * t - 1);
    dw[1] = 0.5 * (9 * t2 - 10 * t);
    dw[2] = 0.5 * (-9 * t2 + 8 * t + 1);
    dw[3] = 0.5 * (3 * t2 - 2 * t);
}

// Tricubic Catmull-Rom interpolation in one cell: node (local + m - 1) of the cell sits at index
// local + m of the block array thanks to the apron. Returns the value and the gradient in units
// of value per cell.
inline double interpolateCell(const float* base, int nodesPerEdge, const int local[3],
                              const double t[3], double gradient[3]) {
    double wx[4], dwx[4], wy[4], dwy[4], wz[4], dwz[4];
    catmullRom(t[0], wx, dwx);
    catmullRom(t[1], wy, dwy);
    catmullRom(t[2], wz, dwz);
    double value = 0, gx = 0, gy = 0, gz = 0;
    for (int c = 0; c < 4; ++c) {
        double s = 0, sx = 0, sy = 0;
        for (int b = 0; b < 4; ++b) {
            const float* row =
                base + ((local[2] + c) * nodesPerEdge + (local[1] + b)) * nodesPerEdge + local[0];
            const double f0 = row[0], f1 = row[1], f2 = row[2], f3 = row[3];
            const double r = wx[0] * f0 + wx[1] * f1 + wx[2] * f2 + wx[3] * f3;
            const double rx = dwx[0] * f0 + dwx[1] * f1 + dwx[2] * f2 + dwx[3] * f3;
            s += wy[b] * r;
            sx += wy[b] * rx;
            sy += dwy[b] * r;
        }
        value += wz[c] * s;
        gx += wz[c] * sx;
        gy += wz[c] * sy;
        gz += dwz[c] * s;
    }
    gradient[0] = gx, gradient[1] = gy, gradient[2] = gz;
    return value;
}

inline bool testBit(const std::uint64_t* mask, int bit) {
    return (mask[bit >> 6] >> (bit & 63)) & 1;
}

}  // namespace

SignedDistanceGrid::SignedDistanceGrid(std::shared_ptr<const MeshSignedDistance> exact,
                                       const SignedDistanceGridOptions& options)
    : m_exact(std::move(exact)), m_options(options) {
    if (!m_exact)
        throw Error("SignedDistanceGrid: the exact mesh query is null");
    const std::string where = "SignedDistanceGrid of mesh '" + m_exact->getSource() + "': ";
    if (!(options.spacing_m > 0) || !std::isfinite(options.spacing_m))
        throw Error(where + "spacing must be positive, got " + std::to_string(options.spacing_m));
    if (!(options.bandWidth_m >= 2 * options.spacing_m) || !std::isfinite(options.bandWidth_m)) {
        throw Error(where + "band width " + std::to_string(options.bandWidth_m) +
                    " m must be finite and at least twice the spacing " +
                    std::to_string(options.spacing_m) + " m");
    }
    m_h = options.spacing_m;
    m_invH = 1.0 / m_h;
    buildGrid();
}

SignedDistanceGrid::SignedDistanceGrid(const TriangleMesh& mesh,
                                       const SignedDistanceGridOptions& options)
    : SignedDistanceGrid(std::make_shared<const MeshSignedDistance>(mesh), options) {}

void SignedDistanceGrid::buildGrid() {
    const Eigen::AlignedBox3d& box = m_exact->getBoundingBox_B();
    // Margin so every point within the band of the surface lies inside the grid.
    const double margin = m_options.bandWidth_m + 2 * m_h;
    m_origin_B = box.min() - Eigen::Vector3d::Constant(margin);
    const Eigen::Vector3d size = box.sizes() + Eigen::Vector3d::Constant(2 * margin);
    size_t numBlocksTotal = 1;
    for (int a = 0; a < 3; ++a) {
        const double cells = std::ceil(size[a] * m_invH);
        const double blocks = std::ceil(cells / kBlockCells);
        if (blocks * kBlockCells > 1 << 20) {
            throw Error("SignedDistanceGrid of mesh '" + m_exact->getSource() + "': spacing " +
                        std::to_string(m_h) + " m is too fine for a mesh of size " +
                        std::to_string(size[a]) + " m");
        }
        m_numBlocks[a] = static_cast<int>(blocks);
        m_numCells[a] = m_numBlocks[a] * kBlockCells;
        numBlocksTotal *= static_cast<size_t>(m_numBlocks[a]);
    }
    if (numBlocksTotal > (size_t(1) << 28)) {
        throw Error("SignedDistanceGrid of mesh '" + m_exact->getSource() +
                    "': too many blocks for spacing " + std::to_string(m_h) + " m");
    }
    const double blockEdge = kBlockCells * m_h;
    m_blockHalfDiagonal_m = 0.5 * std::sqrt(3.0) * blockEdge;
    m_blockSlot.assign(numBlocksTotal, -1);
    m_blockInfo.resize(numBlocksTotal);
    const int nbx = m_numBlocks[0], nby = m_numBlocks[1];

    int numThreads = m_options.numThreads > 0
                         ? m_options.numThreads
                         : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    numThreads = std::min(numThreads, 64);
    // Runs body(begin, end, hint) over chunks of [0, count) on the worker threads.
    auto runParallel = [numThreads](size_t count, const auto& body) {
        constexpr size_t kChunk = 256;
        std::atomic<size_t> next{0};
        auto worker = [&]() {
            int hint = -1;
            for (size_t begin = next.fetch_add(kChunk); begin < count;
                 begin = next.fetch_add(kChunk))
                body(begin, std::min(count, begin + kChunk), hint);
        };
        std::vector<std::thread> threads;
        for (int t = 1; t < numThreads; ++t)
            threads.emplace_back(worker);
        worker();
        for (auto& t : threads)
            t.join();
    };
    auto blockCentre = [&](size_t b) {
        const int bx = static_cast<int>(b % nbx), by = static_cast<int>((b / nbx) % nby);
        const int bz = static_cast<int>(b / (size_t(nbx) * nby));
        return Eigen::Vector3d(m_origin_B +
                               blockEdge * (Eigen::Vector3d(bx, by, bz).array() + 0.5).matrix());
    };

    // Pass 1: exact distance at every block centre; a block is active if it can contain points
    // within the band (the distance is 1-Lipschitz).
    runParallel(numBlocksTotal, [&](size_t begin, size_t end, int& hint) {
        for (size_t b = begin; b < end; ++b) {
            const ContactQuery q = m_exact->findSignedDistance(blockCentre(b), hint);
            BlockInfo& info = m_blockInfo[b];
            info.centreDistance_m = static_cast<float>(q.distance_m);
            for (int i = 0; i < 3; ++i)
                info.n[i] = static_cast<float>(q.n_B[i]);
        }
    });
    std::vector<size_t> active;
    for (size_t b = 0; b < numBlocksTotal; ++b) {
        if (std::abs(double(m_blockInfo[b].centreDistance_m)) <=
            m_options.bandWidth_m + m_blockHalfDiagonal_m + 1e-6 * m_h) {
            m_blockSlot[b] = static_cast<int>(active.size());
            active.push_back(b);
        }
    }
    m_numActiveBlocks = static_cast<int>(active.size());

    // Pass 2: the distinct nodes the active blocks need (blocks share their aprons), as keys of
    // node (i, j, k), i in [-1, numCells + 1], sorted so that neighbours are computed in turn.
    const std::int64_t sx = m_numCells[0] + 3, sy = m_numCells[1] + 3;
    auto nodeKey = [sx, sy](int i, int j, int k) {
        return (std::int64_t(k) + 1) * sx * sy + (std::int64_t(j) + 1) * sx + (i + 1);
    };
    std::vector<std::int64_t> keys;
    keys.reserve(active.size() * 600);
    for (size_t b : active) {
        const int bx = static_cast<int>(b % nbx), by = static_cast<int>((b / nbx) % nby);
        const int bz = static_cast<int>(b / (size_t(nbx) * nby));
        for (int k = -1; k <= kBlockCells + 1; ++k)
            for (int j = -1; j <= kBlockCells + 1; ++j)
                for (int i = -1; i <= kBlockCells + 1; ++i)
                    keys.push_back(
                        nodeKey(bx * kBlockCells + i, by * kBlockCells + j, bz * kBlockCells + k));
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

    // Pass 3: node values, coarse to fine. Only nodes with |d| <= needed (band + the stencil
    // reach 2 sqrt(3) h) must be exact. Nodes on the stride-8 lattice get exact distances. A node
    // of a finer level first takes a lower bound from its nearest coarser node Q, |d(p)| >=
    // |d(Q)| - |p - Q| with the sign of d(Q) (valid whether Q holds the exact distance or itself
    // a bound); if that bound exceeds `needed` the node keeps it. Otherwise a search bounded by
    // `needed` either finds the exact distance or proves |d(p)| > needed, which is cheap even
    // deep inside a convex part, where a full search would test many nearly equidistant
    // triangles.
    const double needed = m_options.bandWidth_m + 2 * std::sqrt(3.0) * m_h + 1e-9;
    std::vector<float> nodeValue(keys.size());
    std::vector<char> nodeExact(keys.size());
    auto decode = [sx, sy](std::int64_t key, int ijk[3]) {
        ijk[0] = static_cast<int>(key % sx) - 1;
        ijk[1] = static_cast<int>((key / sx) % sy) - 1;
        ijk[2] = static_cast<int>(key / (sx * sy)) - 1;
    };
    auto nodePosition = [this](const int ijk[3]) {
        return Eigen::Vector3d(m_origin_B + m_h * Eigen::Vector3d(ijk[0], ijk[1], ijk[2]));
    };
    // Level of a node: 0 on the stride-8 lattice, 1 on stride 4, 2 on stride 2, 3 otherwise.
    auto levelOf = [](const int ijk[3]) {
        int level = 0;
        for (int a = 0; a < 3; ++a) {
            const int m = ((ijk[a] % 8) + 8) % 8;
            level = std::max(level, m == 0 ? 0 : (m % 4 == 0 ? 1 : (m % 2 == 0 ? 2 : 3)));
        }
        return level;
    };
    std::vector<std::vector<size_t>> byLevel(4);
    for (size_t n = 0; n < keys.size(); ++n) {
        int ijk[3];
        decode(keys[n], ijk);
        byLevel[levelOf(ijk)].push_back(n);
    }
    for (int level = 0; level < 4; ++level) {
        const std::vector<size_t>& nodes = byLevel[level];
        const int parentStride = 16 >> level;  // level 1 -> 8, 2 -> 4, 3 -> 2
        runParallel(nodes.size(), [&](size_t begin, size_t end, int& hint) {
            for (size_t m = begin; m < end; ++m) {
                const size_t n = nodes[m];
                int ijk[3];
                decode(keys[n], ijk);
                const Eigen::Vector3d p = nodePosition(ijk);
                if (level > 0) {
                    // Nearest node of the coarser lattice (rounding down on ties).
                    int parent[3];
                    for (int a = 0; a < 3; ++a) {
                        const int r = ((ijk[a] % parentStride) + parentStride) % parentStride;
                        parent[a] = ijk[a] - r + (r > parentStride / 2 ? parentStride : 0);
                    }
                    const std::int64_t key = nodeKey(parent[0], parent[1], parent[2]);
                    const auto it = std::lower_bound(keys.begin(), keys.end(), key);
                    if (it != keys.end() && *it == key) {
                        const double v = nodeValue[it - keys.begin()];
                        const double bound = std::abs(v) - (p - nodePosition(parent)).norm();
                        if (bound > needed) {
                            nodeValue[n] = static_cast<float>(v >= 0 ? bound : -bound);
                            nodeExact[n] = 0;
                            continue;
                        }
                        ContactQuery q;
                        if (m_exact->findSignedDistanceWithin(p, needed, q)) {
                            nodeValue[n] = static_cast<float>(q.distance_m);
                            nodeExact[n] = 1;
                            continue;
                        }
                        if (bound > 0) {  // |d(p)| > needed, sign of the parent
                            const double value = std::max(needed, bound);
                            nodeValue[n] = static_cast<float>(v >= 0 ? value : -value);
                            nodeExact[n] = 0;
                            continue;
                        }
                    }
                }
                nodeValue[n] = static_cast<float>(m_exact->findSignedDistance(p, hint).distance_m);
                nodeExact[n] = 1;
            }
        });
    }

    // Pass 4: copy into the blocks with their aprons; flag the cells whose 4^3 stencil is exact,
    // and among those the cells where the interpolant matches the exact distance at the cell
    // centre within the tolerance (where it does not, the mesh has features too sharp or thin
    // for the spacing, and queries there go to the exact search).
    m_values.assign(active.size() * kBlockSize, 0.0f);
    constexpr int kMaskWords = kBlockCells * kBlockCells * kBlockCells / 64;
    m_cellExact.assign(active.size() * kMaskWords, 0);
    m_cellAccurate.assign(active.size() * kMaskWords, 0);
    const double cellTolerance = m_options.cellTolerance_h * m_h;
    std::atomic<long> numChecked{0}, numInaccurate{0};
    runParallel(active.size(), [&](size_t begin, size_t end, int& hint) {
        std::vector<char> exact(kBlockSize);
        for (size_t slot = begin; slot < end; ++slot) {
            const size_t b = active[slot];
            const int bx = static_cast<int>(b % nbx), by = static_cast<int>((b / nbx) % nby);
            const int bz = static_cast<int>(b / (size_t(nbx) * nby));
            float* values = &m_values[slot * kBlockSize];
            for (int k = 0; k < kBlockNodes; ++k) {
                for (int j = 0; j < kBlockNodes; ++j) {
                    // Nodes of one row are consecutive keys.
                    const std::int64_t first = nodeKey(
                        bx * kBlockCells - 1, by * kBlockCells + j - 1, bz * kBlockCells + k - 1);
                    const size_t n =
                        std::lower_bound(keys.begin(), keys.end(), first) - keys.begin();
                    for (int i = 0; i < kBlockNodes; ++i) {
                        const int index = (k * kBlockNodes + j) * kBlockNodes + i;
                        values[index] = nodeValue[n + i];
                        exact[index] = nodeExact[n + i];
                    }
                }
            }
            std::uint64_t* exactMask = &m_cellExact[slot * kMaskWords];
            std::uint64_t* accurateMask = &m_cellAccurate[slot * kMaskWords];
            long checked = 0, inaccurate = 0;
            for (int k = 0; k < kBlockCells; ++k) {
                for (int j = 0; j < kBlockCells; ++j) {
                    for (int i = 0; i < kBlockCells; ++i) {
                        bool all = true;
                        for (int c = 0; c < 4 && all; ++c)
                            for (int r = 0; r < 4 && all; ++r)
                                for (int q = 0; q < 4 && all; ++q)
                                    all = exact[((k + c) * kBlockNodes + (j + r)) * kBlockNodes +
                                                (i + q)] != 0;
                        if (!all)
                            continue;
                        const int cell = (k * kBlockCells + j) * kBlockCells + i;
                        exactMask[cell >> 6] |= std::uint64_t(1) << (cell & 63);
                        bool accurate = true;
                        if (cellTolerance > 0) {
                            const int local[3] = {i, j, k};
                            const double half[3] = {0.5, 0.5, 0.5};
                            double g[3];
                            const double interpolated =
                                interpolateCell(values, kBlockNodes, local, half, g);
                            const Eigen::Vector3d centre =
                                m_origin_B + m_h * Eigen::Vector3d(bx * kBlockCells + i + 0.5,
                                                                   by * kBlockCells + j + 0.5,
                                                                   bz * kBlockCells + k + 0.5);
                            const double d = m_exact->findSignedDistance(centre, hint).distance_m;
                            accurate = std::abs(interpolated - d) <= cellTolerance;
                            ++checked;
                            inaccurate += !accurate;
                        }
                        if (accurate)
                            accurateMask[cell >> 6] |= std::uint64_t(1) << (cell & 63);
                    }
                }
            }
            numChecked += checked;
            numInaccurate += inaccurate;
        }
    });
    m_numCheckedCells = numChecked;
    m_numInaccurateCells = numInaccurate;
}

bool SignedDistanceGrid::isInterpolated(const Eigen::Vector3d& p_BQ) const {
    int block = 0, stride = 1, local[3];
    for (int a = 0; a < 3; ++a) {
        const double x = (p_BQ[a] - m_origin_B[a]) * m_invH;
        if (!(x >= 0 && x < m_numCells[a]))
            return false;
        const int cell = static_cast<int>(x), b = cell / kBlockCells;
        local[a] = cell - b * kBlockCells;
        block += stride * b;
        stride *= m_numBlocks[a];
    }
    const int slot = m_blockSlot[block];
    if (slot < 0)
        return false;
    const int cell = (local[2] * kBlockCells + local[1]) * kBlockCells + local[0];
    return testBit(&m_cellExact[static_cast<size_t>(slot) * 8], cell) &&
           testBit(&m_cellAccurate[static_cast<size_t>(slot) * 8], cell);
}

ContactQuery SignedDistanceGrid::findSignedDistance(const Eigen::Vector3d& p_BQ) const {
    return query(p_BQ, false);
}

ContactQuery SignedDistanceGrid::findSignedDistanceBoundedOutside(
    const Eigen::Vector3d& p_BQ) const {
    return query(p_BQ, true);
}

ContactQuery SignedDistanceGrid::query(const Eigen::Vector3d& p_BQ, bool boundOutside) const {
    double t[3];
    int local[3], block = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
        const double x = (p_BQ[a] - m_origin_B[a]) * m_invH;
        if (!(x >= 0 && x < m_numCells[a]))
            return findOutsideBand(p_BQ, -1, -1, local, boundOutside);
        const int cell = static_cast<int>(x);
        t[a] = x - cell;
        const int b = cell / kBlockCells;
        local[a] = cell - b * kBlockCells;
        block += stride * b;
        stride *= m_numBlocks[a];
    }
    const int slot = m_blockSlot[block];
    if (slot < 0)
        return findOutsideBand(p_BQ, block, slot, local, boundOutside);
    const int cell = (local[2] * kBlockCells + local[1]) * kBlockCells + local[0];
    if (!testBit(&m_cellExact[static_cast<size_t>(slot) * 8], cell))
        return findOutsideBand(p_BQ, block, slot, local, boundOutside);

    // Cells where interpolation was found inaccurate at build time (sharp or thin features
    // relative to h) are answered exactly.
    if (!testBit(&m_cellAccurate[static_cast<size_t>(slot) * 8], cell))
        return m_exact->findSignedDistance(p_BQ);
    const float* base = &m_values[static_cast<size_t>(slot) * kBlockSize];
    double g[3];
    const double value = interpolateCell(base, kBlockNodes, local, t, g);
    const Eigen::Vector3d gradient = m_invH * Eigen::Vector3d(g[0], g[1], g[2]);
    const double norm = gradient.norm();
    // A vanishing gradient only occurs on the medial axis deep inside: ask the mesh there.
    if (!(norm > 1e-3))
        return m_exact->findSignedDistance(p_BQ);
    ContactQuery result;
    result.distance_m = value;
    result.n_B = gradient / norm;
    result.gradientNorm = norm;
    result.p_BClosest = p_BQ - value * result.n_B;
    return result;
}

ContactQuery SignedDistanceGrid::findOutsideBand(const Eigen::Vector3d& p_BQ, int block, int slot,
                                                 const int local[3], bool boundOutside) const {
    const bool boundAll = !m_options.exactOutsideBand;
    if (!boundAll && !boundOutside)
        return m_exact->findSignedDistance(p_BQ);
    ContactQuery result;
    if (block < 0) {
        if (!p_BQ.allFinite())
            return m_exact->findSignedDistance(p_BQ);  // the Error that names the mesh
        // Outside the grid: the distance to the mesh's bounding box is a lower bound (its norm
        // scaled first, so that a far point cannot overflow it).
        const Eigen::AlignedBox3d& box = m_exact->getBoundingBox_B();
        const Eigen::Vector3d onBox = p_BQ.cwiseMax(box.min()).cwiseMin(box.max());
        const Eigen::Vector3d away = p_BQ - onBox;
        const double scale = away.cwiseAbs().maxCoeff();
        const double norm = scale > 0 ? (away / scale).norm() : 0.0;
        result.distance_m = scale * norm;
        result.n_B = scale > 0 ? Eigen::Vector3d(away / scale / norm) : Eigen::Vector3d::UnitZ();
        result.p_BClosest = onBox;
        return result;
    }
    const BlockInfo& info = m_blockInfo[block];
    result.n_B = Eigen::Vector3d(info.n[0], info.n[1], info.n[2]).normalized();
    if (slot < 0) {
        // In an empty block: |distance| >= |distance at the centre| - half diagonal > band.
        const double centre = info.centreDistance_m;
        const double bound = std::abs(centre) - m_blockHalfDiagonal_m;
        result.distance_m = centre >= 0 ? bound : -bound;
        if (!boundAll && centre < 0)
            return m_exact->findSignedDistance(p_BQ);
    } else {
        // A cell whose stencil has a node farther than band + 2 sqrt(3) h, all within
        // 2 sqrt(3) h of Q: |distance| > band. The sign is that of the cell's corner node when
        // that node is farther from the surface than from Q.
        const float corner =
            m_values[static_cast<size_t>(slot) * kBlockSize +
                     ((local[2] + 1) * kBlockNodes + (local[1] + 1)) * kBlockNodes + local[0] + 1];
        if (!(std::abs(double(corner)) > std::sqrt(3.0) * m_h))
            return m_exact->findSignedDistance(p_BQ);
        result.distance_m = corner > 0 ? m_options.bandWidth_m : -m_options.bandWidth_m;
        if (!boundAll && corner < 0)
            return m_exact->findSignedDistance(p_BQ);
    }
    result.p_BClosest = p_BQ - result.distance_m * result.n_B;
    return result;
}

double SignedDistanceGrid::getExactBand_m() const {
    return m_options.exactOutsideBand ? 1e300 : m_options.bandWidth_m;
}

size_t SignedDistanceGrid::calcMemoryBytes() const {
    return m_values.size() * sizeof(float) + m_blockSlot.size() * sizeof(int) +
           m_blockInfo.size() * sizeof(BlockInfo) +
           (m_cellExact.size() + m_cellAccurate.size()) * sizeof(std::uint64_t);
}

}  // namespace shellmuscle
