#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/VtpWriter.h>
#include <shellmuscle/io/XmlEscape.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace shellmuscle {

namespace {

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    if (!out)
        throw Error("Cannot open '" + path + "' for writing");
    out << text;
    out.close();
    if (!out)
        throw Error("Writing '" + path + "' failed");
}

}  // namespace

VtpWriter::VtpWriter(const TriangleMesh& mesh) : m_mesh(mesh) {
    if (!mesh.vertices_m.allFinite())
        throw Error("VtpWriter: mesh '" + mesh.source + "' has non-finite vertex coordinates");
    if (mesh.getNumTriangles() > 0 &&
        (mesh.triangles.minCoeff() < 0 || mesh.triangles.maxCoeff() >= mesh.getNumVertices())) {
        throw Error("VtpWriter: mesh '" + mesh.source + "' has vertex indices out of range");
    }
}

VtpWriter& VtpWriter::addField(std::vector<Field>& fields, const std::string& kind,
                               const std::string& name, const double* data, int components,
                               Eigen::Index entries, Eigen::Index expected) {
    const std::string where =
        "VtpWriter (mesh '" + m_mesh.source + "'): " + kind + " field '" + name + "': ";
    if (name.empty())
        throw Error(where + "the name is empty");
    for (const auto& f : fields) {
        if (f.name == name)
            throw Error(where + "a field of that name was already added");
    }
    if (entries != expected) {
        throw Error(where + "has " + std::to_string(entries) + " entries, expected " +
                    std::to_string(expected));
    }
    Field field{name, components, std::vector<double>(data, data + components * entries)};
    for (size_t i = 0; i < field.values.size(); ++i) {
        if (!std::isfinite(field.values[i]))
            throw Error(where + "entry " + std::to_string(i / components) + " is not finite");
    }
    fields.push_back(std::move(field));
    return *this;
}

VtpWriter& VtpWriter::addPointScalars(const std::string& name, const Eigen::VectorXd& values) {
    return addField(m_pointFields, "point", name, values.data(), 1, values.size(),
                    m_mesh.getNumVertices());
}

VtpWriter& VtpWriter::addPointVectors(const std::string& name, const Eigen::Matrix3Xd& values) {
    return addField(m_pointFields, "point", name, values.data(), 3, values.cols(),
                    m_mesh.getNumVertices());
}

VtpWriter& VtpWriter::addCellScalars(const std::string& name, const Eigen::VectorXd& values) {
    return addField(m_cellFields, "cell", name, values.data(), 1, values.size(),
                    m_mesh.getNumTriangles());
}

VtpWriter& VtpWriter::addCellVectors(const std::string& name, const Eigen::Matrix3Xd& values) {
    return addField(m_cellFields, "cell", name, values.data(), 3, values.cols(),
                    m_mesh.getNumTriangles());
}

std::string VtpWriter::toString() const {
    std::ostringstream out;
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    const int nv = m_mesh.getNumVertices(), nt = m_mesh.getNumTriangles();
    // "--" may not appear inside an XML comment.
    std::string comment = escapeXml(m_mesh.source);
    for (size_t i = comment.find("--"); i != std::string::npos; i = comment.find("--"))
        comment.replace(i, 2, "- -");
    auto writeFields = [&out](const char* tag, const std::vector<Field>& fields) {
        out << "      <" << tag;
        for (const auto& f : fields) {
            if (f.components == 1) {
                out << " Scalars=\"" << escapeXml(f.name) << "\"";
                break;
            }
        }
        for (const auto& f : fields) {
            if (f.components == 3) {
                out << " Vectors=\"" << escapeXml(f.name) << "\"";
                break;
            }
        }
        out << ">\n";
        for (const auto& f : fields) {
            out << "        <DataArray type=\"Float64\" Name=\"" << escapeXml(f.name)
                << "\" NumberOfComponents=\"" << f.components << "\" format=\"ascii\">\n";
            for (size_t i = 0; i < f.values.size(); ++i)
                out << (i % (3 * f.components) == 0 ? "          " : " ") << f.values[i]
                    << ((i + 1) % (3 * f.components) == 0 || i + 1 == f.values.size() ? "\n" : "");
            out << "        </DataArray>\n";
        }
        out << "      </" << tag << ">\n";
    };
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <!-- " << comment << " -->\n"
        << "  <PolyData>\n"
        << "    <Piece NumberOfPoints=\"" << nv << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\""
        << " NumberOfStrips=\"0\" NumberOfPolys=\"" << nt << "\">\n";
    writeFields("PointData", m_pointFields);
    writeFields("CellData", m_cellFields);
    out << "      <Points>\n"
        << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (int k = 0; k < nv; ++k) {
        out << "          " << m_mesh.vertices_m(0, k) << " " << m_mesh.vertices_m(1, k) << " "
            << m_mesh.vertices_m(2, k) << "\n";
    }
    out << "        </DataArray>\n"
        << "      </Points>\n"
        << "      <Polys>\n"
        << "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
    for (int t = 0; t < nt; ++t) {
        out << "          " << m_mesh.triangles(0, t) << " " << m_mesh.triangles(1, t) << " "
            << m_mesh.triangles(2, t) << "\n";
    }
    out << "        </DataArray>\n"
        << "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
    for (int t = 0; t < nt; ++t)
        out << (t % 10 == 0 ? "          " : " ") << 3 * (t + 1)
            << ((t + 1) % 10 == 0 || t + 1 == nt ? "\n" : "");
    out << "        </DataArray>\n"
        << "      </Polys>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "</VTKFile>\n";
    return out.str();
}

void VtpWriter::write(const std::string& path) const {
    writeFile(path, toString());
}

void VtpWriter::writeCollection(const std::string& pvdPath,
                                const std::vector<std::pair<double, std::string>>& timeAndFile) {
    std::ostringstream out;
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const auto& [time, file] : timeAndFile) {
        if (!std::isfinite(time))
            throw Error("VtpWriter::writeCollection '" + pvdPath + "': time of '" + file +
                        "' is not finite");
        out << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\""
            << escapeXml(file) << "\"/>\n";
    }
    out << "  </Collection>\n"
        << "</VTKFile>\n";
    writeFile(pvdPath, out.str());
}

}  // namespace shellmuscle
