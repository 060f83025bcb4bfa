#pragma once
/// @file
/// Step 2 of MuscleGenerator: the initial path of a muscle around the bones.

#include <shellmuscle/generation/MuscleBoneSet.h>
#include <shellmuscle/generation/MuscleGeneratorOptions.h>
#include <shellmuscle/generation/MuscleSegmentDefinition.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// A grid of bone-avoiding paths between the attachment curves, in G (m): point (a, b) is
/// column a + nA b, a = 0..nA-1 along (a = 0 on the origin), b = 0..nB-1 across. Both curves
/// are resampled by arc length to nB points and each pair of matching points is joined by a
/// line of nA points (through the guide curve if the segment has one, makeGuidedLines()); the
/// interior points are then alternately smoothed (Laplacian along and across) and pushed out of
/// every contact bone along the distance gradient to MuscleGeneratorOptions::pathClearance_m,
/// starting from those lines (MusclePathPush::Gradient) or from the lines lifted off the bones
/// and lowered onto them (MusclePathPush::LoweredFromOutside).
class MuscleInitialPath {
public:
    /// The path of `def` between its attachment curves origin_G and insertion_G (G, m; as
    /// MuscleAttachmentCurves gives them) with numAlong x numAcross points, pushed out of the
    /// bones `contactBones` of `bones`. MusclePathPush::GradientThenLowered is pushed as
    /// Gradient (the choice between the two is MuscleRetryPolicy's).
    /// @throws shellmuscle::Error on a non-finite guide point (naming the muscle), an unknown
    ///         guide bone or degenerate straight lines (LoweredFromOutside)
    MuscleInitialPath(const MuscleBoneSet& bones, const MuscleGeneratorOptions& options,
                      const MuscleSegmentDefinition& def, const Eigen::Matrix3Xd& origin_G,
                      const Eigen::Matrix3Xd& insertion_G, int numAlong, int numAcross,
                      const std::vector<std::string>& contactBones);

    int getNumAlong() const { return m_numAlong; }
    int getNumAcross() const { return m_numAcross; }
    /// The attachment curves resampled to numAcross points (G, m).
    const Eigen::Matrix3Xd& getOrigin_G() const { return m_origin_G; }
    const Eigen::Matrix3Xd& getInsertion_G() const { return m_insertion_G; }
    /// The guide curve resampled to numAcross points in the sense of the origin (G, m); no
    /// columns without a guide.
    const Eigen::Matrix3Xd& getGuide_G() const { return m_guide_G; }
    /// Per path b the sample a through its guide point (empty without a guide).
    const std::vector<int>& getGuideIndex() const { return m_guideIndex; }
    /// The path grid (G, m), column a + nA b.
    const Eigen::Matrix3Xd& getGrid_G() const { return m_grid_G; }
    /// How the grid was pushed out of bone: Gradient or LoweredFromOutside.
    MusclePathPush getPush() const { return m_push; }

    /// Initial path lines through a guide curve: column a + nA b is the point at t = a / (nA - 1)
    /// of the polyline origin(b) -> guide(b) -> insertion(b), each leg uniform, with guide(b)
    /// at the sample a_b nearest to the parameter of its projection onto the straight line
    /// origin(b) -> insertion(b), a_b in [1, nA - 2] (guideIndex[b] = a_b if given; the path
    /// keeps these points fixed while it is smoothed). origin, guide and insertion have nB
    /// columns; an empty guide gives the straight lines (guideIndex empty).
    /// @throws shellmuscle::Error on mismatched sizes or nA < 3
    static Eigen::Matrix3Xd makeGuidedLines(const Eigen::Matrix3Xd& origin,
                                            const Eigen::Matrix3Xd& guide,
                                            const Eigen::Matrix3Xd& insertion, int nA,
                                            std::vector<int>* guideIndex = nullptr);

private:
    int m_numAlong = 0, m_numAcross = 0;
    Eigen::Matrix3Xd m_origin_G, m_insertion_G, m_guide_G;
    std::vector<int> m_guideIndex;
    Eigen::Matrix3Xd m_grid_G;
    MusclePathPush m_push = MusclePathPush::Gradient;
};

}  // namespace shellmuscle
