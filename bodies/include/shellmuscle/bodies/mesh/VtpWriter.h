#pragma once
/// @file
/// Writes triangle meshes with point and cell fields as VTK XML PolyData (.vtp, ASCII), and
/// ParaView collections (.pvd) that make a time series of them.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>
#include <shellmuscle/io/PolyDataVtpWriter.h>

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

/// A .vtp file of one triangle mesh with optional named fields: scalars (one value) or vectors
/// (three components) per point or per triangle (cell); the mesh's source goes into a comment.
/// The adapter of a TriangleMesh to PolyDataVtpWriter: coordinates and field values are written
/// with 17 significant digits, so a reader gets the doubles back exactly.
///
/// Typical use, once per frame: VtpWriter(mesh).addPointScalars("activation", a).write(path).
class VtpWriter {
public:
    /// Copies the mesh.
    /// @throws shellmuscle::Error if a vertex is not finite or a triangle index is out of range
    explicit VtpWriter(const TriangleMesh& mesh);

    /// One value per vertex. @throws shellmuscle::Error on a size mismatch, a duplicate or empty
    /// name, or a non-finite value
    VtpWriter& addPointScalars(const std::string& name, const Eigen::VectorXd& values);
    /// One 3-vector per vertex (column k for vertex k). @throws as addPointScalars
    VtpWriter& addPointVectors(const std::string& name, const Eigen::Matrix3Xd& values);
    /// One value per triangle. @throws as addPointScalars
    VtpWriter& addCellScalars(const std::string& name, const Eigen::VectorXd& values);
    /// One 3-vector per triangle. @throws as addPointScalars
    VtpWriter& addCellVectors(const std::string& name, const Eigen::Matrix3Xd& values);

    /// The whole file as text.
    std::string toString() const;
    /// Writes the file (parent directory must exist). @throws shellmuscle::Error naming the path
    /// if it cannot be written
    void write(const std::string& path) const;

    /// Writes a ParaView collection listing (time (s), .vtp file) pairs; file names are written
    /// as given, so make them relative to the .pvd's directory.
    /// @throws shellmuscle::Error naming the path if it cannot be written
    static void writeCollection(const std::string& pvdPath,
                                const std::vector<std::pair<double, std::string>>& timeAndFile);

private:
    PolyDataVtpWriter m_file;
};

}  // namespace shellmuscle
