#pragma once
/// @file
/// Writes a tessellated B-spline surface with point fields as an ASCII VTK PolyData file (.vtp)
/// that ParaView opens (through PolyDataVtpWriter).

#include <shellmuscle/geometry/BSplineSurface.h>

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace shellmuscle {

/// Tessellates a surface on a uniform grid of parameters (corners included), two triangles per
/// grid cell, and writes the points of any configuration of its control points together with
/// scalar and vector fields evaluated at each grid point's (u, v).
class SurfaceVtpWriter {
public:
    using ScalarField = std::function<double(double u, double v)>;
    using VectorField = std::function<Eigen::Vector3d(double u, double v)>;

    /// @param surface     the surface whose basis is tessellated (copied)
    /// @param numPointsU  grid points along u (>= 2), likewise numPointsV
    /// @throws shellmuscle::Error if a count is below 2
    SurfaceVtpWriter(BSplineSurface surface, int numPointsU, int numPointsV);

    int getNumPoints() const { return m_numU * m_numV; }
    int getNumTriangles() const { return 2 * (m_numU - 1) * (m_numV - 1); }
    /// Parameters (u, v) of grid point i + numPointsU * j.
    Eigen::Vector2d getParameters(int i, int j) const;

    /// Adds a point field evaluated at every grid point when writing (names must be unique).
    /// @throws shellmuscle::Error if the name is empty or taken
    void addScalarField(const std::string& name, ScalarField field);
    void addVectorField(const std::string& name, VectorField field);
    void clearFields();

    /// Writes the surface with the given control points (3 x N, same layout as the surface's).
    /// @throws shellmuscle::Error if the file cannot be written, the control points do not match
    /// or a field is not finite somewhere (naming the field and (u, v))
    void write(const std::string& path, const Eigen::Matrix3Xd& controlPoints) const;
    /// Writes the surface's own control points.
    void write(const std::string& path) const { write(path, m_surface.getControlPoints()); }

    /// The triangles of a numPointsU x numPointsV grid of points (point i + numPointsU * j), two
    /// per grid cell, counter-clockwise in (u, v) so that their normals follow x_u x x_v.
    static Eigen::Matrix3Xi calcGridTriangles(int numPointsU, int numPointsV);

private:
    struct Field {
        std::string name;
        ScalarField scalar;
        VectorField vector;
    };
    void checkName(const std::string& name) const;

    BSplineSurface m_surface;
    int m_numU, m_numV;
    std::vector<Field> m_fields;
};

}  // namespace shellmuscle
