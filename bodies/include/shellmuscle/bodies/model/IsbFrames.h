#pragma once
/// @file
/// The ISB joint coordinate frames of the shoulder bones built from their bony landmarks.

#include <Eigen/Geometry>

namespace shellmuscle {

/// Frames of the thorax, clavicle, scapula, humerus and forearm from bony landmarks as the ISB
/// recommends them for the right side (Wu et al. 2005, J Biomech 38:981-992, part II: shoulder,
/// elbow, wrist and hand). All landmarks are given in one common frame, F (m); the result is the
/// pose X_FB of the bone frame B in F: its rotation's columns are the unit axes X, Y, Z, its
/// translation the origin. For a left shoulder, mirror the landmarks first.
///
/// Each function throws shellmuscle::Error naming the bone and its landmarks when they do not
/// span the frame (coincident or collinear points).
class IsbFrames {
public:
    /// Thorax: origin IJ; Y from the midpoint of PX and T8 to the midpoint of IJ and C7 (up);
    /// Z normal to the plane of IJ, C7 and the midpoint of PX and T8, pointing right; X = Y x Z
    /// (forward).
    static Eigen::Isometry3d calcThoraxFrame(const Eigen::Vector3d& IJ, const Eigen::Vector3d& PX,
                                             const Eigen::Vector3d& C7, const Eigen::Vector3d& T8);

    /// Clavicle: origin SC; Z from SC to AC; X normal to Z and to the thorax's Y axis `yThorax`
    /// (X = yThorax x Z, forward); Y = Z x X.
    static Eigen::Isometry3d calcClavicleFrame(const Eigen::Vector3d& SC, const Eigen::Vector3d& AC,
                                               const Eigen::Vector3d& yThorax);

    /// Scapula: origin AA; Z from TS to AA; X normal to the plane of AI, AA and TS, forward;
    /// Y = Z x X.
    static Eigen::Isometry3d calcScapulaFrame(const Eigen::Vector3d& AA, const Eigen::Vector3d& TS,
                                              const Eigen::Vector3d& AI);

    /// Humerus (first option of the recommendation, the epicondyles): origin GH; Y from the
    /// midpoint of EL and EM to GH; X normal to the plane of EL, EM and GH, forward; Z = X x Y.
    static Eigen::Isometry3d calcHumerusFrame(const Eigen::Vector3d& GH, const Eigen::Vector3d& EL,
                                              const Eigen::Vector3d& EM);

    /// Forearm: origin US; Y from US to the midpoint of EL and EM; X normal to the plane of US, RS
    /// and that midpoint, forward; Z = X x Y.
    static Eigen::Isometry3d calcForearmFrame(const Eigen::Vector3d& US, const Eigen::Vector3d& RS,
                                              const Eigen::Vector3d& EL, const Eigen::Vector3d& EM);
};

}  // namespace shellmuscle
