#pragma once
/// @file
/// Quality measures of a generated muscle against its bones.

#include <shellmuscle/generation/GeneratedMuscle.h>
#include <shellmuscle/generation/MuscleBoneSet.h>
#include <shellmuscle/geometry/BSplineSurface.h>

#include <Eigen/Core>

#include <string>

namespace shellmuscle {

/// Quality measures of a generated muscle (see calc() and MuscleGenerator::calcMetrics).
struct MuscleGenerationMetrics {
    /// Largest distance (m) of the surface's attachment edges (u = 0, u = 1) from their curves.
    double maxAttachmentError_m = 0;
    /// Largest distance (m) of the attachment curves' points from their bones' measured surface
    /// (the curves are smoothed within MuscleGeneratorOptions::attachmentBand_m of it).
    double maxAttachmentCurveDistance_m = 0;
    /// Largest penetration (m, >= 0) of the rest surface into any bone, and that bone.
    double maxPenetration_m = 0;
    std::string deepestBone;
    /// Smallest |a1 x a2| over the samples relative to its mean (> 0: no degenerate point), and
    /// the smallest cosine between the normals of neighbouring samples (> 0: no fold).
    double minJacobianRatio = 0;
    double minNeighbourNormalCosine = 0;
    /// Largest absolute principal curvature (1/m).
    double maxCurvature_per_m = 0;
    /// Straight lines between matching attachment points: the deepest point (m, > 0 inside a
    /// bone) of any line, of the line between the curves' midpoints, and the fraction of lines
    /// that pass through bone.
    double straightLineMaxDepth_m = 0;
    double straightLineMidDepth_m = 0;
    double straightLineFractionThroughBone = 0;
    /// Number of surface samples used (per direction).
    int numSamples = 0;

    /// Measures a generated muscle on an (n + 1) x (n + 1) grid of parameter samples (n = 8 per
    /// element in the longer direction, at least 40), against every bone of `bones` with a
    /// surface (their measured surfaces, MuscleGeneratorBone::getMeasureSurface()).
    /// @throws shellmuscle::Error on a muscle without a rest surface or with an attachment bone
    ///         that `bones` lacks
    static MuscleGenerationMetrics calc(const GeneratedMuscle& muscle, const MuscleBoneSet& bones);
    /// Smallest signed distance (m) to bone `bone` of the rest-surface samples that lie within
    /// `radius_m` of centre_G (G, m; 1e300 if none does), e.g. contact with the humeral head.
    /// @throws shellmuscle::Error if the bone is absent or has no surface
    static double calcMinDistanceNear(const GeneratedMuscle& muscle, const MuscleBoneSet& bones,
                                      const std::string& bone, const Eigen::Vector3d& centre_G,
                                      double radius_m);
    /// How far a surface is from a regular sheet: its largest absolute principal curvature
    /// (1/m) on the samples of calc(), or 1e300 if a normal is degenerate or flips between
    /// neighbouring samples (a fold).
    static double calcIrregularity(const BSplineSurface& surface);
};

}  // namespace shellmuscle
