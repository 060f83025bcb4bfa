#include <shellmuscle/Error.h>
#include <shellmuscle/io/PolyDataVtpWriter.h>
#include <shellmuscle/io/XmlEscape.h>

#include "io/TextFile.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace shellmuscle {

PolyDataVtpWriter::PolyDataVtpWriter(std::string context) : m_context(std::move(context)) {}

PolyDataVtpWriter& PolyDataVtpWriter::setPoints(const Eigen::Matrix3Xd& points) {
    for (Eigen::Index k = 0; k < points.cols(); ++k)
        if (!points.col(k).allFinite())
            throw Error(m_context + ": point " + std::to_string(k) + " is not finite");
    m_points = points;
    return *this;
}

PolyDataVtpWriter::Cells PolyDataVtpWriter::makeCells(const char* kind,
                                                      std::vector<int> connectivity,
                                                      std::vector<int> offsets) const {
    const std::string where = m_context + ": " + kind + ": ";
    int previous = 0;
    for (size_t c = 0; c < offsets.size(); ++c) {
        if (offsets[c] <= previous)
            throw Error(where + "offset " + std::to_string(c) + " does not increase");
        previous = offsets[c];
    }
    if (static_cast<size_t>(previous) != connectivity.size())
        throw Error(where + "the offsets end at " + std::to_string(previous) + ", the " +
                    std::to_string(connectivity.size()) + " indices do not");
    for (int i : connectivity)
        if (i < 0 || i >= getNumPoints())
            throw Error(where + "point index " + std::to_string(i) + " is not one of the " +
                        std::to_string(getNumPoints()) + " points");
    return {std::move(connectivity), std::move(offsets)};
}

PolyDataVtpWriter& PolyDataVtpWriter::setTriangles(const Eigen::Matrix3Xi& triangles) {
    std::vector<int> offsets(triangles.cols());
    for (size_t t = 0; t < offsets.size(); ++t)
        offsets[t] = 3 * static_cast<int>(t + 1);
    return setPolys(std::vector<int>(triangles.data(), triangles.data() + triangles.size()),
                    std::move(offsets));
}

PolyDataVtpWriter& PolyDataVtpWriter::setPolys(std::vector<int> connectivity,
                                               std::vector<int> offsets) {
    m_polys = makeCells("polygons", std::move(connectivity), std::move(offsets));
    return *this;
}

PolyDataVtpWriter& PolyDataVtpWriter::setLines(std::vector<int> connectivity,
                                               std::vector<int> offsets) {
    m_lines = makeCells("lines", std::move(connectivity), std::move(offsets));
    return *this;
}

PolyDataVtpWriter& PolyDataVtpWriter::setComment(const std::string& comment) {
    m_comment = escapeXml(comment);
    for (size_t i = m_comment.find("--"); i != std::string::npos; i = m_comment.find("--"))
        m_comment.replace(i, 2, "- -");
    return *this;
}

PolyDataVtpWriter& PolyDataVtpWriter::setPrecision(int pointDigits, int fieldDigits) {
    if (pointDigits < 1 || pointDigits > 17 || fieldDigits < 1 || fieldDigits > 17)
        throw Error(m_context + ": precision must be 1 to 17 digits");
    m_pointDigits = pointDigits;
    m_fieldDigits = fieldDigits;
    return *this;
}

PolyDataVtpWriter& PolyDataVtpWriter::addField(std::vector<Field>& fields, const std::string& kind,
                                               const std::string& name, const double* data,
                                               int components, Eigen::Index entries,
                                               Eigen::Index expected) {
    const std::string where = m_context + ": " + kind + " field '" + name + "': ";
    if (name.empty())
        throw Error(where + "the name is empty");
    for (const Field& f : fields)
        if (f.name == name)
            throw Error(where + "a field of that name was already added");
    if (entries != expected)
        throw Error(where + "has " + std::to_string(entries) + " entries, expected " +
                    std::to_string(expected));
    Field field{name, components, std::vector<double>(data, data + components * entries)};
    for (size_t i = 0; i < field.values.size(); ++i)
        if (!std::isfinite(field.values[i]))
            throw Error(where + "entry " + std::to_string(i / components) + " is not finite");
    fields.push_back(std::move(field));
    return *this;
}

PolyDataVtpWriter& PolyDataVtpWriter::addPointScalars(const std::string& name,
                                                      const Eigen::VectorXd& values) {
    return addField(m_pointFields, "point", name, values.data(), 1, values.size(), getNumPoints());
}

PolyDataVtpWriter& PolyDataVtpWriter::addPointVectors(const std::string& name,
                                                      const Eigen::Matrix3Xd& values) {
    return addField(m_pointFields, "point", name, values.data(), 3, values.cols(), getNumPoints());
}

PolyDataVtpWriter& PolyDataVtpWriter::addCellScalars(const std::string& name,
                                                     const Eigen::VectorXd& values) {
    return addField(m_cellFields, "cell", name, values.data(), 1, values.size(), getNumCells());
}

PolyDataVtpWriter& PolyDataVtpWriter::addCellVectors(const std::string& name,
                                                     const Eigen::Matrix3Xd& values) {
    return addField(m_cellFields, "cell", name, values.data(), 3, values.cols(), getNumCells());
}

namespace {

// A cell block (<Lines> or <Polys>): one cell a line, then the offsets ten a line.
void writeCells(std::ostream& out, const char* tag, const std::vector<int>& connectivity,
                const std::vector<int>& offsets) {
    out << "      <" << tag << ">\n"
        << "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
    size_t begin = 0;
    for (int end : offsets) {
        out << "         ";
        for (size_t i = begin; i < static_cast<size_t>(end); ++i)
            out << " " << connectivity[i];
        out << "\n";
        begin = end;
    }
    out << "        </DataArray>\n"
        << "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
    for (size_t c = 0; c < offsets.size(); ++c)
        out << (c % 10 == 0 ? "          " : " ") << offsets[c]
            << ((c + 1) % 10 == 0 || c + 1 == offsets.size() ? "\n" : "");
    out << "        </DataArray>\n"
        << "      </" << tag << ">\n";
}

}  // namespace

// The fields of one kind, three entries a line; the first scalar and vector fields are active.
void PolyDataVtpWriter::writeFields(std::ostream& out, const char* tag,
                                    const std::vector<Field>& fields) const {
    out << "      <" << tag;
    for (int wanted : {1, 3}) {
        for (const Field& f : fields) {
            if (f.components == wanted) {
                out << (wanted == 1 ? " Scalars=\"" : " Vectors=\"") << escapeXml(f.name) << "\"";
                break;
            }
        }
    }
    out << ">\n" << std::setprecision(m_fieldDigits);
    for (const Field& f : fields) {
        const size_t perLine = 3 * f.components;
        out << "        <DataArray type=\"Float64\" Name=\"" << escapeXml(f.name)
            << "\" NumberOfComponents=\"" << f.components << "\" format=\"ascii\">\n";
        for (size_t i = 0; i < f.values.size(); ++i)
            out << (i % perLine == 0 ? "          " : " ") << f.values[i]
                << ((i + 1) % perLine == 0 || i + 1 == f.values.size() ? "\n" : "");
        out << "        </DataArray>\n";
    }
    out << "      </" << tag << ">\n";
}

std::string PolyDataVtpWriter::toString() const {
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    if (!m_comment.empty())
        out << "  <!-- " << m_comment << " -->\n";
    out << "  <PolyData>\n"
        << "    <Piece NumberOfPoints=\"" << getNumPoints() << "\" NumberOfVerts=\"0\""
        << " NumberOfLines=\"" << getNumLines() << "\" NumberOfStrips=\"0\" NumberOfPolys=\""
        << getNumPolys() << "\">\n";
    writeFields(out, "PointData", m_pointFields);
    writeFields(out, "CellData", m_cellFields);
    out << "      <Points>\n"
        << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
        << std::setprecision(m_pointDigits);
    for (Eigen::Index k = 0; k < m_points.cols(); ++k)
        out << "          " << m_points(0, k) << " " << m_points(1, k) << " " << m_points(2, k)
            << "\n";
    out << "        </DataArray>\n"
        << "      </Points>\n";
    if (getNumLines() > 0)
        writeCells(out, "Lines", m_lines.connectivity, m_lines.offsets);
    if (getNumPolys() > 0 || getNumLines() == 0)
        writeCells(out, "Polys", m_polys.connectivity, m_polys.offsets);
    out << "    </Piece>\n"
        << "  </PolyData>\n"
        << "</VTKFile>\n";
    return out.str();
}

void PolyDataVtpWriter::write(const std::string& path) const {
    io::writeTextFile(path, toString(), m_context);
}

}  // namespace shellmuscle
