#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace shellmuscle {

TriangleMesh MeshPrimitives::makeBox(const Eigen::Vector3d& halfExtents_m, int divisions) {
    if (!(halfExtents_m.minCoeff() > 0) || !halfExtents_m.allFinite())
        throw Error("MeshPrimitives::makeBox: half extents must be positive and finite");
    if (divisions < 1 || divisions > 1000)
        throw Error("MeshPrimitives::makeBox: divisions must be in [1, 1000], got " +
                    std::to_string(divisions));
    const int n = divisions;
    // Vertices on the surface of an (n+1)^3 lattice; interior lattice points are skipped.
    std::vector<int> index((n + 1) * (n + 1) * (n + 1), -1);
    std::vector<Eigen::Vector3d> vertices;
    auto latticeIndex = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
    auto vertexAt = [&](int i, int j, int k) {
        int& id = index[latticeIndex(i, j, k)];
        if (id < 0) {
            id = static_cast<int>(vertices.size());
            const Eigen::Vector3d t(double(i) / n, double(j) / n, double(k) / n);
            vertices.push_back((2.0 * t.array() - 1.0).matrix().cwiseProduct(halfExtents_m));
        }
        return id;
    };
    std::vector<Eigen::Vector3i> triangles;
    // Each face: axis `a` fixed at side s (0 or n); (u, v) span the other two axes, ordered so
    // that u x v points out of the box.
    for (int a = 0; a < 3; ++a) {
        for (int side = 0; side < 2; ++side) {
            int u = (a + 1) % 3, v = (a + 2) % 3;
            if (side == 0)
                std::swap(u, v);
            for (int p = 0; p < n; ++p) {
                for (int q = 0; q < n; ++q) {
                    std::array<int, 4> corner;
                    const int dp[4] = {0, 1, 1, 0}, dq[4] = {0, 0, 1, 1};
                    for (int c = 0; c < 4; ++c) {
                        int ijk[3];
                        ijk[a] = side * n;
                        ijk[u] = p + dp[c];
                        ijk[v] = q + dq[c];
                        corner[c] = vertexAt(ijk[0], ijk[1], ijk[2]);
                    }
                    triangles.emplace_back(corner[0], corner[1], corner[2]);
                    triangles.emplace_back(corner[0], corner[2], corner[3]);
                }
            }
        }
    }
    TriangleMesh mesh;
    mesh.vertices_m.resize(3, static_cast<Eigen::Index>(vertices.size()));
    for (size_t k = 0; k < vertices.size(); ++k)
        mesh.vertices_m.col(k) = vertices[k];
    mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
    for (size_t t = 0; t < triangles.size(); ++t)
        mesh.triangles.col(t) = triangles[t];
    mesh.source = "MeshPrimitives::makeBox";
    return mesh;
}

TriangleMesh MeshPrimitives::makeIcosphere(double radius_m, int subdivisions) {
    if (!(radius_m > 0) || !std::isfinite(radius_m))
        throw Error("MeshPrimitives::makeIcosphere: radius must be positive and finite");
    if (subdivisions < 0 || subdivisions > 8)
        throw Error("MeshPrimitives::makeIcosphere: subdivisions must be in [0, 8], got " +
                    std::to_string(subdivisions));
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Eigen::Vector3d> vertices = {
        {-1, phi, 0},  {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi},  {0, 1, phi},
        {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1},  {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
    for (auto& p : vertices)
        p.normalize();
    std::vector<Eigen::Vector3i> triangles = {
        {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int level = 0; level < subdivisions; ++level) {
        // One midpoint per edge, shared by the two triangles of that edge.
        std::unordered_map<std::uint64_t, int> midpoint;
        auto midpointOf = [&](int a, int b) {
            const std::uint64_t key =
                (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
            auto it = midpoint.find(key);
            if (it != midpoint.end())
                return it->second;
            const int id = static_cast<int>(vertices.size());
            vertices.push_back((vertices[a] + vertices[b]).normalized());
            midpoint.emplace(key, id);
            return id;
        };
        std::vector<Eigen::Vector3i> finer;
        finer.reserve(triangles.size() * 4);
        for (const auto& t : triangles) {
            const int ab = midpointOf(t[0], t[1]), bc = midpointOf(t[1], t[2]),
                      ca = midpointOf(t[2], t[0]);
            finer.emplace_back(t[0], ab, ca);
            finer.emplace_back(t[1], bc, ab);
            finer.emplace_back(t[2], ca, bc);
            finer.emplace_back(ab, bc, ca);
        }
        triangles.swap(finer);
    }
    TriangleMesh mesh;
    mesh.vertices_m.resize(3, static_cast<Eigen::Index>(vertices.size()));
    for (size_t k = 0; k < vertices.size(); ++k)
        mesh.vertices_m.col(k) = radius_m * vertices[k];
    mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
    for (size_t t = 0; t < triangles.size(); ++t)
        mesh.triangles.col(t) = triangles[t];
    mesh.source = "MeshPrimitives::makeIcosphere";
    return mesh;
}

}  // namespace shellmuscle
