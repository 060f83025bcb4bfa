#include <shellmuscle/BSplineSurface.h>
#include <shellmuscle/Error.h>

#include <cmath>
#include <string>

namespace shellmuscle {

namespace {

void checkControlPoints(const BSplineBasis& basisU, const BSplineBasis& basisV,
                        const Eigen::Matrix3Xd& controlPoints, const char* where) {
    const int expected = basisU.getNumBasis() * basisV.getNumBasis();
    if (controlPoints.cols() != expected)
        throw Error(std::string(where) + ": " + std::to_string(controlPoints.cols()) +
                    " control points given, but the knot vectors (u: " +
                    basisU.getKnots().toString() + ", v: " + basisV.getKnots().toString() +
                    ") need " + std::to_string(basisU.getNumBasis()) + " x " +
                    std::to_string(basisV.getNumBasis()) + " = " + std::to_string(expected));
    for (Eigen::Index k = 0; k < controlPoints.cols(); ++k)
        if (!controlPoints.col(k).allFinite())
            throw Error(std::string(where) + ": control point " + std::to_string(k) +
                        " is not finite");
}

}  // namespace

BSplineSurface::BSplineSurface(KnotVector knotsU, KnotVector knotsV, Eigen::Matrix3Xd controlPoints)
    : m_basisU(std::move(knotsU)),
      m_basisV(std::move(knotsV)),
      m_controlPoints(std::move(controlPoints)) {
    checkControlPoints(m_basisU, m_basisV, m_controlPoints, "BSplineSurface");
    m_weights = Eigen::VectorXd::Ones(m_controlPoints.cols());
    m_rational = false;
}

BSplineSurface::BSplineSurface(KnotVector knotsU, KnotVector knotsV, Eigen::Matrix3Xd controlPoints,
                               Eigen::VectorXd weights)
    : m_basisU(std::move(knotsU)),
      m_basisV(std::move(knotsV)),
      m_controlPoints(std::move(controlPoints)),
      m_weights(std::move(weights)) {
    checkControlPoints(m_basisU, m_basisV, m_controlPoints, "BSplineSurface");
    if (m_weights.size() != m_controlPoints.cols())
        throw Error("BSplineSurface: " + std::to_string(m_weights.size()) + " weights given for " +
                    std::to_string(m_controlPoints.cols()) + " control points");
    for (Eigen::Index k = 0; k < m_weights.size(); ++k)
        if (!(m_weights[k] > 0.0) || !std::isfinite(m_weights[k]))
            throw Error("BSplineSurface: weight " + std::to_string(k) + " is " +
                        std::to_string(m_weights[k]) + "; weights must be positive and finite");
    // Weights that are all equal give a polynomial surface: keep the cheaper non-rational path.
    m_rational = (m_weights.array() != m_weights[0]).any();
    if (!m_rational && m_weights[0] != 1.0)
        m_weights.setOnes();
}

void BSplineSurface::setControlPoints(const Eigen::Matrix3Xd& controlPoints) {
    checkControlPoints(m_basisU, m_basisV, controlPoints, "BSplineSurface::setControlPoints");
    m_controlPoints = controlPoints;
}

void BSplineSurface::evaluateBasis(double u, double v, SurfaceBasisValues& out) const {
    if (!std::isfinite(u) || !std::isfinite(v))
        throw Error("BSplineSurface::evaluateBasis: parameter (" + std::to_string(u) + ", " +
                    std::to_string(v) + ") is not finite");
    const int p = getDegreeU(), q = getDegreeV();
    const int numU = getNumU();
    BasisDerivatives Nu, Nv;
    m_basisU.evaluate(u, 2, out.spanU, Nu);
    m_basisV.evaluate(v, 2, out.spanV, Nv);
    out.count = (p + 1) * (q + 1);
    out.values.resize(6, out.count);
    // Column c = a + (p+1) b belongs to control point (spanU-p+a, spanV-q+b). First the
    // weighted tensor products N_a(u) M_b(v) w and their derivatives, and their sums W.
    double W[6] = {0, 0, 0, 0, 0, 0};
    for (int b = 0; b <= q; ++b) {
        for (int a = 0; a <= p; ++a) {
            const int c = a + (p + 1) * b;
            const int k = (out.spanU - p + a) + numU * (out.spanV - q + b);
            out.controlPoint[c] = k;
            const double w = m_weights[k];
            double* col = out.values.col(c).data();
            col[0] = Nu(0, a) * Nv(0, b) * w;
            col[1] = Nu(1, a) * Nv(0, b) * w;
            col[2] = Nu(0, a) * Nv(1, b) * w;
            col[3] = Nu(2, a) * Nv(0, b) * w;
            col[4] = Nu(1, a) * Nv(1, b) * w;
            col[5] = Nu(0, a) * Nv(2, b) * w;
            for (int r = 0; r < 6; ++r)
                W[r] += col[r];
        }
    }
    if (!m_rational)
        return;  // weights are 1: W = 1 and its derivatives vanish
    // Quotient rule for R = A / W, A = N M w:
    //   R_u = (A_u - R W_u) / W,  R_uu = (A_uu - 2 R_u W_u - R W_uu) / W,
    //   R_uv = (A_uv - R_u W_v - R_v W_u - R W_uv) / W.
    const double invW = 1.0 / W[0];
    for (int c = 0; c < out.count; ++c) {
        double* col = out.values.col(c).data();
        const double R = col[0] * invW;
        const double Ru = (col[1] - R * W[1]) * invW;
        const double Rv = (col[2] - R * W[2]) * invW;
        const double Ruu = (col[3] - 2.0 * Ru * W[1] - R * W[3]) * invW;
        const double Ruv = (col[4] - Ru * W[2] - Rv * W[1] - R * W[4]) * invW;
        const double Rvv = (col[5] - 2.0 * Rv * W[2] - R * W[5]) * invW;
        col[0] = R;
        col[1] = Ru;
        col[2] = Rv;
        col[3] = Ruu;
        col[4] = Ruv;
        col[5] = Rvv;
    }
}

Eigen::Vector3d BSplineSurface::evaluate(double u, double v) const {
    SurfaceBasisValues basis;
    evaluateBasis(u, v, basis);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int c = 0; c < basis.count; ++c)
        x += basis.values(0, c) * m_controlPoints.col(basis.controlPoint[c]);
    return x;
}

SurfaceDerivatives BSplineSurface::evaluateDerivatives(double u, double v) const {
    return evaluateDerivatives(u, v, m_controlPoints);
}

SurfaceDerivatives BSplineSurface::evaluateDerivatives(
    double u, double v, const Eigen::Matrix3Xd& controlPoints) const {
    if (controlPoints.cols() != getNumControlPoints())
        throw Error("BSplineSurface::evaluateDerivatives: " + std::to_string(controlPoints.cols()) +
                    " control points given, the surface has " +
                    std::to_string(getNumControlPoints()));
    SurfaceBasisValues basis;
    evaluateBasis(u, v, basis);
    SurfaceDerivatives d;
    d.x.setZero();
    d.xu.setZero();
    d.xv.setZero();
    d.xuu.setZero();
    d.xuv.setZero();
    d.xvv.setZero();
    for (int c = 0; c < basis.count; ++c) {
        const auto P = controlPoints.col(basis.controlPoint[c]);
        d.x += basis.values(0, c) * P;
        d.xu += basis.values(1, c) * P;
        d.xv += basis.values(2, c) * P;
        d.xuu += basis.values(3, c) * P;
        d.xuv += basis.values(4, c) * P;
        d.xvv += basis.values(5, c) * P;
    }
    return d;
}

BSplineSurface BSplineSurface::insertKnotU(double, int) const {
    throw Error("BSplineSurface::insertKnotU: not implemented yet");
}
BSplineSurface BSplineSurface::insertKnotV(double, int) const {
    throw Error("BSplineSurface::insertKnotV: not implemented yet");
}
BSplineSurface BSplineSurface::refine(int, int) const {
    throw Error("BSplineSurface::refine: not implemented yet");
}
BSplineSurface BSplineSurface::elevateDegreeU(int) const {
    throw Error("BSplineSurface::elevateDegreeU: not implemented yet");
}
BSplineSurface BSplineSurface::elevateDegreeV(int) const {
    throw Error("BSplineSurface::elevateDegreeV: not implemented yet");
}
BSplineSurface BSplineSurface::fitLeastSquares(const Eigen::Matrix3Xd&, const std::vector<double>&,
                                               const std::vector<double>&, KnotVector, KnotVector) {
    throw Error("BSplineSurface::fitLeastSquares: not implemented yet");
}
std::pair<std::vector<double>, std::vector<double>> BSplineSurface::chordLengthParameters(
    const Eigen::Matrix3Xd&, int, int) {
    throw Error("BSplineSurface::chordLengthParameters: not implemented yet");
}

}  // namespace shellmuscle
