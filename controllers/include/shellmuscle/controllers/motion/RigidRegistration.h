#pragma once
/// @file
/// Rigid registration of measured points onto model points (Kabsch 1976; Umeyama 1991).

#include <shellmuscle/controllers/motion/MarkerTrajectories.h>

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace shellmuscle {

/// The rigid transform p_model = R p_measured + p_offset (R proper rotation, offset in m).
struct RigidTransform {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p_offset_m = Eigen::Vector3d::Zero();
    double rmsResidual_m = 0;  ///< RMS distance of the registered points from their targets (m)
};

/// Least-squares rigid transform taking `measured[i]` onto `model[i]`: `Eigen::umeyama` without
/// scaling (SVD of the cross-covariance, determinant corrected so R is a rotation).
/// @throws shellmuscle::Error for fewer than 3 pairs, size mismatch, NaN, or collinear points.
RigidTransform calcRigidRegistration(const std::vector<Eigen::Vector3d>& measured,
                                     const std::vector<Eigen::Vector3d>& model);

/// The rotation R minimising sum |R a_i - b_i|^2, about the origin (no translation): Umeyama on
/// the points together with their mirror images through the origin, whose centroid is there.
/// Two non-parallel vectors fix it.
Eigen::Matrix3d calcRotationAboutOrigin(const std::vector<Eigen::Vector3d>& a,
                                        const std::vector<Eigen::Vector3d>& b);

/// Registers trajectories to the model from chosen markers: the markers' mean positions over the
/// frames [firstFrame, firstFrame + frameCount) (missing samples skipped) are matched to their
/// model positions (m, model ground frame); the transform is applied to all markers and returned.
/// @throws shellmuscle::Error for unknown marker names (listing the file's markers) or markers
/// without samples in the window.
RigidTransform registerToModel(MarkerTrajectories& trajectories,
                               const std::vector<std::string>& markerNames,
                               const std::vector<Eigen::Vector3d>& modelPositions_m,
                               int firstFrame = 0, int frameCount = 1);

}  // namespace shellmuscle
