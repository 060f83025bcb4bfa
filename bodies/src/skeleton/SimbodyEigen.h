#pragma once
// Conversions between the Eigen types of the model description and Simbody's types. Private to
// bodies/: the public API speaks Eigen at the description level and Simbody at the system level.

#include <Simbody.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace shellmuscle::detail {

inline SimTK::Vec3 toVec3(const Eigen::Vector3d& v) {
    return SimTK::Vec3(v.x(), v.y(), v.z());
}

inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) {
    return Eigen::Vector3d(v[0], v[1], v[2]);
}

inline SimTK::Mat33 toMat33(const Eigen::Matrix3d& m) {
    SimTK::Mat33 out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out(i, j) = m(i, j);
    return out;
}

inline Eigen::Matrix3d toEigen(const SimTK::Mat33& m) {
    Eigen::Matrix3d out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out(i, j) = m(i, j);
    return out;
}

/// Rotation from a matrix that is orthonormal up to round-off (re-orthonormalised by Simbody).
inline SimTK::Rotation toRotation(const Eigen::Matrix3d& R) {
    return SimTK::Rotation(toMat33(R));
}

inline SimTK::Transform toTransform(const Eigen::Isometry3d& X) {
    return SimTK::Transform(toRotation(X.linear()), toVec3(X.translation()));
}

inline Eigen::Isometry3d toEigen(const SimTK::Transform& X) {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = toEigen(SimTK::Mat33(X.R()));
    out.translation() = toEigen(X.p());
    return out;
}

}  // namespace shellmuscle::detail
