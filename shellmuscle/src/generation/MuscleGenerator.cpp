#include <shellmuscle/Error.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/generation/MuscleGenerator.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/shell/ShellDeadLoad.h>
#include <shellmuscle/shell/ShellDofMap.h>
#include <shellmuscle/shell/ShellModel.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>
#include <shellmuscle/shell/ShellPressureLoad.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <set>

namespace shellmuscle {

namespace {

using Clock = std::chrono::steady_clock;

// Smoothing passes of the dense attachment curves (see prepareAttachment).
constexpr int kAttachmentSmoothingIterations = 30;
// Step of the bi-Laplacian band smoothing (stable below 1/8).
constexpr double kBandSmoothingStep = 1.0 / 16;
double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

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
            errors[e] = std::max(errors[e], MuscleGenerator::calcDistanceToPolyline(x, curve));
        }
    return errors;
}

// A C1 curve through the points of a polyline (centripetal Catmull-Rom, end tangents by
// reflection), sampled at `perSegment` points per segment. The attachment points are corners of
// the polyline; a B-spline edge with a few control points cannot follow a corner, so the curve
// through them is made smooth before it is projected onto the bone.
Eigen::Matrix3Xd smoothThrough(const Eigen::Matrix3Xd& p, int perSegment) {
    const int n = static_cast<int>(p.cols());
    if (n < 3)
        return p;
    auto point = [&](int i) -> Eigen::Vector3d {
        if (i < 0)
            return 2 * p.col(0) - p.col(1);
        if (i >= n)
            return 2 * p.col(n - 1) - p.col(n - 2);
        return p.col(i);
    };
    Eigen::Matrix3Xd out(3, (n - 1) * perSegment + 1);
    int k = 0;
    for (int i = 0; i + 1 < n; ++i) {
        const Eigen::Vector3d P0 = point(i - 1), P1 = point(i), P2 = point(i + 1),
                              P3 = point(i + 2);
        const double t0 = 0, t1 = t0 + std::sqrt((P1 - P0).norm()),
                     t2 = t1 + std::sqrt((P2 - P1).norm()), t3 = t2 + std::sqrt((P3 - P2).norm());
        for (int j = 0; j < perSegment; ++j) {
            const double t = t1 + (t2 - t1) * double(j) / perSegment;
            const Eigen::Vector3d A1 = ((t1 - t) * P0 + (t - t0) * P1) / (t1 - t0);
            const Eigen::Vector3d A2 = ((t2 - t) * P1 + (t - t1) * P2) / (t2 - t1);
            const Eigen::Vector3d A3 = ((t3 - t) * P2 + (t - t2) * P3) / (t3 - t2);
            const Eigen::Vector3d B1 = ((t2 - t) * A1 + (t - t0) * A2) / (t2 - t0);
            const Eigen::Vector3d B2 = ((t3 - t) * A2 + (t - t1) * A3) / (t3 - t1);
            out.col(k++) = ((t2 - t) * B1 + (t - t1) * B2) / (t2 - t1);
        }
    }
    out.col(k) = p.col(n - 1);
    return out;
}

// Samples per direction of the quality measures: 8 per element of the finer direction, at
// least 40.
int calcNumSamples(const BSplineSurface& s) {
    const int elements = std::max(s.getKnotsU().getNumElements(), s.getKnotsV().getNumElements());
    return std::max(40, 8 * elements);
}

// Shape of a surface on (n + 1)^2 samples: the smallest |a1 x a2| relative to its mean, the
// smallest cosine between the normals of neighbouring samples and the largest absolute
// principal curvature (1/m; 1e300 where the metric is degenerate).
struct SurfaceShape {
    double minJacobianRatio = 0;
    double minNeighbourNormalCosine = 1;
    double maxCurvature_per_m = 0;
};

SurfaceShape calcSurfaceShape(const BSplineSurface& s, int n) {
    SurfaceShape out;
    std::vector<Eigen::Vector3d> normals((n + 1) * (n + 1));
    std::vector<double> jac((n + 1) * (n + 1));
    double sumJ = 0;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const SurfaceDerivatives d = s.calcDerivatives(double(i) / n, double(j) / n);
            const Eigen::Vector3d c = d.xu.cross(d.xv);
            const double J = c.norm();
            jac[i + (n + 1) * j] = J;
            sumJ += J;
            const Eigen::Vector3d nn = J > 0 ? Eigen::Vector3d(c / J) : Eigen::Vector3d::Zero();
            normals[i + (n + 1) * j] = nn;
            // principal curvatures: eigenvalues of I^-1 II
            const double E = d.xu.dot(d.xu), F = d.xu.dot(d.xv), G = d.xv.dot(d.xv);
            const double L = d.xuu.dot(nn), M = d.xuv.dot(nn), N = d.xvv.dot(nn);
            const double det = E * G - F * F;
            if (det > 0) {
                const double K = (L * N - M * M) / det;
                const double H = 0.5 * (E * N - 2 * F * M + G * L) / det;
                const double root = std::sqrt(std::max(0.0, H * H - K));
                const double k = std::abs(H) + root;
                // a nearly degenerate metric can give NaN: no bounded curvature either
                out.maxCurvature_per_m =
                    std::max(out.maxCurvature_per_m, std::isfinite(k) ? k : 1e300);
            } else {
                out.maxCurvature_per_m = 1e300;
            }
        }
    const double meanJ = sumJ / ((n + 1) * (n + 1));
    out.minJacobianRatio = *std::min_element(jac.begin(), jac.end()) / meanJ;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const Eigen::Vector3d& a = normals[i + (n + 1) * j];
            if (i < n)
                out.minNeighbourNormalCosine =
                    std::min(out.minNeighbourNormalCosine, a.dot(normals[i + 1 + (n + 1) * j]));
            if (j < n)
                out.minNeighbourNormalCosine =
                    std::min(out.minNeighbourNormalCosine, a.dot(normals[i + (n + 1) * (j + 1)]));
        }
    return out;
}

// How far a fitted surface is from a regular sheet: its largest curvature (1/m), or 1e300 if
// a normal is degenerate or flips between neighbouring samples (a fold).
double calcIrregularity(const BSplineSurface& s) {
    const SurfaceShape shape = calcSurfaceShape(s, calcNumSamples(s));
    if (!(shape.minJacobianRatio > 0) || !(shape.minNeighbourNormalCosine > 0))
        return 1e300;
    return shape.maxCurvature_per_m;
}

// Inflation of the generation sheet to `loadFactor` (in/out). A narrow strap under a follower
// pressure can reach a limit point (it curls, Newton stalls) before the full pressure; the sheet
// is then inflated as far as it goes instead: the target is halved (at most kInflationHalvings
// times) until a solve converges, and `loadFactor` is lowered to it so that later stages and the
// release start from there. The pressure only lifts the sheet off the bones before it settles,
// so a lower one changes the path the release takes, not what is asked of the rest state.
// Returns the Newton iterations; rethrows when even the smallest target fails.
constexpr int kInflationHalvings = 3;
int inflatePartially(ShellNewtonSolver& solver, double& loadFactor) {
    int iterations = 0;
    for (int halving = 0;; ++halving) {
        try {
            iterations += solver.solve(loadFactor).iterations;
            return iterations;
        } catch (const ConvergenceError& e) {
            iterations += e.getIterations();
            const double start = solver.getLoadFactor();  // the state the solve returned to
            if (halving == kInflationHalvings || !(loadFactor > start))
                throw;
            loadFactor = start + 0.5 * (loadFactor - start);
        }
    }
}

}  // namespace

MuscleShape parseMuscleShape(const std::string& text) {
    if (text == "broadToBroad")
        return MuscleShape::BroadToBroad;
    if (text == "broadToNarrow")
        return MuscleShape::BroadToNarrow;
    if (text == "narrowToNarrow")
        return MuscleShape::NarrowToNarrow;
    throw Error("unknown muscle shape '" + text +
                "' (expected broadToBroad, broadToNarrow or narrowToNarrow)");
}

const char* getMuscleShapeName(MuscleShape shape) {
    switch (shape) {
        case MuscleShape::BroadToBroad:
            return "broadToBroad";
        case MuscleShape::BroadToNarrow:
            return "broadToNarrow";
        case MuscleShape::NarrowToNarrow:
            return "narrowToNarrow";
    }
    return "?";
}

MuscleResolution getMuscleResolution(MuscleShape shape) {
    MuscleResolution r;
    switch (shape) {
        case MuscleShape::BroadToBroad:
            r.numControlAlong = 9;
            r.numControlAcross = 7;
            r.numSamplesAlong = 27;
            r.numSamplesAcross = 21;
            break;
        case MuscleShape::BroadToNarrow:
            r.numControlAlong = 10;
            r.numControlAcross = 6;
            r.numSamplesAlong = 30;
            r.numSamplesAcross = 18;
            break;
        case MuscleShape::NarrowToNarrow:
            r.numControlAlong = 9;
            r.numControlAcross = 4;
            r.numSamplesAlong = 27;
            r.numSamplesAcross = 12;
            break;
    }
    return r;
}

MuscleGenerator::MuscleGenerator(std::vector<MuscleGeneratorBone> bones,
                                 const MuscleGeneratorOptions& options)
    : m_bones(std::move(bones)), m_options(options) {
    std::set<std::string> names;
    for (const auto& b : m_bones)
        if (!names.insert(b.name).second)
            throw Error("MuscleGenerator: bone '" + b.name + "' given twice");
    if (options.degree < 2)
        throw Error("MuscleGenerator: degree must be >= 2");
    if (!(options.sheetShearModulus_Pa > 0) || !(options.sheetThickness_m > 0) ||
        !(options.contactStiffness_Pa_per_m > 0) || !(options.contactGap_m >= 0) ||
        !(options.narrowWidth_m > 0) || options.numLoadSteps < 1 || options.pathIterations < 0 ||
        !(options.attachmentBand_m >= 0) || options.attachmentBandIterations < 0 ||
        !(options.attachmentFitTolerance_m > 0) || !(options.fitFairing >= 0) ||
        !(options.retryCurvature_per_m >= 0) || !(options.retryPenetration_m > 0) ||
        !(options.retrySheetThickness_m > 0) || options.retryContactSidePoints < 0 ||
        options.contactSidePoints < 0)
        throw Error("MuscleGenerator: invalid options (moduli, widths and steps must be positive)");
}

const MuscleGeneratorBone& MuscleGenerator::getBone(const std::string& name) const {
    for (const auto& b : m_bones)
        if (b.name == name)
            return b;
    throw Error("MuscleGenerator: no bone '" + name + "'");
}

Eigen::Matrix3Xd MuscleGenerator::makeGuidedLines(const Eigen::Matrix3Xd& origin,
                                                  const Eigen::Matrix3Xd& guide,
                                                  const Eigen::Matrix3Xd& insertion, int nA,
                                                  std::vector<int>* guideIndex) {
    const int nB = static_cast<int>(origin.cols());
    if (nA < 3 || insertion.cols() != nB || (guide.cols() != 0 && guide.cols() != nB))
        throw Error(
            "MuscleGenerator::makeGuidedLines: origin, guide and insertion need the same "
            "number of points and nA >= 3");
    if (guideIndex)
        guideIndex->clear();
    Eigen::Matrix3Xd grid(3, nA * nB);
    for (int b = 0; b < nB; ++b) {
        const Eigen::Vector3d o = origin.col(b), i = insertion.col(b);
        if (guide.cols() == 0) {
            for (int a = 0; a < nA; ++a) {
                const double t = double(a) / (nA - 1);
                grid.col(a + nA * b) = (1 - t) * o + t * i;
            }
            continue;
        }
        const Eigen::Vector3d g = guide.col(b), d = i - o;
        const double t = d.squaredNorm() > 0 ? (g - o).dot(d) / d.squaredNorm() : 0.5;
        const int ag = std::clamp(static_cast<int>(std::lround(t * (nA - 1))), 1, nA - 2);
        if (guideIndex)
            guideIndex->push_back(ag);
        for (int a = 0; a <= ag; ++a)
            grid.col(a + nA * b) = o + (double(a) / ag) * (g - o);
        for (int a = ag + 1; a < nA; ++a)
            grid.col(a + nA * b) = g + (double(a - ag) / (nA - 1 - ag)) * (i - g);
    }
    return grid;
}

Eigen::Matrix3Xd MuscleGenerator::resamplePolyline(const Eigen::Matrix3Xd& polyline, int count) {
    if (polyline.cols() == 0)
        throw Error("MuscleGenerator::resamplePolyline: empty polyline");
    if (count < 1)
        throw Error("MuscleGenerator::resamplePolyline: count must be >= 1");
    const int n = static_cast<int>(polyline.cols());
    std::vector<double> s(n, 0.0);
    for (int i = 1; i < n; ++i)
        s[i] = s[i - 1] + (polyline.col(i) - polyline.col(i - 1)).norm();
    Eigen::Matrix3Xd out(3, count);
    if (n == 1 || s.back() <= 0) {
        for (int k = 0; k < count; ++k)
            out.col(k) = polyline.col(0);
        return out;
    }
    int seg = 0;
    for (int k = 0; k < count; ++k) {
        const double target = count == 1 ? 0.0 : s.back() * k / (count - 1);
        while (seg < n - 2 && s[seg + 1] < target)
            ++seg;
        const double len = s[seg + 1] - s[seg];
        const double t = len > 0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
        out.col(k) = (1 - t) * polyline.col(seg) + t * polyline.col(seg + 1);
    }
    out.col(0) = polyline.col(0);
    out.col(count - 1) = polyline.col(n - 1);
    return out;
}

double MuscleGenerator::calcDistanceToPolyline(const Eigen::Vector3d& p,
                                               const Eigen::Matrix3Xd& line) {
    if (line.cols() == 0)
        return 1e300;
    double best = (p - line.col(0)).norm();
    for (int i = 0; i + 1 < line.cols(); ++i) {
        const Eigen::Vector3d a = line.col(i), ab = line.col(i + 1) - a;
        const double l2 = ab.squaredNorm();
        const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, (p - a - t * ab).norm());
    }
    return best;
}

KnotVector MuscleGenerator::refineKnotsForCurves(const std::vector<Eigen::Matrix3Xd>& curves,
                                                 const KnotVector& initial, double tolerance_m,
                                                 int maxNumBasis) {
    if (!(tolerance_m > 0))
        throw Error("MuscleGenerator::refineKnotsForCurves: tolerance must be positive");
    for (const auto& c : curves)
        if (c.cols() < 2 || !c.allFinite())
            throw Error(
                "MuscleGenerator::refineKnotsForCurves: each curve needs >= 2 finite points");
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

Eigen::Matrix3Xd MuscleGenerator::fitCurveWithinTolerance(const BSplineBasis& basis,
                                                          const Eigen::Matrix3Xd& curve,
                                                          double tolerance_m) {
    if (!(tolerance_m > 0))
        throw Error("MuscleGenerator::fitCurveWithinTolerance: tolerance must be positive");
    if (curve.cols() < 2 || !curve.allFinite())
        throw Error("MuscleGenerator::fitCurveWithinTolerance: the curve needs >= 2 finite points");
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
                worst = std::max(worst, calcDistanceToPolyline(x, curve));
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

double MuscleGenerator::findSignedDistance(const Eigen::Vector3d& p_G,
                                           const std::vector<std::string>& bones,
                                           Eigen::Vector3d* n_G) const {
    double best = 1e300;
    for (const auto& b : m_bones) {
        if (!b.surface)
            continue;
        if (!bones.empty() && std::find(bones.begin(), bones.end(), b.name) == bones.end())
            continue;
        const ContactQuery q = b.surface->findSignedDistance(b.X_GB.inverse() * p_G);
        if (q.distance_m < best) {
            best = q.distance_m;
            if (n_G)
                *n_G = b.X_GB.linear() * q.n_B;
        }
    }
    return best;
}

Eigen::Matrix3Xd MuscleGenerator::prepareAttachment(const MuscleSegmentDefinition& def,
                                                    const MuscleAttachmentCurve& curve,
                                                    const Eigen::Vector3d& towards_G) const {
    const std::string where = "MuscleGenerator: muscle '" + def.name + "': ";
    if (curve.p_B_m.cols() == 0)
        throw Error(where + "empty attachment curve on " + curve.bone);
    if (!curve.p_B_m.allFinite())
        throw Error(where + "non-finite attachment point on " + curve.bone);
    const MuscleGeneratorBone* bone = nullptr;
    for (const auto& b : m_bones)
        if (b.name == curve.bone)
            bone = &b;
    if (!bone)
        throw Error(where + "attachment on unknown bone '" + curve.bone + "'");
    Eigen::Matrix3Xd p_G = bone->X_GB * curve.p_B_m;
    // projection onto the bone (a few closest-point steps: exact for a point near the surface)
    auto project = [&](Eigen::Vector3d p) {
        if (!bone->surface)
            return p;
        for (int it = 0; it < 4; ++it) {
            const ContactQuery q = bone->surface->findSignedDistance(bone->X_GB.inverse() * p);
            p = bone->X_GB * q.p_BClosest;
        }
        return p;
    };
    if (p_G.cols() == 1) {
        // a narrow attachment: a segment across the line of action, tangent to the bone
        const Eigen::Vector3d c = project(p_G.col(0));
        Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
        if (bone->surface)
            n = bone->X_GB.linear() *
                bone->surface->findSignedDistance(bone->X_GB.inverse() * c).n_B;
        Eigen::Vector3d e = towards_G - c;
        Eigen::Vector3d w = e.cross(n);
        if (w.norm() < 1e-12 * std::max(1.0, e.norm()))
            w = n.unitOrthogonal();
        w.normalize();
        const int numPoints = 9;
        p_G.resize(3, numPoints);
        for (int k = 0; k < numPoints; ++k) {
            const double s = m_options.narrowWidth_m * (double(k) / (numPoints - 1) - 0.5);
            p_G.col(k) = c + s * w;
        }
    }
    for (int k = 0; k < p_G.cols(); ++k)
        p_G.col(k) = project(p_G.col(k));
    // a smooth curve through the points, resampled densely by arc length and projected again
    // so that it stays on the bone
    Eigen::Matrix3Xd dense = resamplePolyline(smoothThrough(p_G, 40), 121);
    for (int k = 0; k < dense.cols(); ++k)
        dense.col(k) = project(dense.col(k));
    // smoothing on the surface: Laplacian steps (ends fixed) each followed by the projection,
    // so that kinks of the closest-point map are evened out while the curve stays on the bone
    for (int it = 0; it < kAttachmentSmoothingIterations; ++it) {
        const Eigen::Matrix3Xd previous = dense;
        for (int k = 1; k + 1 < dense.cols(); ++k)
            dense.col(k) =
                project(0.5 * previous.col(k) + 0.25 * (previous.col(k - 1) + previous.col(k + 1)));
        dense = resamplePolyline(dense, static_cast<int>(dense.cols()));
        for (int k = 1; k + 1 < dense.cols(); ++k)
            dense.col(k) = project(dense.col(k));
    }
    if (bone->surface && m_options.attachmentBand_m > 0)
        dense = smoothWithinBand(dense, *bone->getMeasureSurface(), bone->X_GB,
                                 m_options.attachmentBand_m, m_options.attachmentBandIterations);
    return dense;
}

Eigen::Matrix3Xd MuscleGenerator::smoothWithinBand(const Eigen::Matrix3Xd& curve_G,
                                                   const ContactSurface& surface,
                                                   const Eigen::Isometry3d& X_GB, double band_m,
                                                   int iterations) {
    if (!(band_m >= 0) || iterations < 0)
        throw Error("MuscleGenerator::smoothWithinBand: band and iterations must be >= 0");
    if (!curve_G.allFinite())
        throw Error("MuscleGenerator::smoothWithinBand: non-finite curve point");
    const int n = static_cast<int>(curve_G.cols());
    if (n < 4)
        return curve_G;
    const Eigen::Isometry3d X_BG = X_GB.inverse();
    // moves x along the distance gradient to the nearest point of the band |d| <= band_m
    auto clamp = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d {
        const ContactQuery q = surface.findSignedDistance(X_BG * x);
        if (std::abs(q.distance_m) <= band_m)
            return x;
        const double side = q.distance_m > 0 ? 1.0 : -1.0;
        return X_GB * Eigen::Vector3d(q.p_BClosest + side * band_m * q.n_B);
    };
    Eigen::Matrix3Xd x = curve_G;
    for (int k = 0; k < n; ++k)
        x.col(k) = clamp(x.col(k));
    // Jacobi steps of the fourth difference (bi-Laplacian): it flattens bumps of a few point
    // spacings fast but leaves a curve of constant curvature (an arc over a round bone) in
    // place, where a Laplacian would pull it towards its chord. Two ghost points at each end
    // continue the curve cubically (an arc's ghosts are then off by O(h^4), not O(h^3)); the
    // end points move only through the clamp.
    Eigen::Matrix3Xd ext(3, n + 4);
    for (int it = 0; it < iterations; ++it) {
        ext.middleCols(2, n) = x;
        ext.col(1) = 4 * x.col(0) - 6 * x.col(1) + 4 * x.col(2) - x.col(3);
        ext.col(0) = 4 * ext.col(1) - 6 * x.col(0) + 4 * x.col(1) - x.col(2);
        ext.col(n + 2) = 4 * x.col(n - 1) - 6 * x.col(n - 2) + 4 * x.col(n - 3) - x.col(n - 4);
        ext.col(n + 3) = 4 * ext.col(n + 2) - 6 * x.col(n - 1) + 4 * x.col(n - 2) - x.col(n - 3);
        for (int k = 0; k < n; ++k) {
            const Eigen::Vector3d d4 = ext.col(k) - 4 * ext.col(k + 1) + 6 * ext.col(k + 2) -
                                       4 * ext.col(k + 3) + ext.col(k + 4);
            const Eigen::Vector3d normal =
                X_GB.linear() * surface.findSignedDistance(X_BG * ext.col(k + 2)).n_B;
            // only the part along the bone normal: the course of the curve on the bone is kept
            x.col(k) = clamp(ext.col(k + 2) - kBandSmoothingStep * normal.dot(d4) * normal);
        }
    }
    return x;
}

Eigen::Matrix3Xd MuscleGenerator::pushAlongGradient(const Eigen::Matrix3Xd& start, int nA, int nB,
                                                    const std::vector<int>& guideIndex,
                                                    const std::vector<std::string>& contactBones,
                                                    int iterations) const {
    Eigen::Matrix3Xd grid = start;
    Eigen::Matrix3Xd smoothed = grid;
    const double c = m_options.pathClearance_m;
    for (int it = 0; it < iterations; ++it) {
        // Laplacian smoothing (Jacobi, so the result does not depend on the visiting order)
        for (int b = 0; b < nB; ++b)
            for (int a = 1; a + 1 < nA; ++a) {
                if (!guideIndex.empty() && a == guideIndex[b])
                    continue;  // the guide points stay (they are only pushed out of bone)
                Eigen::Vector3d mean = grid.col(a - 1 + nA * b) + grid.col(a + 1 + nA * b);
                int count = 2;
                // across only between the two side paths: smoothing a side path towards its
                // one inner neighbour would narrow the sheet at every iteration
                if (b > 0 && b + 1 < nB) {
                    mean += grid.col(a + nA * (b - 1)) + grid.col(a + nA * (b + 1));
                    count += 2;
                }
                mean /= count;
                smoothed.col(a + nA * b) =
                    grid.col(a + nA * b) + m_options.pathSmoothing * (mean - grid.col(a + nA * b));
            }
        grid = smoothed;
        // push out of every contact bone along the distance gradient
        for (int b = 0; b < nB; ++b)
            for (int a = 1; a + 1 < nA; ++a) {
                Eigen::Vector3d x = grid.col(a + nA * b);
                for (const auto& name : contactBones) {
                    const MuscleGeneratorBone& bone = getBone(name);
                    const ContactQuery q =
                        bone.surface->findSignedDistance(bone.X_GB.inverse() * x);
                    if (q.distance_m < c)
                        x += (c - q.distance_m) * (bone.X_GB.linear() * q.n_B);
                }
                grid.col(a + nA * b) = x;
            }
        smoothed = grid;
    }
    return grid;
}

Eigen::Matrix3Xd MuscleGenerator::lowerOntoBones(
    const Eigen::Matrix3Xd& lines, int nA, int nB, const std::vector<int>& guideIndex,
    const std::vector<std::string>& contactBones) const {
    const int n = nA * nB;
    // unit normal of the ruled sheet through the lines (central differences, one-sided at the
    // sides and the ends)
    Eigen::Matrix3Xd normal(3, n);
    for (int b = 0; b < nB; ++b)
        for (int a = 0; a < nA; ++a) {
            const int a0 = std::clamp(a - 1, 0, nA - 2), b0 = std::max(0, b - 1),
                      b1 = std::min(nB - 1, b + 1);
            const Eigen::Vector3d along = lines.col(a0 + 1 + nA * b) - lines.col(a0 + nA * b);
            const Eigen::Vector3d across = lines.col(a + nA * b1) - lines.col(a + nA * b0);
            const Eigen::Vector3d nrm = along.cross(across);
            if (!(nrm.norm() > 1e-12 * along.squaredNorm()))
                throw Error(
                    "MuscleGenerator: the straight lines between the attachments are "
                    "degenerate (the attachment curves run along the line of action)");
            normal.col(a + nA * b) = nrm.normalized();
        }
    const double c = m_options.pathClearance_m;
    // the side of the sheet the bones are left on: where most of the depth inside them points
    double vote = 0;
    for (int b = 0; b < nB; ++b)
        for (int a = 1; a + 1 < nA; ++a) {
            const int i = a + nA * b;
            for (const auto& name : contactBones) {
                const MuscleGeneratorBone& bone = getBone(name);
                const ContactQuery q = bone.surface->findSignedDistance(
                    bone.X_GB.inverse() * Eigen::Vector3d(lines.col(i)));
                if (q.distance_m < c)
                    vote += (c - q.distance_m) * (bone.X_GB.linear() * q.n_B).dot(normal.col(i));
            }
        }
    const double side = vote < 0 ? -1.0 : 1.0;
    // lift profile sin(pi t) along each line (0 at the attachments)
    Eigen::VectorXd profile(n);
    for (int b = 0; b < nB; ++b)
        for (int a = 0; a < nA; ++a)
            profile(a + nA * b) = std::sin(M_PI * a / (nA - 1));
    const auto lifted = [&](double height_m) {
        Eigen::Matrix3Xd x = lines;
        for (int i = 0; i < n; ++i)
            x.col(i) += side * height_m * profile(i) * normal.col(i);
        return x;
    };
    const auto clearsBones = [&](const Eigen::Matrix3Xd& x) {
        for (int b = 0; b < nB; ++b)
            for (int a = 1; a + 1 < nA; ++a)
                if (findSignedDistance(x.col(a + nA * b), contactBones) < c)
                    return false;
        return true;
    };
    // the lowest arc of 5, 10, 20, 40 or 80 mm that clears every bone
    double height_m = 5e-3;
    while (height_m < 0.08 && !clearsBones(lifted(height_m)))
        height_m *= 2;
    // lowered in steps of at most half the clearance; each step pushes the points it brought
    // into a bone back out along the distance gradient, which near the surface of a bone
    // approached from outside points back to that side
    const int steps = static_cast<int>(std::ceil(height_m / (0.5 * c)));
    Eigen::Matrix3Xd x = lifted(height_m);
    for (int k = 0; k < steps; ++k) {
        for (int b = 0; b < nB; ++b)
            for (int a = 1; a + 1 < nA; ++a) {
                const int i = a + nA * b;
                x.col(i) -= side * (height_m / steps) * profile(i) * normal.col(i);
            }
        // one iteration of smoothing and push-out
        x = pushAlongGradient(x, nA, nB, guideIndex, contactBones, 1);
    }
    return pushAlongGradient(x, nA, nB, guideIndex, contactBones, m_options.pathIterations);
}

GeneratedMuscle MuscleGenerator::generate(const MuscleSegmentDefinition& definition) const {
    return generate(definition, getMuscleResolution(definition.shape));
}

std::pair<int, double> MuscleGenerator::calcBadness(const GeneratedMuscle& m) const {
    // settled and released first, then the smaller of penetration per contact gap and
    // curvature per 1 / clearance (a fold counts as unbounded)
    const MuscleGenerationMetrics q = calcMetrics(m);
    const double shape =
        q.minNeighbourNormalCosine > 0 ? q.maxCurvature_per_m * m_options.pathClearance_m : 1e300;
    return {m.mechanicsConverged && m.releasedLoadFactor == 0 ? 0 : 1,
            std::max(q.maxPenetration_m / m_options.contactGap_m, shape)};
}

GeneratedMuscle MuscleGenerator::generate(const MuscleSegmentDefinition& def,
                                          const MuscleResolution& res) const {
    if (m_options.retryCurvature_per_m > 0 && m_options.runMechanics) {
        // the thin sheet first; where its rest state curls tighter than the bound or lies
        // deeper in a bone, the thicker sheet too, and the better one is kept (see
        // retryCurvature_per_m)
        MuscleGeneratorOptions options = m_options;
        options.retryCurvature_per_m = 0;
        GeneratedMuscle thin = MuscleGenerator(m_bones, options).generate(def, res);
        const bool same = m_options.retrySheetThickness_m == m_options.sheetThickness_m &&
                          m_options.retryContactSidePoints == m_options.contactSidePoints;
        const MuscleGenerationMetrics q = calcMetrics(thin);
        if (same || (q.maxCurvature_per_m <= m_options.retryCurvature_per_m &&
                     q.maxPenetration_m <= m_options.retryPenetration_m))
            return thin;
        options.sheetThickness_m = m_options.retrySheetThickness_m;
        options.contactSidePoints = m_options.retryContactSidePoints;
        GeneratedMuscle thick = MuscleGenerator(m_bones, options).generate(def, res);
        const double both = thin.totalTime_s + thick.totalTime_s;
        GeneratedMuscle& kept = calcBadness(thick) < calcBadness(thin) ? thick : thin;
        kept.totalTime_s = both;  // the time to generate it includes the other candidate
        return std::move(kept);
    }
    if (m_options.pathPush == MusclePathPush::GradientThenLowered) {
        // the gradient path first; where its fit has a fold or a cusp, the lowered path is
        // generated too and the better settled sheet is kept (see MusclePathPush)
        MuscleGeneratorOptions options = m_options;
        options.pathPush = MusclePathPush::Gradient;
        GeneratedMuscle gradient = MuscleGenerator(m_bones, options).generate(def, res);
        if (def.guide.p_B_m.cols() > 0 ||
            calcIrregularity(*gradient.fittedSurface) <= 1.0 / m_options.pathClearance_m)
            return gradient;
        options.pathPush = MusclePathPush::LoweredFromOutside;
        GeneratedMuscle lowered = MuscleGenerator(m_bones, options).generate(def, res);
        const double both = gradient.totalTime_s + lowered.totalTime_s;
        GeneratedMuscle& kept = calcBadness(lowered) < calcBadness(gradient) ? lowered : gradient;
        kept.totalTime_s = both;  // the time to generate it includes the other candidate
        return std::move(kept);
    }
    const auto start = Clock::now();
    const std::string where = "MuscleGenerator: muscle '" + def.name + "': ";
    const int p = m_options.degree;
    if (res.numControlAlong < p + 1 || res.numControlAcross < p + 1 ||
        res.numSamplesAlong < res.numControlAlong || res.numSamplesAcross < res.numControlAcross)
        throw Error(where + "resolution too small for the degree");
    if (!(def.thickness_m > 0))
        throw Error(where + "thickness must be positive");

    GeneratedMuscle out;
    out.name = def.name;
    out.generationSheetThickness_m = m_options.sheetThickness_m;
    out.shape = def.shape;
    out.originBone = def.origin.bone;
    out.insertionBone = def.insertion.bone;
    for (const auto& b : m_bones)
        if (b.surface &&
            (def.contactBones.empty() || std::find(def.contactBones.begin(), def.contactBones.end(),
                                                   b.name) != def.contactBones.end()))
            out.contactBones.push_back(b.name);
    for (const auto& name : def.contactBones)
        getBone(name);

    // 1. attachment curves in G
    auto centroid = [&](const MuscleAttachmentCurve& c) {
        const Eigen::Vector3d mean_B = c.p_B_m.rowwise().mean();
        return Eigen::Vector3d(getBone(c.bone).X_GB * mean_B);
    };
    if (def.origin.p_B_m.cols() == 0 || def.insertion.p_B_m.cols() == 0)
        throw Error(where + "empty attachment curve");
    const Eigen::Vector3d originCentre = centroid(def.origin);
    const Eigen::Vector3d insertionCentre = centroid(def.insertion);
    out.originCurve_G = prepareAttachment(def, def.origin, insertionCentre);
    out.insertionCurve_G = prepareAttachment(def, def.insertion, originCentre);
    {
        // untwist: the insertion runs in the same sense as the origin
        const Eigen::Vector3d o0 = out.originCurve_G.leftCols<1>(),
                              o1 = out.originCurve_G.rightCols<1>();
        const Eigen::Vector3d i0 = out.insertionCurve_G.leftCols<1>(),
                              i1 = out.insertionCurve_G.rightCols<1>();
        if ((o0 - i0).norm() + (o1 - i1).norm() > (o0 - i1).norm() + (o1 - i0).norm())
            out.insertionCurve_G = out.insertionCurve_G.rowwise().reverse().eval();
    }

    // knots across: those of the category, refined where an attachment edge cannot follow its
    // curve; enough samples across that every knot span holds at least three
    const KnotVector knotsV = refineKnotsForCurves(
        {out.originCurve_G, out.insertionCurve_G},
        KnotVector::openUniform(p, res.numControlAcross - p), m_options.attachmentFitTolerance_m,
        std::max(res.numControlAcross, m_options.maxControlAcross));
    int numSamplesAcross = res.numSamplesAcross;
    {
        const std::vector<double> breaks = knotsV.getBreakpoints();
        double minSpan = 1.0;
        for (size_t e = 0; e + 1 < breaks.size(); ++e)
            minSpan = std::min(minSpan, breaks[e + 1] - breaks[e]);
        numSamplesAcross =
            std::max(numSamplesAcross, static_cast<int>(std::ceil(3.0 / minSpan)) + 1);
    }

    // 2. initial path grid, point (a, b) = column a + nA b, a along, b across
    const auto pathStart = Clock::now();
    const int nA = res.numSamplesAlong, nB = numSamplesAcross;
    const Eigen::Matrix3Xd O = resamplePolyline(out.originCurve_G, nB);
    const Eigen::Matrix3Xd I = resamplePolyline(out.insertionCurve_G, nB);
    Eigen::Matrix3Xd guide_G;
    if (def.guide.p_B_m.cols() > 0) {
        if (!def.guide.p_B_m.allFinite())
            throw Error(where + "non-finite guide point");
        const Eigen::Matrix3Xd g_G = getBone(def.guide.bone).X_GB * def.guide.p_B_m;
        guide_G = resamplePolyline(smoothThrough(g_G, 40), nB);
        // the guide runs across in the sense of the origin curve as used
        if ((guide_G.col(0) - O.col(0)).norm() + (guide_G.col(nB - 1) - O.col(nB - 1)).norm() >
            (guide_G.col(0) - O.col(nB - 1)).norm() + (guide_G.col(nB - 1) - O.col(0)).norm())
            guide_G = guide_G.rowwise().reverse().eval();
    }
    std::vector<int> guideIndex;  // per path b the sample through its guide point, if any
    const Eigen::Matrix3Xd lines = makeGuidedLines(O, guide_G, I, nA, &guideIndex);
    Eigen::Matrix3Xd grid = m_options.pathPush == MusclePathPush::LoweredFromOutside
                                ? lowerOntoBones(lines, nA, nB, guideIndex, out.contactBones)
                                : pushAlongGradient(lines, nA, nB, guideIndex, out.contactBones,
                                                    m_options.pathIterations);
    out.pathPush = m_options.pathPush == MusclePathPush::LoweredFromOutside
                       ? MusclePathPush::LoweredFromOutside
                       : MusclePathPush::Gradient;
    out.initialPath_G = grid;
    out.numPathAlong = nA;
    out.numPathAcross = nB;
    out.pathTime_s = secondsSince(pathStart);

    // 3. least-squares fit
    const auto fitStart = Clock::now();
    // parameters along: the mean normalised arc length of the paths
    const auto calcParamsU = [&](const Eigen::Matrix3Xd& path) {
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
    };
    std::vector<double> paramsU = calcParamsU(grid), paramsV(nB);
    for (int b = 0; b < nB; ++b)
        paramsV[b] = double(b) / (nB - 1);
    const KnotVector knotsU = KnotVector::openUniform(p, res.numControlAlong - p);
    BSplineSurface fitted = BSplineSurface::fitLeastSquares(grid, paramsU, paramsV, knotsU, knotsV);
    // attachment rows follow the dense curves
    const Eigen::Matrix3Xd rowO = fitCurveWithinTolerance(fitted.getBasisV(), out.originCurve_G,
                                                          m_options.attachmentFitTolerance_m);
    const Eigen::Matrix3Xd rowI = fitCurveWithinTolerance(fitted.getBasisV(), out.insertionCurve_G,
                                                          m_options.attachmentFitTolerance_m);
    // Interior rows fitted with the two edge rows fixed: replacing the edges of a free fit kinks
    // the surface next to them, and where the path bends around a bone close to an attachment
    // that kink folds it. The tensor-product least-squares problem with fixed rows separates:
    // P_int = Nu_int^+ R (Nv^+)^T per coordinate. Nv is augmented by a fairing term on the
    // second differences of the control points across, so that a crease of the path grid (paths
    // pushed to either side of a bone edge) is not fitted into a curl of the sheet's side.
    const auto fitWithEdges = [&](const Eigen::Matrix3Xd& points) {
        Eigen::Matrix3Xd P = fitted.getControlPoints();
        const int nU = fitted.getNumU(), nV = fitted.getNumV();
        Eigen::MatrixXd Nu(nA, nU), Nv = Eigen::MatrixXd::Zero(nB + nV - 2, nV);
        for (int a = 0; a < nA; ++a) {
            const std::vector<double> values = fitted.getBasisU().calcAll(paramsU[a], 0);
            for (int i = 0; i < nU; ++i)
                Nu(a, i) = values[i];
        }
        for (int b = 0; b < nB; ++b) {
            const std::vector<double> values = fitted.getBasisV().calcAll(paramsV[b], 0);
            for (int j = 0; j < nV; ++j)
                Nv(b, j) = values[j];
        }
        // weight relative to the nB / nV samples each control point carries
        const double w = std::sqrt(m_options.fitFairing * nB / nV);
        for (int j = 0; j + 2 < nV; ++j) {
            Nv(nB + j, j) = w;
            Nv(nB + j, j + 1) = -2 * w;
            Nv(nB + j, j + 2) = w;
        }
        const Eigen::MatrixXd NuInt = Nu.middleCols(1, nU - 2);
        const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qrU(NuInt), qrV(Nv);
        if (qrU.rank() < nU - 2 || qrV.rank() < nV)
            throw Error(where + "surface fit is singular");
        for (int c = 0; c < 3; ++c) {
            Eigen::MatrixXd R(nA, nB);
            for (int b = 0; b < nB; ++b)
                for (int a = 0; a < nA; ++a)
                    R(a, b) = points(c, a + nA * b);
            const Eigen::VectorXd edgeO = rowO.row(c).transpose(), edgeI = rowI.row(c).transpose();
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
    };
    fitted.setControlPoints(fitWithEdges(grid));
    // orientation: the normal a3 = a1 x a2 points away from the bones on average
    bool flipped = false;
    {
        double sum = 0;
        for (int b = 0; b < nB; ++b)
            for (int a = 1; a + 1 < nA; ++a) {
                const SurfaceDerivatives d = fitted.calcDerivatives(paramsU[a], paramsV[b]);
                Eigen::Vector3d n;
                if (findSignedDistance(d.x, out.contactBones, &n) < 1e299)
                    sum += d.xu.cross(d.xv).normalized().dot(n);
            }
        if (sum < 0) {
            flipped = true;
            Eigen::Matrix3Xd P = fitted.getControlPoints();
            const int nU = fitted.getNumU(), nV = fitted.getNumV();
            for (int j = 0; j < nV; ++j)
                for (int i = 0; i < nU; ++i)
                    P.col(fitted.index(i, j)) =
                        fitted.getControlPoints().col(fitted.index(i, nV - 1 - j));
            // v -> 1 - v: the knots are mirrored too (refined knots need not be symmetric)
            std::vector<double> mirrored = knotsV.getKnots();
            std::reverse(mirrored.begin(), mirrored.end());
            for (double& k : mirrored)
                k = 1.0 - k;
            fitted = BSplineSurface(knotsU, KnotVector(knotsV.getDegree(), mirrored), P);
            out.originCurve_G = out.originCurve_G.rowwise().reverse().eval();
            out.insertionCurve_G = out.insertionCurve_G.rowwise().reverse().eval();
        }
    }
    out.fittedSurface = std::make_shared<const BSplineSurface>(fitted);
    out.fitTime_s = secondsSince(fitStart);
    for (int j = 0; j < fitted.getNumV(); ++j) {
        out.originControlPoints.push_back(fitted.index(0, j));
        out.insertionControlPoints.push_back(fitted.index(fitted.getNumU() - 1, j));
    }

    // 4.-5. inflation and release with contact
    BSplineSurface rest = fitted;
    if (m_options.runMechanics) {
        const auto mechStart = Clock::now();
        ShellMaterialParameters params;
        params.thickness_m = m_options.sheetThickness_m;
        ShellModelOptions modelOptions;
        modelOptions.bending = true;
        modelOptions.numGaussU = p + 2;
        modelOptions.numGaussV = p + 2;
        // The sheet's stress-free state is pulled towards the straight lines between the
        // attachments, so that the sheet is taut: released from the pressure it wraps tightly
        // onto the bones instead of springing back to the initial path.
        // With a guide curve the lines run through it: the straight ones cut through the bone
        // feature the guide leads the path around, and a reference pulled into it makes the
        // released sheet slide back over that feature.
        Eigen::Matrix3Xd straight(3, nA * nB);
        for (int b = 0; b < nB; ++b)
            for (int a = 0; a < nA; ++a)
                straight.col(a + nA * b) = (1 - paramsU[a]) * O.col(b) + paramsU[a] * I.col(b);
        if (guide_G.cols() > 0)
            straight = makeGuidedLines(O, guide_G, I, nA);
        ShellNewtonOptions newton;
        newton.numLoadSteps = m_options.numLoadSteps;
        newton.maxIterations = 40;
        newton.maxStepHalvings = 6;
        if (m_options.backtracking)
            newton.lineSearch = ShellLineSearch::Backtracking;
        // the exact mesh distance has normals that jump across mesh edges, which stalls Newton
        // short of round-off; 1e-5 of the force scale still fixes the geometry to micrometres
        newton.residualTolerance = 1e-5;
        newton.incrementTolerance = 1e-6;
        ShellContactOptions contactOptions;
        contactOptions.stiffness_Pa_per_m = m_options.contactStiffness_Pa_per_m;
        contactOptions.smoothingWidth_m = m_options.contactSmoothingWidth_m;
        // mesh distances have a gradient that jumps across mesh edges: a finite-difference
        // curvature tangent there is noise, so only the n n^T part is kept
        contactOptions.curvatureTangent = m_options.contactCurvatureTangent;
        contactOptions.sidePointsPerElement = m_options.contactSidePoints;
        auto contact = std::make_shared<ShellContactTerm>(contactOptions);
        for (const auto& name : out.contactBones) {
            const MuscleGeneratorBone& bone = getBone(name);
            const int i = contact->addBody(bone.getContactSurface(), m_options.contactGap_m, name);
            contact->setBodyPose(i, bone.X_GB.linear(), bone.X_GB.translation());
        }
        const double length =
            0.5 * ((O.col(0) - I.col(0)).norm() + (O.col(nB - 1) - I.col(nB - 1)).norm()) + 1e-3;
        const double pressure = m_options.inflationPressureScale * m_options.sheetShearModulus_Pa *
                                m_options.sheetThickness_m / length;
        const auto pressureLoad = std::make_shared<ShellPressureLoad>(pressure);
        // The generation sheet for a stress-free state a fraction beta of the way to the straight
        // lines, started from the fitted surface.
        auto makeSolver = [&](double beta) {
            const Eigen::Matrix3Xd blended = (1 - beta) * grid + beta * straight;
            // the stress-free state: the same fit (edges fixed, fairing) of the blended grid
            Eigen::Matrix3Xd P = fitWithEdges(blended);
            if (flipped) {
                // the fit of the initial path was mirrored in v; mirror the reference alike
                const Eigen::Matrix3Xd Q = P;
                const int nU = fitted.getNumU(), nV = fitted.getNumV();
                for (int j = 0; j < nV; ++j)
                    for (int i = 0; i < nU; ++i)
                        P.col(fitted.index(i, j)) = Q.col(fitted.index(i, nV - 1 - j));
            }
            const BSplineSurface reference(knotsU, fitted.getKnotsV(), P);
            ShellModel model(
                reference,
                std::make_shared<NeoHookeanShellMaterial>(m_options.sheetShearModulus_Pa, 2),
                params, modelOptions);
            ShellDofMap dofs(model);
            for (int k : out.originControlPoints)
                dofs.fix(k);
            for (int k : out.insertionControlPoints)
                dofs.fix(k);
            auto made =
                std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs), newton);
            made->addTerm(contact);
            made->addTerm(pressureLoad);
            return made;
        };
        // A fit with a cusp or a curl tighter than half the sheet thickness is outside the
        // domain of the shell model (a layer through the thickness with a non-positive metric):
        // no solve can start there (Newton fails before its first iteration). The sheet then
        // starts from its stress-free state and that is pulled further towards the straight
        // lines (beta doubled, up to 1) until it is a valid shell: the straight lines between
        // the attachments are as smooth as the attachment curves.
        std::unique_ptr<ShellNewtonSolver> made;
        double beta = m_options.tautness;
        for (;; beta = std::min(1.0, std::max(2 * beta, 0.05))) {
            made = makeSolver(beta);
            made->setPositions(fitted.getControlPoints());
            if (made->assemble(false).valid)
                break;
            if (m_options.validStart) {
                made->resetToReference();
                if (made->assemble(false).valid)
                    break;
            }
            if (!m_options.validStart || beta >= 1.0) {
                made->setPositions(fitted.getControlPoints());
                break;  // the solve fails below and reports it
            }
        }
        out.generationTautness = beta;
        ShellNewtonSolver& solver = *made;
        // SHELLMUSCLE_GENERATOR_TRACE=1 prints every generation solve (diagnosis)
        const bool tracing = std::getenv("SHELLMUSCLE_GENERATOR_TRACE") != nullptr;
        if (tracing)
            std::fprintf(stderr, "[generator] %s: tautness %g, start %s\n", def.name.c_str(), beta,
                         (solver.getPositions() - fitted.getControlPoints()).norm() <=
                                 1e-9 * fitted.getControlPoints().norm()
                             ? "fitted"
                             : "stress-free");
        auto trace = [&](const std::string& what, const ShellNewtonReport& r) {
            if (!tracing)
                return;
            std::fprintf(stderr,
                         "[generator] %s %s: %d it, %d load steps, %d halvings, %d line-search "
                         "cuts, %d shifted of %d factorisations, |r| %.3g / F %.3g\n",
                         def.name.c_str(), what.c_str(), r.iterations, r.loadSteps, r.stepHalvings,
                         r.lineSearchCuts, r.shiftedFactorizations, r.factorizations,
                         r.residualNorm, r.forceScale);
        };
        auto traceFailure = [&](const std::string& what, const ConvergenceError& e) {
            if (tracing)
                std::fprintf(stderr, "[generator] %s %s FAILED: %s\n", def.name.c_str(),
                             what.c_str(), e.what());
        };
        try {
            // the fit may cut into bone by millimetres: contact stiffens in stages (continuation)
            // so that the first solves need not resolve a large penetration against a stiff
            // penalty at once
            const std::vector<double> stages = {1e-3, 1e-2, 1e-1, 1.0};
            // contact stages left when the inflation fails (settled without the pressure below)
            std::vector<double> stagesLeft;
            for (size_t st = 0; st < stages.size(); ++st) {
                contactOptions.stiffness_Pa_per_m =
                    stages[st] * m_options.contactStiffness_Pa_per_m;
                contact->setOptions(contactOptions);
                try {
                    out.inflationIterations += inflatePartially(solver, out.inflatedLoadFactor);
                } catch (const ConvergenceError& e) {
                    traceFailure("inflation at contact stage " + std::to_string(stages[st]), e);
                    if (!m_options.conservativeRelease)
                        throw;
                    stagesLeft.assign(stages.begin() + st, stages.end());
                    out.inflatedLoadFactor = solver.getLoadFactor();
                    break;
                }
                if (tracing)
                    std::fprintf(stderr, "[generator] %s inflated to %g at contact stage %g\n",
                                 def.name.c_str(), out.inflatedLoadFactor, stages[st]);
            }
            // release in steps; a sheet that has lost all tension somewhere can become unstable
            // before the pressure is fully gone (the load path passes a limit point, and no
            // step past it converges). With the conservative release the rest of the pressure
            // is then removed at once and the sheet settled in one long solve, as after a failed
            // inflation: the energy line search descends to a state of equilibrium without the
            // pressure even where the load path to it does not exist. If that fails too, the
            // last converged state is kept and the pressure left on it is reported
            // (releasedLoadFactor).
            out.releasedLoadFactor = out.inflatedLoadFactor;
            std::function<bool(ShellNewtonSolver&)> settleWithoutPressure;
            auto release = [&](ShellNewtonSolver& releaseSolver, bool settleAtOnce) {
                for (const double factor : {0.5, 0.25, 0.1, 0.05, 0.02, 0.01, 0.0}) {
                    if (factor >= out.inflatedLoadFactor)
                        continue;  // a partial inflation starts the release lower
                    try {
                        const ShellNewtonReport report = releaseSolver.solve(factor);
                        out.releaseIterations += report.iterations;
                        out.releasedLoadFactor = factor;
                        trace("release to " + std::to_string(factor), report);
                    } catch (const ConvergenceError& e) {
                        traceFailure("release to " + std::to_string(factor), e);
                        if (settleAtOnce && settleWithoutPressure(releaseSolver))
                            break;
                        if (out.releasedLoadFactor == out.inflatedLoadFactor)
                            throw;  // not even the first release step: the mechanics failed
                        break;
                    }
                }
                rest.setControlPoints(releaseSolver.getPositions());
            };
            if (m_options.conservativeRelease) {
                // the follower pressure frozen at the inflated state: the same forces there, so
                // the release starts in equilibrium, but with a potential (see the option)
                const Eigen::Matrix3Xd forces =
                    pressureLoad->calcControlPointForces(solver.getModel(), solver.getPositions());
                auto dead = std::make_shared<ShellDeadLoad>();
                for (int k = 0; k < forces.cols(); ++k)
                    dead->addControlPointForce(k, forces.col(k));
                ShellNewtonOptions releaseOptions = newton;
                releaseOptions.lineSearch = ShellLineSearch::Backtracking;
                releaseOptions.modifyIndefiniteTangent = true;
                ShellNewtonSolver releaseSolver(solver.getModel(), solver.getDofMap(),
                                                releaseOptions);
                releaseSolver.addTerm(contact);
                releaseSolver.addTerm(dead);
                releaseSolver.setPositions(solver.getPositions());
                releaseSolver.setLoadFactor(solver.getLoadFactor());
                // An inflation that failed (a sheet started far inside a bone, a curl that the
                // follower pressure makes unstable) leaves the remaining contact stages to the
                // conservative solver, at the pressure reached (often none): the sheet is then
                // settled from its start without being lifted off first.
                // at a fixed load a halved step repeats the same Newton iterations from the
                // same state, so the settling gets one longer attempt instead (it converges
                // linearly under line-search cuts: 80 iterations left four thoracoscapular
                // sheets 2-300 times above the tolerance, 400 settled them)
                const auto useOneLongSolve = [&](ShellNewtonSolver& settling) {
                    settling.updOptions().numLoadSteps = 1;
                    settling.updOptions().maxStepHalvings = 0;
                    settling.updOptions().maxIterations = 10 * newton.maxIterations;
                };
                useOneLongSolve(releaseSolver);
                for (const double stage : stagesLeft) {
                    contactOptions.stiffness_Pa_per_m = stage * m_options.contactStiffness_Pa_per_m;
                    contact->setOptions(contactOptions);
                    try {
                        const ShellNewtonReport report =
                            releaseSolver.solve(releaseSolver.getLoadFactor());
                        out.inflationIterations += report.iterations;
                        trace("settling at contact stage " + std::to_string(stage), report);
                    } catch (const ConvergenceError& e) {
                        traceFailure("settling at contact stage " + std::to_string(stage), e);
                        throw;
                    }
                }
                releaseSolver.updOptions() = releaseOptions;
                // the long solve at zero load of a release that stalls (see above)
                settleWithoutPressure = [&](ShellNewtonSolver& stalled) {
                    const ShellNewtonOptions stepped = stalled.getOptions();
                    useOneLongSolve(stalled);
                    bool settled = false;
                    try {
                        const double stalledAt = out.releasedLoadFactor;
                        const ShellNewtonReport report = stalled.solve(0.0);
                        out.releaseIterations += report.iterations;
                        out.releasedLoadFactor = 0.0;
                        out.releaseStalledAt = stalledAt;
                        trace("settling without the pressure", report);
                        if (!out.mechanicsMessage.empty())
                            out.mechanicsMessage += "; ";
                        else
                            out.mechanicsMessage = where;
                        out.mechanicsMessage += "the release stalled below the load factor " +
                                                std::to_string(stalledAt) +
                                                "; the rest of the pressure was removed at once";
                        settled = true;
                    } catch (const ConvergenceError& e) {
                        traceFailure("settling without the pressure", e);
                    }
                    stalled.updOptions() = stepped;
                    return settled;
                };
                if (!stagesLeft.empty())
                    out.mechanicsMessage = where +
                                           "the inflation failed; settled from the load factor " +
                                           std::to_string(out.inflatedLoadFactor) + " reached";
                release(releaseSolver, true);
            } else {
                release(solver, false);
            }
            out.mechanicsConverged = true;
        } catch (const ConvergenceError& e) {
            // the fitted surface stays the rest state; the failure is reported, not hidden
            out.mechanicsConverged = false;
            out.releasedLoadFactor = 1.0;  // nothing was released onto the rest state
            out.mechanicsMessage = where + "generation solve failed: " + e.what();
        }
        out.mechanicsTime_s = secondsSince(mechStart);
    }
    out.restSurface = std::make_shared<const BSplineSurface>(rest);

    // 6. fibre field and rest fibre lengths
    out.fibreField =
        std::make_shared<const LaplaceFibreField>(rest, ShellEdge::UMin, ShellEdge::UMax);
    const int numLength = 64;
    for (int b = 0; b < nB; ++b) {
        const double v = double(b) / (nB - 1);
        double length = 0;
        Eigen::Vector3d prev = rest.calcPoint(0.0, v);
        for (int k = 1; k <= numLength; ++k) {
            const Eigen::Vector3d x = rest.calcPoint(double(k) / numLength, v);
            length += (x - prev).norm();
            prev = x;
        }
        out.restFibreLength_m.push_back(length);
    }
    out.totalTime_s = secondsSince(start);
    return out;
}

MuscleGenerationMetrics MuscleGenerator::calcMetrics(const GeneratedMuscle& muscle) const {
    if (!muscle.restSurface)
        throw Error("MuscleGenerator::calcMetrics: muscle without surface");
    const BSplineSurface& s = *muscle.restSurface;
    MuscleGenerationMetrics m;
    const int n = calcNumSamples(s);
    m.numSamples = n;
    // attachments
    for (int j = 0; j <= n; ++j) {
        const double v = double(j) / n;
        m.maxAttachmentError_m =
            std::max({m.maxAttachmentError_m,
                      calcDistanceToPolyline(s.calcPoint(0.0, v), muscle.originCurve_G),
                      calcDistanceToPolyline(s.calcPoint(1.0, v), muscle.insertionCurve_G)});
    }
    for (int e = 0; e < 2; ++e) {
        const MuscleGeneratorBone& bone =
            getBone(e == 0 ? muscle.originBone : muscle.insertionBone);
        if (!bone.getMeasureSurface())
            continue;
        const Eigen::Matrix3Xd& curve = e == 0 ? muscle.originCurve_G : muscle.insertionCurve_G;
        for (int k = 0; k < curve.cols(); ++k)
            m.maxAttachmentCurveDistance_m =
                std::max(m.maxAttachmentCurveDistance_m,
                         std::abs(bone.getMeasureSurface()
                                      ->findSignedDistance(bone.X_GB.inverse() *
                                                           Eigen::Vector3d(curve.col(k)))
                                      .distance_m));
    }
    // samples: penetration, Jacobian, curvature, folds
    const SurfaceShape shape = calcSurfaceShape(s, n);
    m.minJacobianRatio = shape.minJacobianRatio;
    m.minNeighbourNormalCosine = shape.minNeighbourNormalCosine;
    m.maxCurvature_per_m = shape.maxCurvature_per_m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const Eigen::Vector3d x = s.calcPoint(double(i) / n, double(j) / n);
            for (const auto& b : m_bones) {
                if (!b.surface)
                    continue;
                const double dist =
                    b.getMeasureSurface()->findSignedDistance(b.X_GB.inverse() * x).distance_m;
                if (-dist > m.maxPenetration_m) {
                    m.maxPenetration_m = -dist;
                    m.deepestBone = b.name;
                }
            }
        }
    // straight lines between matching attachment points
    const int nB = 15, nL = 60;
    const Eigen::Matrix3Xd O = resamplePolyline(muscle.originCurve_G, nB);
    const Eigen::Matrix3Xd I = resamplePolyline(muscle.insertionCurve_G, nB);
    int through = 0;
    for (int b = 0; b < nB; ++b) {
        double depth = -1e300;
        for (int k = 1; k < nL; ++k) {
            const double t = 0.02 + 0.96 * double(k) / nL;
            const Eigen::Vector3d x = (1 - t) * O.col(b) + t * I.col(b);
            depth = std::max(depth, -findSignedDistance(x, {}));
        }
        if (depth > 0)
            ++through;
        m.straightLineMaxDepth_m = std::max(m.straightLineMaxDepth_m, depth);
        if (b == nB / 2)
            m.straightLineMidDepth_m = depth;
    }
    m.straightLineFractionThroughBone = double(through) / nB;
    return m;
}

double MuscleGenerator::calcMinDistanceNear(const GeneratedMuscle& muscle, const std::string& bone,
                                            const Eigen::Vector3d& centre_G,
                                            double radius_m) const {
    const MuscleGeneratorBone& b = getBone(bone);
    if (!b.surface)
        throw Error("MuscleGenerator: bone '" + bone + "' has no surface");
    const BSplineSurface& s = *muscle.restSurface;
    const int n = calcNumSamples(s);
    double best = 1e300;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const Eigen::Vector3d x = s.calcPoint(double(i) / n, double(j) / n);
            if ((x - centre_G).norm() > radius_m)
                continue;
            best = std::min(
                best, b.getMeasureSurface()->findSignedDistance(b.X_GB.inverse() * x).distance_m);
        }
    return best;
}

}  // namespace shellmuscle
