#pragma once
/// @file
/// Landmark targets of a motion-capture trial for the full shoulder (FullShoulderModel: free
/// clavicle and scapula): the epicondyles EM and EL and the scapula's AA, TS and AI from the
/// subject's markers, registered on the thorax frame by frame.

#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>
#include <shellmuscle/controllers/motion/MarkerTrajectories.h>
#include <shellmuscle/controllers/motion/RigidRegistration.h>

#include <Simbody.h>
#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// How the subject's markers become the model's landmark targets.
enum class TrialPlacement {
    /// The subject's motion since the window's first frame, applied to the model from its pose in
    /// the model's state. Scapula: the rigid motion that takes the subject's aa, ts and ai from
    /// the first frame to each frame (least squares) gives wanted positions of the model's AA,
    /// TS and AI; the model's girdle pose (clavicle on SC, scapula on AC) closest to them with
    /// the scapulothoracic contact points at their distances from the thorax (contactWeight)
    /// gives the targets, so that they are reachable by the model's clavicle and stay on its
    /// thorax whatever the bones' sizes. Humerus: EM and EL turn with the subject's humerus
    /// (the rotation that best takes its EM - gu and EL - gu from the first frame to each
    /// frame) about the model's glenohumeral centre carried by that girdle pose. The scapula's
    /// and humerus' rotations are the subject's. For a model that is not the subject's (the
    /// default model).
    SubjectMotion,
    /// The registered markers themselves (EM = 2 centelbow - EpL, EL = EpL, AA, TS, AI). For the
    /// subject's own model, whose bones carry those markers.
    Markers,
};

/// Settings of makeFullShoulderTrial().
struct FullShoulderTrialOptions {
    /// Thorax markers registered onto the model's IJ, (IJ + C7)/2 and (PX + T8)/2.
    std::string ij = "ij", ijc7 = "centijc7", pxt8 = "centpxt8";
    /// Humerus markers: the glenohumeral centre, the elbow centre and the lateral epicondyle.
    std::string glenohumeral = "gu", elbowCentre = "centelbow", lateralEpicondyle = "EpL";
    /// Scapula markers: acromial angle, trigonum spinae, inferior angle.
    std::string acromialAngle = "aa", trigonumSpinae = "ts", inferiorAngle = "ai";
    TrialPlacement placement = TrialPlacement::SubjectMotion;
    /// Zero-lag low-pass cut-off before the splines (Hz; <= 0: none).
    double cutoff_Hz = 6;
    /// Time window of the trial (s, the file's times).
    double start_s = 0, end_s = 1e300;
    /// Model time (s) of the window's first frame; the targets hold the first frame before and
    /// the last after the window.
    double modelStart_s = 0;
    /// Weights of the scapula's targets relative to EM and EL (weight 1); 0: no scapula targets.
    double scapulaWeight = 0.3;
    /// The scapula's landmarks that get targets, a subset of AA, TS and AI (e.g. AA alone, so
    /// that the medial border is free to lift off the thorax).
    std::vector<std::string> scapulaLandmarks = {"AA", "TS", "AI"};
    /// SubjectMotion's girdle fit, in metres of a scapula landmark's distance from its wanted
    /// place per metre: a scapulothoracic contact point's entering the thorax (a point within
    /// 2 mm of it in the model's state: its coming closer than there) and the stretching of a
    /// coracoclavicular ligament beyond its length there (> 0) ...
    double contactWeight = 10;
    /// ... a point within 2 mm of the thorax in the model's state lifting off it (>= 0) ...
    double liftOffWeight = 1;
    /// ... and of the landmarks' centroid from its wanted position (m), against their positions
    /// about it (the scapula's orientation, m): small, so the girdle fit follows the subject's
    /// scapular rotation and lets the model's clavicle, ligaments and thorax place the scapula
    /// (the subject's translation, applied to bones of another size and place, is not
    /// reachable); > 0.
    double scapulaPositionWeight = 1;
};

/// A trial on the full shoulder.
struct FullShoulderTrial {
    /// Thorax registration of the window's first frame (markers -> model ground), and the largest
    /// RMS residual of the frame-by-frame thorax registrations (m).
    RigidTransform registration;
    double worstThoraxResidual_m = 0;
    /// True when the markers were mirrored through the model's mid-sagittal plane (through IJ,
    /// normal to ground z) because the trial's arm is on the other side than the model's.
    bool mirrored = false;
    double duration_s = 0;  ///< end - start of the window (s)
    /// Humerothoracic elevation of the targets (deg: the line from the target GH centre to the
    /// epicondyles' midpoint against the thorax' -y axis), at the first frame and the largest.
    double startElevation_deg = 0, maxElevation_deg = 0;
    /// Scapular upward rotation of the subject's scapula from the first frame to its largest
    /// (deg, the rotation angle of its rigid motion).
    double maxScapulaRotation_deg = 0;
    /// SubjectMotion: the largest distance of a scapula target from the subject's motion applied
    /// to the model (what the girdle's joints and the thorax contact do not allow; m), and the
    /// largest entering of the thorax or lifting off it of a contact point at the targets (m,
    /// as the options' weights count them).
    double worstScapulaFit_m = 0, worstContactDistanceChange_m = 0;
    /// The targets' samples (EM, EL, AA, TS, AI, model time, ground).
    MarkerTrajectories samples;
    /// The subject's registered (and mirrored) markers at the same times: GH (gu), EM, EL, AA,
    /// TS, AI (model time, ground), e.g. to compare the model's scapula angles with the
    /// subject's.
    MarkerTrajectories subject;
    /// EM and EL (weight 1), then those of AA, TS and AI in scapulaLandmarks (scapulaWeight)
    /// when that is > 0.
    std::vector<LandmarkTarget> targets;
};

/// Reads nothing: `markers` are a trial's (readTrcFile), `source` names it in messages. Fills
/// gaps, filters, registers each frame's thorax markers onto the model's thorax landmarks and
/// places the humerus and scapula targets as options.placement says, from the model's pose in
/// `state` (realized to Position; e.g. after settling).
/// @throws shellmuscle::Error for a missing marker (named with the file's markers), a window with
/// fewer than 4 frames, collinear thorax or scapula markers, or options out of range
FullShoulderTrial makeFullShoulderTrial(const FullShoulderModel& model, const SimTK::State& state,
                                        MarkerTrajectories markers, const std::string& source,
                                        const FullShoulderTrialOptions& options = {});

/// makeFullShoulderTrial() of a .trc file.
/// @throws shellmuscle::Error as readTrcFile and makeFullShoulderTrial do
FullShoulderTrial makeFullShoulderTrial(const FullShoulderModel& model, const SimTK::State& state,
                                        const std::string& trcPath,
                                        const FullShoulderTrialOptions& options = {});

}  // namespace shellmuscle
