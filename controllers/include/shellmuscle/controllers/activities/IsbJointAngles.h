#pragma once
/// @file
/// Joint angles of the shoulder in the sequences of the ISB recommendation (Wu et al. 2005, J
/// Biomech 38:981-992), for a right shoulder in ISB frames (x anterior, y superior, z lateral).

#include <Eigen/Core>

namespace shellmuscle {

/// Humerothoracic (or glenohumeral) angles, the ISB Y-X-Y sequence: plane of elevation about the
/// proximal y, elevation as a negative rotation about the rotated x, axial rotation about the
/// humerus' y (positive = internal). Plane of elevation 0 is abduction in the frontal plane,
/// 90 deg forward flexion; elevation 0 is the arm along the thorax' -y axis (rad).
struct HumerothoracicAngles {
    double planeOfElevation_rad = 0;
    double elevation_rad = 0;
    double axialRotation_rad = 0;
};

/// R = Ry(plane) Rx(-elevation) Ry(axial): the humerus frame's orientation in the thorax frame
/// for a humerus whose frame coincides with the thorax frame at zero angles.
Eigen::Matrix3d calcHumerothoracicRotation(const HumerothoracicAngles& angles);

/// The angles of R (the inverse of calcHumerothoracicRotation, elevation in [0, pi]); at zero
/// elevation the plane is undefined and taken as 0, the whole rotation about y as axial.
HumerothoracicAngles calcHumerothoracicAngles(const Eigen::Matrix3d& R);

/// Scapulothoracic angles, the ISB Y-X-Z sequence: protraction (retraction negative) about y,
/// lateral (upward) rotation about the rotated x, posterior tilt about z (rad). For a left
/// shoulder, mirror the rotation first (mirrorToRightShoulder).
struct ScapulothoracicAngles {
    double protraction_rad = 0;
    double lateralRotation_rad = 0;
    double tilt_rad = 0;
};

/// R = Ry(protraction) Rx(lateralRotation) Rz(tilt) decomposed (lateral rotation in
/// [-pi/2, pi/2]).
ScapulothoracicAngles calcScapulothoracicAngles(const Eigen::Matrix3d& R);

/// The rotation of the mirror-image left shoulder, S R S with S = diag(1, 1, -1), so that the
/// right-shoulder sequences apply to a left shoulder.
Eigen::Matrix3d mirrorToRightShoulder(const Eigen::Matrix3d& R);

}  // namespace shellmuscle
