#include <shellmuscle/Error.h>
#include <shellmuscle/generation/MuscleSurfaceFit.h>
#include <shellmuscle/generation/Polyline.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

namespace {

// Least-squares fit of a curve with basis `basis` to points at parameters `params`.
Eigen::Matrix3Xd fitCurve(const BSplineBasis& basis, const Eigen::Matrix3Xd& points,
                          const std::vector<double>& params) {
    const int n = basis.getNumBasis();
    const int m = static_cast<int>(params.size());
    Eigen::MatrixXd N = Eigen::MatrixXd::Zero(m, n);
    for (int r = 0; r < m; ++r) {
        const std::vector<double> values = basis.calcAll(params[r], 0);
        for (int c = 0; c < n; ++c)
            N(r, c) = values[c];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(N);
    if (qr.rank() < n)
        throw Error("MuscleGenerator: attachment curve fit is singular");
    const Eigen::MatrixXd P = qr.solve(points.transpose());
    return P.transpose();
}

// Uniform arc-length parameters of the m points of a densely resampled curve.
std::vector<double> uniformParameters(int m) {
    std::vector<double> t(m);
    for (int k = 0; k < m; ++k)
        t[k] = m > 1 ? double(k) / (m - 1) : 0.0;
    return t;
}

// Largest distance of the least-squares fit of `curve` (uniform parameters) from the curve in
// each knot span (16 samples per span).
std::vector<double> calcCurveFitErrors(const BSplineBasis& basis, const Eigen::Matrix3Xd& curve) {
    const Eigen::Matrix3Xd row =
        fitCurve(basis, curve, uniformParameters(static_cast<int>(curve.cols())));
    const std::vector<double> breaks = basis.getKnots().getBreakpoints();
    std::vector<double> errors(breaks.size() - 1, 0.0);
    for (size_t e = 0; e + 1 < breaks.size(); ++e)
        for (int k = 0; k <= 16; ++k) {
            const double v = breaks[e] + (breaks[e + 1] - breaks[e]) * k / 16.0;
            const std::vector<double> values = basis.calcAll(v, 0);
            Eigen::Vector3d x = Eigen::Vector3d::Zero();
            for (int j = 0; j < basis.getNumBasis(); ++j)
                x += values[j] * row.col(j);
            errors[e] = std::max(errors[e], Polyline::calcDistance(x, curve));
        }
    return errors;
}

// Parameters along: the mean normalised arc length of the paths of a grid (column a + nA b).
std::vector<double> calcParamsAlong(const Eigen::Matrix3Xd& path, int nA, int nB,
                                    const std::string& where) {
    std::vector<double> params(nA, 0.0);
    for (int b = 0; b < nB; ++b) {
        std::vector<double> s(nA, 0.0);
        for (int a = 1; a < nA; ++a)
            s[a] = s[a - 1] + (path.col(a + nA * b) - path.col(a - 1 + nA * b)).norm();
        if (!(s.back() > 0))
            throw Error(where + "origin and insertion coincide");
        for (int a = 0; a < nA; ++a)
            params[a] += s[a] / s.back() / nB;
    }
    params.front() = 0.0;
    params.back() = 1.0;
    return params;
}

std::vector<double> calcParamsAcross(int nB) {
    std::vector<double> params(nB);
    for (int b = 0; b < nB; ++b)
        params[b] = double(b) / (nB - 1);
    return params;
}

}  // namespace

KnotVector MuscleSurfaceFit::calcKnotsAcross(const Eigen::Matrix3Xd& origin_G,
                                             const Eigen::Matrix3Xd& insertion_G,
                                             const MuscleResolution& resolution,
                                             const MuscleGeneratorOptions& options) {
    const int p = options.degree;
    return refineKnotsForCurves({origin_G, insertion_G},
                                KnotVector::openUniform(p, resolution.numControlAcross - p),
                                options.attachmentFitTolerance_m,
                                std::max(resolution.numControlAcross, options.maxControlAcross));
}

int MuscleSurfaceFit::calcNumSamplesAcross(const KnotVector& knotsV, int numSamplesAcross) {
    const std::vector<double> breaks = knotsV.getBreakpoints();
    double minSpan = 1.0;
    for (size_t e = 0; e + 1 < breaks.size(); ++e)
        minSpan = std::min(minSpan, breaks[e + 1] - breaks[e]);
    return std::max(numSamplesAcross, static_cast<int>(std::ceil(3.0 / minSpan)) + 1);
}

MuscleSurfaceFit::MuscleSurfaceFit(const MuscleBoneSet& bones,
                                   const MuscleGeneratorOptions& options,
                                   const std::string& muscleName, const MuscleInitialPath& path,
                                   const Eigen::Matrix3Xd& origin_G,
                                   const Eigen::Matrix3Xd& insertion_G, const KnotVector& knotsV,
                                   int numControlAlong,
                                   const std::vector<std::string>& contactBones)
    : m_where("MuscleGenerator: muscle '" + muscleName + "': "),
      m_fairing(options.fitFairing),
      m_numAlong(path.getNumAlong()),
      m_numAcross(path.getNumAcross()),
      m_paramsU(calcParamsAlong(path.getGrid_G(), m_numAlong, m_numAcross, m_where)),
      m_paramsV(calcParamsAcross(m_numAcross)),
      m_surface(BSplineSurface::fitLeastSquares(
          path.getGrid_G(), m_paramsU, m_paramsV,
          KnotVector::openUniform(options.degree, numControlAlong - options.degree), knotsV)) {
    const int nA = m_numAlong, nB = m_numAcross;
    const KnotVector knotsU = m_surface.getKnotsU();
    // attachment rows follow the dense curves
    m_originRow =
        fitCurveWithinTolerance(m_surface.getBasisV(), origin_G, options.attachmentFitTolerance_m);
    m_insertionRow = fitCurveWithinTolerance(m_surface.getBasisV(), insertion_G,
                                             options.attachmentFitTolerance_m);
    m_surface.setControlPoints(fitWithEdges(path.getGrid_G()));
    // orientation: the normal a3 = a1 x a2 points away from the bones on average
    double sum = 0;
    for (int b = 0; b < nB; ++b)
        for (int a = 1; a + 1 < nA; ++a) {
            const SurfaceDerivatives d = m_surface.calcDerivatives(m_paramsU[a], m_paramsV[b]);
            Eigen::Vector3d n;
            if (bones.findSignedDistance(d.x, contactBones, &n) < 1e299)
                sum += d.xu.cross(d.xv).normalized().dot(n);
        }
    if (sum < 0) {
        m_flipped = true;
        const Eigen::Matrix3Xd P = mirrorAcross(m_surface.getControlPoints());
        // v -> 1 - v: the knots are mirrored too (refined knots need not be symmetric)
        std::vector<double> mirrored = knotsV.getKnots();
        std::reverse(mirrored.begin(), mirrored.end());
        for (double& k : mirrored)
            k = 1.0 - k;
        m_surface = BSplineSurface(knotsU, KnotVector(knotsV.getDegree(), mirrored), P);
    }
}

std::vector<int> MuscleSurfaceFit::getOriginControlPoints() const {
    std::vector<int> indices;
    for (int j = 0; j < m_surface.getNumV(); ++j)
        indices.push_back(m_surface.index(0, j));
    return indices;
}

std::vector<int> MuscleSurfaceFit::getInsertionControlPoints() const {
    std::vector<int> indices;
    for (int j = 0; j < m_surface.getNumV(); ++j)
        indices.push_back(m_surface.index(m_surface.getNumU() - 1, j));
    return indices;
}

Eigen::Matrix3Xd MuscleSurfaceFit::calcControlPointsThrough(const Eigen::Matrix3Xd& grid_G) const {
    const Eigen::Matrix3Xd P = fitWithEdges(grid_G);
    // the fit of the initial path was mirrored in v; mirror this one alike
    return m_flipped ? mirrorAcross(P) : P;
}

// Interior rows fitted with the two edge rows fixed: replacing the edges of a free fit kinks
// the surface next to them, and where the path bends around a bone close to an attachment
// that kink folds it. The tensor-product least-squares problem with fixed rows separates:
// P_int = Nu_int^+ R (Nv^+)^T per coordinate. Nv is augmented by a fairing term on the
// second differences of the control points across, so that a crease of the path grid (paths
// pushed to either side of a bone edge) is not fitted into a curl of the sheet's side.
Eigen::Matrix3Xd MuscleSurfaceFit::fitWithEdges(const Eigen::Matrix3Xd& points) const {
    const int nA = m_numAlong, nB = m_numAcross;
    const BSplineSurface& fitted = m_surface;
    Eigen::Matrix3Xd P = fitted.getControlPoints();
    const int nU = fitted.getNumU(), nV = fitted.getNumV();
    Eigen::MatrixXd Nu(nA, nU), Nv = Eigen::MatrixXd::Zero(nB + nV - 2, nV);
    for (int a = 0; a < nA; ++a) {
        const std::vector<double> values = fitted.getBasisU().calcAll(m_paramsU[a], 0);
        for (int i = 0; i < nU; ++i)
            Nu(a, i) = values[i];
    }
    for (int b = 0; b < nB; ++b) {
        const std::vector<double> values = fitted.getBasisV().calcAll(m_paramsV[b], 0);
        for (int j = 0; j < nV; ++j)
            Nv(b, j) = values[j];
    }
    // weight relative to the nB / nV samples each control point carries
    const double w = std::sqrt(m_fairing * nB / nV);
    for (int j = 0; j + 2 < nV; ++j) {
        Nv(nB + j, j) = w;
        Nv(nB + j, j + 1) = -2 * w;
        Nv(nB + j, j + 2) = w;
    }
    const Eigen::MatrixXd NuInt = Nu.middleCols(1, nU - 2);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qrU(NuInt), qrV(Nv);
    if (qrU.rank() < nU - 2 || qrV.rank() < nV)
        throw Error(m_where + "surface fit is singular");
    for (int c = 0; c < 3; ++c) {
        Eigen::MatrixXd R(nA, nB);
        for (int b = 0; b < nB; ++b)
            for (int a = 0; a < nA; ++a)
                R(a, b) = points(c, a + nA * b);
        const Eigen::VectorXd edgeO = m_originRow.row(c).transpose(),
                              edgeI = m_insertionRow.row(c).transpose();
        const Eigen::MatrixXd NvSamples = Nv.topRows(nB);
        R -= Nu.col(0) * (NvSamples * edgeO).transpose() +
             Nu.col(nU - 1) * (NvSamples * edgeI).transpose();
        const Eigen::MatrixXd Y = qrU.solve(R);  // (nU-2) x nB
        Eigen::MatrixXd Yt = Eigen::MatrixXd::Zero(nB + nV - 2, nU - 2);
        Yt.topRows(nB) = Y.transpose();
        // fairing rows (zero right-hand side) smooth each interior row i of control points
        const Eigen::MatrixXd Z = qrV.solve(Yt);  // nV x (nU-2)
        for (int j = 0; j < nV; ++j) {
            P(c, fitted.index(0, j)) = edgeO(j);
            P(c, fitted.index(nU - 1, j)) = edgeI(j);
            for (int i = 1; i + 1 < nU; ++i)
                P(c, fitted.index(i, j)) = Z(j, i - 1);
        }
    }
    return P;
}

Eigen::Matrix3Xd MuscleSurfaceFit::mirrorAcross(const Eigen::Matrix3Xd& Q) const {
    Eigen::Matrix3Xd P = Q;
    const int nU = m_surface.getNumU(), nV = m_surface.getNumV();
    for (int j = 0; j < nV; ++j)
        for (int i = 0; i < nU; ++i)
            P.col(m_surface.index(i, j)) = Q.col(m_surface.index(i, nV - 1 - j));
    return P;
}

KnotVector MuscleSurfaceFit::refineKnotsForCurves(const std::vector<Eigen::Matrix3Xd>& curves,
                                                  const KnotVector& initial, double tolerance_m,
                                                  int maxNumBasis) {
    if (!(tolerance_m > 0))
        throw Error("MuscleSurfaceFit::refineKnotsForCurves: tolerance must be positive");
    for (const auto& c : curves)
        if (c.cols() < 2 || !c.allFinite())
            throw Error(
                "MuscleSurfaceFit::refineKnotsForCurves: each curve needs >= 2 finite points");
    // a span is not split below four point spacings of the coarsest curve, so that every span
    // keeps points to fit
    int minPoints = 1 << 30;
    for (const auto& c : curves)
        minPoints = std::min(minPoints, static_cast<int>(c.cols()));
    const double minSpan = curves.empty() ? 1.0 : 8.0 / (minPoints - 1);
    KnotVector knots = initial;
    while (knots.getNumBasis() < maxNumBasis) {
        const BSplineBasis basis(knots);
        const std::vector<double> breaks = knots.getBreakpoints();
        std::vector<double> worst(breaks.size() - 1, 0.0);
        for (const auto& c : curves) {
            if (c.cols() < 2 * basis.getNumBasis())
                return knots;  // too few points to fit a finer basis
            const std::vector<double> e = calcCurveFitErrors(basis, c);
            for (size_t i = 0; i < worst.size(); ++i)
                worst[i] = std::max(worst[i], e[i]);
        }
        // halve the worst span that may still be split: refinement only where an edge cannot
        // follow its curve
        int split = -1;
        for (size_t i = 0; i < worst.size(); ++i)
            if (worst[i] > tolerance_m && breaks[i + 1] - breaks[i] >= minSpan &&
                (split < 0 || worst[i] > worst[split]))
                split = static_cast<int>(i);
        if (split < 0)
            break;
        const double middle = 0.5 * (breaks[split] + breaks[split + 1]);
        std::vector<double> k = knots.getKnots();
        k.insert(std::upper_bound(k.begin(), k.end(), middle), middle);
        knots = KnotVector(knots.getDegree(), k);
    }
    return knots;
}

Eigen::Matrix3Xd MuscleSurfaceFit::fitCurveWithinTolerance(const BSplineBasis& basis,
                                                           const Eigen::Matrix3Xd& curve,
                                                           double tolerance_m) {
    if (!(tolerance_m > 0))
        throw Error("MuscleSurfaceFit::fitCurveWithinTolerance: tolerance must be positive");
    if (curve.cols() < 2 || !curve.allFinite())
        throw Error(
            "MuscleSurfaceFit::fitCurveWithinTolerance: the curve needs >= 2 finite points");
    const int n = basis.getNumBasis();
    const int m = static_cast<int>(curve.cols());
    const std::vector<double> params = uniformParameters(m);
    // normal equations of the data term (mean squared distance) ...
    Eigen::MatrixXd N = Eigen::MatrixXd::Zero(m, n);
    for (int r = 0; r < m; ++r) {
        const std::vector<double> values = basis.calcAll(params[r], 0);
        for (int c = 0; c < n; ++c)
            N(r, c) = values[c];
    }
    const Eigen::MatrixXd A = N.transpose() * N / m;
    const Eigen::MatrixXd b = N.transpose() * curve.transpose() / m;
    // ... and the Gram matrix of the second derivatives (Gauss-Legendre, exact for degree <= 3)
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
    const std::vector<double> breaks = basis.getKnots().getBreakpoints();
    const double gauss = 0.5 / std::sqrt(3.0);
    for (size_t e = 0; e + 1 < breaks.size(); ++e) {
        const double h = breaks[e + 1] - breaks[e];
        for (const double xi : {0.5 - gauss, 0.5 + gauss}) {
            const std::vector<double> d2 = basis.calcAll(breaks[e] + xi * h, 2);
            const Eigen::Map<const Eigen::VectorXd> g(d2.data(), n);
            B += 0.5 * h * g * g.transpose();
        }
    }
    const auto maxError = [&](const Eigen::Matrix3Xd& row) {
        double worst = 0;
        for (size_t e = 0; e + 1 < breaks.size(); ++e)
            for (int k = 0; k <= 16; ++k) {
                const std::vector<double> values =
                    basis.calcAll(breaks[e] + (breaks[e + 1] - breaks[e]) * k / 16.0, 0);
                Eigen::Vector3d x = Eigen::Vector3d::Zero();
                for (int j = 0; j < n; ++j)
                    x += values[j] * row.col(j);
                worst = std::max(worst, Polyline::calcDistance(x, curve));
            }
        return worst;
    };
    const Eigen::Matrix3Xd plain = fitCurve(basis, curve, params);
    if (maxError(plain) > tolerance_m)
        return plain;
    // the ladder: lambda relative to the scale trace(A) / trace(B) that balances the two terms,
    // from 1 down by factors of 2 (the error grows monotonically with lambda)
    const double scale = A.trace() / std::max(B.trace(), 1e-300);
    for (double lambda = 1.0; lambda > 1e-12; lambda *= 0.5) {
        const Eigen::LDLT<Eigen::MatrixXd> ldlt(A + lambda * scale * B);
        const Eigen::Matrix3Xd row = ldlt.solve(b).transpose();
        if (row.allFinite() && maxError(row) <= tolerance_m)
            return row;
    }
    return plain;
}

}  // namespace shellmuscle
