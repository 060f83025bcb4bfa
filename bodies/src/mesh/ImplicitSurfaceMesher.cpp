#include <shellmuscle/bodies/mesh/ImplicitSurfaceMesher.h>

#include <shellmuscle/Error.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace shellmuscle {

namespace {

using Vec3 = Eigen::Vector3d;
using Face = std::array<int, 3>;
using Function = ImplicitSurfaceMesher::Function;

constexpr double kGradientStep_m = 1e-6;
constexpr double kPi = 3.14159265358979323846;

// Forward differences, given f(p): the step is far below the geometry's scales, so the
// truncation error (about 1e-6 relative) does not matter for normals and projections.
Vec3 calcGradient(const Function& f, const Vec3& p, double fp) {
    Vec3 g;
    for (int k = 0; k < 3; ++k) {
        Vec3 a = p;
        a[k] += kGradientStep_m;
        g[k] = (f(a) - fp) / kGradientStep_m;
    }
    return g;
}

Vec3 calcUnitGradient(const Function& f, const Vec3& p) {
    const Vec3 g = calcGradient(f, p, f(p));
    const double n = g.norm();
    return n > 0 ? Vec3(g / n) : Vec3::UnitZ();
}

// Newton steps along the gradient onto the zero level set.
Vec3 projectOntoSurface(const Function& f, Vec3 p) {
    for (int it = 0; it < 4; ++it) {
        const double value = f(p);
        if (std::abs(value) < 1e-9)
            break;
        const Vec3 g = calcGradient(f, p, value);
        const double g2 = g.squaredNorm();
        if (g2 < 1e-12)
            break;
        p -= value * g / g2;
    }
    return p;
}

// The largest cosine of the three angles of a triangle: the smaller, the better the worst
// angle (1 for a degenerate triangle).
double calcMaxCosine(const Vec3& a, const Vec3& b, const Vec3& c) {
    auto cosine = [](const Vec3& p, const Vec3& q, const Vec3& r) {
        const Vec3 u = q - p, v = r - p;
        const double d = std::sqrt(u.squaredNorm() * v.squaredNorm());
        return d > 0 ? u.dot(v) / d : 1.0;
    };
    return std::max({cosine(a, b, c), cosine(b, c, a), cosine(c, a, b)});
}

// The working mesh: positions, unit gradients at the vertices, faces and vertex-face incidence.
struct WorkMesh {
    std::vector<Vec3> x;
    std::vector<Vec3> g;
    std::vector<Face> faces;
    std::vector<char> faceAlive;
    std::vector<char> vertexAlive;
    std::vector<std::vector<int>> vertexFaces;

    void buildIncidence() {
        vertexFaces.assign(x.size(), {});
        for (int fi = 0; fi < static_cast<int>(faces.size()); ++fi)
            if (faceAlive[fi])
                for (int v : faces[fi])
                    vertexFaces[v].push_back(fi);
    }

    // Sorted neighbours of v.
    std::vector<int> getNeighbours(int v) const {
        std::vector<int> n;
        for (int fi : vertexFaces[v])
            for (int w : faces[fi])
                if (w != v)
                    n.push_back(w);
        std::sort(n.begin(), n.end());
        n.erase(std::unique(n.begin(), n.end()), n.end());
        return n;
    }

    bool hasEdge(int a, int b) const {
        for (int fi : vertexFaces[a]) {
            const Face& f = faces[fi];
            if (f[0] == b || f[1] == b || f[2] == b)
                return true;
        }
        return false;
    }

    void removeFaceFromVertex(int v, int fi) {
        auto& list = vertexFaces[v];
        list.erase(std::remove(list.begin(), list.end(), fi), list.end());
    }
};

// Checks applied to every face that an operation would create.
struct FaceCheck {
    const Function& f;
    double cosMaxDeviation;
    double chordTolerance_m;
    double maxEdge_m;
    double minArea2_m2;

    // Cosine of the angle between a face's normal and the mean gradient at its vertices.
    static double calcCosDeviation(const WorkMesh& m, const Face& face) {
        const Vec3 n = (m.x[face[1]] - m.x[face[0]]).cross(m.x[face[2]] - m.x[face[0]]);
        const Vec3 g = m.g[face[0]] + m.g[face[1]] + m.g[face[2]];
        const double d = n.norm() * g.norm();
        return d > 0 ? n.dot(g) / d : -1.0;
    }

    // |f| at the centroid: about the distance of the face's middle from the surface.
    double calcChord(const WorkMesh& m, const Face& face) const {
        return std::abs(f((m.x[face[0]] + m.x[face[1]] + m.x[face[2]]) / 3.0));
    }

    // Whether a face (with vertex movedVertex at *moved, if given) passes the checks. With
    // `before` (the face as it is now, which the operation replaces), a face that fails the
    // normal cone or the chord tolerance is still accepted if it is no worse than `before`:
    // this lets the first passes clean up marching-tetrahedra slivers, and never lets a face
    // get worse than it was.
    bool isAcceptable(const WorkMesh& m, const Face& face, const Vec3* moved = nullptr,
                      int movedVertex = -1, const Vec3* movedGradient = nullptr,
                      bool checkChord = true, const Face* before = nullptr) const {
        Vec3 p[3], g[3];
        for (int k = 0; k < 3; ++k) {
            const bool isMoved = face[k] == movedVertex;
            p[k] = isMoved ? *moved : m.x[face[k]];
            g[k] = isMoved ? *movedGradient : m.g[face[k]];
        }
        for (int k = 0; k < 3; ++k)
            if ((p[(k + 1) % 3] - p[k]).norm() > maxEdge_m)
                return false;
        const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
        const double area2 = n.norm();
        if (area2 < minArea2_m2)
            return false;
        const Vec3 gMean = g[0] + g[1] + g[2];
        const double cosDeviation = n.dot(gMean) / (area2 * gMean.norm());
        if (cosDeviation < cosMaxDeviation &&
            (!before || cosDeviation < calcCosDeviation(m, *before) - 1e-9))
            return false;
        if (checkChord) {
            const double chord = std::abs(f((p[0] + p[1] + p[2]) / 3.0));
            if (chord > chordTolerance_m && (!before || chord > calcChord(m, *before) + 1e-12))
                return false;
        }
        return true;
    }
};

WorkMesh runMarchingTetrahedra(const Function& f, const Eigen::AlignedBox3d& box, double h,
                               const std::string& name) {
    const Vec3 origin = box.min();
    const Eigen::Vector3d extent = box.max() - box.min();
    const int nx = static_cast<int>(std::ceil(extent.x() / h)) + 1;
    const int ny = static_cast<int>(std::ceil(extent.y() / h)) + 1;
    const int nz = static_cast<int>(std::ceil(extent.z() / h)) + 1;
    auto index = [&](int i, int j, int k) {
        return static_cast<std::int64_t>(i) +
               nx * (static_cast<std::int64_t>(j) + ny * static_cast<std::int64_t>(k));
    };
    auto point = [&](int i, int j, int k) { return Vec3(origin + h * Vec3(i, j, k)); };

    // Sample the function. Blocks of kBlock^3 points whose centre value exceeds twice the
    // block's half diagonal cannot contain the surface (the functions are distance estimates
    // with a Lipschitz constant close to 1), so they take the centre's value.
    constexpr int kBlock = 4;
    std::vector<double> value(static_cast<size_t>(nx) * ny * nz);
    for (int bk = 0; bk < nz; bk += kBlock)
        for (int bj = 0; bj < ny; bj += kBlock)
            for (int bi = 0; bi < nx; bi += kBlock) {
                const int ei = std::min(bi + kBlock, nx), ej = std::min(bj + kBlock, ny),
                          ek = std::min(bk + kBlock, nz);
                const Vec3 c = origin + h * 0.5 * Vec3(bi + ei - 1, bj + ej - 1, bk + ek - 1);
                const double radius = 0.5 * h * Vec3(ei - bi - 1, ej - bj - 1, ek - bk - 1).norm();
                const double fc = f(c);
                const bool far = std::abs(fc) > 2.0 * radius + h;
                for (int k = bk; k < ek; ++k)
                    for (int j = bj; j < ej; ++j)
                        for (int i = bi; i < ei; ++i)
                            value[index(i, j, k)] = far ? fc : f(point(i, j, k));
            }
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const bool onBoundary =
                    i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1;
                if (onBoundary && value[index(i, j, k)] < 0)
                    throw Error("Implicit solid '" + name +
                                "' reaches the boundary of its meshing box; enlarge the box");
            }

    // The six tetrahedra of a cube around its main diagonal (corner 0 to corner 7), each with
    // positive orientation. Corner m has offsets (m & 1, m >> 1 & 1, m >> 2 & 1).
    std::array<std::array<int, 4>, 6> tets;
    {
        const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
        auto corner = [](int m) { return Vec3(m & 1, (m >> 1) & 1, (m >> 2) & 1); };
        for (int t = 0; t < 6; ++t) {
            const int a = 0, b = 1 << perms[t][0], c = b | (1 << perms[t][1]), d = 7;
            const double det =
                (corner(b) - corner(a)).cross(corner(c) - corner(a)).dot(corner(d) - corner(a));
            tets[t] = det > 0 ? std::array<int, 4>{a, b, c, d} : std::array<int, 4>{a, c, b, d};
        }
    }
    // For an isolated vertex i of a tetrahedron, the other three in an order that makes
    // (i, p, q, r) an even permutation of (0, 1, 2, 3).
    const int rest[4][3] = {{1, 2, 3}, {0, 3, 2}, {3, 0, 1}, {2, 1, 0}};

    WorkMesh m;
    std::unordered_map<std::uint64_t, int> edgeVertex;
    auto vertexOnEdge = [&](std::int64_t ga, const Vec3& pa, std::int64_t gb, const Vec3& pb) {
        const std::uint64_t key = (static_cast<std::uint64_t>(std::min(ga, gb)) << 32) |
                                  static_cast<std::uint64_t>(std::max(ga, gb));
        auto it = edgeVertex.find(key);
        if (it != edgeVertex.end())
            return it->second;
        const double fa = value[ga], fb = value[gb];
        // from the inside end (negative) towards the outside end; kept off the grid points so
        // no triangle degenerates
        const bool aInside = fa < 0;
        const double fi = aInside ? fa : fb, fo = aInside ? fb : fa;
        const Vec3& pi = aInside ? pa : pb;
        const Vec3& po = aInside ? pb : pa;
        const double t = std::clamp(fi / (fi - fo), 0.02, 0.98);
        m.x.push_back(pi + t * (po - pi));
        const int id = static_cast<int>(m.x.size()) - 1;
        edgeVertex.emplace(key, id);
        return id;
    };

    for (int k = 0; k + 1 < nz; ++k)
        for (int j = 0; j + 1 < ny; ++j)
            for (int i = 0; i + 1 < nx; ++i) {
                std::int64_t g[8];
                bool in[8];
                int numInside = 0;
                for (int c = 0; c < 8; ++c) {
                    g[c] = index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
                    in[c] = value[g[c]] < 0;
                    numInside += in[c];
                }
                if (numInside == 0 || numInside == 8)
                    continue;
                Vec3 p[8];
                for (int c = 0; c < 8; ++c)
                    p[c] = point(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
                for (const auto& tet : tets) {
                    int ins = 0;
                    for (int v : tet)
                        ins += in[v];
                    if (ins == 0 || ins == 4)
                        continue;
                    auto e = [&](int u, int w) {
                        return vertexOnEdge(g[tet[u]], p[tet[u]], g[tet[w]], p[tet[w]]);
                    };
                    if (ins == 1 || ins == 3) {
                        int iso = 0;
                        for (int v = 0; v < 4; ++v)
                            if (in[tet[v]] == (ins == 1))
                                iso = v;
                        const int* r = rest[iso];
                        if (ins == 1)
                            m.faces.push_back({e(iso, r[0]), e(iso, r[1]), e(iso, r[2])});
                        else
                            m.faces.push_back({e(iso, r[0]), e(iso, r[2]), e(iso, r[1])});
                    } else {
                        int inside[2], outside[2], ni = 0, no = 0;
                        for (int v = 0; v < 4; ++v)
                            (in[tet[v]] ? inside[ni++] : outside[no++]) = v;
                        // make (inside0, inside1, outside0, outside1) an even permutation
                        const int perm[4] = {inside[0], inside[1], outside[0], outside[1]};
                        int inversions = 0;
                        for (int a = 0; a < 4; ++a)
                            for (int b = a + 1; b < 4; ++b)
                                inversions += perm[a] > perm[b];
                        if (inversions % 2)
                            std::swap(outside[0], outside[1]);
                        const int q[4] = {e(inside[0], outside[0]), e(inside[0], outside[1]),
                                          e(inside[1], outside[1]), e(inside[1], outside[0])};
                        if ((m.x[q[0]] - m.x[q[2]]).squaredNorm() <=
                            (m.x[q[1]] - m.x[q[3]]).squaredNorm()) {
                            m.faces.push_back({q[0], q[1], q[2]});
                            m.faces.push_back({q[0], q[2], q[3]});
                        } else {
                            m.faces.push_back({q[0], q[1], q[3]});
                            m.faces.push_back({q[1], q[2], q[3]});
                        }
                    }
                }
            }
    if (m.faces.empty())
        throw Error("Implicit solid '" + name + "' is empty on its meshing grid");
    m.faceAlive.assign(m.faces.size(), 1);
    m.vertexAlive.assign(m.x.size(), 1);
    return m;
}

// Half-edge collapse of r into k, if every check passes.
bool tryCollapse(WorkMesh& m, int r, int k, const FaceCheck& check) {
    const std::vector<int>& facesR = m.vertexFaces[r];
    int shared[2], numShared = 0, opposite[2];
    for (int fi : facesR) {
        const Face& f = m.faces[fi];
        if (f[0] == k || f[1] == k || f[2] == k) {
            if (numShared == 2)
                return false;
            for (int v : f)
                if (v != r && v != k)
                    opposite[numShared] = v;
            shared[numShared++] = fi;
        }
    }
    if (numShared != 2 || opposite[0] == opposite[1])
        return false;
    // link condition: the common neighbours of r and k are exactly the two opposite vertices
    const std::vector<int> nr = m.getNeighbours(r), nk = m.getNeighbours(k);
    std::vector<int> common;
    std::set_intersection(nr.begin(), nr.end(), nk.begin(), nk.end(), std::back_inserter(common));
    if (common.size() != 2)
        return false;
    for (int o : opposite)
        if (m.vertexFaces[o].size() < 4)
            return false;
    if (nr.size() + nk.size() < 8)
        return false;

    // no new angle below 10 degrees, or below the worst angle already there
    double oldMaxCosine = -1;
    for (int fi : facesR) {
        const Face& f = m.faces[fi];
        oldMaxCosine = std::max(oldMaxCosine, calcMaxCosine(m.x[f[0]], m.x[f[1]], m.x[f[2]]));
    }
    const double cosineCeiling = std::max(oldMaxCosine, std::cos(10.0 * kPi / 180.0));
    // geometric checks first, then the ones that evaluate the function
    for (int pass = 0; pass < 2; ++pass)
        for (int fi : facesR) {
            if (fi == shared[0] || fi == shared[1])
                continue;
            Face f = m.faces[fi];
            for (int& v : f)
                if (v == r)
                    v = k;
            if (pass == 0 && calcMaxCosine(m.x[f[0]], m.x[f[1]], m.x[f[2]]) > cosineCeiling)
                return false;
            if (!check.isAcceptable(m, f, nullptr, -1, nullptr, pass == 1, &m.faces[fi]))
                return false;
        }
    // the new edges must stay on the surface too
    for (int w : nr) {
        if (w == k)
            continue;
        if (std::abs(check.f(0.5 * (m.x[k] + m.x[w]))) > check.chordTolerance_m)
            return false;
    }

    for (int s : shared) {
        m.faceAlive[s] = 0;
        for (int v : m.faces[s])
            if (v != r)
                m.removeFaceFromVertex(v, s);
    }
    for (int fi : facesR) {
        if (!m.faceAlive[fi])
            continue;
        for (int& v : m.faces[fi])
            if (v == r)
                v = k;
        m.vertexFaces[k].push_back(fi);
    }
    m.vertexFaces[r].clear();
    m.vertexAlive[r] = 0;
    return true;
}

// Passes over the short edges sorted by length (shortest first) until no edge collapses; sorted
// passes instead of a priority queue keep the cost low for the hundreds of thousands of edges of
// a fine marching-tetrahedra mesh.
int runCollapses(WorkMesh& m, double lowLength_m, const FaceCheck& check) {
    struct Entry {
        double length;
        int a, b;
        bool operator<(const Entry& o) const {
            if (length != o.length)
                return length < o.length;
            if (a != o.a)
                return a < o.a;
            return b < o.b;
        }
    };
    int total = 0;
    std::vector<Entry> edges;
    for (int pass = 0; pass < 20; ++pass) {
        edges.clear();
        for (int fi = 0; fi < static_cast<int>(m.faces.size()); ++fi) {
            if (!m.faceAlive[fi])
                continue;
            for (int e = 0; e < 3; ++e) {
                const int a = m.faces[fi][e], b = m.faces[fi][(e + 1) % 3];
                const double len = (m.x[a] - m.x[b]).norm();
                if (a < b && len < lowLength_m)
                    edges.push_back({len, a, b});
            }
        }
        std::sort(edges.begin(), edges.end());
        int numCollapsed = 0;
        for (const Entry& e : edges) {
            // an endpoint touched in this pass waits for the next one
            if (!m.vertexAlive[e.a] || !m.vertexAlive[e.b] || !m.hasEdge(e.a, e.b))
                continue;
            if ((m.x[e.a] - m.x[e.b]).norm() != e.length)
                continue;
            if (tryCollapse(m, e.b, e.a, check) || tryCollapse(m, e.a, e.b, check))
                ++numCollapsed;
        }
        total += numCollapsed;
        if (numCollapsed == 0)
            break;
    }
    return total;
}

int runFlips(WorkMesh& m, const FaceCheck& check) {
    int total = 0;
    for (int pass = 0; pass < 10; ++pass) {
        int numFlipped = 0;
        for (int f1 = 0; f1 < static_cast<int>(m.faces.size()); ++f1) {
            for (int e = 0; e < 3; ++e) {
                if (!m.faceAlive[f1])
                    break;
                const Face face1 = m.faces[f1];
                const int a = face1[e], b = face1[(e + 1) % 3], c = face1[(e + 2) % 3];
                if (a > b)
                    continue;
                int f2 = -1, d = -1;
                for (int fi : m.vertexFaces[b]) {
                    const Face& f = m.faces[fi];
                    for (int s = 0; s < 3; ++s)
                        if (f[s] == b && f[(s + 1) % 3] == a) {
                            f2 = fi;
                            d = f[(s + 2) % 3];
                        }
                }
                if (f2 < 0 || c == d || m.hasEdge(c, d))
                    continue;
                if (m.vertexFaces[a].size() < 4 || m.vertexFaces[b].size() < 4)
                    continue;
                const Face n1 = {d, b, c}, n2 = {c, a, d};
                const double oldQ = std::max(calcMaxCosine(m.x[a], m.x[b], m.x[c]),
                                             calcMaxCosine(m.x[b], m.x[a], m.x[d]));
                const double newQ = std::max(calcMaxCosine(m.x[d], m.x[b], m.x[c]),
                                             calcMaxCosine(m.x[c], m.x[a], m.x[d]));
                if (newQ >= oldQ - 1e-6)
                    continue;
                if (!check.isAcceptable(m, n1) || !check.isAcceptable(m, n2))
                    continue;
                if (std::abs(check.f(0.5 * (m.x[c] + m.x[d]))) > check.chordTolerance_m)
                    continue;
                m.faces[f1] = n1;
                m.faces[f2] = n2;
                m.removeFaceFromVertex(a, f1);
                m.removeFaceFromVertex(b, f2);
                m.vertexFaces[c].push_back(f2);
                m.vertexFaces[d].push_back(f1);
                ++numFlipped;
            }
        }
        total += numFlipped;
        if (numFlipped == 0)
            break;
    }
    return total;
}

void runRelaxation(WorkMesh& m, const Function& f, double maxStep_m, const FaceCheck& check) {
    for (int v = 0; v < static_cast<int>(m.x.size()); ++v) {
        if (!m.vertexAlive[v])
            continue;
        const std::vector<int> ring = m.getNeighbours(v);
        Vec3 centroid = Vec3::Zero();
        for (int w : ring)
            centroid += m.x[w];
        centroid /= static_cast<double>(ring.size());
        Vec3 d = centroid - m.x[v];
        d -= m.g[v] * m.g[v].dot(d);
        const Vec3 target = projectOntoSurface(f, m.x[v] + 0.5 * d);
        if ((target - m.x[v]).norm() > maxStep_m)
            continue;
        const Vec3 gTarget = calcUnitGradient(f, target);
        bool ok = true;
        for (int fi : m.vertexFaces[v])
            if (!check.isAcceptable(m, m.faces[fi], &target, v, &gTarget, true, &m.faces[fi])) {
                ok = false;
                break;
            }
        if (!ok)
            continue;
        m.x[v] = target;
        m.g[v] = gTarget;
    }
}

TriangleMesh compactAndValidate(const WorkMesh& m, const std::string& name) {
    std::vector<int> newIndex(m.x.size(), -1);
    int nv = 0;
    for (size_t v = 0; v < m.x.size(); ++v)
        if (m.vertexAlive[v] && !m.vertexFaces[v].empty())
            newIndex[v] = nv++;
    int nf = 0;
    for (size_t fi = 0; fi < m.faces.size(); ++fi)
        nf += m.faceAlive[fi];
    TriangleMesh mesh;
    mesh.source = name;
    mesh.vertices_m.resize(3, nv);
    mesh.triangles.resize(3, nf);
    for (size_t v = 0; v < m.x.size(); ++v)
        if (newIndex[v] >= 0)
            mesh.vertices_m.col(newIndex[v]) = m.x[v];
    int t = 0;
    for (size_t fi = 0; fi < m.faces.size(); ++fi)
        if (m.faceAlive[fi]) {
            for (int k = 0; k < 3; ++k) {
                const int idx = newIndex[m.faces[fi][k]];
                if (idx < 0)
                    throw Error("Mesh of '" + name + "': a face references a removed vertex");
                mesh.triangles(k, t) = idx;
            }
            ++t;
        }

    // every directed edge once, with its reverse once: closed and consistently oriented
    std::unordered_map<std::uint64_t, int> directed;
    directed.reserve(static_cast<size_t>(nf) * 3);
    auto key = [](int a, int b) {
        return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
    };
    for (int fi = 0; fi < nf; ++fi)
        for (int e = 0; e < 3; ++e) {
            const int a = mesh.triangles(e, fi), b = mesh.triangles((e + 1) % 3, fi);
            if (a == b)
                throw Error("Mesh of '" + name + "' has a degenerate face");
            if (++directed[key(a, b)] > 1)
                throw Error("Mesh of '" + name + "' has an edge used twice in one direction");
        }
    for (const auto& entry : directed) {
        const int a = static_cast<int>(entry.first >> 32);
        const int b = static_cast<int>(entry.first & 0xffffffffu);
        if (directed.find(key(b, a)) == directed.end())
            throw Error("Mesh of '" + name + "' is not closed");
    }
    // one connected component
    std::vector<std::vector<int>> adjacency(nv);
    for (int fi = 0; fi < nf; ++fi)
        for (int e = 0; e < 3; ++e)
            adjacency[mesh.triangles(e, fi)].push_back(mesh.triangles((e + 1) % 3, fi));
    std::vector<char> seen(nv, 0);
    std::vector<int> stack = {0};
    seen[0] = 1;
    int reached = 1;
    while (!stack.empty()) {
        const int v = stack.back();
        stack.pop_back();
        for (int w : adjacency[v])
            if (!seen[w]) {
                seen[w] = 1;
                ++reached;
                stack.push_back(w);
            }
    }
    if (reached != nv) {
        const int other = static_cast<int>(std::find(seen.begin(), seen.end(), 0) - seen.begin());
        const Eigen::Vector3d p = mesh.vertices_m.col(other);
        throw Error("Mesh of '" + name + "' has more than one connected component (" +
                    std::to_string(nv - reached) + " of " + std::to_string(nv) +
                    " vertices apart from the first, one at (" + std::to_string(p.x()) + ", " +
                    std::to_string(p.y()) + ", " + std::to_string(p.z()) + ") m)");
    }
    // vertex manifold: the link of every vertex is one cycle
    std::vector<std::vector<std::pair<int, int>>> link(nv);
    for (int fi = 0; fi < nf; ++fi)
        for (int e = 0; e < 3; ++e)
            link[mesh.triangles(e, fi)].push_back(
                {mesh.triangles((e + 1) % 3, fi), mesh.triangles((e + 2) % 3, fi)});
    for (int v = 0; v < nv; ++v) {
        const auto& l = link[v];
        int current = l.front().first, steps = 0;
        do {
            auto it = std::find_if(l.begin(), l.end(), [&](const std::pair<int, int>& p) {
                return p.first == current;
            });
            current = it->second;
            ++steps;
        } while (current != l.front().first && steps <= static_cast<int>(l.size()));
        if (steps != static_cast<int>(l.size()))
            throw Error("Mesh of '" + name + "' is not manifold at a vertex");
    }
    return mesh;
}

}  // namespace

ImplicitSurfaceMesher::ImplicitSurfaceMesher(Function function, const Eigen::AlignedBox3d& box,
                                             Options options, std::string name)
    : m_function(std::move(function)), m_box(box), m_options(options), m_name(std::move(name)) {}

TriangleMesh ImplicitSurfaceMesher::calcMesh() const {
    const Function& f = m_function;
    WorkMesh m = runMarchingTetrahedra(f, m_box, m_options.gridSpacing_m, m_name);
    m.g.resize(m.x.size());
    for (size_t v = 0; v < m.x.size(); ++v)
        m.g[v] = calcUnitGradient(f, m.x[v]);
    m.buildIncidence();

    const double target = m_options.targetEdgeLength_m;
    const FaceCheck check{f, std::cos(m_options.maxNormalDeviation_rad), m_options.chordTolerance_m,
                          4.0 / 3.0 * target,
                          1e-4 * m_options.gridSpacing_m * m_options.gridSpacing_m};
    for (int round = 0; round < m_options.rounds; ++round) {
        runCollapses(m, 0.8 * target, check);
        runFlips(m, check);
        for (int it = 0; it < m_options.relaxIterationsPerRound; ++it)
            runRelaxation(m, f, 0.5 * target, check);
    }
    // a last projection of the vertices relaxation left off the surface, where it is safe
    for (size_t v = 0; v < m.x.size(); ++v) {
        if (!m.vertexAlive[v] || std::abs(f(m.x[v])) < 1e-9)
            continue;
        const Vec3 p = projectOntoSurface(f, m.x[v]);
        if ((p - m.x[v]).norm() > 0.1 * target)
            continue;
        const Vec3 gp = calcUnitGradient(f, p);
        bool ok = true;
        for (int fi : m.vertexFaces[v])
            ok = ok && check.isAcceptable(m, m.faces[fi], &p, static_cast<int>(v), &gp, true,
                                          &m.faces[fi]);
        if (ok) {
            m.x[v] = p;
            m.g[v] = gp;
        }
    }
    return compactAndValidate(m, m_name);
}

}  // namespace shellmuscle
