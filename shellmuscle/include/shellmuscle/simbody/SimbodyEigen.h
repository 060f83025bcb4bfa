#pragma once
/// @file
/// Conversions between Eigen's and Simbody's vectors, matrices, rotations and poses. The core
/// layers and the model descriptions speak Eigen, the multibody systems Simbody; this header is
/// where the two meet (it includes Simbody, so the core layers never include it).

#include <Simbody.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace shellmuscle {

/// Eigen 3-vector as a Simbody Vec3 (same components).
inline SimTK::Vec3 toVec3(const Eigen::Vector3d& v) {
    return SimTK::Vec3(v.x(), v.y(), v.z());
}

/// Simbody Vec3 (or UnitVec3) as an Eigen 3-vector.
inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) {
    return Eigen::Vector3d(v[0], v[1], v[2]);
}

/// Eigen 3x3 matrix as a Simbody Mat33 (same entries).
inline SimTK::Mat33 toMat33(const Eigen::Matrix3d& m) {
    SimTK::Mat33 out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out(i, j) = m(i, j);
    return out;
}

/// Simbody Mat33 as an Eigen 3x3 matrix.
inline Eigen::Matrix3d toEigen(const SimTK::Mat33& m) {
    Eigen::Matrix3d out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out(i, j) = m(i, j);
    return out;
}

/// Simbody rotation as its Eigen 3x3 matrix.
inline Eigen::Matrix3d toEigen(const SimTK::Rotation& R) {
    return toEigen(R.asMat33());
}

/// Rotation from a matrix that is orthonormal up to round-off, re-orthonormalised by Simbody;
/// with `isOrthonormal` the matrix is taken as it is (for one already orthonormal to machine
/// precision, whose last digits re-orthonormalisation would change).
inline SimTK::Rotation toRotation(const Eigen::Matrix3d& R, bool isOrthonormal = false) {
    return isOrthonormal ? SimTK::Rotation(toMat33(R), true) : SimTK::Rotation(toMat33(R));
}

/// Eigen pose as a Simbody transform, its rotation as by toRotation.
inline SimTK::Transform toTransform(const Eigen::Isometry3d& X, bool isOrthonormal = false) {
    return SimTK::Transform(toRotation(X.linear(), isOrthonormal), toVec3(X.translation()));
}

/// Simbody transform as an Eigen pose.
inline Eigen::Isometry3d toEigen(const SimTK::Transform& X) {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = toEigen(X.R());
    out.translation() = toEigen(X.p());
    return out;
}

}  // namespace shellmuscle
