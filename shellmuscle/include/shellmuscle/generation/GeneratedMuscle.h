#pragma once
/// @file
/// The result of MuscleGenerator: a muscle's rest state and what the generation did.

#include <shellmuscle/fields/LaplaceFibreField.h>
#include <shellmuscle/generation/MuscleGeneratorOptions.h>
#include <shellmuscle/generation/MuscleShape.h>
#include <shellmuscle/geometry/BSplineSurface.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// A generated muscle: its rest state and what the generation did.
struct GeneratedMuscle {
    std::string name;
    MuscleShape shape = MuscleShape::BroadToNarrow;
    /// Rest (reference) surface in G: u along (origin at u = 0), v across.
    std::shared_ptr<const BSplineSurface> restSurface;
    /// The least-squares fit before the mechanical steps.
    std::shared_ptr<const BSplineSurface> fittedSurface;
    /// Fibre field on the rest surface (Laplace problem from UMin to UMax).
    std::shared_ptr<const LaplaceFibreField> fibreField;
    /// Bones of the attachments and the control points fixed to them (rows u = 0 and u = 1).
    std::string originBone, insertionBone;
    std::vector<int> originControlPoints, insertionControlPoints;
    /// Attachment curves as used (spread, projected, resampled densely), in G (m).
    Eigen::Matrix3Xd originCurve_G, insertionCurve_G;
    /// Initial bone-avoiding path grid (numSamplesAlong x numSamplesAcross, column a + nA b).
    Eigen::Matrix3Xd initialPath_G;
    /// How that path was pushed out of bone (Gradient or LoweredFromOutside). Not cached.
    MusclePathPush pathPush = MusclePathPush::Gradient;
    int numPathAlong = 0, numPathAcross = 0;
    /// Rest fibre length (m) along u at each of numPathAcross equally spaced v.
    std::vector<double> restFibreLength_m;
    /// Bones contact was enforced against.
    std::vector<std::string> contactBones;
    /// Newton iterations of the inflation and of the release, and the wall time (s) per stage.
    int inflationIterations = 0, releaseIterations = 0;
    /// Fraction of the inflation pressure still acting on the rest state: 0 when the release
    /// converged all the way, else the last load factor it converged at.
    double releasedLoadFactor = 1.0;
    /// Load factor at which the stepped release stalled and the rest of the pressure was removed
    /// at once (MuscleGeneratorOptions::conservativeRelease; see
    /// MuscleRetryPolicy::settleStalledRelease); -1 when the stepped release went through. Not
    /// cached.
    double releaseStalledAt = -1;
    /// Fraction of the inflation pressure the sheet was inflated to: 1 normally, less when the
    /// full pressure made it unstable (see MuscleInflation).
    double inflatedLoadFactor = 1.0;
    /// Tautness of the generation sheet used: MuscleGeneratorOptions::tautness, more when the
    /// fitted surface was no valid shell (MuscleGeneratorOptions::validStart). Not cached.
    double generationTautness = 0;
    /// Thickness (m) of the generation sheet of the kept rest state: sheetThickness_m, or
    /// retrySheetThickness_m when the second try was better (see retryCurvature_per_m).
    double generationSheetThickness_m = 0;
    /// Whether inflation and release converged. If not, the rest state is the fitted surface
    /// and mechanicsMessage says why.
    bool mechanicsConverged = false;
    std::string mechanicsMessage;
    double pathTime_s = 0, fitTime_s = 0, mechanicsTime_s = 0, totalTime_s = 0;
};

}  // namespace shellmuscle
