#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/RigidRegistration.h>

namespace shellmuscle {

RigidTransform calcRigidRegistration(const std::vector<Eigen::Vector3d>& measured,
                                     const std::vector<Eigen::Vector3d>& model) {
    if (measured.size() != model.size() || measured.size() < 3) {
        throw Error("calcRigidRegistration: needs at least 3 point pairs (got " +
                    std::to_string(measured.size()) + " measured, " + std::to_string(model.size()) +
                    " model)");
    }
    const double n = static_cast<double>(measured.size());
    Eigen::Vector3d cMeasured = Eigen::Vector3d::Zero(), cModel = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < measured.size(); ++i) {
        if (!measured[i].allFinite() || !model[i].allFinite()) {
            throw Error("calcRigidRegistration: point pair " + std::to_string(i) +
                        " is not finite");
        }
        cMeasured += measured[i] / n;
        cModel += model[i] / n;
    }
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    double scale = 0;
    for (size_t i = 0; i < measured.size(); ++i) {
        H += (measured[i] - cMeasured) * (model[i] - cModel).transpose();
        scale += (measured[i] - cMeasured).squaredNorm();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d sigma = svd.singularValues();
    // two non-zero singular values fix the rotation; collinear points leave a free spin
    if (!(sigma[1] > 1e-10 * std::max(scale, 1e-300))) {
        throw Error("calcRigidRegistration: the points are collinear or coincident");
    }
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
    RigidTransform X;
    X.R = svd.matrixV() * D * svd.matrixU().transpose();
    X.p_offset_m = cModel - X.R * cMeasured;
    double sum = 0;
    for (size_t i = 0; i < measured.size(); ++i) {
        sum += (X.R * measured[i] + X.p_offset_m - model[i]).squaredNorm();
    }
    X.rmsResidual_m = std::sqrt(sum / n);
    return X;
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
