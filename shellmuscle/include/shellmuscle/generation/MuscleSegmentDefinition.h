#pragma once
/// @file
/// What MuscleGenerator is asked to generate: a muscle segment between two attachment curves.

#include <shellmuscle/generation/MuscleShape.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// An attachment curve: an ordered polyline (or point set in curve order) in the frame of its
/// bone (m). A single point marks a narrow attachment; it is spread into a short segment (see
/// MuscleGeneratorOptions::narrowWidth_m).
struct MuscleAttachmentCurve {
    std::string bone;
    Eigen::Matrix3Xd p_B_m;
};

/// One muscle segment to generate.
struct MuscleSegmentDefinition {
    std::string name;
    MuscleAttachmentCurve origin, insertion;
    /// Bones the surface may touch (contact during generation); empty = every bone with a surface.
    std::vector<std::string> contactBones;
    /// Optional guide curve (empty p_B_m = none): points in the frame of its bone, in the same
    /// order across as the origin, that the initial path passes through (each straight line
    /// origin -> insertion becomes origin -> guide point -> insertion before it is smoothed and
    /// pushed out of the bones). It only chooses on which side of a bone feature the path
    /// starts (e.g. the subscapularis below the coracoid root); it is not projected onto its
    /// bone, not a via point of the mechanics and not part of the rest state.
    MuscleAttachmentCurve guide;
    MuscleShape shape = MuscleShape::BroadToNarrow;
    /// Muscle thickness (m), > 0 (kept for the muscle's material; the generation solve uses
    /// MuscleGeneratorOptions::sheetThickness_m).
    double thickness_m = 5e-3;
    /// Physiological cross-section area (m^2), >= 0; 0 = not known. Not used by the generation:
    /// a muscle built from the result that is given a sigma_max gets the maximum isometric force
    /// pcsa_m2 * sigma_max through a thickness texture (MuscleStrengthProfile) instead of the
    /// uniform thickness_m.
    double pcsa_m2 = 0;
    /// Fraction of the muscle's length, from the insertion, that is tendon (in [0, 0.8]); used with
    /// pcsa_m2 (MuscleStrengthOptions::tendonFraction). Default 0.2.
    double tendonFraction = 0.2;
};

}  // namespace shellmuscle
