#include <shellmuscle/controllers/activities/IsbJointAngles.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

Eigen::Matrix3d calcHumerothoracicRotation(const HumerothoracicAngles& angles) {
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
    return (Eigen::AngleAxisd(angles.planeOfElevation_rad, y) *
            Eigen::AngleAxisd(-angles.elevation_rad, x) *
            Eigen::AngleAxisd(angles.axialRotation_rad, y))
        .toRotationMatrix();
}

HumerothoracicAngles calcHumerothoracicAngles(const Eigen::Matrix3d& R) {
    // Ry(a) Rx(-b) Ry(c): R(1,1) = cos b, R(0,1) = -sin a sin b, R(2,1) = -cos a sin b,
    // R(1,0) = -sin b sin c, R(1,2) = sin b cos c
    HumerothoracicAngles out;
    out.elevation_rad = std::acos(std::clamp(R(1, 1), -1.0, 1.0));
    const double s = std::sin(out.elevation_rad);
    if (s < 1e-9) {
        out.axialRotation_rad = std::atan2(R(0, 2), R(0, 0));
        return out;
    }
    out.planeOfElevation_rad = std::atan2(-R(0, 1), -R(2, 1));
    out.axialRotation_rad = std::atan2(-R(1, 0), R(1, 2));
    return out;
}

ScapulothoracicAngles calcScapulothoracicAngles(const Eigen::Matrix3d& R) {
    // Ry(a) Rx(b) Rz(c): R(1,2) = -sin b, R(0,2) = sin a cos b, R(2,2) = cos a cos b,
    // R(1,0) = cos b sin c, R(1,1) = cos b cos c
    ScapulothoracicAngles out;
    out.lateralRotation_rad = std::asin(std::clamp(-R(1, 2), -1.0, 1.0));
    out.protraction_rad = std::atan2(R(0, 2), R(2, 2));
    out.tilt_rad = std::atan2(R(1, 0), R(1, 1));
    return out;
}

Eigen::Matrix3d mirrorToRightShoulder(const Eigen::Matrix3d& R) {
    const Eigen::Matrix3d S = Eigen::Vector3d(1, 1, -1).asDiagonal();
    return S * R * S;
}

}  // namespace shellmuscle
