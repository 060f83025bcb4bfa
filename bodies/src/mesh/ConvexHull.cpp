#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/ConvexHull.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace shellmuscle {

namespace {

struct HullFace {
    std::array<int, 3> v;   // counter-clockwise seen from outside
    std::array<int, 3> nb;  // face across edge v[e] -> v[e + 1]
    Eigen::Vector3d n;      // unit outward normal
    double offset = 0;      // n . p on the plane
    std::vector<int> outside;
    bool alive = true;
    int visibleTag = -1;
};

}  // namespace

ConvexHull::ConvexHull(const Eigen::Matrix3Xd& points_B, const std::string& source) {
    build(points_B, source);
}

ConvexHull::ConvexHull(const TriangleMesh& mesh) {
    build(mesh.vertices_m, mesh.source);
}

void ConvexHull::build(const Eigen::Matrix3Xd& P, const std::string& source) {
    const std::string where =
        "Convex hull of '" + (source.empty() ? std::string("<points>") : source) + "': ";
    const int n = static_cast<int>(P.cols());
    if (n < 4)
        throw Error(where + "needs at least 4 points, got " + std::to_string(n));
    if (!P.allFinite())
        throw Error(where + "points have NaN or infinite coordinates");
    const Eigen::Vector3d lo = P.rowwise().minCoeff(), hi = P.rowwise().maxCoeff();
    const double scale = (hi - lo).norm();
    if (!(scale > 0))
        throw Error(where + "all points coincide");
    const double eps = 1e-10 * scale;      // "outside a face" threshold (m)
    const double flatness = 1e-8 * scale;  // below this the input counts as degenerate

    // Initial tetrahedron from extreme points.
    int extreme[6];
    for (int a = 0; a < 3; ++a) {
        P.row(a).minCoeff(&extreme[2 * a]);
        P.row(a).maxCoeff(&extreme[2 * a + 1]);
    }
    int i0 = extreme[0], i1 = extreme[1];
    double best = -1;
    for (int x = 0; x < 6; ++x) {
        for (int y = x + 1; y < 6; ++y) {
            const double d = (P.col(extreme[x]) - P.col(extreme[y])).squaredNorm();
            if (d > best) {
                best = d;
                i0 = extreme[x];
                i1 = extreme[y];
            }
        }
    }
    const Eigen::Vector3d lineDir = (P.col(i1) - P.col(i0)).normalized();
    int i2 = -1;
    best = -1;
    for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d d = P.col(k) - P.col(i0);
        const double dist = (d - d.dot(lineDir) * lineDir).norm();
        if (dist > best) {
            best = dist;
            i2 = k;
        }
    }
    if (best <= flatness)
        throw Error(where + "all points are (nearly) collinear");
    const Eigen::Vector3d planeN =
        (P.col(i1) - P.col(i0)).cross(P.col(i2) - P.col(i0)).normalized();
    int i3 = -1;
    best = -1;
    for (int k = 0; k < n; ++k) {
        const double dist = std::abs(planeN.dot(P.col(k) - P.col(i0)));
        if (dist > best) {
            best = dist;
            i3 = k;
        }
    }
    if (best <= flatness)
        throw Error(where + "all points are (nearly) coplanar: the hull has no volume");

    std::vector<HullFace> faces;
    auto makeFace = [&](int a, int b, int c) {
        HullFace f;
        f.v = {a, b, c};
        f.nb = {-1, -1, -1};
        const Eigen::Vector3d cross = (P.col(b) - P.col(a)).cross(P.col(c) - P.col(a));
        const double norm = cross.norm();
        if (!(norm > 0))
            throw Error(where + "numerically degenerate input (zero-area hull face)");
        f.n = cross / norm;
        f.offset = f.n.dot(P.col(a));
        faces.push_back(std::move(f));
        return static_cast<int>(faces.size()) - 1;
    };
    auto distance = [&](const HullFace& f, int k) { return f.n.dot(P.col(k)) - f.offset; };

    {
        const Eigen::Vector3d centre = (P.col(i0) + P.col(i1) + P.col(i2) + P.col(i3)) / 4.0;
        const std::array<std::array<int, 3>, 4> tris = {
            {{i0, i1, i2}, {i0, i3, i1}, {i1, i3, i2}, {i0, i2, i3}}};
        for (auto t : tris) {
            const Eigen::Vector3d cross =
                (P.col(t[1]) - P.col(t[0])).cross(P.col(t[2]) - P.col(t[0]));
            if (cross.dot(centre - P.col(t[0])) > 0)
                std::swap(t[1], t[2]);
            makeFace(t[0], t[1], t[2]);
        }
        std::map<std::pair<int, int>, std::pair<int, int>> edgeOwner;  // directed edge -> face, e
        for (int f = 0; f < 4; ++f)
            for (int e = 0; e < 3; ++e)
                edgeOwner[{faces[f].v[e], faces[f].v[(e + 1) % 3]}] = {f, e};
        for (int f = 0; f < 4; ++f) {
            for (int e = 0; e < 3; ++e) {
                const auto it = edgeOwner.find({faces[f].v[(e + 1) % 3], faces[f].v[e]});
                faces[f].nb[e] = it->second.first;
            }
        }
    }
    for (int k = 0; k < n; ++k) {
        if (k == i0 || k == i1 || k == i2 || k == i3)
            continue;
        for (int f = 0; f < 4; ++f) {
            if (distance(faces[f], k) > eps) {
                faces[f].outside.push_back(k);
                break;
            }
        }
    }

    std::vector<int> pending = {0, 1, 2, 3};
    std::vector<int> visible, horizonFace, horizonEdge, newFaces, byStart(n, -1);
    int tag = 0;
    while (!pending.empty()) {
        const int f0 = pending.back();
        pending.pop_back();
        if (!faces[f0].alive || faces[f0].outside.empty())
            continue;
        int eye = faces[f0].outside.front();
        double eyeDistance = -1;
        for (int k : faces[f0].outside) {
            const double d = distance(faces[f0], k);
            if (d > eyeDistance) {
                eyeDistance = d;
                eye = k;
            }
        }
        // Faces the eye sees, grown from f0 across edges; the horizon is where it stops.
        ++tag;
        visible.assign(1, f0);
        faces[f0].visibleTag = tag;
        horizonFace.clear();
        horizonEdge.clear();
        for (size_t q = 0; q < visible.size(); ++q) {
            const int f = visible[q];
            for (int e = 0; e < 3; ++e) {
                const int g = faces[f].nb[e];
                if (faces[g].visibleTag == tag)
                    continue;
                if (distance(faces[g], eye) > eps) {
                    faces[g].visibleTag = tag;
                    visible.push_back(g);
                } else {
                    horizonFace.push_back(f);
                    horizonEdge.push_back(e);
                }
            }
        }
        // A visible face found after its neighbour was recorded as horizon: drop such edges.
        newFaces.clear();
        for (size_t h = 0; h < horizonFace.size(); ++h) {
            const int f = horizonFace[h], e = horizonEdge[h];
            const int g = faces[f].nb[e];
            if (faces[g].visibleTag == tag)
                continue;
            const int a = faces[f].v[e], b = faces[f].v[(e + 1) % 3];
            const int nf = makeFace(a, b, eye);
            HullFace& outer = faces[g];
            for (int k = 0; k < 3; ++k) {
                if (outer.nb[k] == f && outer.v[k] == b) {
                    outer.nb[k] = nf;
                    break;
                }
            }
            faces[nf].nb[0] = g;
            if (byStart[a] != -1)
                throw Error(where + "numerically degenerate input (non-simple horizon)");
            byStart[a] = nf;
            newFaces.push_back(nf);
        }
        for (int nf : newFaces) {
            const int b = faces[nf].v[1];
            const int next = byStart[b];
            if (next < 0)
                throw Error(where + "numerically degenerate input (open horizon)");
            faces[nf].nb[1] = next;
            faces[next].nb[2] = nf;
        }
        for (int nf : newFaces)
            byStart[faces[nf].v[0]] = -1;
        // Points outside the removed faces go to the first new face they are outside of.
        for (int f : visible) {
            for (int k : faces[f].outside) {
                if (k == eye)
                    continue;
                for (int nf : newFaces) {
                    if (distance(faces[nf], k) > eps) {
                        faces[nf].outside.push_back(k);
                        break;
                    }
                }
            }
            faces[f].alive = false;
            std::vector<int>().swap(faces[f].outside);
        }
        for (int nf : newFaces) {
            if (!faces[nf].outside.empty())
                pending.push_back(nf);
        }
    }

    // Compact the surviving faces into a mesh over the hull vertices.
    std::vector<int> hullIndex(n, -1);
    m_inputIndex.clear();
    std::vector<std::array<int, 3>> tris;
    std::vector<const HullFace*> kept;
    for (const auto& f : faces) {
        if (!f.alive)
            continue;
        std::array<int, 3> t;
        for (int c = 0; c < 3; ++c) {
            int& h = hullIndex[f.v[c]];
            if (h < 0) {
                h = static_cast<int>(m_inputIndex.size());
                m_inputIndex.push_back(f.v[c]);
            }
            t[c] = h;
        }
        tris.push_back(t);
        kept.push_back(&f);
    }
    const int nv = static_cast<int>(m_inputIndex.size());
    const int nt = static_cast<int>(tris.size());
    m_mesh.source = "convex hull of " + (source.empty() ? std::string("<points>") : source);
    m_mesh.vertices_m.resize(3, nv);
    for (int k = 0; k < nv; ++k)
        m_mesh.vertices_m.col(k) = P.col(m_inputIndex[k]);
    m_mesh.triangles.resize(3, nt);
    m_faceNormals.resize(3, nt);
    m_faceOffsets.resize(nt);
    for (int t = 0; t < nt; ++t) {
        m_mesh.triangles.col(t) = Eigen::Vector3i(tris[t][0], tris[t][1], tris[t][2]);
        m_faceNormals.col(t) = kept[t]->n;
        m_faceOffsets[t] = kept[t]->offset;
    }
    m_interior_B = m_mesh.vertices_m.rowwise().mean();

    // Vertex adjacency: each directed triangle edge a -> b makes b a neighbour of a; the twin
    // edge in the adjacent face adds the reverse.
    std::vector<int> degree(nv, 0);
    for (const auto& t : tris)
        for (int c = 0; c < 3; ++c)
            ++degree[t[c]];
    m_neighbourStart.assign(nv + 1, 0);
    for (int k = 0; k < nv; ++k)
        m_neighbourStart[k + 1] = m_neighbourStart[k] + degree[k];
    m_neighbours.assign(m_neighbourStart[nv], 0);
    std::vector<int> fill(m_neighbourStart.begin(), m_neighbourStart.end() - 1);
    for (const auto& t : tris)
        for (int c = 0; c < 3; ++c)
            m_neighbours[fill[t[c]]++] = t[(c + 1) % 3];
}

int ConvexHull::findSupportVertex(const Eigen::Vector3d& direction_B, int startVertex) const {
    const auto& V = m_mesh.vertices_m;
    const int nv = getNumVertices();
    int current = (startVertex >= 0 && startVertex < nv) ? startVertex : 0;
    double value = direction_B.dot(V.col(current));
    // Climb to a neighbour with a larger projection until none is larger; on a convex
    // polytope a local maximum of a linear function is the global one.
    for (bool moved = true; moved;) {
        moved = false;
        const int from = current;
        for (int i = m_neighbourStart[from]; i < m_neighbourStart[from + 1]; ++i) {
            const int k = m_neighbours[i];
            const double candidate = direction_B.dot(V.col(k));
            if (candidate > value) {
                value = candidate;
                current = k;
                moved = true;
            }
        }
    }
    return current;
}

double ConvexHull::calcFacePlaneDistance(const Eigen::Vector3d& p_B) const {
    double worst = -1e300;
    for (Eigen::Index t = 0; t < m_faceNormals.cols(); ++t)
        worst = std::max(worst, m_faceNormals.col(t).dot(p_B) - m_faceOffsets[t]);
    return worst;
}

}  // namespace shellmuscle
