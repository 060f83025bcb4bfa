#include <shellmuscle/bodies/mesh/ImplicitSurfaceMesher.h>

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshOffsetSurface.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace shellmuscle {

namespace {

struct Triangle {
    Eigen::Vector3d a, b, c;
};

// Closest point on triangle abc to p (Ericson, "Real-Time Collision Detection", 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Triangle& t) {
    const Eigen::Vector3d ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return t.a;
    const Eigen::Vector3d bp = p - t.b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return t.b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return t.a + d1 / (d1 - d3) * ab;
    const Eigen::Vector3d cp = p - t.c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return t.c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return t.a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return t.b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (t.c - t.b);
    const double denom = 1.0 / (va + vb + vc);
    return t.a + ab * (vb * denom) + ac * (vc * denom);
}

// Solid angle of triangle abc seen from p (Van Oosterom and Strackee 1983), signed by the
// triangle's orientation.
double solidAngle(const Eigen::Vector3d& p, const Triangle& t) {
    const Eigen::Vector3d a = t.a - p, b = t.b - p, c = t.c - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    return 2.0 * std::atan2(numerator, denominator);
}

class OffsetField {
public:
    OffsetField(const TriangleMesh& mesh, const MeshOffsetOptions& o) : m_offset(o.offset_m) {
        for (int t = 0; t < mesh.getNumTriangles(); ++t)
            m_triangles.push_back({mesh.vertices_m.col(mesh.triangles(0, t)),
                                   mesh.vertices_m.col(mesh.triangles(1, t)),
                                   mesh.vertices_m.col(mesh.triangles(2, t))});
        m_band = 4 * o.spacing_m;
        m_box = Eigen::AlignedBox3d(mesh.vertices_m.rowwise().minCoeff(),
                                    mesh.vertices_m.rowwise().maxCoeff());
        m_box.min().array() -= o.offset_m + 5 * o.spacing_m;
        m_box.max().array() += o.offset_m + 5 * o.spacing_m;
        // triangles bucketed by cells of the band's size, each in every cell within the band
        m_cell = m_band;
        for (int t = 0; t < static_cast<int>(m_triangles.size()); ++t) {
            const Triangle& tri = m_triangles[t];
            const Eigen::Vector3d lo = tri.a.cwiseMin(tri.b).cwiseMin(tri.c).array() - m_band;
            const Eigen::Vector3d hi = tri.a.cwiseMax(tri.b).cwiseMax(tri.c).array() + m_band;
            const Eigen::Vector3i l = cellOf(lo), h = cellOf(hi);
            for (int i = l.x(); i <= h.x(); ++i)
                for (int j = l.y(); j <= h.y(); ++j)
                    for (int k = l.z(); k <= h.z(); ++k)
                        m_buckets[key({i, j, k})].push_back(t);
        }
        // coarse winding numbers for points beyond the band
        m_coarse = 3 * o.spacing_m;
        m_coarseCount = ((m_box.max() - m_box.min()) / m_coarse).array().ceil().cast<int>() + 1;
        m_coarseWinding.resize(static_cast<size_t>(m_coarseCount.prod()));
        for (int k = 0; k < m_coarseCount.z(); ++k)
            for (int j = 0; j < m_coarseCount.y(); ++j)
                for (int i = 0; i < m_coarseCount.x(); ++i)
                    m_coarseWinding[coarseIndex(i, j, k)] =
                        calcWinding(m_box.min() + m_coarse * Eigen::Vector3d(i, j, k));
    }

    const Eigen::AlignedBox3d& getBox() const { return m_box; }
    double getBand() const { return m_band; }

    double calcValue(const Eigen::Vector3d& p) const {
        double u2 = m_band * m_band;
        bool near = false;
        const auto it = m_buckets.find(key(cellOf(p)));
        if (it != m_buckets.end())
            for (const int t : it->second) {
                const double d2 = (closestPointOnTriangle(p, m_triangles[t]) - p).squaredNorm();
                if (d2 < u2) {
                    u2 = d2;
                    near = true;
                }
            }
        double winding;
        if (near) {
            winding = calcWinding(p);
        } else {
            const Eigen::Vector3i c = ((p - m_box.min()) / m_coarse)
                                          .array()
                                          .round()
                                          .cast<int>()
                                          .cwiseMax(0)
                                          .cwiseMin(m_coarseCount.array() - 1);
            winding = m_coarseWinding[coarseIndex(c.x(), c.y(), c.z())];
        }
        const double u = std::sqrt(u2);
        return (winding > 0.5 ? -u : u) - m_offset;
    }

private:
    Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
        return (p / m_cell).array().floor().cast<int>();
    }
    static long long key(const Eigen::Vector3i& c) {
        return ((static_cast<long long>(c.x()) + (1 << 20)) << 42) |
               ((static_cast<long long>(c.y()) + (1 << 20)) << 21) |
               (static_cast<long long>(c.z()) + (1 << 20));
    }
    size_t coarseIndex(int i, int j, int k) const {
        return static_cast<size_t>(i) +
               static_cast<size_t>(m_coarseCount.x()) *
                   (static_cast<size_t>(j) + static_cast<size_t>(m_coarseCount.y()) * k);
    }
    double calcWinding(const Eigen::Vector3d& p) const {
        double sum = 0;
        for (const auto& t : m_triangles)
            sum += solidAngle(p, t);
        return sum / (4 * M_PI);
    }

    double m_offset, m_band = 0, m_cell = 0, m_coarse = 0;
    std::vector<Triangle> m_triangles;
    Eigen::AlignedBox3d m_box;
    std::unordered_map<long long, std::vector<int>> m_buckets;
    Eigen::Vector3i m_coarseCount = Eigen::Vector3i::Zero();
    std::vector<double> m_coarseWinding;
};

// The offset field sampled once at the nodes of a regular grid and interpolated trilinearly (the
// mesher evaluates it many times); only the largest connected inside region is kept.
class SampledField {
public:
    SampledField(const OffsetField& field, double spacing_m) : m_h(spacing_m) {
        m_origin = field.getBox().min();
        m_far = field.getBand();
        m_count = ((field.getBox().max() - m_origin) / m_h).array().ceil().cast<int>() + 1;
        m_values.resize(static_cast<size_t>(m_count.prod()));
        for (int k = 0; k < m_count.z(); ++k)
            for (int j = 0; j < m_count.y(); ++j)
                for (int i = 0; i < m_count.x(); ++i)
                    m_values[index(i, j, k)] =
                        field.calcValue(m_origin + m_h * Eigen::Vector3d(i, j, k));
        keepLargestInsideRegion();
    }

    int getNumDroppedRegions() const { return m_droppedRegions; }

    double operator()(const Eigen::Vector3d& p) const {
        const Eigen::Vector3d x = (p - m_origin) / m_h;
        const Eigen::Vector3i c = x.array().floor().cast<int>();
        if ((c.array() < 0).any() || (c.array() >= m_count.array() - 1).any())
            return m_far;
        const Eigen::Vector3d f = x - c.cast<double>();
        double value = 0;
        for (int corner = 0; corner < 8; ++corner) {
            const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
            const double w =
                (di ? f.x() : 1 - f.x()) * (dj ? f.y() : 1 - f.y()) * (dk ? f.z() : 1 - f.z());
            value += w * m_values[index(c.x() + di, c.y() + dj, c.z() + dk)];
        }
        return value;
    }

private:
    size_t index(int i, int j, int k) const {
        return static_cast<size_t>(i) +
               static_cast<size_t>(m_count.x()) *
                   (static_cast<size_t>(j) + static_cast<size_t>(m_count.y()) * k);
    }

    // 6-connected regions of nodes with negative (inside = true) or non-negative values:
    // labels (-1 for the other sign) and region sizes.
    std::vector<size_t> labelRegions(bool inside, std::vector<int>& label) const {
        label.assign(m_values.size(), -1);
        std::vector<size_t> sizes, stack;
        const auto wanted = [&](size_t n) { return (m_values[n] < 0) == inside; };
        for (size_t seed = 0; seed < m_values.size(); ++seed) {
            if (!wanted(seed) || label[seed] >= 0)
                continue;
            const int id = static_cast<int>(sizes.size());
            size_t size = 0;
            stack.assign(1, seed);
            label[seed] = id;
            while (!stack.empty()) {
                const size_t n = stack.back();
                stack.pop_back();
                ++size;
                const int i = static_cast<int>(n % m_count.x());
                const int j = static_cast<int>((n / m_count.x()) % m_count.y());
                const int k =
                    static_cast<int>(n / (static_cast<size_t>(m_count.x()) * m_count.y()));
                const int neighbours[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                                              {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
                for (const auto& q : neighbours) {
                    if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= m_count.x() ||
                        q[1] >= m_count.y() || q[2] >= m_count.z())
                        continue;
                    const size_t m = index(q[0], q[1], q[2]);
                    if (wanted(m) && label[m] < 0) {
                        label[m] = id;
                        stack.push_back(m);
                    }
                }
            }
            sizes.push_back(size);
        }
        return sizes;
    }

    // The mesher needs one closed surface: outside pockets enclosed by the solid (where the
    // winding number of a defective mesh drops below 1/2) are filled, and of the inside regions
    // (separate pieces of the input, or pockets it puts inside) only the largest is kept.
    void keepLargestInsideRegion() {
        std::vector<int> label;
        labelRegions(false, label);
        const int outside = label[0];  // node 0 is a corner of the box, outside the solid
        for (size_t n = 0; n < m_values.size(); ++n)
            if (label[n] >= 0 && label[n] != outside)
                m_values[n] = -m_far;
        const std::vector<size_t> sizes = labelRegions(true, label);
        if (sizes.size() < 2)
            return;
        const int keep =
            static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
        for (size_t n = 0; n < m_values.size(); ++n)
            if (label[n] >= 0 && label[n] != keep)
                m_values[n] = m_far;
        m_droppedRegions = static_cast<int>(sizes.size()) - 1;
    }

    double m_h, m_far = 0;
    Eigen::Vector3d m_origin;
    Eigen::Vector3i m_count;
    std::vector<double> m_values;
    int m_droppedRegions = 0;
};

}  // namespace

TriangleMesh makeClosedOffsetSurface(const TriangleMesh& mesh, const MeshOffsetOptions& options,
                                     int* droppedRegions) {
    const std::string name = mesh.source.empty() ? std::string("mesh") : mesh.source;
    if (mesh.getNumTriangles() == 0)
        throw Error("makeClosedOffsetSurface: '" + name + "' has no triangles");
    if (!(options.offset_m > 0) || !(options.spacing_m > 0) || !(options.targetEdgeLength_m > 0))
        throw Error("makeClosedOffsetSurface: offset, spacing and edge length must be positive");
    const OffsetField exact(mesh, options);
    const SampledField field(exact, options.spacing_m);
    if (droppedRegions)
        *droppedRegions = field.getNumDroppedRegions();
    ImplicitSurfaceMesher::Options meshing;
    meshing.gridSpacing_m = options.spacing_m;
    meshing.targetEdgeLength_m = options.targetEdgeLength_m;
    TriangleMesh out = ImplicitSurfaceMesher([&](const Eigen::Vector3d& p) { return field(p); },
                                             exact.getBox(), meshing, name + " (closed offset)")
                           .calcMesh();
    out.source = name + " (closed " + std::to_string(options.offset_m * 1e3) + " mm offset)";
    return out;
}

}  // namespace shellmuscle
