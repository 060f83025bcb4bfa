#pragma once
/// @file
/// The isogeometric discretisation of a Kirchhoff–Love shell: reference B-spline surface,
/// elements (knot spans), Gauss–Legendre quadrature points with their precomputed basis values and
/// reference geometry, the material and per-point material parameters (Kiendl et al. 2009).

#include <shellmuscle/geometry/BSplineSurface.h>
#include <shellmuscle/material/ShellMaterial.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace shellmuscle {

/// Sides of a tensor-product patch: u = start, u = end, v = start, v = end.
enum class ShellEdge { UMin, UMax, VMin, VMax };

/// Options fixed when a ShellModel is built.
struct ShellModelOptions {
    /// Gauss points per element in u and v; 0 means degree + 1 (the usual full integration).
    int numGaussU = 0;
    int numGaussV = 0;
    /// Include bending (Kirchhoff–Love shell). False gives a pure membrane: curvatures are neither
    /// computed nor differentiated, which is several times cheaper.
    bool bending = true;
};

/// One quadrature point with its reference geometry (everything in the frame of the control
/// points, lengths in m).
struct ShellQuadraturePoint {
    int element = 0;             ///< element (knot span) the point lies in
    double u = 0, v = 0;         ///< parametric coordinates
    double weight = 0;           ///< Gauss weight in parameter space (du dv)
    double area_m2 = 0;          ///< weight * |A1 x A2|: the reference area it represents
    Eigen::Vector3d X;           ///< reference position
    Eigen::Vector3d A1, A2, A3;  ///< reference covariant base vectors and unit normal
    Eigen::Vector3d A;           ///< reference metric A_ab, Voigt [11, 22, 12]
    Eigen::Vector3d B;           ///< reference curvature B_ab = X_,ab . A3, Voigt [11, 22, 12]
};

/// Geometry, quadrature and material of one shell. The reference surface fixes the topology
/// (knots, degrees, weights); the current configuration is any set of control points of the
/// same layout. Per-point material parameters can be changed at any time (e.g. activation).
class ShellModel {
public:
    /// @param reference   reference (stress-free) surface; degree >= 2 in both directions when
    ///                    bending is on (the basis must be C1 across elements)
    /// @param material    material law, shared (stateless)
    /// @param parameters  initial material parameters of every quadrature point
    /// @throws shellmuscle::Error on degree < 2 with bending, a degenerate reference (|A1 x A2|
    ///         = 0 at a quadrature point), a null material or non-positive thickness
    ShellModel(BSplineSurface reference, std::shared_ptr<const ShellMaterial> material,
               const ShellMaterialParameters& parameters, const ShellModelOptions& options = {});

    const BSplineSurface& getReferenceSurface() const { return m_surface; }
    const Eigen::Matrix3Xd& getReferenceControlPoints() const {
        return m_surface.getControlPoints();
    }
    const ShellModelOptions& getOptions() const { return m_options; }
    bool hasBending() const { return m_options.bending; }

    int getNumControlPoints() const { return m_surface.getNumControlPoints(); }
    int getNumU() const { return m_surface.getNumU(); }
    int getNumV() const { return m_surface.getNumV(); }
    int getNumElements() const { return m_numElementsU * m_numElementsV; }
    int getNumElementsU() const { return m_numElementsU; }
    int getNumElementsV() const { return m_numElementsV; }
    /// Control points per element, (p+1)(q+1).
    int getNumElementControlPoints() const { return m_numElementControlPoints; }
    int getNumQuadraturePoints() const { return static_cast<int>(m_points.size()); }
    int getNumQuadraturePointsPerElement() const { return m_numPointsPerElement; }

    /// Control points of element e (getNumElementControlPoints() indices); the basis columns of
    /// every quadrature point of the element follow this order.
    const int* getElementControlPoints(int e) const {
        return m_elementControlPoints.data() + static_cast<size_t>(e) * m_numElementControlPoints;
    }
    /// Quadrature points of element e are firstPoint .. firstPoint + perElement - 1.
    int getElementFirstQuadraturePoint(int e) const { return e * m_numPointsPerElement; }

    const ShellQuadraturePoint& getQuadraturePoint(int q) const { return m_points[q]; }
    /// Basis values at quadrature point q: rows R, R_u, R_v, R_uu, R_uv, R_vv, one column per
    /// element control point (6 x getNumElementControlPoints()).
    Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>> getBasis(int q) const {
        return {m_basis.data() + static_cast<size_t>(q) * 6 * m_numElementControlPoints, 6,
                m_numElementControlPoints};
    }

    const ShellMaterial& getMaterial() const { return *m_material; }
    const std::shared_ptr<const ShellMaterial>& getMaterialPtr() const { return m_material; }
    void setMaterial(std::shared_ptr<const ShellMaterial> material);

    const ShellMaterialParameters& getParameters(int q) const { return m_parameters[q]; }
    ShellMaterialParameters& updParameters(int q) { return m_parameters[q]; }
    /// Sets the parameters of every quadrature point.
    void setParameters(const ShellMaterialParameters& parameters);

    /// Reference area (m^2), the sum of the quadrature areas.
    double calcReferenceArea() const;
    /// Control points of row `row` (0 = on the edge, 1 = next, ...) along an edge, in order of
    /// the parameter running along the edge.
    std::vector<int> getEdgeControlPoints(ShellEdge edge, int row = 0) const;

private:
    BSplineSurface m_surface;
    std::shared_ptr<const ShellMaterial> m_material;
    ShellModelOptions m_options;
    int m_numElementsU = 0, m_numElementsV = 0;
    int m_numElementControlPoints = 0;
    int m_numPointsPerElement = 0;
    std::vector<int> m_elementControlPoints;
    std::vector<ShellQuadraturePoint> m_points;
    std::vector<double> m_basis;
    std::vector<ShellMaterialParameters> m_parameters;
};

}  // namespace shellmuscle
