#pragma once
/// @file
/// The one writer of VTK XML PolyData files (.vtp, ASCII): points, line and polygon cells, named
/// point and cell fields. The surface, mesh and scene writers are thin users of it.

#include <Eigen/Core>

#include <iosfwd>
#include <string>
#include <vector>

namespace shellmuscle {

/// One PolyData piece written as ASCII VTK XML: points (3 x N, m), optional lines (polylines)
/// and polygons (triangles or any other size) given by connectivity and offsets as VTK stores
/// them, and named fields of one value (scalars) or three (vectors) per point or per cell. Cells
/// are numbered as VTK does: the lines first, then the polygons. The first scalar and vector field
/// of each kind are marked active (`Scalars`, `Vectors`) so that ParaView colours by them.
///
/// Set the points first, then the cells, then the fields; every call checks its input and throws
/// shellmuscle::Error with a message that starts with the context given at construction.
class PolyDataVtpWriter {
public:
    /// @param context  names what is written in error messages, e.g. "VtpWriter (mesh 'scapula')"
    explicit PolyDataVtpWriter(std::string context);

    /// The points (m). @throws shellmuscle::Error if a coordinate is not finite
    PolyDataVtpWriter& setPoints(const Eigen::Matrix3Xd& points);
    /// Triangles as polygons, column t = the point indices of triangle t.
    /// @throws shellmuscle::Error if an index is not a point
    PolyDataVtpWriter& setTriangles(const Eigen::Matrix3Xi& triangles);
    /// Polygons: cell c has the point indices connectivity[offsets[c-1] .. offsets[c]) (with
    /// offsets[-1] = 0). @throws shellmuscle::Error if an index is not a point or the offsets do
    /// not increase to the end of the connectivity
    PolyDataVtpWriter& setPolys(std::vector<int> connectivity, std::vector<int> offsets);
    /// Polylines, stored as setPolys stores polygons. @throws as setPolys
    PolyDataVtpWriter& setLines(std::vector<int> connectivity, std::vector<int> offsets);
    /// A comment written into the file's header (escaped; "--" is broken up as XML requires).
    PolyDataVtpWriter& setComment(const std::string& comment);
    /// Significant digits of the point coordinates and of the field values (1..17); the default
    /// 17 reads back the same doubles.
    PolyDataVtpWriter& setPrecision(int pointDigits, int fieldDigits);

    /// One value per point. @throws shellmuscle::Error on a size mismatch, a duplicate or empty
    /// name, or a non-finite value (naming the entry)
    PolyDataVtpWriter& addPointScalars(const std::string& name, const Eigen::VectorXd& values);
    /// One 3-vector per point (column k for point k). @throws as addPointScalars
    PolyDataVtpWriter& addPointVectors(const std::string& name, const Eigen::Matrix3Xd& values);
    /// One value per cell. @throws as addPointScalars
    PolyDataVtpWriter& addCellScalars(const std::string& name, const Eigen::VectorXd& values);
    /// One 3-vector per cell. @throws as addPointScalars
    PolyDataVtpWriter& addCellVectors(const std::string& name, const Eigen::Matrix3Xd& values);

    int getNumPoints() const { return static_cast<int>(m_points.cols()); }
    int getNumLines() const { return static_cast<int>(m_lines.offsets.size()); }
    int getNumPolys() const { return static_cast<int>(m_polys.offsets.size()); }
    int getNumCells() const { return getNumLines() + getNumPolys(); }

    /// The whole file as text.
    std::string toString() const;
    /// Writes the file (the parent folder must exist).
    /// @throws shellmuscle::Error naming the path if it cannot be written
    void write(const std::string& path) const;

private:
    struct Cells {
        std::vector<int> connectivity, offsets;
    };
    struct Field {
        std::string name;
        int components;
        std::vector<double> values;  // components per entry, entry after entry
    };
    Cells makeCells(const char* kind, std::vector<int> connectivity,
                    std::vector<int> offsets) const;
    void writeFields(std::ostream& out, const char* tag, const std::vector<Field>& fields) const;
    PolyDataVtpWriter& addField(std::vector<Field>& fields, const std::string& kind,
                                const std::string& name, const double* data, int components,
                                Eigen::Index entries, Eigen::Index expected);

    std::string m_context;
    std::string m_comment;
    int m_pointDigits = 17, m_fieldDigits = 17;
    Eigen::Matrix3Xd m_points;
    Cells m_lines, m_polys;
    std::vector<Field> m_pointFields, m_cellFields;
};

}  // namespace shellmuscle
