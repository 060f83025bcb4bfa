#include "mesh/PlyReader.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshLoader.h>

#include <shellmuscle/bodies/mesh/VtpReader.h>

#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numeric>
#include <vector>

namespace shellmuscle {

namespace {

std::string lowerExtension(const std::string& path) {
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of("/\\");
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return "";
    std::string ext = path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// Appends the triangles of every mesh reachable from `node`, in the file's root frame.
void collectNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parentTransform,
                 std::vector<Eigen::Vector3d>& vertices, std::vector<Eigen::Vector3i>& triangles) {
    const aiMatrix4x4 transform = parentTransform * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        // assimp checks its scene only with aiProcess_ValidateDataStructure, which is not used
        // (see readWithAssimp): the references are checked here
        if (node.mMeshes[m] >= scene.mNumMeshes || scene.mMeshes[node.mMeshes[m]] == nullptr)
            throw Error("corrupt data: mesh index out of range");
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        if (!(mesh.mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON)))
            continue;
        if (mesh.mNumVertices > 0 && mesh.mVertices == nullptr)
            throw Error("corrupt data: a mesh without vertex coordinates");
        const int offset = static_cast<int>(vertices.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = transform * mesh.mVertices[v];
            vertices.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            // Polygons as fans from their first corner (exact for convex polygons; points and
            // lines are dropped).
            for (unsigned c = 0; c < face.mNumIndices; ++c) {
                if (face.mIndices[c] >= mesh.mNumVertices)
                    throw Error("corrupt data: face index out of range");
            }
            for (unsigned c = 2; c < face.mNumIndices; ++c) {
                triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                       offset + static_cast<int>(face.mIndices[c - 1]),
                                       offset + static_cast<int>(face.mIndices[c]));
            }
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        if (node.mChildren[c] != nullptr)
            collectNode(scene, *node.mChildren[c], transform, vertices, triangles);
}

TriangleMesh readWithAssimp(const std::string& path) {
    Assimp::Importer importer;
    // No assimp post-processing: Debian's assimp aborts on an internal assertion in its
    // triangulation step for some valid binary PLY files. Polygons are triangulated and vertices
    // welded here instead.
    const aiScene* scene = importer.ReadFile(path, 0u);
    if (scene == nullptr) {
        throw Error("Mesh file '" + path +
                    "': cannot parse it as a mesh (assimp: " + importer.GetErrorString() + ")");
    }
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Eigen::Vector3i> triangles;
    if (scene->mRootNode != nullptr) {
        try {
            collectNode(*scene, *scene->mRootNode, aiMatrix4x4(), vertices, triangles);
        } catch (const Error& e) {
            throw Error("Mesh file '" + path + "': " + e.what());
        }
    }
    TriangleMesh mesh;
    mesh.source = path;
    mesh.vertices_m.resize(3, static_cast<Eigen::Index>(vertices.size()));
    for (size_t k = 0; k < vertices.size(); ++k)
        mesh.vertices_m.col(k) = vertices[k];
    mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
    for (size_t t = 0; t < triangles.size(); ++t)
        mesh.triangles.col(t) = triangles[t];
    return mesh;
}

}  // namespace

TriangleMesh MeshLoader::load(const std::string& path, const MeshLoadOptions& options) {
    if (!(options.scale_m_per_unit > 0) || !std::isfinite(options.scale_m_per_unit)) {
        throw Error("Mesh file '" + path + "': unit scale must be positive and finite, got " +
                    std::to_string(options.scale_m_per_unit) + " m per unit");
    }
    {
        std::ifstream probe(path, std::ios::binary);
        if (!probe)
            throw Error("Mesh file '" + path + "': cannot open it (missing or unreadable)");
    }
    TriangleMesh mesh;
    const std::string extension = lowerExtension(path);
    if (extension == ".ply") {
        mesh = readPlyFile(path);
    } else if (extension == ".vtp") {
        mesh = readVtpPolyData(path);
        mesh.source = path;
    } else {
        mesh = readWithAssimp(path);
    }
    if (mesh.getNumTriangles() == 0 || mesh.getNumVertices() == 0) {
        throw Error("Mesh file '" + path + "': contains no triangles (" +
                    std::to_string(mesh.getNumVertices()) + " vertices)");
    }
    if (!mesh.vertices_m.allFinite())
        throw Error("Mesh file '" + path + "': has vertices with NaN or infinite coordinates");
    if (options.weldIdenticalVertices)
        weldIdenticalVertices(mesh);
    mesh.vertices_m *= options.scale_m_per_unit;
    return mesh;
}

void MeshLoader::weldIdenticalVertices(TriangleMesh& mesh) {
    const int nv = mesh.getNumVertices();
    const auto& V = mesh.vertices_m;
    std::vector<int> order(nv);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&V](int i, int j) {
        for (int r = 0; r < 3; ++r) {
            if (V(r, i) != V(r, j))
                return V(r, i) < V(r, j);
        }
        return i < j;
    });
    // representative[k]: the smallest index with k's coordinates (first in sorted order).
    std::vector<int> representative(nv);
    for (int s = 0; s < nv; ++s) {
        const int k = order[s];
        representative[k] =
            (s > 0 && V.col(k) == V.col(order[s - 1])) ? representative[order[s - 1]] : k;
    }
    std::vector<char> used(nv, 0);
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        for (int c = 0; c < 3; ++c) {
            int& id = mesh.triangles(c, t);
            if (id >= 0 && id < nv) {
                id = representative[id];
                used[id] = 1;
            }
        }
    }
    std::vector<int> newIndex(nv, -1);
    int count = 0;
    for (int k = 0; k < nv; ++k) {
        if (used[k])
            newIndex[k] = count++;
    }
    Eigen::Matrix3Xd compact(3, count);
    for (int k = 0; k < nv; ++k) {
        if (used[k])
            compact.col(newIndex[k]) = V.col(k);
    }
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        for (int c = 0; c < 3; ++c) {
            int& id = mesh.triangles(c, t);
            if (id >= 0 && id < nv)
                id = newIndex[id];
        }
    }
    mesh.vertices_m.swap(compact);
}

}  // namespace shellmuscle
