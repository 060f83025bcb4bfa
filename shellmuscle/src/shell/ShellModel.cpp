#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/GaussLegendreRule.h>
#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace shellmuscle {

namespace {
void checkParameters(const ShellMaterialParameters& p, const char* where) {
    if (!(p.thickness_m > 0) || !std::isfinite(p.thickness_m))
        throw Error(std::string(where) + ": the thickness must be positive, got " +
                    std::to_string(p.thickness_m) + " m");
}
}  // namespace

ShellModel::ShellModel(BSplineSurface reference, std::shared_ptr<const ShellMaterial> material,
                       const ShellMaterialParameters& parameters, const ShellModelOptions& options)
    : m_surface(std::move(reference)), m_material(std::move(material)), m_options(options) {
    if (!m_material)
        throw Error("ShellModel: no material given");
    checkParameters(parameters, "ShellModel");
    const int p = m_surface.getDegreeU(), q = m_surface.getDegreeV();
    if (m_options.bending && (p < 2 || q < 2))
        throw Error(
            "ShellModel: a Kirchhoff-Love shell with bending needs degree >= 2 in u and v "
            "(C1 continuity), the surface has degrees (" +
            std::to_string(p) + ", " + std::to_string(q) +
            "); elevate the degree or use a membrane (ShellModelOptions::bending = false)");
    const int numGaussU = m_options.numGaussU > 0 ? m_options.numGaussU : p + 1;
    const int numGaussV = m_options.numGaussV > 0 ? m_options.numGaussV : q + 1;
    const GaussLegendreRule ruleU(numGaussU), ruleV(numGaussV);

    const std::vector<double> breaksU = m_surface.getKnotsU().getBreakpoints();
    const std::vector<double> breaksV = m_surface.getKnotsV().getBreakpoints();
    m_numElementsU = static_cast<int>(breaksU.size()) - 1;
    m_numElementsV = static_cast<int>(breaksV.size()) - 1;
    m_numElementControlPoints = (p + 1) * (q + 1);
    m_numPointsPerElement = numGaussU * numGaussV;
    const int numElements = getNumElements();
    const int nE = m_numElementControlPoints;
    m_elementControlPoints.resize(static_cast<size_t>(numElements) * nE);
    m_points.resize(static_cast<size_t>(numElements) * m_numPointsPerElement);
    m_basis.resize(m_points.size() * 6 * nE);

    const Eigen::Matrix3Xd& P = m_surface.getControlPoints();
    SurfaceBasisValues values;
    for (int ev = 0; ev < m_numElementsV; ++ev) {
        for (int eu = 0; eu < m_numElementsU; ++eu) {
            const int e = eu + m_numElementsU * ev;
            int* connectivity = m_elementControlPoints.data() + static_cast<size_t>(e) * nE;
            for (int gv = 0; gv < numGaussV; ++gv) {
                for (int gu = 0; gu < numGaussU; ++gu) {
                    const int qi = e * m_numPointsPerElement + gu + numGaussU * gv;
                    ShellQuadraturePoint& point = m_points[qi];
                    point.element = e;
                    point.u = ruleU.getNode(gu, breaksU[eu], breaksU[eu + 1]);
                    point.v = ruleV.getNode(gv, breaksV[ev], breaksV[ev + 1]);
                    point.weight = ruleU.getWeight(gu, breaksU[eu], breaksU[eu + 1]) *
                                   ruleV.getWeight(gv, breaksV[ev], breaksV[ev + 1]);
                    m_surface.calcBasis(point.u, point.v, values);
                    if (values.count != nE)
                        throw Error("ShellModel: unexpected basis support size");
                    if (gu == 0 && gv == 0) {
                        for (int c = 0; c < nE; ++c)
                            connectivity[c] = values.controlPoint[c];
                    } else {
                        for (int c = 0; c < nE; ++c)
                            if (connectivity[c] != values.controlPoint[c])
                                throw Error("ShellModel: quadrature points of element " +
                                            std::to_string(e) + " lie in different knot spans");
                    }
                    double* basis = m_basis.data() + static_cast<size_t>(qi) * 6 * nE;
                    Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic>>(basis, 6, nE) =
                        values.values.leftCols(nE);

                    // Reference geometry from the same basis values the solver uses.
                    Eigen::Vector3d X = Eigen::Vector3d::Zero(), Xu = X, Xv = X, Xuu = X, Xuv = X,
                                    Xvv = X;
                    for (int c = 0; c < nE; ++c) {
                        const Eigen::Vector3d Pk = P.col(connectivity[c]);
                        X += values.values(0, c) * Pk;
                        Xu += values.values(1, c) * Pk;
                        Xv += values.values(2, c) * Pk;
                        Xuu += values.values(3, c) * Pk;
                        Xuv += values.values(4, c) * Pk;
                        Xvv += values.values(5, c) * Pk;
                    }
                    const Eigen::Vector3d normal = Xu.cross(Xv);
                    const double J = normal.norm();
                    if (!(J > 0) || !std::isfinite(J))
                        throw Error(
                            "ShellModel: the reference surface is degenerate "
                            "(|A1 x A2| = " +
                            std::to_string(J) + ") at quadrature point (u, v) = (" +
                            std::to_string(point.u) + ", " + std::to_string(point.v) + ")");
                    point.X = X;
                    point.A1 = Xu;
                    point.A2 = Xv;
                    point.A3 = normal / J;
                    point.area_m2 = point.weight * J;
                    point.A = Eigen::Vector3d(Xu.dot(Xu), Xv.dot(Xv), Xu.dot(Xv));
                    point.B =
                        Eigen::Vector3d(Xuu.dot(point.A3), Xvv.dot(point.A3), Xuv.dot(point.A3));
                }
            }
        }
    }
    m_parameters.assign(m_points.size(), parameters);
}

void ShellModel::setMaterial(std::shared_ptr<const ShellMaterial> material) {
    if (!material)
        throw Error("ShellModel::setMaterial: no material given");
    m_material = std::move(material);
}

void ShellModel::setParameters(const ShellMaterialParameters& parameters) {
    checkParameters(parameters, "ShellModel::setParameters");
    m_parameters.assign(m_points.size(), parameters);
}

double ShellModel::calcReferenceArea() const {
    double area = 0;
    for (const auto& point : m_points)
        area += point.area_m2;
    return area;
}

std::vector<int> ShellModel::getEdgeControlPoints(ShellEdge edge, int row) const {
    const int nu = getNumU(), nv = getNumV();
    const bool alongV = (edge == ShellEdge::UMin || edge == ShellEdge::UMax);
    const int rows = alongV ? nu : nv;
    if (row < 0 || row >= rows)
        throw Error("ShellModel::getEdgeControlPoints: row " + std::to_string(row) +
                    " does not exist (the patch has " + std::to_string(rows) +
                    " rows across this edge)");
    std::vector<int> points;
    if (alongV) {
        const int i = (edge == ShellEdge::UMin) ? row : nu - 1 - row;
        for (int j = 0; j < nv; ++j)
            points.push_back(i + nu * j);
    } else {
        const int j = (edge == ShellEdge::VMin) ? row : nv - 1 - row;
        for (int i = 0; i < nu; ++i)
            points.push_back(i + nu * j);
    }
    return points;
}

}  // namespace shellmuscle
