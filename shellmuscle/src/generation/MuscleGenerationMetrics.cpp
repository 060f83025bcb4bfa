#include <shellmuscle/Error.h>
#include <shellmuscle/generation/MuscleGenerationMetrics.h>
#include <shellmuscle/generation/Polyline.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace shellmuscle {

namespace {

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

}  // namespace

double MuscleGenerationMetrics::calcIrregularity(const BSplineSurface& s) {
    const SurfaceShape shape = calcSurfaceShape(s, calcNumSamples(s));
    if (!(shape.minJacobianRatio > 0) || !(shape.minNeighbourNormalCosine > 0))
        return 1e300;
    return shape.maxCurvature_per_m;
}

MuscleGenerationMetrics MuscleGenerationMetrics::calc(const GeneratedMuscle& muscle,
                                                      const MuscleBoneSet& bones) {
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
                      Polyline::calcDistance(s.calcPoint(0.0, v), muscle.originCurve_G),
                      Polyline::calcDistance(s.calcPoint(1.0, v), muscle.insertionCurve_G)});
    }
    for (int e = 0; e < 2; ++e) {
        const MuscleGeneratorBone& bone =
            bones.getBone(e == 0 ? muscle.originBone : muscle.insertionBone);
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
            for (const auto& b : bones.getBones()) {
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
    const Eigen::Matrix3Xd O = Polyline::resample(muscle.originCurve_G, nB);
    const Eigen::Matrix3Xd I = Polyline::resample(muscle.insertionCurve_G, nB);
    int through = 0;
    for (int b = 0; b < nB; ++b) {
        double depth = -1e300;
        for (int k = 1; k < nL; ++k) {
            const double t = 0.02 + 0.96 * double(k) / nL;
            const Eigen::Vector3d x = (1 - t) * O.col(b) + t * I.col(b);
            depth = std::max(depth, -bones.findSignedDistance(x, {}));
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

double MuscleGenerationMetrics::calcMinDistanceNear(const GeneratedMuscle& muscle,
                                                    const MuscleBoneSet& bones,
                                                    const std::string& bone,
                                                    const Eigen::Vector3d& centre_G,
                                                    double radius_m) {
    const MuscleGeneratorBone& b = bones.getBone(bone);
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
