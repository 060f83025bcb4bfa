#include <shellmuscle/muscle/BoneMotion.h>

#include <cmath>

namespace shellmuscle {

Eigen::Matrix<double, 6, 1> calcBoneMotion(const Eigen::Isometry3d& X_from,
                                           const Eigen::Isometry3d& X_to) {
    const Eigen::AngleAxisd rotation(X_to.linear() * X_from.linear().transpose());
    Eigen::Matrix<double, 6, 1> motion;
    motion.head<3>() = rotation.angle() * rotation.axis();
    motion.tail<3>() = X_to.translation() - X_from.translation();
    return motion;
}

Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& X0, const Eigen::Isometry3d& X1,
                                  double s) {
    if (s >= 1.0)
        return X1;
    const Eigen::AngleAxisd relative(X0.linear().transpose() * X1.linear());
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = X0.linear();
    if (std::abs(relative.angle()) > 0)
        X.linear() =
            X0.linear() * Eigen::AngleAxisd(s * relative.angle(), relative.axis()).matrix();
    X.translation() = X0.translation() + s * (X1.translation() - X0.translation());
    return X;
}

Eigen::Isometry3d extrapolatePose(const Eigen::Isometry3d& X0, const Eigen::Vector3d& w_G,
                                  const Eigen::Vector3d& v_G, double h_s) {
    Eigen::Isometry3d X = X0;
    const Eigen::Vector3d rotation = h_s * w_G;
    const double angle = rotation.norm();
    if (angle > 0)
        X.linear() = Eigen::AngleAxisd(angle, rotation / angle).matrix() * X0.linear();
    X.translation() = X0.translation() + h_s * v_G;
    return X;
}

}  // namespace shellmuscle
