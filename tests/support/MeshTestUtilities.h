#pragma once
// Helpers shared by the mesh tests: temporary directories, writers of the mesh formats the loader
// reads, analytic signed distances and an independent inside/outside test.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>
#include "support/TempDir.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace shellmuscle::meshtest {

/// A fresh directory under the system temp dir, removed when the object goes away.
using test::TempDir;

inline void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

/// OBJ with vertex coordinates multiplied by `scale` (e.g. 1000 to write millimetres).
inline void writeObj(const std::string& path, const TriangleMesh& mesh, double scale = 1.0) {
    std::ofstream out(path);
    out.precision(17);
    out << "# written by a shellmuscle test\no mesh\n";
    for (int k = 0; k < mesh.getNumVertices(); ++k)
        out << "v " << scale * mesh.vertices_m(0, k) << " " << scale * mesh.vertices_m(1, k) << " "
            << scale * mesh.vertices_m(2, k) << "\n";
    for (int t = 0; t < mesh.getNumTriangles(); ++t)
        out << "f " << mesh.triangles(0, t) + 1 << " " << mesh.triangles(1, t) + 1 << " "
            << mesh.triangles(2, t) + 1 << "\n";
}

inline Eigen::Vector3d faceNormal(const TriangleMesh& mesh, int t) {
    const Eigen::Vector3d a = mesh.vertices_m.col(mesh.triangles(0, t));
    const Eigen::Vector3d b = mesh.vertices_m.col(mesh.triangles(1, t));
    const Eigen::Vector3d c = mesh.vertices_m.col(mesh.triangles(2, t));
    return (b - a).cross(c - a).normalized();
}

inline void writeAsciiStl(const std::string& path, const TriangleMesh& mesh, double scale = 1.0) {
    std::ofstream out(path);
    out.precision(17);
    out << "solid test\n";
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        const Eigen::Vector3d n = faceNormal(mesh, t);
        out << " facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n  outer loop\n";
        for (int c = 0; c < 3; ++c) {
            const Eigen::Vector3d p = scale * mesh.vertices_m.col(mesh.triangles(c, t));
            out << "   vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
        }
        out << "  endloop\n endfacet\n";
    }
    out << "endsolid test\n";
}

inline void writeBinaryStl(const std::string& path, const TriangleMesh& mesh, double scale = 1.0) {
    std::ofstream out(path, std::ios::binary);
    char header[80] = "binary STL written by a shellmuscle test";
    out.write(header, 80);
    const std::uint32_t count = static_cast<std::uint32_t>(mesh.getNumTriangles());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        float data[12];
        const Eigen::Vector3d n = faceNormal(mesh, t);
        for (int i = 0; i < 3; ++i)
            data[i] = static_cast<float>(n[i]);
        for (int c = 0; c < 3; ++c)
            for (int i = 0; i < 3; ++i)
                data[3 + 3 * c + i] =
                    static_cast<float>(scale * mesh.vertices_m(i, mesh.triangles(c, t)));
        out.write(reinterpret_cast<const char*>(data), sizeof(data));
        const std::uint16_t attributes = 0;
        out.write(reinterpret_cast<const char*>(&attributes), 2);
    }
}

inline void writeAsciiPly(const std::string& path, const TriangleMesh& mesh, double scale = 1.0) {
    std::ofstream out(path);
    out.precision(17);
    out << "ply\nformat ascii 1.0\ncomment shellmuscle test\nelement vertex "
        << mesh.getNumVertices()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
        << mesh.getNumTriangles() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (int k = 0; k < mesh.getNumVertices(); ++k)
        out << scale * mesh.vertices_m(0, k) << " " << scale * mesh.vertices_m(1, k) << " "
            << scale * mesh.vertices_m(2, k) << "\n";
    for (int t = 0; t < mesh.getNumTriangles(); ++t)
        out << "3 " << mesh.triangles(0, t) << " " << mesh.triangles(1, t) << " "
            << mesh.triangles(2, t) << "\n";
}

inline void writeBinaryPly(const std::string& path, const TriangleMesh& mesh) {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << mesh.getNumVertices()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
        << mesh.getNumTriangles() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (int k = 0; k < mesh.getNumVertices(); ++k)
        for (int i = 0; i < 3; ++i) {
            const float x = static_cast<float>(mesh.vertices_m(i, k));
            out.write(reinterpret_cast<const char*>(&x), 4);
        }
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        const unsigned char three = 3;
        out.write(reinterpret_cast<const char*>(&three), 1);
        for (int c = 0; c < 3; ++c) {
            const std::int32_t id = mesh.triangles(c, t);
            out.write(reinterpret_cast<const char*>(&id), 4);
        }
    }
}

/// Signed distance to an axis-aligned box centred at the origin (exact).
inline double boxSignedDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
    const Eigen::Vector3d q = p.cwiseAbs() - half;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// Generalised winding number of a closed mesh about p (1 inside, 0 outside), from the solid
/// angles of its triangles (Van Oosterom & Strackee 1983): an inside test that shares nothing
/// with the pseudo-normal sign under test.
inline double windingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
    double total = 0;
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        const Eigen::Vector3d a = mesh.vertices_m.col(mesh.triangles(0, t)) - p;
        const Eigen::Vector3d b = mesh.vertices_m.col(mesh.triangles(1, t)) - p;
        const Eigen::Vector3d c = mesh.vertices_m.col(mesh.triangles(2, t)) - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double numerator = a.dot(b.cross(c));
        const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        total += 2 * std::atan2(numerator, denominator);
    }
    return total / (4 * M_PI);
}

}  // namespace shellmuscle::meshtest
