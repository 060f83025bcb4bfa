#include <shellmuscle/Error.h>
#include <shellmuscle/io/SurfaceVtpWriter.h>
#include <shellmuscle/io/XmlEscape.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace shellmuscle {

SurfaceVtpWriter::SurfaceVtpWriter(BSplineSurface surface, int numPointsU, int numPointsV)
    : m_surface(std::move(surface)), m_numU(numPointsU), m_numV(numPointsV) {
    if (numPointsU < 2 || numPointsV < 2)
        throw Error("SurfaceVtpWriter: at least 2 x 2 grid points are needed, got " +
                    std::to_string(numPointsU) + " x " + std::to_string(numPointsV));
}

Eigen::Vector2d SurfaceVtpWriter::getParameters(int i, int j) const {
    const KnotVector& ku = m_surface.getKnotsU();
    const KnotVector& kv = m_surface.getKnotsV();
    const double s = static_cast<double>(i) / (m_numU - 1);
    const double t = static_cast<double>(j) / (m_numV - 1);
    return Eigen::Vector2d(ku.getDomainStart() + s * (ku.getDomainEnd() - ku.getDomainStart()),
                           kv.getDomainStart() + t * (kv.getDomainEnd() - kv.getDomainStart()));
}

void SurfaceVtpWriter::checkName(const std::string& name) const {
    if (name.empty())
        throw Error("SurfaceVtpWriter: a field needs a name");
    for (const Field& f : m_fields)
        if (f.name == name)
            throw Error("SurfaceVtpWriter: field '" + name + "' is already defined");
}

void SurfaceVtpWriter::addScalarField(const std::string& name, ScalarField field) {
    checkName(name);
    if (!field)
        throw Error("SurfaceVtpWriter: field '" + name + "' is empty");
    m_fields.push_back({name, std::move(field), nullptr});
}

void SurfaceVtpWriter::addVectorField(const std::string& name, VectorField field) {
    checkName(name);
    if (!field)
        throw Error("SurfaceVtpWriter: field '" + name + "' is empty");
    m_fields.push_back({name, nullptr, std::move(field)});
}

void SurfaceVtpWriter::clearFields() {
    m_fields.clear();
}

void SurfaceVtpWriter::write(const std::string& path, const Eigen::Matrix3Xd& controlPoints) const {
    if (controlPoints.cols() != m_surface.getNumControlPoints())
        throw Error("SurfaceVtpWriter: " + std::to_string(controlPoints.cols()) +
                    " control points given for a surface with " +
                    std::to_string(m_surface.getNumControlPoints()) + " (writing " + path + ")");
    // Evaluate everything first, so that a bad field leaves no half-written file.
    const int numPoints = getNumPoints();
    std::ostringstream points, data;
    points << std::setprecision(12);
    data << std::setprecision(10);
    SurfaceBasisValues basis;
    for (int j = 0; j < m_numV; ++j) {
        for (int i = 0; i < m_numU; ++i) {
            const Eigen::Vector2d uv = getParameters(i, j);
            m_surface.evaluateBasis(uv[0], uv[1], basis);
            Eigen::Vector3d x = Eigen::Vector3d::Zero();
            for (int c = 0; c < basis.count; ++c)
                x += basis.values(0, c) * controlPoints.col(basis.controlPoint[c]);
            if (!x.allFinite())
                throw Error("SurfaceVtpWriter: control points are not finite (writing " + path +
                            ")");
            points << x[0] << " " << x[1] << " " << x[2] << "\n";
        }
    }
    for (const Field& field : m_fields) {
        const int components = field.scalar ? 1 : 3;
        data << "        <DataArray type=\"Float64\" Name=\"" << escapeXml(field.name)
             << "\" NumberOfComponents=\"" << components << "\" format=\"ascii\">\n";
        for (int j = 0; j < m_numV; ++j) {
            for (int i = 0; i < m_numU; ++i) {
                const Eigen::Vector2d uv = getParameters(i, j);
                Eigen::Vector3d value(0, 0, 0);
                if (field.scalar)
                    value[0] = field.scalar(uv[0], uv[1]);
                else
                    value = field.vector(uv[0], uv[1]);
                if (!value.allFinite()) {
                    std::ostringstream where;
                    where << "(u, v) = (" << uv[0] << ", " << uv[1] << ")";
                    throw Error("SurfaceVtpWriter: field '" + field.name + "' is not finite at " +
                                where.str() + " (writing " + path + ")");
                }
                if (field.scalar)
                    data << value[0] << "\n";
                else
                    data << value[0] << " " << value[1] << " " << value[2] << "\n";
            }
        }
        data << "        </DataArray>\n";
    }

    std::ofstream out(path);
    if (!out)
        throw Error("SurfaceVtpWriter: cannot open " + path + " for writing");
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <PolyData>\n"
        << "    <Piece NumberOfPoints=\"" << numPoints << "\" NumberOfVerts=\"0\" "
        << "NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << getNumTriangles()
        << "\">\n"
        << "      <PointData>\n"
        << data.str() << "      </PointData>\n"
        << "      <Points>\n"
        << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
        << points.str() << "        </DataArray>\n"
        << "      </Points>\n"
        << "      <Polys>\n"
        << "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
    // Two counter-clockwise triangles per cell (in (u, v)), so the normals follow x_u x x_v.
    for (int j = 0; j + 1 < m_numV; ++j) {
        for (int i = 0; i + 1 < m_numU; ++i) {
            const int a = i + m_numU * j, b = a + 1, c = a + m_numU + 1, d = a + m_numU;
            out << a << " " << b << " " << c << "\n" << a << " " << c << " " << d << "\n";
        }
    }
    out << "        </DataArray>\n"
        << "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
    for (int k = 1; k <= getNumTriangles(); ++k)
        out << 3 * k << (k % 16 == 0 ? "\n" : " ");
    out << "\n        </DataArray>\n"
        << "      </Polys>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "</VTKFile>\n";
    out.close();
    if (!out)
        throw Error("SurfaceVtpWriter: writing " + path + " failed");
}

}  // namespace shellmuscle
