#pragma once
/// @file
/// Settings of MuscleGenerator and of each of its steps.

namespace shellmuscle {

/// How the initial path between the attachments is pushed out of bone (step 2,
/// MuscleInitialPath).
enum class MusclePathPush {
    /// Every path point moves along the distance gradient of the bone it is in: the nearest way
    /// out. Neighbouring points deep inside a bone (a straight line through the middle of the
    /// humeral head) or inside a thin feature can leave it on opposite sides, and the sheet
    /// fitted through them folds.
    Gradient,
    /// The straight lines are lifted off to one side of their ruled sheet (the side most of the
    /// depth inside the bones points to) on an arc sin(pi t) high enough to clear every bone,
    /// then lowered onto the bones in steps of half the clearance, each point brought into a
    /// bone pushed back out along the gradient (near the surface, to the side it came from);
    /// then smoothed and pushed as Gradient. Every path wraps the bones on the same side.
    LoweredFromOutside,
    /// Gradient; where its fit has a fold or a cusp (a degenerate or flipped normal, or a
    /// curvature beyond 1 / pathClearance_m), the muscle is generated with LoweredFromOutside
    /// too and the better result kept (GeneratedMuscle::pathPush says which): mechanics
    /// converged and released first, then the smaller of max penetration / contactGap_m and
    /// max curvature x pathClearance_m (a fold counts as unbounded). totalTime_s counts both.
    /// Not with a guide curve (the guide decides the side). See MuscleRetryPolicy.
    GradientThenLowered,
};

/// Settings of the generation. Defaults suit shoulder muscles on the default bones.
struct MuscleGeneratorOptions {
    /// Degree of the surface in both directions (>= 2, C1 for bending).
    int degree = 2;
    /// Gap the initial path keeps from the bones (m).
    double pathClearance_m = 1e-3;
    /// Iterations of push-out and smoothing of the initial path.
    int pathIterations = 300;
    /// Laplacian smoothing factor per iteration (0..1): the share of the way to the neighbours'
    /// mean a path point moves.
    double pathSmoothing = 0.5;
    /// How the initial path is pushed out of bone (MusclePathPush).
    MusclePathPush pathPush = MusclePathPush::GradientThenLowered;
    /// Width (m) a single-point attachment is spread to, perpendicular to the line of action and
    /// tangent to the bone.
    double narrowWidth_m = 6e-3;
    /// Attachment curves on a faceted bone mesh pick up bumps from the facets (sag of the order of
    /// h^2 / 8R for edges h and bone radius R) that no edge of a few control points can follow.
    /// They are smoothed along the bone normal within this band (m) of the bone's measured
    /// surface (MuscleGeneratorBone::getMeasureSurface()), so the stored curve stays on the bone
    /// to band_m (see MuscleAttachmentCurves::smoothWithinBand()). 0 = off.
    double attachmentBand_m = 0.08e-3;
    /// Smoothing steps of that band smoothing.
    int attachmentBandIterations = 300;
    /// The knots across are refined (MuscleSurfaceFit::refineKnotsForCurves()) until both
    /// attachment edges lie within this distance (m) of their curves, up to maxControlAcross
    /// control points across; the samples across grow with them (at least 3 per knot span).
    double attachmentFitTolerance_m = 0.09e-3;
    int maxControlAcross = 16;
    /// Fairing of the surface fit (>= 0): weight of the second differences of the control
    /// points across relative to the samples (0 = plain least squares). It keeps a crease of the
    /// initial path (neighbouring paths pushed to either side of a bone edge) from curling the
    /// sheet's free sides.
    double fitFairing = 0.03;
    /// Run the mechanical steps (inflation, settling). False stops after the fit.
    bool runMechanics = true;
    /// The sheet of the generation solve: a neo-Hookean shell of this shear modulus (Pa) and
    /// thickness (m). Only its membrane stiffness mu t against the pressure and contact matters;
    /// it is thinner than a muscle so that its bending stiffness stays small and tight wraps
    /// keep valid shifted metrics through the thickness.
    double sheetShearModulus_Pa = 1e5;
    double sheetThickness_m = 5e-4;
    /// Tautness (0..1]: the stress-free state of the generation sheet lies this fraction of the
    /// way from the initial path to the straight lines between the attachments (1 = straight),
    /// so that the released sheet is stretched over the bones and settles onto them. A tauter
    /// sheet settles closer onto the bones and presses on them harder.
    double tautness = 0.5;
    /// Inflation pressure as a multiple of mu t / L (dimensionless), L the muscle length.
    double inflationPressureScale = 2.0;
    /// Contact: penalty stiffness (Pa/m, pressure per penetration) and the gap at which it
    /// engages (m; the mid-surface rests about this far from the bone).
    double contactStiffness_Pa_per_m = 2e8;
    double contactGap_m = 0.6e-3;
    /// Smoothing width of the contact law (m, see ShellContactOptions).
    double contactSmoothingWidth_m = 1e-4;
    /// Include the curvature part of the contact tangent (see ShellContactOptions).
    bool contactCurvatureTangent = false;
    /// Contact points per element on the sheet's free sides v = 0, 1
    /// (ShellContactOptions::sidePointsPerElement; 0 = only the interior Gauss points). Off in
    /// the first try, whose thin sheet they can move onto worse states; the second try uses
    /// retryContactSidePoints, where on the thicker sheet they keep a free side out of the bone.
    int contactSidePoints = 0;
    /// Second try with a thicker sheet (MuscleRetryPolicy): a rest state whose largest principal
    /// curvature exceeds retryCurvature_per_m (a radius below 1 mm: a free side curled where no
    /// bone holds it, a crease over a bone's edge) or that lies deeper than retryPenetration_m
    /// inside a bone (a free side between the Gauss points) is generated again with a sheet of
    /// retrySheetThickness_m and retryContactSidePoints contact points per side element, and
    /// the better rest state is kept (settled and released first, then the smaller of
    /// penetration per contact gap and curvature times pathClearance_m, as for
    /// MusclePathPush::GradientThenLowered). The thicker sheet (bending stiffness x 8 at twice
    /// the thickness) holds such curls open but twists a fan's skewed insertion corner more, so
    /// it is the second try only. retryCurvature_per_m = 0: never retry.
    double retryCurvature_per_m = 1000;
    double retryPenetration_m = 0.5e-3;
    double retrySheetThickness_m = 1e-3;
    int retryContactSidePoints = 3;
    /// Backtracking line search in the generation solves (else the safeguard line search).
    bool backtracking = true;
    /// Load steps of the inflation and of the release.
    int numLoadSteps = 4;
    /// Release with a conservative load: the follower pressure's forces at the inflated state
    /// are frozen into a dead load that the release scales down, and the release solves modify
    /// an indefinite tangent (ShellNewtonOptions::modifyIndefiniteTangent) with the energy
    /// backtracking line search. The follower pressure's tangent is not symmetric, so a
    /// compressed, wrinkling sheet (an indefinite tangent) cannot be helped there; with the dead
    /// load every term has a potential and each release step descends in energy. The equilibrium
    /// at zero load (the rest state asked for) is the same, only the path to it changes. False:
    /// release the follower pressure itself (MuscleRelease).
    bool conservativeRelease = true;
    /// When the fitted surface is outside the shell model's domain (a cusp or a curl tighter
    /// than half the sheet thickness: Newton cannot start), start the mechanics from the sheet's
    /// stress-free state instead, and pull that further towards the straight lines (tautness
    /// doubled up to 1) until it is a valid shell (GeneratedMuscle::generationTautness,
    /// MuscleGenerationSheet). False: such a muscle keeps its fitted surface and reports the
    /// failed mechanics.
    bool validStart = true;
};

}  // namespace shellmuscle
