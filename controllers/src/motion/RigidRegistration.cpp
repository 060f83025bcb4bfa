#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/RigidRegistration.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

RigidTransform calcRigidRegistration(const std::vector<Eigen::Vector3d>& measured,
                                     const std::vector<Eigen::Vector3d>& model) {
    if (measured.size() != model.size() || measured.size() < 3) {
        throw Error("calcRigidRegistration: needs at least 3 point pairs (got " +
                    std::to_string(measured.size()) + " measured, " + std::to_string(model.size()) +
                    " model)");
    }
    const Eigen::Index n = static_cast<Eigen::Index>(measured.size());
    Eigen::Matrix3Xd from(3, n), to(3, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        if (!measured[i].allFinite() || !model[i].allFinite()) {
            throw Error("calcRigidRegistration: point pair " + std::to_string(i) +
                        " is not finite");
        }
        from.col(i) = measured[i];
        to.col(i) = model[i];
    }
    // Two non-zero singular values of the cross-covariance fix the rotation; collinear or
    // coincident points leave a free spin that umeyama would resolve arbitrarily.
    const Eigen::Matrix3Xd fromCentred = from.colwise() - from.rowwise().mean();
    const Eigen::Matrix3Xd toCentred = to.colwise() - to.rowwise().mean();
    const Eigen::Vector3d sigma =
        Eigen::JacobiSVD<Eigen::Matrix3d>(fromCentred * toCentred.transpose()).singularValues();
    if (!(sigma[1] > 1e-10 * std::max(fromCentred.squaredNorm(), 1e-300))) {
        throw Error("calcRigidRegistration: the points are collinear or coincident");
    }
    const Eigen::Matrix4d T = Eigen::umeyama(from, to, /*with_scaling=*/false);
    RigidTransform X;
    X.R = T.topLeftCorner<3, 3>();
    X.p_offset_m = T.topRightCorner<3, 1>();
    double sum = 0;
    for (size_t i = 0; i < measured.size(); ++i) {
        sum += (X.R * measured[i] + X.p_offset_m - model[i]).squaredNorm();
    }
    X.rmsResidual_m = std::sqrt(sum / static_cast<double>(n));
    return X;
}

Eigen::Matrix3d calcRotationAboutOrigin(const std::vector<Eigen::Vector3d>& a,
                                        const std::vector<Eigen::Vector3d>& b) {
    const Eigen::Index n = static_cast<Eigen::Index>(a.size());
    Eigen::Matrix3Xd from(3, 2 * n), to(3, 2 * n);
    for (Eigen::Index i = 0; i < n; ++i) {
        from.col(2 * i) = a[i];
        from.col(2 * i + 1) = -a[i];
        to.col(2 * i) = b[i];
        to.col(2 * i + 1) = -b[i];
    }
    return Eigen::umeyama(from, to, /*with_scaling=*/false).topLeftCorner<3, 3>();
}

RigidTransform registerToModel(MarkerTrajectories& trajectories,
                               const std::vector<std::string>& markerNames,
                               const std::vector<Eigen::Vector3d>& modelPositions_m, int firstFrame,
                               int frameCount) {
    if (markerNames.size() != modelPositions_m.size()) {
        throw Error("registerToModel: " + std::to_string(markerNames.size()) + " markers but " +
                    std::to_string(modelPositions_m.size()) + " model positions");
    }
    const int last = std::min(trajectories.getNumFrames(), firstFrame + frameCount);
    std::vector<Eigen::Vector3d> measured;
    for (const std::string& name : markerNames) {
        const Eigen::Matrix3Xd& p = trajectories.getPositions_m(trajectories.getMarkerIndex(name));
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int count = 0;
        for (int j = std::max(0, firstFrame); j < last; ++j) {
            if (p.col(j).allFinite()) {
                sum += p.col(j);
                ++count;
            }
        }
        if (count == 0) {
            throw Error(trajectories.getSource() + ": marker '" + name +
                        "' has no sample in the registration frames");
        }
        measured.push_back(sum / count);
    }
    const RigidTransform X = calcRigidRegistration(measured, modelPositions_m);
    trajectories.transform(X.R, X.p_offset_m);
    return X;
}

}  // namespace shellmuscle
