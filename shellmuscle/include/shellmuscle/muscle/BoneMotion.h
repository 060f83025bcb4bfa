#pragma once
/// @file
/// Rigid motions of the bones a muscle is attached to, as the muscle layer sees them: poses
/// X_GB (Eigen::Isometry3d, rotation R_GB and origin p_GB in ground, m) and small motions as
/// twists (rotation vector omega (rad), translation t (m) of the origin, both in G).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace shellmuscle {

/// Poses X_GB of a muscle's bones, indexed as the muscle indexes them.
using BonePoses = std::vector<Eigen::Isometry3d>;

/// The motion from pose X_from to pose X_to as a twist about X_from's origin: omega is the
/// rotation vector of R_to R_from^T (|omega| <= pi) and t = p_to - p_from, so that a point p
/// fixed in the body moves to exp([omega]) (p - p_from) + p_from + t.
Eigen::Matrix<double, 6, 1> calcBoneMotion(const Eigen::Isometry3d& X_from,
                                           const Eigen::Isometry3d& X_to);

/// The pose a fraction s in [0, 1] of the way from X0 to X1: the origin on the straight line,
/// the rotation about the fixed axis of R0^T R1. s >= 1 returns X1 exactly.
Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& X0, const Eigen::Isometry3d& X1,
                                  double s);

/// The pose after time h_s at constant angular velocity w_G (rad/s) and origin velocity v_G (m/s):
/// R = exp(h [w]) R0, p = p0 + h v.
Eigen::Isometry3d extrapolatePose(const Eigen::Isometry3d& X0, const Eigen::Vector3d& w_G,
                                  const Eigen::Vector3d& v_G, double h_s);

}  // namespace shellmuscle
