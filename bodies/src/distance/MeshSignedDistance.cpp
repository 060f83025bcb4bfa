#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/mesh/MeshCheck.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>

namespace shellmuscle {

namespace {

constexpr int kLeafSize = 4;
constexpr int kStackSize = 128;  // the median split keeps the depth near log2(n / kLeafSize)
// Relative barycentric distance below which a closest point counts as lying on an edge or a
// vertex, so that the sign uses that feature's pseudo-normal (see Baerentzen & Aanaes 2005).
constexpr double kFeatureSnap = 1e-10;
// Beyond this many bounding radii from the mesh's centre a query is answered by the support
// vertex (see findFar): there |Q - support| equals the distance to double precision (relative
// error below r^2 / (2 (R - r)^2) < 1e-16), while the triangle tests would lose the closest
// point in round-off (they subtract products of the size R^2).
constexpr double kFarRatio = 1e8;

// Region codes of the closest point on a triangle.
enum Region { kFace = 0, kVertexA, kVertexB, kVertexC, kEdgeAB, kEdgeBC, kEdgeCA };

inline double dot3(const double* x, const double* y) {
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
}

// Closest point on segment a + t e, t in [0, 1], to q (for degenerate triangles).
inline double closestOnSegment(const double* q, const double* a, const double* e, double* out,
                               double& t) {
    const double ee = dot3(e, e);
    const double d[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
    t = ee > 0 ? std::clamp(dot3(d, e) / ee, 0.0, 1.0) : 0.0;
    double dist2 = 0;
    for (int i = 0; i < 3; ++i) {
        out[i] = a[i] + t * e[i];
        dist2 += (q[i] - out[i]) * (q[i] - out[i]);
    }
    return dist2;
}

// Ericson's closest point on triangle (a, a + ab, a + ac) to q; returns the region code.
inline int closestOnTriangle(const double* q, const double* a, const double* ab, const double* ac,
                             double* out) {
    const double ap[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
    const double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
    if (d1 <= 0 && d2 <= 0) {
        out[0] = a[0], out[1] = a[1], out[2] = a[2];
        return kVertexA;
    }
    const double bp[3] = {ap[0] - ab[0], ap[1] - ab[1], ap[2] - ab[2]};
    const double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
    if (d3 >= 0 && d4 <= d3) {
        for (int i = 0; i < 3; ++i)
            out[i] = a[i] + ab[i];
        return kVertexB;
    }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double t = d1 / (d1 - d3);
        for (int i = 0; i < 3; ++i)
            out[i] = a[i] + t * ab[i];
        return t < kFeatureSnap ? kVertexA : (t > 1 - kFeatureSnap ? kVertexB : kEdgeAB);
    }
    const double cp[3] = {ap[0] - ac[0], ap[1] - ac[1], ap[2] - ac[2]};
    const double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
    if (d6 >= 0 && d5 <= d6) {
        for (int i = 0; i < 3; ++i)
            out[i] = a[i] + ac[i];
        return kVertexC;
    }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double t = d2 / (d2 - d6);
        for (int i = 0; i < 3; ++i)
            out[i] = a[i] + t * ac[i];
        return t < kFeatureSnap ? kVertexA : (t > 1 - kFeatureSnap ? kVertexC : kEdgeCA);
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        for (int i = 0; i < 3; ++i)
            out[i] = a[i] + ab[i] + t * (ac[i] - ab[i]);
        return t < kFeatureSnap ? kVertexB : (t > 1 - kFeatureSnap ? kVertexC : kEdgeBC);
    }
    const double sum = va + vb + vc;
    if (!(sum > 0)) {
        // Degenerate (collinear) triangle that slipped through the tests above: closest of the
        // three edges.
        double best[3], trial[3], t, tBest;
        const double bc[3] = {ac[0] - ab[0], ac[1] - ab[1], ac[2] - ab[2]};
        const double b[3] = {a[0] + ab[0], a[1] + ab[1], a[2] + ab[2]};
        double dBest = closestOnSegment(q, a, ab, best, tBest);
        int region = kEdgeAB;
        if (closestOnSegment(q, b, bc, trial, t) < dBest) {
            dBest = closestOnSegment(q, b, bc, best, tBest);
            region = kEdgeBC;
        }
        if (closestOnSegment(q, a, ac, trial, t) < dBest) {
            closestOnSegment(q, a, ac, best, tBest);
            region = kEdgeCA;
        }
        out[0] = best[0], out[1] = best[1], out[2] = best[2];
        return region;
    }
    const double v = vb / sum, w = vc / sum, u = 1 - v - w;
    for (int i = 0; i < 3; ++i)
        out[i] = a[i] + v * ab[i] + w * ac[i];
    const bool su = u < kFeatureSnap, sv = v < kFeatureSnap, sw = w < kFeatureSnap;
    if (su + sv + sw >= 2)
        return !su ? kVertexA : (!sv ? kVertexB : kVertexC);
    if (sw)
        return kEdgeAB;
    if (su)
        return kEdgeBC;
    if (sv)
        return kEdgeCA;
    return kFace;
}

inline double boxDistanceSq(const double* q, const float* lo, const float* hi) {
    double d2 = 0;
    for (int i = 0; i < 3; ++i) {
        const double below = double(lo[i]) - q[i], above = q[i] - double(hi[i]);
        const double d = below > 0 ? below : (above > 0 ? above : 0.0);
        d2 += d * d;
    }
    return d2;
}

}  // namespace

MeshSignedDistance::MeshSignedDistance(const TriangleMesh& mesh) : m_source(mesh.source) {
    MeshCheck::calc(mesh).requireClosedOutwardSurface("build a signed-distance query");
    const int nt = mesh.getNumTriangles(), nv = mesh.getNumVertices();
    const auto& V = mesh.vertices_m;
    const auto& T = mesh.triangles;

    m_box_B.setEmpty();
    for (int k = 0; k < nv; ++k)
        m_box_B.extend(V.col(k));
    m_vertices_B = V;
    m_centre_B = m_box_B.center();
    m_farDistance_m =
        kFarRatio * std::max(0.5 * m_box_B.diagonal().norm(), std::numeric_limits<double>::min());

    // Face normals and angle-weighted vertex pseudo-normals.
    std::vector<Eigen::Vector3d> faceNormal(nt);
    m_vertexNormals.assign(nv, Eigen::Vector3d::Zero());
    for (int t = 0; t < nt; ++t) {
        const Eigen::Vector3d p[3] = {V.col(T(0, t)), V.col(T(1, t)), V.col(T(2, t))};
        const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
        const double norm = cross.norm();
        faceNormal[t] = norm > 0 ? Eigen::Vector3d(cross / norm) : Eigen::Vector3d::Zero();
        for (int c = 0; c < 3; ++c) {
            const Eigen::Vector3d e1 = p[(c + 1) % 3] - p[c], e2 = p[(c + 2) % 3] - p[c];
            m_maxEdgeLength_m = std::max(m_maxEdgeLength_m, e1.norm());
            const double n1 = e1.norm(), n2 = e2.norm();
            if (n1 > 0 && n2 > 0 && norm > 0) {
                const double angle = std::acos(std::clamp(e1.dot(e2) / (n1 * n2), -1.0, 1.0));
                m_vertexNormals[T(c, t)] += angle * faceNormal[t];
            }
        }
    }
    for (auto& n : m_vertexNormals) {
        const double norm = n.norm();
        if (norm > 0)
            n /= norm;
    }

    // The triangle across each edge, from sorted undirected edge keys (closed manifold: pairs).
    std::vector<std::pair<std::uint64_t, int>> edges;  // key, 3 * triangle + local edge
    edges.reserve(3 * static_cast<size_t>(nt));
    for (int t = 0; t < nt; ++t) {
        for (int c = 0; c < 3; ++c) {
            const std::uint64_t a = static_cast<std::uint32_t>(T(c, t));
            const std::uint64_t b = static_cast<std::uint32_t>(T((c + 1) % 3, t));
            edges.emplace_back(std::min(a, b) << 32 | std::max(a, b), 3 * t + c);
        }
    }
    std::sort(edges.begin(), edges.end());
    std::vector<Eigen::Vector3d> edgeNormal(3 * static_cast<size_t>(nt), Eigen::Vector3d::Zero());
    for (size_t i = 0; i + 1 < edges.size(); i += 2) {
        const int e0 = edges[i].second, e1 = edges[i + 1].second;
        const Eigen::Vector3d sum = faceNormal[e0 / 3] + faceNormal[e1 / 3];
        edgeNormal[e0] = sum;
        edgeNormal[e1] = sum;
    }

    // Tree over triangle centroids.
    std::vector<Eigen::Vector3d> centroids(nt);
    for (int t = 0; t < nt; ++t)
        centroids[t] = (V.col(T(0, t)) + V.col(T(1, t)) + V.col(T(2, t))) / 3.0;
    m_order.resize(nt);
    std::iota(m_order.begin(), m_order.end(), 0);
    m_nodes.reserve(2 * static_cast<size_t>(nt / kLeafSize + 1));
    m_nodes.push_back(Node());
    build(m_order, 0, nt, centroids, mesh);

    m_triangles.resize(nt);
    m_features.resize(nt);
    m_slotOf.resize(nt);
    for (int slot = 0; slot < nt; ++slot) {
        const int t = m_order[slot];
        m_slotOf[t] = slot;
        const Eigen::Vector3d a = V.col(T(0, t)), b = V.col(T(1, t)), c = V.col(T(2, t));
        Triangle& tri = m_triangles[slot];
        Features& f = m_features[slot];
        for (int i = 0; i < 3; ++i) {
            tri.a[i] = a[i];
            tri.ab[i] = b[i] - a[i];
            tri.ac[i] = c[i] - a[i];
            tri.n[i] = faceNormal[t][i];
            f.face[i] = faceNormal[t][i];
            for (int e = 0; e < 3; ++e)
                f.edge[e][i] = edgeNormal[3 * t + e][i];
            f.vertex[i] = T(i, t);
        }
    }
}

// Top-down median split on the longest axis of the triangle centroids; the two children of an
// inner node are stored next to each other.
void MeshSignedDistance::build(std::vector<int>& triangles, int begin, int end,
                               const std::vector<Eigen::Vector3d>& centroids,
                               const TriangleMesh& mesh) {
    // Iterative over an explicit work list so that huge meshes cannot overflow the call stack.
    struct Work {
        int node, begin, end;
    };
    std::vector<Work> work = {{0, begin, end}};
    while (!work.empty()) {
        const Work w = work.back();
        work.pop_back();
        Eigen::AlignedBox3d box, centroidBox;
        for (int i = w.begin; i < w.end; ++i) {
            const int t = triangles[i];
            for (int c = 0; c < 3; ++c)
                box.extend(mesh.vertices_m.col(mesh.triangles(c, t)));
            centroidBox.extend(centroids[t]);
        }
        Node& node = m_nodes[w.node];
        for (int i = 0; i < 3; ++i) {
            const float lo = static_cast<float>(box.min()[i]);
            const float hi = static_cast<float>(box.max()[i]);
            node.lo[i] = double(lo) > box.min()[i] ? std::nextafter(lo, -INFINITY) : lo;
            node.hi[i] = double(hi) < box.max()[i] ? std::nextafter(hi, INFINITY) : hi;
        }
        if (w.end - w.begin <= kLeafSize) {
            node.first = w.begin;
            node.count = w.end - w.begin;
            continue;
        }
        int axis;
        centroidBox.sizes().maxCoeff(&axis);
        const int mid = (w.begin + w.end) / 2;
        std::nth_element(
            triangles.begin() + w.begin, triangles.begin() + mid, triangles.begin() + w.end,
            [&centroids, axis](int x, int y) { return centroids[x][axis] < centroids[y][axis]; });
        const int left = static_cast<int>(m_nodes.size());
        node.first = left;
        node.count = 0;
        m_nodes.push_back(Node());  // invalidates `node`
        m_nodes.push_back(Node());
        work.push_back({left, w.begin, mid});
        work.push_back({left + 1, mid, w.end});
    }
}

void MeshSignedDistance::testTriangle(const double q[3], int slot, Closest& best) const {
    const Triangle& tri = m_triangles[slot];
    // The distance to the triangle's plane bounds the distance to the triangle from below.
    const double plane =
        tri.n[0] * (q[0] - tri.a[0]) + tri.n[1] * (q[1] - tri.a[1]) + tri.n[2] * (q[2] - tri.a[2]);
    if (plane * plane >= best.distanceSq)
        return;
    double c[3];
    const int region = closestOnTriangle(q, tri.a, tri.ab, tri.ac, c);
    const double d2 = (q[0] - c[0]) * (q[0] - c[0]) + (q[1] - c[1]) * (q[1] - c[1]) +
                      (q[2] - c[2]) * (q[2] - c[2]);
    if (d2 < best.distanceSq) {
        best.distanceSq = d2;
        best.slot = slot;
        best.region = region;
        best.p[0] = c[0], best.p[1] = c[1], best.p[2] = c[2];
    }
}

void MeshSignedDistance::searchTree(const double q[3], Closest& best) const {
    struct Entry {
        int node;
        double distanceSq;
    };
    Entry stack[kStackSize];
    int top = 0;
    stack[top++] = {0, boxDistanceSq(q, m_nodes[0].lo, m_nodes[0].hi)};
    while (top > 0) {
        const Entry entry = stack[--top];
        if (entry.distanceSq >= best.distanceSq)
            continue;
        const Node& node = m_nodes[entry.node];
        if (node.count > 0) {
            for (int s = node.first; s < node.first + node.count; ++s)
                testTriangle(q, s, best);
            continue;
        }
        const int l = node.first, r = node.first + 1;
        const double dl = boxDistanceSq(q, m_nodes[l].lo, m_nodes[l].hi);
        const double dr = boxDistanceSq(q, m_nodes[r].lo, m_nodes[r].hi);
        // Push the farther child first so the nearer one is searched first.
        if (dl <= dr) {
            if (dr < best.distanceSq)
                stack[top++] = {r, dr};
            if (dl < best.distanceSq)
                stack[top++] = {l, dl};
        } else {
            if (dl < best.distanceSq)
                stack[top++] = {l, dl};
            if (dr < best.distanceSq)
                stack[top++] = {r, dr};
        }
    }
}

ContactQuery MeshSignedDistance::finish(const Eigen::Vector3d& p_BQ, const Closest& best) const {
    const Features& f = m_features[best.slot];
    const double* pseudo;
    switch (best.region) {
        case kFace:
            pseudo = f.face;
            break;
        case kVertexA:
            pseudo = m_vertexNormals[f.vertex[0]].data();
            break;
        case kVertexB:
            pseudo = m_vertexNormals[f.vertex[1]].data();
            break;
        case kVertexC:
            pseudo = m_vertexNormals[f.vertex[2]].data();
            break;
        case kEdgeAB:
            pseudo = f.edge[0];
            break;
        case kEdgeBC:
            pseudo = f.edge[1];
            break;
        default:
            pseudo = f.edge[2];
            break;
    }
    ContactQuery result;
    result.p_BClosest = Eigen::Vector3d(best.p[0], best.p[1], best.p[2]);
    const Eigen::Vector3d diff = p_BQ - result.p_BClosest;
    const Eigen::Vector3d N(pseudo[0], pseudo[1], pseudo[2]);
    // A closed mesh lies inside its bounding box, so every point outside the box is outside;
    // the pseudo-normal decides only inside it, where its dot product is well conditioned.
    const double sign = !m_box_B.contains(p_BQ) || diff.dot(N) >= 0 ? 1.0 : -1.0;
    const double distance = std::sqrt(best.distanceSq);
    result.distance_m = sign * distance;
    // On a face the gradient is the face normal; elsewhere the direction to the query point,
    // unless that is lost in round-off (query on the surface).
    if (best.region == kFace) {
        result.n_B = N;
    } else if (distance > 1e-12 * (m_maxEdgeLength_m + 1e-300)) {
        result.n_B = (sign / distance) * diff;
    } else {
        const double norm = N.norm();
        result.n_B = norm > 0 ? Eigen::Vector3d(N / norm) : Eigen::Vector3d::UnitZ();
    }
    return result;
}

void MeshSignedDistance::requireFinite(const Eigen::Vector3d& p_BQ) const {
    if (p_BQ.allFinite())
        return;
    std::ostringstream msg;
    msg << "signed distance to '" << m_source << "': the query point (" << p_BQ[0] << ", "
        << p_BQ[1] << ", " << p_BQ[2] << ") m is not finite";
    throw Error(msg.str());
}

bool MeshSignedDistance::isFar(const Eigen::Vector3d& p_BQ) const {
    // the largest coordinate difference first, so that the norm cannot overflow
    const Eigen::Vector3d d = p_BQ - m_centre_B;
    return d.cwiseAbs().maxCoeff() > m_farDistance_m || d.norm() > m_farDistance_m;
}

ContactQuery MeshSignedDistance::findFar(const Eigen::Vector3d& p_BQ) const {
    // The closest point of a far query is, to double precision, the support vertex: the vertex
    // farthest along the direction u from the mesh's centre to Q. Every mesh point x has
    // |Q - x| >= u . (Q - x), which the support vertex minimises, and it is itself within
    // r^2 / (2 (R - r)) of that bound (r the bounding radius, R = |Q - centre|).
    const Eigen::Vector3d d = p_BQ - m_centre_B;
    const Eigen::Vector3d u = d / d.cwiseAbs().maxCoeff();  // scaled against overflow
    Eigen::Index support = 0;
    (u.transpose() * m_vertices_B).maxCoeff(&support);
    ContactQuery result;
    result.p_BClosest = m_vertices_B.col(support);
    const Eigen::Vector3d diff = p_BQ - result.p_BClosest;
    const double scale = diff.cwiseAbs().maxCoeff();
    const Eigen::Vector3d scaled = diff / scale;
    const double norm = scaled.norm();
    result.distance_m = scale * norm;
    result.n_B = scaled / norm;
    return result;
}

ContactQuery MeshSignedDistance::findSignedDistance(const Eigen::Vector3d& p_BQ) const {
    requireFinite(p_BQ);
    if (isFar(p_BQ))
        return findFar(p_BQ);
    Closest best;
    const double q[3] = {p_BQ[0], p_BQ[1], p_BQ[2]};
    searchTree(q, best);
    return finish(p_BQ, best);
}

ContactQuery MeshSignedDistance::findSignedDistance(const Eigen::Vector3d& p_BQ,
                                                    int& triangleHint) const {
    requireFinite(p_BQ);
    if (isFar(p_BQ))
        return findFar(p_BQ);
    Closest best;
    const double q[3] = {p_BQ[0], p_BQ[1], p_BQ[2]};
    if (triangleHint >= 0 && triangleHint < getNumTriangles())
        testTriangle(q, m_slotOf[triangleHint], best);
    searchTree(q, best);
    triangleHint = m_order[best.slot];
    return finish(p_BQ, best);
}

bool MeshSignedDistance::findSignedDistanceWithin(const Eigen::Vector3d& p_BQ, double maxDistance_m,
                                                  ContactQuery& result) const {
    requireFinite(p_BQ);
    if (isFar(p_BQ)) {
        const ContactQuery far = findFar(p_BQ);
        if (!(far.distance_m <= maxDistance_m))
            return false;
        result = far;
        return true;
    }
    Closest best;
    // Slightly above the bound so that a surface point exactly at maxDistance_m is found.
    best.distanceSq = maxDistance_m * maxDistance_m * (1 + 1e-12);
    const double q[3] = {p_BQ[0], p_BQ[1], p_BQ[2]};
    searchTree(q, best);
    if (best.slot < 0)
        return false;
    result = finish(p_BQ, best);
    return true;
}

ContactQuery MeshSignedDistance::calcSignedDistanceBruteForce(const Eigen::Vector3d& p_BQ) const {
    requireFinite(p_BQ);
    if (isFar(p_BQ))
        return findFar(p_BQ);
    Closest best;
    const double q[3] = {p_BQ[0], p_BQ[1], p_BQ[2]};
    for (int s = 0; s < getNumTriangles(); ++s)
        testTriangle(q, s, best);
    return finish(p_BQ, best);
}

}  // namespace shellmuscle
