#include "OpenSimImportMeshes.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/VtpReader.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

namespace {

using State = OpenSimImportState;

TriangleMesh loadMeshByExtension(const std::string& path) {
    const std::string lower = State::toLower(path);
    if (lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".vtp") == 0)
        return readVtpPolyData(path);
    throw Error(path +
                ": only .vtp meshes are read by the default loader; pass "
                "OpenSimShoulderImportOptions::loadMesh for other formats");
}

}  // namespace

void OpenSimImportMeshes::load(OpenSimImportState& state) {
    if (!state.options.loadMeshes)
        return;
    const auto load = state.options.loadMesh ? state.options.loadMesh : loadMeshByExtension;
    std::map<std::string, std::vector<Eigen::Vector3d>> vertices;
    std::map<std::string, std::vector<Eigen::Vector3i>> triangles;
    std::map<std::string, std::string> sources;
    for (const auto& geometry : state.model.meshes) {
        std::string bone, body;
        Eigen::Isometry3d X_SF;
        if (!state.locateFrame(geometry.frame, bone, X_SF, &body)) {
            state.warnAt(geometry.line, "mesh '" + geometry.meshFile + "' is on '" + body +
                                            "', which is not part of a bone: not used");
            continue;
        }
        if (geometry.resolvedPath.empty())
            continue;  // the reader has warned
        TriangleMesh mesh;
        try {
            mesh = load(geometry.resolvedPath);
        } catch (const Error& e) {
            state.warnAt(geometry.line, std::string("mesh not loaded: ") + e.what());
            continue;
        }
        const Eigen::Isometry3d X_BF = state.bones.at(bone).X_SB.inverse() * X_SF;
        auto& v = vertices[bone];
        auto& t = triangles[bone];
        const int base = static_cast<int>(v.size());
        for (int i = 0; i < mesh.getNumVertices(); ++i)
            v.push_back(X_BF * mesh.vertices_m.col(i).cwiseProduct(geometry.scaleFactors));
        // A mirroring scale (negative determinant) turns the triangles inside out.
        const bool mirrored = geometry.scaleFactors.prod() < 0;
        for (int k = 0; k < mesh.getNumTriangles(); ++k) {
            Eigen::Vector3i tri = mesh.triangles.col(k).array() + base;
            if (mirrored)
                std::swap(tri[1], tri[2]);
            t.push_back(tri);
        }
        sources[bone] += (sources[bone].empty() ? "" : " + ") + geometry.resolvedPath;
    }
    for (auto& [bone, v] : vertices) {
        TriangleMesh& mesh = state.updBone(bone).mesh;
        mesh.source = sources[bone];
        mesh.vertices_m.resize(3, static_cast<Eigen::Index>(v.size()));
        for (std::size_t i = 0; i < v.size(); ++i)
            mesh.vertices_m.col(static_cast<Eigen::Index>(i)) = v[i];
        const auto& t = triangles[bone];
        mesh.triangles.resize(3, static_cast<Eigen::Index>(t.size()));
        for (std::size_t i = 0; i < t.size(); ++i)
            mesh.triangles.col(static_cast<Eigen::Index>(i)) = t[i];
    }
    for (const auto& name : state.boneOrder)
        if (state.out.getBone(name).mesh.getNumVertices() == 0)
            state.warn("the " + name + " has no mesh");
}

}  // namespace shellmuscle
