#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/SignedDistanceGrid.h>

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

}  // namespace

SignedDistanceGrid::SignedDistanceGrid(std::shared_ptr<const MeshSignedDistance> exact,
                                       const SignedDistanceGridOptions& options)
    : m_exact(std::move(exact)), m_options(options) {
    if (!m_exact)
        throw Error("SignedDistanceGrid: the exact mesh query is null");
    const std::string where = "SignedDistanceGrid of mesh '" + m_exact->getSource() + "': ";
    if (!(options.spacing_m > 0) || !std::isfinite(options.spacing_m))
        throw Error(where + "spacing must be positive, got " + std::to_string(options.spacing_m));
    if (!(options.bandWidth_m >= options.spacing_m) || !std::isfinite(options.bandWidth_m)) {
        throw Error(where + "band width " + std::to_string(options.bandWidth_m) +
                    " m must be finite and at least the spacing " +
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

    auto blockCorner = [&](size_t b) {
        const int bx = static_cast<int>(b % m_numBlocks[0]);
        const int by = static_cast<int>((b / m_numBlocks[0]) % m_numBlocks[1]);
        const int bz = static_cast<int>(b / (size_t(m_numBlocks[0]) * m_numBlocks[1]));
        return Eigen::Vector3d(m_origin_B + blockEdge * Eigen::Vector3d(bx, by, bz));
    };

    int numThreads = m_options.numThreads > 0
                         ? m_options.numThreads
                         : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    numThreads = std::min(numThreads, 64);
    auto runParallel = [numThreads](size_t count, const auto& body) {
        std::atomic<size_t> next{0};
        auto worker = [&]() {
            int hint = -1;
            for (size_t b = next++; b < count; b = next++)
                body(b, hint);
        };
        std::vector<std::thread> threads;
        for (int t = 1; t < numThreads; ++t)
            threads.emplace_back(worker);
        worker();
        for (auto& t : threads)
            t.join();
    };

    // Pass 1: which blocks can contain points within the band (1-Lipschitz distance).
    runParallel(numBlocksTotal, [&](size_t b, int& hint) {
        const Eigen::Vector3d centre = blockCorner(b) + Eigen::Vector3d::Constant(0.5 * blockEdge);
        const ContactQuery q = m_exact->findSignedDistance(centre, hint);
        BlockInfo& info = m_blockInfo[b];
        info.centreDistance_m = static_cast<float>(q.distance_m);
        for (int i = 0; i < 3; ++i)
            info.n[i] = static_cast<float>(q.n_B[i]);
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
    m_values.assign(active.size() * kBlockSize, 0.0f);

    // Pass 2: exact distances at the nodes of active blocks, nodes -1 .. kBlockCells + 1.
    runParallel(active.size(), [&](size_t slot, int& hint) {
        const Eigen::Vector3d corner = blockCorner(active[slot]);
        float* values = &m_values[slot * kBlockSize];
        for (int k = 0; k < kBlockNodes; ++k) {
            for (int j = 0; j < kBlockNodes; ++j) {
                for (int i = 0; i < kBlockNodes; ++i) {
                    const Eigen::Vector3d p = corner + m_h * Eigen::Vector3d(i - 1, j - 1, k - 1);
                    values[(k * kBlockNodes + j) * kBlockNodes + i] =
                        static_cast<float>(m_exact->findSignedDistance(p, hint).distance_m);
                }
            }
        }
    });
}

bool SignedDistanceGrid::isInterpolated(const Eigen::Vector3d& p_BQ) const {
    int block = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
        const double x = (p_BQ[a] - m_origin_B[a]) * m_invH;
        if (!(x >= 0 && x < m_numCells[a]))
            return false;
        block += stride * (static_cast<int>(x) / kBlockCells);
        stride *= m_numBlocks[a];
    }
    return m_blockSlot[block] >= 0;
}

ContactQuery SignedDistanceGrid::findSignedDistance(const Eigen::Vector3d& p_BQ) const {
    double t[3];
    int local[3], block = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
        const double x = (p_BQ[a] - m_origin_B[a]) * m_invH;
        if (!(x >= 0 && x < m_numCells[a]))
            return findOutsideBand(p_BQ, -1);
        const int cell = static_cast<int>(x);
        t[a] = x - cell;
        const int b = cell / kBlockCells;
        local[a] = cell - b * kBlockCells;
        block += stride * b;
        stride *= m_numBlocks[a];
    }
    const int slot = m_blockSlot[block];
    if (slot < 0)
        return findOutsideBand(p_BQ, block);

    double wx[4], dwx[4], wy[4], dwy[4], wz[4], dwz[4];
    catmullRom(t[0], wx, dwx);
    catmullRom(t[1], wy, dwy);
    catmullRom(t[2], wz, dwz);
    // Node (local + m - 1) of the cell sits at array index local + m thanks to the apron.
    const float* base = &m_values[static_cast<size_t>(slot) * kBlockSize];
    double value = 0, gx = 0, gy = 0, gz = 0;
    for (int c = 0; c < 4; ++c) {
        double s = 0, sx = 0, sy = 0;
        for (int b = 0; b < 4; ++b) {
            const float* row =
                base + ((local[2] + c) * kBlockNodes + (local[1] + b)) * kBlockNodes + local[0];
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
    const Eigen::Vector3d gradient = m_invH * Eigen::Vector3d(gx, gy, gz);
    const double norm = gradient.norm();
    // A vanishing gradient only occurs on the medial axis deep inside: ask the mesh there.
    if (!(norm > 1e-3))
        return m_exact->findSignedDistance(p_BQ);
    ContactQuery result;
    result.distance_m = value;
    result.n_B = gradient / norm;
    result.p_BClosest = p_BQ - value * result.n_B;
    return result;
}

ContactQuery SignedDistanceGrid::findOutsideBand(const Eigen::Vector3d& p_BQ, int block) const {
    if (m_options.exactOutsideBand)
        return m_exact->findSignedDistance(p_BQ);
    ContactQuery result;
    if (block < 0) {
        // Outside the grid: the distance to the mesh's bounding box is a lower bound.
        const Eigen::AlignedBox3d& box = m_exact->getBoundingBox_B();
        const Eigen::Vector3d onBox = p_BQ.cwiseMax(box.min()).cwiseMin(box.max());
        const Eigen::Vector3d away = p_BQ - onBox;
        const double distance = away.norm();
        result.distance_m = distance;
        result.n_B = distance > 0 ? Eigen::Vector3d(away / distance) : Eigen::Vector3d::UnitZ();
        result.p_BClosest = onBox;
        return result;
    }
    // In an empty block: |distance| >= |distance at the centre| - half diagonal > band.
    const BlockInfo& info = m_blockInfo[block];
    const double centre = info.centreDistance_m;
    const double bound = std::abs(centre) - m_blockHalfDiagonal_m;
    result.distance_m = centre >= 0 ? bound : -bound;
    result.n_B = Eigen::Vector3d(info.n[0], info.n[1], info.n[2]).normalized();
    result.p_BClosest = p_BQ - result.distance_m * result.n_B;
    return result;
}

double SignedDistanceGrid::getExactBand_m() const {
    return m_options.exactOutsideBand ? 1e300 : m_options.bandWidth_m;
}

size_t SignedDistanceGrid::calcMemoryBytes() const {
    return m_values.size() * sizeof(float) + m_blockSlot.size() * sizeof(int) +
           m_blockInfo.size() * sizeof(BlockInfo);
}

}  // namespace shellmuscle
