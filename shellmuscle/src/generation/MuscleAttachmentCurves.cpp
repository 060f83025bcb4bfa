#include <shellmuscle/Error.h>
#include <shellmuscle/generation/MuscleAttachmentCurves.h>
#include <shellmuscle/generation/Polyline.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shellmuscle {

namespace {

// Samples per polyline segment of the smooth curve through the attachment points.
constexpr int kSamplesPerSegment = 40;
// Smoothing passes of the dense attachment curves on the bone.
constexpr int kAttachmentSmoothingIterations = 30;
// Step of the bi-Laplacian band smoothing (stable below 1/8).
constexpr double kBandSmoothingStep = 1.0 / 16;
// Points a single-point attachment is spread to.
constexpr int kNumSpreadPoints = 9;

}  // namespace

MuscleAttachmentCurves::MuscleAttachmentCurves(const MuscleBoneSet& bones,
                                               const MuscleGeneratorOptions& options)
    : m_bones(bones), m_options(options) {}

MuscleAttachmentCurves::Curves MuscleAttachmentCurves::calcCurves(
    const MuscleSegmentDefinition& def) const {
    const std::string where = "MuscleGenerator: muscle '" + def.name + "': ";
    auto centroid = [&](const MuscleAttachmentCurve& c) {
        const Eigen::Vector3d mean_B = c.p_B_m.rowwise().mean();
        return Eigen::Vector3d(m_bones.getBone(c.bone).X_GB * mean_B);
    };
    if (def.origin.p_B_m.cols() == 0 || def.insertion.p_B_m.cols() == 0)
        throw Error(where + "empty attachment curve");
    const Eigen::Vector3d originCentre = centroid(def.origin);
    const Eigen::Vector3d insertionCentre = centroid(def.insertion);
    Curves out;
    out.origin_G = calcCurve(def, def.origin, insertionCentre);
    out.insertion_G = calcCurve(def, def.insertion, originCentre);
    // untwist: the insertion runs in the same sense as the origin
    const Eigen::Vector3d o0 = out.origin_G.leftCols<1>(), o1 = out.origin_G.rightCols<1>();
    const Eigen::Vector3d i0 = out.insertion_G.leftCols<1>(), i1 = out.insertion_G.rightCols<1>();
    if ((o0 - i0).norm() + (o1 - i1).norm() > (o0 - i1).norm() + (o1 - i0).norm())
        out.insertion_G = out.insertion_G.rowwise().reverse().eval();
    return out;
}

Eigen::Matrix3Xd MuscleAttachmentCurves::calcCurve(const MuscleSegmentDefinition& def,
                                                   const MuscleAttachmentCurve& curve,
                                                   const Eigen::Vector3d& towards_G) const {
    const std::string where = "MuscleGenerator: muscle '" + def.name + "': ";
    if (curve.p_B_m.cols() == 0)
        throw Error(where + "empty attachment curve on " + curve.bone);
    if (!curve.p_B_m.allFinite())
        throw Error(where + "non-finite attachment point on " + curve.bone);
    const MuscleGeneratorBone* bone = m_bones.findBone(curve.bone);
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
        p_G.resize(3, kNumSpreadPoints);
        for (int k = 0; k < kNumSpreadPoints; ++k) {
            const double s = m_options.narrowWidth_m * (double(k) / (kNumSpreadPoints - 1) - 0.5);
            p_G.col(k) = c + s * w;
        }
    }
    for (int k = 0; k < p_G.cols(); ++k)
        p_G.col(k) = project(p_G.col(k));
    // a smooth curve through the points, resampled densely by arc length and projected again
    // so that it stays on the bone
    Eigen::Matrix3Xd dense = Polyline::resample(
        Polyline::calcSmoothCurveThrough(p_G, kSamplesPerSegment), kNumDensePoints);
    for (int k = 0; k < dense.cols(); ++k)
        dense.col(k) = project(dense.col(k));
    // smoothing on the surface: Laplacian steps (ends fixed) each followed by the projection,
    // so that kinks of the closest-point map are evened out while the curve stays on the bone
    for (int it = 0; it < kAttachmentSmoothingIterations; ++it) {
        const Eigen::Matrix3Xd previous = dense;
        for (int k = 1; k + 1 < dense.cols(); ++k)
            dense.col(k) =
                project(0.5 * previous.col(k) + 0.25 * (previous.col(k - 1) + previous.col(k + 1)));
        dense = Polyline::resample(dense, static_cast<int>(dense.cols()));
        for (int k = 1; k + 1 < dense.cols(); ++k)
            dense.col(k) = project(dense.col(k));
    }
    if (bone->surface && m_options.attachmentBand_m > 0)
        dense = smoothWithinBand(dense, *bone->getMeasureSurface(), bone->X_GB,
                                 m_options.attachmentBand_m, m_options.attachmentBandIterations);
    return dense;
}

Eigen::Matrix3Xd MuscleAttachmentCurves::smoothWithinBand(const Eigen::Matrix3Xd& curve_G,
                                                          const ContactSurface& surface,
                                                          const Eigen::Isometry3d& X_GB,
                                                          double band_m, int iterations) {
    if (!(band_m >= 0) || iterations < 0)
        throw Error("MuscleAttachmentCurves::smoothWithinBand: band and iterations must be >= 0");
    if (!curve_G.allFinite())
        throw Error("MuscleAttachmentCurves::smoothWithinBand: non-finite curve point");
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

}  // namespace shellmuscle
