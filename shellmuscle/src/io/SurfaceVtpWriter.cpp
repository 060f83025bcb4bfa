#include <shellmuscle/Error.h>
#include <shellmuscle/io/PolyDataVtpWriter.h>
#include <shellmuscle/io/SurfaceVtpWriter.h>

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

Eigen::Matrix3Xi SurfaceVtpWriter::calcGridTriangles(int numPointsU, int numPointsV) {
    Eigen::Matrix3Xi triangles(3, 2 * (numPointsU - 1) * (numPointsV - 1));
    // Two counter-clockwise triangles per cell (in (u, v)), so the normals follow x_u x x_v.
    int t = 0;
    for (int j = 0; j + 1 < numPointsV; ++j) {
        for (int i = 0; i + 1 < numPointsU; ++i) {
            const int a = i + numPointsU * j, b = a + 1, c = a + numPointsU + 1, d = a + numPointsU;
            triangles.col(t++) = Eigen::Vector3i(a, b, c);
            triangles.col(t++) = Eigen::Vector3i(a, c, d);
        }
    }
    return triangles;
}

void SurfaceVtpWriter::write(const std::string& path, const Eigen::Matrix3Xd& controlPoints) const {
    if (controlPoints.cols() != m_surface.getNumControlPoints())
        throw Error("SurfaceVtpWriter: " + std::to_string(controlPoints.cols()) +
                    " control points given for a surface with " +
                    std::to_string(m_surface.getNumControlPoints()) + " (writing " + path + ")");
    // Evaluate everything first, so that a bad field leaves no half-written file.
    const int numPoints = getNumPoints();
    Eigen::Matrix3Xd points(3, numPoints);
    SurfaceBasisValues basis;
    for (int j = 0; j < m_numV; ++j) {
        for (int i = 0; i < m_numU; ++i) {
            const Eigen::Vector2d uv = getParameters(i, j);
            m_surface.calcBasis(uv[0], uv[1], basis);
            Eigen::Vector3d x = Eigen::Vector3d::Zero();
            for (int c = 0; c < basis.count; ++c)
                x += basis.values(0, c) * controlPoints.col(basis.controlPoint[c]);
            if (!x.allFinite())
                throw Error("SurfaceVtpWriter: control points are not finite (writing " + path +
                            ")");
            points.col(i + m_numU * j) = x;
        }
    }
    PolyDataVtpWriter file("SurfaceVtpWriter");
    // 12 digits for points and 10 for fields: a plotted surface needs no exact round trip, and
    // the files stay smaller.
    file.setPrecision(12, 10).setPoints(points).setTriangles(calcGridTriangles(m_numU, m_numV));
    for (const Field& field : m_fields) {
        Eigen::Matrix3Xd values = Eigen::Matrix3Xd::Zero(3, numPoints);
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
                values.col(i + m_numU * j) = value;
            }
        }
        if (field.scalar)
            file.addPointScalars(field.name, values.row(0).transpose());
        else
            file.addPointVectors(field.name, values);
    }
    file.write(path);
}

}  // namespace shellmuscle
