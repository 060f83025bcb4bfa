#include "mesh/ObjFile.h"

#include <shellmuscle/Error.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace shellmuscle {

namespace {

// Parses the vertex index of an OBJ face corner ("7", "7/3", "7//2", "-1").
bool parseCorner(const std::string& token, int numVertices, int& index) {
    const std::string first = token.substr(0, token.find('/'));
    if (first.empty())
        return false;
    size_t used = 0;
    long value = 0;
    try {
        value = std::stol(first, &used);
    } catch (const std::exception&) {
        return false;
    }
    if (used != first.size() || value == 0)
        return false;
    index = value > 0 ? static_cast<int>(value - 1) : numVertices + static_cast<int>(value);
    return index >= 0 && index < numVertices;
}

}  // namespace

TriangleMesh ObjFile::read(const std::string& path, double scale_m_per_unit) {
    std::ifstream in(path);
    if (!in)
        throw Error("Cannot open mesh file '" + path + "'");
    std::vector<double> xyz;
    std::vector<int> tri;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        std::istringstream ls(line);
        std::string tag;
        if (!(ls >> tag) || tag[0] == '#')
            continue;
        const std::string where = path + ":" + std::to_string(lineNumber) + ": ";
        if (tag == "v") {
            double p[3];
            if (!(ls >> p[0] >> p[1] >> p[2]))
                throw Error(where + "a vertex needs three numbers");
            for (double c : p) {
                if (!std::isfinite(c))
                    throw Error(where + "vertex coordinate is not finite");
                xyz.push_back(c * scale_m_per_unit);
            }
        } else if (tag == "f") {
            std::vector<int> corners;
            std::string token;
            const int numVertices = static_cast<int>(xyz.size() / 3);
            while (ls >> token) {
                int index;
                if (!parseCorner(token, numVertices, index))
                    throw Error(where + "bad or out-of-range vertex index '" + token + "'");
                corners.push_back(index);
            }
            if (corners.size() < 3)
                throw Error(where + "a face needs at least three vertices");
            for (size_t k = 1; k + 1 < corners.size(); ++k)
                tri.insert(tri.end(), {corners[0], corners[k], corners[k + 1]});
        }
        // other records (vn, vt, o, g, s, usemtl, mtllib, l, ...) carry nothing we use
    }
    if (tri.empty())
        throw Error("Mesh file '" + path + "' holds no triangle");
    TriangleMesh mesh;
    mesh.source = path;
    mesh.vertices_m = Eigen::Map<const Eigen::Matrix3Xd>(xyz.data(), 3, xyz.size() / 3);
    mesh.triangles = Eigen::Map<const Eigen::Matrix3Xi>(tri.data(), 3, tri.size() / 3);
    return mesh;
}

void ObjFile::write(const TriangleMesh& mesh, const std::string& path, const std::string& header) {
    std::FILE* file = std::fopen(path.c_str(), "w");
    if (!file)
        throw Error("Cannot write mesh file '" + path + "'");
    std::istringstream hs(header);
    std::string line;
    while (std::getline(hs, line))
        std::fprintf(file, "# %s\n", line.c_str());
    for (int i = 0; i < mesh.getNumVertices(); ++i)
        std::fprintf(file, "v %.10f %.10f %.10f\n", mesh.vertices_m(0, i), mesh.vertices_m(1, i),
                     mesh.vertices_m(2, i));
    for (int t = 0; t < mesh.getNumTriangles(); ++t)
        std::fprintf(file, "f %d %d %d\n", mesh.triangles(0, t) + 1, mesh.triangles(1, t) + 1,
                     mesh.triangles(2, t) + 1);
    const bool ok = std::ferror(file) == 0;
    if (std::fclose(file) != 0 || !ok)
        throw Error("Error while writing mesh file '" + path + "'");
}

}  // namespace shellmuscle
