#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshCheck.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>

namespace shellmuscle {

namespace {

struct HalfEdge {
    std::uint64_t key;  // (min vertex << 32) | max vertex
    int triangle;
    bool forward;  // traversed from the smaller to the larger vertex index
};

int findRoot(std::vector<int>& parent, int i) {
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

// Whether segment q0-q1 meets triangle (a, b, c), boundaries included (Moeller-Trumbore with
// the ray parameter limited to the segment). Segments parallel to the plane never count.
bool segmentHitsTriangle(const Eigen::Vector3d& q0, const Eigen::Vector3d& q1,
                         const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) {
    const Eigen::Vector3d e1 = b - a, e2 = c - a, dir = q1 - q0;
    const Eigen::Vector3d pvec = dir.cross(e2);
    const double det = e1.dot(pvec);
    const double scale = e1.norm() * e2.norm() * dir.norm();
    if (!(std::abs(det) > 1e-12 * scale))
        return false;
    const double inv = 1.0 / det;
    const Eigen::Vector3d tvec = q0 - a;
    const double u = tvec.dot(pvec) * inv;
    if (u < 0 || u > 1)
        return false;
    const Eigen::Vector3d qvec = tvec.cross(e1);
    const double v = dir.dot(qvec) * inv;
    if (v < 0 || u + v > 1)
        return false;
    const double t = e2.dot(qvec) * inv;
    return t >= 0 && t <= 1;
}

// Counts intersecting pairs of vertex-disjoint triangles. Triangles go into the cells of a hash
// grid (cell = mean triangle box size) covered by their boxes; each pair is tested once, in the
// cell holding the lower corner of the overlap of their boxes.
void findSelfIntersections(const TriangleMesh& mesh, const std::vector<char>& usable,
                           MeshCheck& check) {
    const auto& V = mesh.vertices_m;
    const auto& T = mesh.triangles;
    const int nt = mesh.getNumTriangles();
    std::vector<Eigen::AlignedBox3d> boxes(nt);
    double meanSize = 0;
    int count = 0;
    for (int t = 0; t < nt; ++t) {
        if (!usable[t])
            continue;
        for (int c = 0; c < 3; ++c)
            boxes[t].extend(V.col(T(c, t)));
        meanSize += boxes[t].sizes().maxCoeff();
        ++count;
    }
    if (count < 2 || !(meanSize > 0))
        return;
    const double cell = meanSize / count;
    const Eigen::Vector3d origin = V.rowwise().minCoeff();
    auto cellOf = [&](const Eigen::Vector3d& p) {
        return ((p - origin) / cell).array().floor().cast<std::int64_t>().matrix().eval();
    };
    auto key = [](const Eigen::Matrix<std::int64_t, 3, 1>& c) {
        return (c[2] * 2097152 + c[1]) * 2097152 + c[0];  // cells per axis < 2^21
    };
    const Eigen::Matrix<std::int64_t, 3, 1> extent = cellOf(V.rowwise().maxCoeff());
    if (extent.maxCoeff() >= 2097152)
        return;  // absurdly fine relative to the size; skip rather than mis-hash
    std::vector<std::pair<std::int64_t, int>> entries;
    for (int t = 0; t < nt; ++t) {
        if (!usable[t])
            continue;
        const auto lo = cellOf(boxes[t].min()), hi = cellOf(boxes[t].max());
        if ((hi - lo).maxCoeff() > 64)
            continue;  // a huge sliver: pairs with it are still found from the other side
        for (auto z = lo[2]; z <= hi[2]; ++z)
            for (auto y = lo[1]; y <= hi[1]; ++y)
                for (auto x = lo[0]; x <= hi[0]; ++x)
                    entries.emplace_back(key({x, y, z}), t);
    }
    std::sort(entries.begin(), entries.end());
    for (size_t i = 0; i < entries.size();) {
        size_t j = i;
        while (j < entries.size() && entries[j].first == entries[i].first)
            ++j;
        for (size_t p = i; p < j; ++p) {
            for (size_t q = p + 1; q < j; ++q) {
                const int s = entries[p].second, t = entries[q].second;
                if (!boxes[s].intersects(boxes[t]))
                    continue;
                if (key(cellOf(boxes[s].intersection(boxes[t]).min())) != entries[i].first)
                    continue;
                bool shared = false;
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b)
                        shared = shared || T(a, s) == T(b, t);
                if (shared)
                    continue;
                const Eigen::Vector3d ps[3] = {V.col(T(0, s)), V.col(T(1, s)), V.col(T(2, s))};
                const Eigen::Vector3d pt[3] = {V.col(T(0, t)), V.col(T(1, t)), V.col(T(2, t))};
                bool hit = false;
                for (int e = 0; e < 3 && !hit; ++e) {
                    hit = segmentHitsTriangle(ps[e], ps[(e + 1) % 3], pt[0], pt[1], pt[2]) ||
                          segmentHitsTriangle(pt[e], pt[(e + 1) % 3], ps[0], ps[1], ps[2]);
                }
                if (hit && check.numSelfIntersections++ == 0)
                    check.exampleSelfIntersection = {std::min(s, t), std::max(s, t)};
            }
        }
        i = j;
    }
}

std::string edgeText(const std::array<int, 2>& e) {
    return "between vertices " + std::to_string(e[0]) + " and " + std::to_string(e[1]);
}

}  // namespace

MeshCheck MeshCheck::calc(const TriangleMesh& mesh, double degenerateTolerance) {
    MeshCheck check;
    check.source = mesh.source;
    check.numVertices = mesh.getNumVertices();
    check.numTriangles = mesh.getNumTriangles();
    const int nv = check.numVertices, nt = check.numTriangles;
    const auto& V = mesh.vertices_m;
    const auto& T = mesh.triangles;

    for (int k = 0; k < nv; ++k) {
        if (!V.col(k).allFinite()) {
            if (check.numNonFiniteVertices++ == 0)
                check.exampleNonFiniteVertex = k;
        }
    }

    // usable[t]: indices valid and distinct, so the triangle has three real edges.
    std::vector<char> usable(nt, 0);
    std::vector<char> referenced(nv, 0);
    for (int t = 0; t < nt; ++t) {
        const Eigen::Vector3i tri = T.col(t);
        if (tri.minCoeff() < 0 || tri.maxCoeff() >= nv) {
            if (check.numInvalidTriangles++ == 0)
                check.exampleInvalidTriangle = t;
            continue;
        }
        for (int c = 0; c < 3; ++c)
            referenced[tri[c]] = 1;
        bool degenerate = tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0];
        if (!degenerate) {
            usable[t] = 1;
            const Eigen::Vector3d a = V.col(tri[0]), b = V.col(tri[1]), c = V.col(tri[2]);
            const double longest2 =
                std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
            const double twiceArea = (b - a).cross(c - a).norm();
            degenerate = !(twiceArea > degenerateTolerance * longest2);
        }
        if (degenerate && check.numDegenerateTriangles++ == 0)
            check.exampleDegenerateTriangle = t;
    }
    check.numUnreferencedVertices =
        nv - static_cast<int>(std::count(referenced.begin(), referenced.end(), 1));

    // Bitwise-identical coordinates: sort vertex ids lexicographically and compare neighbours.
    {
        std::vector<int> order(nv);
        std::iota(order.begin(), order.end(), 0);
        auto less = [&V](int i, int j) {
            for (int r = 0; r < 3; ++r) {
                if (V(r, i) != V(r, j))
                    return V(r, i) < V(r, j);
            }
            return i < j;
        };
        std::sort(order.begin(), order.end(), less);
        for (int k = 1; k < nv; ++k) {
            if (V.col(order[k]) == V.col(order[k - 1])) {
                if (check.numDuplicateVertices++ == 0)
                    check.exampleDuplicateVertices = {order[k - 1], order[k]};
            }
        }
    }

    std::vector<HalfEdge> halfEdges;
    halfEdges.reserve(3 * static_cast<size_t>(nt));
    for (int t = 0; t < nt; ++t) {
        if (!usable[t])
            continue;
        for (int c = 0; c < 3; ++c) {
            const int a = T(c, t), b = T((c + 1) % 3, t);
            const std::uint64_t lo = static_cast<std::uint32_t>(std::min(a, b));
            const std::uint64_t hi = static_cast<std::uint32_t>(std::max(a, b));
            halfEdges.push_back({(lo << 32) | hi, t, a < b});
        }
    }
    std::sort(halfEdges.begin(), halfEdges.end(),
              [](const HalfEdge& x, const HalfEdge& y) { return x.key < y.key; });

    std::vector<int> parent(nt);
    std::iota(parent.begin(), parent.end(), 0);
    for (size_t i = 0; i < halfEdges.size();) {
        size_t j = i;
        while (j < halfEdges.size() && halfEdges[j].key == halfEdges[i].key)
            ++j;
        const size_t count = j - i;
        const std::array<int, 2> edge = {static_cast<int>(halfEdges[i].key >> 32),
                                         static_cast<int>(halfEdges[i].key & 0xffffffffu)};
        if (count == 1) {
            if (check.numBoundaryEdges++ == 0)
                check.exampleBoundaryEdge = edge;
        } else if (count > 2) {
            if (check.numNonManifoldEdges++ == 0)
                check.exampleNonManifoldEdge = edge;
        } else {
            if (halfEdges[i].forward == halfEdges[i + 1].forward) {
                if (check.numInconsistentEdges++ == 0)
                    check.exampleInconsistentEdge = edge;
            }
            const int ra = findRoot(parent, halfEdges[i].triangle);
            const int rb = findRoot(parent, halfEdges[i + 1].triangle);
            if (ra != rb)
                parent[ra] = rb;
        }
        i = j;
    }

    // Signed volume per component, about the vertex mean to limit round-off.
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    if (nv > 0 && check.numNonFiniteVertices == 0)
        origin = V.rowwise().mean();
    std::vector<double> componentVolume(nt, 0.0);
    std::vector<char> isRoot(nt, 0);
    for (int t = 0; t < nt; ++t) {
        if (!usable[t])
            continue;
        const int root = findRoot(parent, t);
        isRoot[root] = 1;
        const Eigen::Vector3d a = V.col(T(0, t)) - origin, b = V.col(T(1, t)) - origin,
                              c = V.col(T(2, t)) - origin;
        const double volume = a.dot(b.cross(c)) / 6.0;
        componentVolume[root] += volume;
        check.signedVolume_m3 += volume;
    }
    for (int t = 0; t < nt; ++t) {
        if (!isRoot[t])
            continue;
        ++check.numComponents;
        if (componentVolume[t] < 0)
            ++check.numInwardComponents;
    }
    if (check.numNonFiniteVertices == 0)
        findSelfIntersections(mesh, usable, check);
    return check;
}

bool MeshCheck::isClosedManifold() const {
    return !isEmpty() && numInvalidTriangles == 0 && numBoundaryEdges == 0 &&
           numNonManifoldEdges == 0;
}

bool MeshCheck::isClosedOutwardSurface() const {
    return isClosedManifold() && numNonFiniteVertices == 0 && numInconsistentEdges == 0 &&
           numInwardComponents == 0 && signedVolume_m3 > 0 && numSelfIntersections == 0;
}

std::vector<std::string> MeshCheck::describeProblems() const {
    std::vector<std::string> problems;
    auto add = [&problems](const std::string& text) { problems.push_back(text); };
    if (isEmpty()) {
        add("empty mesh (" + std::to_string(numVertices) + " vertices, " +
            std::to_string(numTriangles) + " triangles)");
    }
    if (numNonFiniteVertices > 0) {
        add(std::to_string(numNonFiniteVertices) + " vertices with NaN or infinite coordinates " +
            "(e.g. vertex " + std::to_string(exampleNonFiniteVertex) + ")");
    }
    if (numInvalidTriangles > 0) {
        add(std::to_string(numInvalidTriangles) + " triangles with vertex indices out of range " +
            "(e.g. triangle " + std::to_string(exampleInvalidTriangle) + ")");
    }
    if (numBoundaryEdges > 0) {
        add(std::to_string(numBoundaryEdges) +
            " open boundary edges used by only one triangle (e.g. the edge " +
            edgeText(exampleBoundaryEdge) + "): the surface has holes");
    }
    if (numNonManifoldEdges > 0) {
        add(std::to_string(numNonManifoldEdges) +
            " non-manifold edges shared by more than two triangles (e.g. the edge " +
            edgeText(exampleNonManifoldEdge) + ")");
    }
    if (numInconsistentEdges > 0) {
        add(std::to_string(numInconsistentEdges) +
            " edges whose two triangles have inconsistent orientation (e.g. the edge " +
            edgeText(exampleInconsistentEdge) + "): some triangles are flipped");
    }
    if (!isEmpty() && numInconsistentEdges == 0 && numBoundaryEdges == 0 &&
        (numInwardComponents > 0 || !(signedVolume_m3 > 0))) {
        std::ostringstream text;
        text << "inward orientation: " << numInwardComponents << " of " << numComponents
             << " components have negative volume (total signed volume " << signedVolume_m3
             << " m^3); triangles must be counter-clockwise seen from outside";
        add(text.str());
    }
    if (numSelfIntersections > 0) {
        add(std::to_string(numSelfIntersections) +
            " pairs of intersecting triangles (e.g. triangles " +
            std::to_string(exampleSelfIntersection[0]) + " and " +
            std::to_string(exampleSelfIntersection[1]) +
            "): the surface passes through itself or components overlap");
    }
    if (numDegenerateTriangles > 0) {
        add(std::to_string(numDegenerateTriangles) +
            " degenerate (zero-area) triangles (e.g. triangle " +
            std::to_string(exampleDegenerateTriangle) + ")");
    }
    if (numDuplicateVertices > 0) {
        add(std::to_string(numDuplicateVertices) + " duplicate vertices (e.g. vertices " +
            std::to_string(exampleDuplicateVertices[0]) + " and " +
            std::to_string(exampleDuplicateVertices[1]) + " coincide)");
    }
    return problems;
}

void MeshCheck::requireClosedOutwardSurface(const std::string& purpose) const {
    if (isClosedOutwardSurface())
        return;
    std::string message = "Mesh '" + (source.empty() ? std::string("<unnamed>") : source) +
                          "': cannot " + purpose +
                          ": a closed, consistently and outward-oriented surface is required, but ";
    const auto problems = describeProblems();
    for (size_t i = 0; i < problems.size() && i < 4; ++i)
        message += (i == 0 ? "" : "; ") + problems[i];
    if (problems.size() > 4)
        message += "; and " + std::to_string(problems.size() - 4) + " more";
    throw Error(message);
}

}  // namespace shellmuscle
