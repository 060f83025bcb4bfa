#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplineSurface.h>

#include <Eigen/QR>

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

void BSplineSurface::calcBasis(double u, double v, SurfaceBasisValues& out) const {
    if (!std::isfinite(u) || !std::isfinite(v))
        throw Error("BSplineSurface::calcBasis: parameter (" + std::to_string(u) + ", " +
                    std::to_string(v) + ") is not finite");
    const int p = getDegreeU(), q = getDegreeV();
    const int numU = getNumU();
    BasisDerivatives Nu, Nv;
    m_basisU.calcNonZero(u, 2, out.spanU, Nu);
    m_basisV.calcNonZero(v, 2, out.spanV, Nv);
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

Eigen::Vector3d BSplineSurface::calcPoint(double u, double v) const {
    SurfaceBasisValues basis;
    calcBasis(u, v, basis);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int c = 0; c < basis.count; ++c)
        x += basis.values(0, c) * m_controlPoints.col(basis.controlPoint[c]);
    return x;
}

SurfaceDerivatives BSplineSurface::calcDerivatives(double u, double v) const {
    return calcDerivatives(u, v, m_controlPoints);
}

SurfaceDerivatives BSplineSurface::calcDerivatives(double u, double v,
                                                   const Eigen::Matrix3Xd& controlPoints) const {
    if (controlPoints.cols() != getNumControlPoints())
        throw Error("BSplineSurface::calcDerivatives: " + std::to_string(controlPoints.cols()) +
                    " control points given, the surface has " +
                    std::to_string(getNumControlPoints()));
    SurfaceBasisValues basis;
    calcBasis(u, v, basis);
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

namespace {

// Refinement works on homogeneous control points (w P, w) (rows 0-2 and 3; only rows 0-2 with
// weights 1 for a polynomial surface), column i + n1 * j of a grid whose first index i runs
// along the direction being refined. The v direction reuses the u code on the transposed grid.

Eigen::MatrixXd toHomogeneous(const BSplineSurface& s) {
    if (!s.isRational())
        return s.getControlPoints();
    Eigen::MatrixXd H(4, s.getNumControlPoints());
    H.topRows(3) = s.getControlPoints().array().rowwise() * s.getWeights().transpose().array();
    H.row(3) = s.getWeights().transpose();
    return H;
}

BSplineSurface fromHomogeneous(KnotVector knotsU, KnotVector knotsV, const Eigen::MatrixXd& H) {
    if (H.rows() == 3)
        return BSplineSurface(std::move(knotsU), std::move(knotsV), H);
    const Eigen::VectorXd w = H.row(3).transpose();
    for (Eigen::Index k = 0; k < w.size(); ++k)
        if (!(w[k] > 0.0))
            throw Error("BSplineSurface refinement produced a non-positive weight " +
                        std::to_string(w[k]) + " at control point " + std::to_string(k));
    Eigen::Matrix3Xd P = H.topRows(3).array().rowwise() / w.transpose().array();
    return BSplineSurface(std::move(knotsU), std::move(knotsV), std::move(P), w);
}

/// Grid with index i + n1 * j re-indexed as j + n2 * i.
Eigen::MatrixXd transposeGrid(const Eigen::MatrixXd& H, int n1, int n2) {
    Eigen::MatrixXd T(H.rows(), H.cols());
    for (int j = 0; j < n2; ++j)
        for (int i = 0; i < n1; ++i)
            T.col(j + n2 * i) = H.col(i + n1 * j);
    return T;
}

/// Boehm's algorithm: inserts each value of newKnots once, in turn, along the first grid index.
/// knots is updated to the refined vector.
Eigen::MatrixXd insertKnotsAlongFirst(Eigen::MatrixXd H, int n2, KnotVector& knots,
                                      const std::vector<double>& newKnots) {
    const int p = knots.getDegree();
    for (const double u : newKnots) {
        const int n1 = knots.getNumBasis();
        const std::vector<double>& t = knots.getKnots();
        const int k = knots.findSpan(u);  // t[k] <= u < t[k+1]
        Eigen::MatrixXd Q(H.rows(), (n1 + 1) * n2);
        for (int j = 0; j < n2; ++j) {
            const auto P = H.middleCols(n1 * j, n1);
            auto out = Q.middleCols((n1 + 1) * j, n1 + 1);
            for (int i = 0; i <= n1; ++i) {
                if (i <= k - p) {
                    out.col(i) = P.col(i);
                } else if (i >= k + 1) {
                    out.col(i) = P.col(i - 1);
                } else {
                    // t[i+p] >= t[k+1] > u >= t[i], so the denominator is positive.
                    const double alpha = (u - t[i]) / (t[i + p] - t[i]);
                    out.col(i) = alpha * P.col(i) + (1.0 - alpha) * P.col(i - 1);
                }
            }
        }
        std::vector<double> refined = t;
        refined.insert(refined.begin() + k + 1, u);
        knots = KnotVector(p, std::move(refined));
        H = std::move(Q);
    }
    return H;
}

/// Degree elevation by `times` along the first grid index. The elevated knot vector repeats
/// every distinct knot value of the domain `times` more; knots outside the domain (unclamped
/// vectors) are kept, so the domain is unchanged. The elevated space contains the original one,
/// so its coefficients are found exactly (up to round-off) by interpolating the original basis
/// at degree+1 points in each element: these points determine a spline of the new space
/// uniquely, and the same linear map T applies to every grid row.
Eigen::MatrixXd elevateAlongFirst(const Eigen::MatrixXd& H, int n2, KnotVector& knots, int times) {
    const int p = knots.getDegree();
    const int q = p + times;
    const std::vector<double>& t = knots.getKnots();
    const double a = knots.getDomainStart(), b = knots.getDomainEnd();
    std::vector<double> elevated;
    for (size_t i = 0; i < t.size(); ++i) {
        elevated.push_back(t[i]);
        const bool lastCopy = (i + 1 == t.size() || t[i + 1] != t[i]);
        if (lastCopy && t[i] >= a && t[i] <= b)
            elevated.insert(elevated.end(), times, t[i]);
    }
    KnotVector newKnots(q, std::move(elevated));
    const BSplineBasis oldBasis(knots), newBasis(newKnots);
    const int n1 = oldBasis.getNumBasis(), m1 = newBasis.getNumBasis();

    const std::vector<double> breaks = knots.getBreakpoints();
    const int numElements = static_cast<int>(breaks.size()) - 1;
    const int numSamples = numElements * (q + 1);
    Eigen::MatrixXd Anew = Eigen::MatrixXd::Zero(numSamples, m1);
    Eigen::MatrixXd Aold = Eigen::MatrixXd::Zero(numSamples, n1);
    BasisDerivatives ders;
    int span = 0;
    for (int e = 0; e < numElements; ++e)
        for (int s = 0; s <= q; ++s) {
            const int row = e * (q + 1) + s;
            const double u = breaks[e] + (breaks[e + 1] - breaks[e]) * (s + 0.5) / (q + 1);
            oldBasis.calcNonZero(u, 0, span, ders);
            for (int c = 0; c <= p; ++c)
                Aold(row, span - p + c) = ders(0, c);
            newBasis.calcNonZero(u, 0, span, ders);
            for (int c = 0; c <= q; ++c)
                Anew(row, span - q + c) = ders(0, c);
        }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Anew);
    if (qr.rank() < m1)
        throw Error("BSplineSurface degree elevation: singular collocation for " +
                    newKnots.toString());
    const Eigen::MatrixXd T = qr.solve(Aold);  // m1 x n1

    Eigen::MatrixXd Q(H.rows(), m1 * n2);
    for (int j = 0; j < n2; ++j)
        Q.middleCols(m1 * j, m1) = H.middleCols(n1 * j, n1) * T.transpose();
    knots = std::move(newKnots);
    return Q;
}

std::vector<double> repeatedKnot(const KnotVector& knots, double u, int times, const char* where) {
    if (!std::isfinite(u) || !(u > knots.getDomainStart()) || !(u < knots.getDomainEnd()))
        throw Error(std::string(where) + ": knot " + std::to_string(u) +
                    " is not inside the open domain of " + knots.toString());
    if (times < 0)
        throw Error(std::string(where) + ": times must be non-negative, got " +
                    std::to_string(times));
    const int multiplicity = knots.getMultiplicity(u);
    if (multiplicity + times > knots.getDegree())
        throw Error(std::string(where) + ": inserting " + std::to_string(u) + " " +
                    std::to_string(times) + " times into " + knots.toString() +
                    " would repeat it " + std::to_string(multiplicity + times) +
                    " times, more than the degree");
    return std::vector<double>(times, u);
}

std::vector<double> elementSubdivisions(const KnotVector& knots, int divisions, const char* where) {
    if (divisions < 1)
        throw Error(std::string(where) + ": divisions must be at least 1, got " +
                    std::to_string(divisions));
    std::vector<double> inserted;
    const std::vector<double> breaks = knots.getBreakpoints();
    for (size_t e = 0; e + 1 < breaks.size(); ++e)
        for (int d = 1; d < divisions; ++d)
            inserted.push_back(breaks[e] + (breaks[e + 1] - breaks[e]) * d / divisions);
    return inserted;
}

void checkElevation(const KnotVector& knots, int times, const char* where) {
    if (times < 0 || knots.getDegree() + times > kMaxBSplineDegree)
        throw Error(std::string(where) + ": cannot elevate degree " +
                    std::to_string(knots.getDegree()) + " by " + std::to_string(times) +
                    " (times must be >= 0 and the degree at most " +
                    std::to_string(kMaxBSplineDegree) + ")");
}

}  // namespace

BSplineSurface BSplineSurface::insertKnotU(double u, int times) const {
    KnotVector knots = getKnotsU();
    const std::vector<double> inserted = repeatedKnot(knots, u, times, "insertKnotU");
    const Eigen::MatrixXd H =
        insertKnotsAlongFirst(toHomogeneous(*this), getNumV(), knots, inserted);
    return fromHomogeneous(std::move(knots), getKnotsV(), H);
}

BSplineSurface BSplineSurface::insertKnotV(double v, int times) const {
    KnotVector knots = getKnotsV();
    const std::vector<double> inserted = repeatedKnot(knots, v, times, "insertKnotV");
    const Eigen::MatrixXd Ht = insertKnotsAlongFirst(
        transposeGrid(toHomogeneous(*this), getNumU(), getNumV()), getNumU(), knots, inserted);
    return fromHomogeneous(getKnotsU(), knots, transposeGrid(Ht, knots.getNumBasis(), getNumU()));
}

BSplineSurface BSplineSurface::refine(int divisionsU, int divisionsV) const {
    KnotVector knotsU = getKnotsU(), knotsV = getKnotsV();
    const std::vector<double> insertU = elementSubdivisions(knotsU, divisionsU, "refine (u)");
    const std::vector<double> insertV = elementSubdivisions(knotsV, divisionsV, "refine (v)");
    const Eigen::MatrixXd Hu =
        insertKnotsAlongFirst(toHomogeneous(*this), getNumV(), knotsU, insertU);
    const int numU = knotsU.getNumBasis();
    const Eigen::MatrixXd Ht =
        insertKnotsAlongFirst(transposeGrid(Hu, numU, getNumV()), numU, knotsV, insertV);
    return fromHomogeneous(std::move(knotsU), knotsV,
                           transposeGrid(Ht, knotsV.getNumBasis(), numU));
}

BSplineSurface BSplineSurface::elevateDegreeU(int times) const {
    KnotVector knots = getKnotsU();
    checkElevation(knots, times, "elevateDegreeU");
    if (times == 0)
        return *this;
    const Eigen::MatrixXd H = elevateAlongFirst(toHomogeneous(*this), getNumV(), knots, times);
    return fromHomogeneous(std::move(knots), getKnotsV(), H);
}

BSplineSurface BSplineSurface::elevateDegreeV(int times) const {
    KnotVector knots = getKnotsV();
    checkElevation(knots, times, "elevateDegreeV");
    if (times == 0)
        return *this;
    const Eigen::MatrixXd Ht = elevateAlongFirst(
        transposeGrid(toHomogeneous(*this), getNumU(), getNumV()), getNumU(), knots, times);
    return fromHomogeneous(getKnotsU(), knots, transposeGrid(Ht, knots.getNumBasis(), getNumU()));
}

namespace {

/// Collocation matrix of a basis at the given parameters, QR-factorised, for the least-squares
/// fit; throws if the parameters do not determine every basis function.
Eigen::ColPivHouseholderQR<Eigen::MatrixXd> factorFitMatrix(const BSplineBasis& basis,
                                                            const std::vector<double>& params,
                                                            const char* direction) {
    const KnotVector& knots = basis.getKnots();
    const int n = basis.getNumBasis(), p = basis.getDegree();
    const int count = static_cast<int>(params.size());
    if (count < n)
        throw Error(std::string("BSplineSurface::fitLeastSquares: underdetermined in ") +
                    direction + ": " + std::to_string(count) + " points for " + std::to_string(n) +
                    " basis functions of " + knots.toString() +
                    "; use more points or fewer elements");
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(count, n);
    BasisDerivatives ders;
    int span = 0;
    for (int a = 0; a < count; ++a) {
        const double u = params[a];
        if (!std::isfinite(u) || u < knots.getDomainStart() || u > knots.getDomainEnd())
            throw Error(std::string("BSplineSurface::fitLeastSquares: ") + direction +
                        " parameter " + std::to_string(a) + " = " + std::to_string(u) +
                        " is outside the domain of " + knots.toString());
        basis.calcNonZero(u, 0, span, ders);
        for (int c = 0; c <= p; ++c)
            A(a, span - p + c) = ders(0, c);
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    qr.setThreshold(1e-10);
    if (qr.rank() < n)
        throw Error(std::string("BSplineSurface::fitLeastSquares: underdetermined in ") +
                    direction + ": the " + std::to_string(count) + " parameters determine only " +
                    std::to_string(qr.rank()) + " of the " + std::to_string(n) +
                    " basis functions of " + knots.toString() +
                    " (some basis functions have no points in their support)");
    return qr;
}

}  // namespace

BSplineSurface BSplineSurface::fitLeastSquares(const Eigen::Matrix3Xd& points,
                                               const std::vector<double>& paramsU,
                                               const std::vector<double>& paramsV,
                                               KnotVector knotsU, KnotVector knotsV) {
    const int numPointsU = static_cast<int>(paramsU.size());
    const int numPointsV = static_cast<int>(paramsV.size());
    if (points.cols() != static_cast<Eigen::Index>(numPointsU) * numPointsV)
        throw Error("BSplineSurface::fitLeastSquares: " + std::to_string(points.cols()) +
                    " points given for a grid of " + std::to_string(numPointsU) + " x " +
                    std::to_string(numPointsV) + " parameters");
    if (!points.allFinite())
        throw Error("BSplineSurface::fitLeastSquares: the points are not all finite");
    const BSplineBasis basisU(knotsU), basisV(knotsV);
    const auto qrU = factorFitMatrix(basisU, paramsU, "u");
    const auto qrV = factorFitMatrix(basisV, paramsV, "v");
    // min |A P B^T - X| separates: P = A^+ X (B^+)^T, one coordinate at a time.
    const int nu = basisU.getNumBasis(), nv = basisV.getNumBasis();
    Eigen::Matrix3Xd P(3, nu * nv);
    for (int c = 0; c < 3; ++c) {
        Eigen::MatrixXd X(numPointsU, numPointsV);
        for (int b = 0; b < numPointsV; ++b)
            for (int a = 0; a < numPointsU; ++a)
                X(a, b) = points(c, a + numPointsU * b);
        const Eigen::MatrixXd Y = qrU.solve(X);               // nu x numPointsV
        const Eigen::MatrixXd Pc = qrV.solve(Y.transpose());  // nv x nu
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i)
                P(c, i + nu * j) = Pc(j, i);
    }
    return BSplineSurface(std::move(knotsU), std::move(knotsV), std::move(P));
}

std::pair<std::vector<double>, std::vector<double>> BSplineSurface::chordLengthParameters(
    const Eigen::Matrix3Xd& points, int numPointsU, int numPointsV) {
    if (numPointsU < 2 || numPointsV < 2 ||
        points.cols() != static_cast<Eigen::Index>(numPointsU) * numPointsV)
        throw Error(
            "BSplineSurface::chordLengthParameters: need a grid of at least 2 x 2 points, "
            "got " +
            std::to_string(points.cols()) + " points for " + std::to_string(numPointsU) + " x " +
            std::to_string(numPointsV));
    if (!points.allFinite())
        throw Error("BSplineSurface::chordLengthParameters: the points are not all finite");
    // Average the normalised chord lengths of all grid lines in one direction; lines of zero
    // length (a pole) carry no information and are skipped.
    auto average = [&](int count, int numLines, auto pointIndex, const char* direction) {
        std::vector<double> params(count, 0.0), lengths(count);
        int used = 0;
        for (int line = 0; line < numLines; ++line) {
            lengths[0] = 0.0;
            for (int a = 1; a < count; ++a)
                lengths[a] =
                    lengths[a - 1] +
                    (points.col(pointIndex(a, line)) - points.col(pointIndex(a - 1, line))).norm();
            if (!(lengths[count - 1] > 0.0))
                continue;
            ++used;
            for (int a = 1; a < count; ++a)
                params[a] += lengths[a] / lengths[count - 1];
        }
        if (used == 0)
            throw Error(
                std::string("BSplineSurface::chordLengthParameters: every grid line along ") +
                direction + " has zero length");
        for (int a = 1; a < count - 1; ++a)
            params[a] /= used;
        params[count - 1] = 1.0;
        return params;
    };
    std::vector<double> u = average(
        numPointsU, numPointsV, [&](int a, int b) { return a + numPointsU * b; }, "u");
    std::vector<double> v = average(
        numPointsV, numPointsU, [&](int b, int a) { return a + numPointsU * b; }, "v");
    return {std::move(u), std::move(v)};
}

}  // namespace shellmuscle
