#pragma once
/// @file
/// Step 1 of MuscleGenerator: the attachment curves of a muscle segment on its bones.

#include <shellmuscle/contact/ContactSurface.h>
#include <shellmuscle/generation/MuscleBoneSet.h>
#include <shellmuscle/generation/MuscleGeneratorOptions.h>
#include <shellmuscle/generation/MuscleSegmentDefinition.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace shellmuscle {

/// The origin and insertion curves of a segment as the generation uses them, in G (m): each is
/// mapped to G and projected onto its bone's surface; a single point is spread to a segment of
/// MuscleGeneratorOptions::narrowWidth_m across the line of action and tangent to the bone; a
/// C1 curve (Polyline::calcSmoothCurveThrough) is laid through the points, resampled densely
/// by arc length (kNumDensePoints), projected and smoothed on the bone, and smoothed along the
/// bone normal within MuscleGeneratorOptions::attachmentBand_m (smoothWithinBand()). The
/// insertion is reversed if that untwists the sheet.
///
/// Holds references to the bones and options, which must outlive it.
class MuscleAttachmentCurves {
public:
    /// Points of a dense attachment curve.
    static constexpr int kNumDensePoints = 121;

    /// Both curves of a segment, in G (m).
    struct Curves {
        Eigen::Matrix3Xd origin_G, insertion_G;
    };

    MuscleAttachmentCurves(const MuscleBoneSet& bones, const MuscleGeneratorOptions& options);

    /// Origin and insertion of `def`, the insertion running in the same sense as the origin.
    /// @throws shellmuscle::Error naming the muscle on an empty curve, an unknown bone or a
    ///         non-finite point
    Curves calcCurves(const MuscleSegmentDefinition& def) const;
    /// One attachment curve of `def`, dense and on its bone; towards_G (m) is the other
    /// attachment's centre, which sets the direction a single point is spread across.
    /// @throws shellmuscle::Error as calcCurves()
    Eigen::Matrix3Xd calcCurve(const MuscleSegmentDefinition& def,
                               const MuscleAttachmentCurve& curve,
                               const Eigen::Vector3d& towards_G) const;

    /// A curve near a bone made smooth along the bone's normal while it stays on the bone:
    /// `iterations` Jacobi steps move each point, along the surface normal only, against the
    /// fourth difference of the curve (two ghost points at each end continue it cubically;
    /// curves of fewer than 4 points are returned as they are), and
    /// every point is then moved back along the distance gradient into the band
    /// |signed distance| <= band_m. The course of the curve along the bone is unchanged, an arc
    /// of constant curvature stays where it is, and bumps of a faceted surface a few point
    /// spacings long are flattened down to the band. curve_G in G (m), surface in its frame B
    /// with pose X_GB.
    /// @throws shellmuscle::Error on a negative band or iteration count or a non-finite point
    static Eigen::Matrix3Xd smoothWithinBand(const Eigen::Matrix3Xd& curve_G,
                                             const ContactSurface& surface,
                                             const Eigen::Isometry3d& X_GB, double band_m,
                                             int iterations);

private:
    const MuscleBoneSet& m_bones;
    const MuscleGeneratorOptions& m_options;
};

}  // namespace shellmuscle
