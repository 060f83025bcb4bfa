#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/IsbFrames.h>

#include <string>

namespace shellmuscle {

namespace {

// Smallest length (m) of a landmark difference or cross product that still gives an axis.
constexpr double kDegenerate = 1e-12;

Eigen::Vector3d unitAxis(const Eigen::Vector3d& v, const char* bone, const char* landmarks) {
    const double norm = v.norm();
    if (!(norm > kDegenerate))
        throw Error(std::string("IsbFrames: the ") + bone + " landmarks " + landmarks +
                    " are coincident or collinear: they do not span a frame");
    return v / norm;
}

Eigen::Isometry3d makePose(const Eigen::Vector3d& origin, const Eigen::Vector3d& x,
                           const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() << x, y, z;
    X.translation() = origin;
    return X;
}

}  // namespace

Eigen::Isometry3d IsbFrames::calcThoraxFrame(const Eigen::Vector3d& IJ, const Eigen::Vector3d& PX,
                                             const Eigen::Vector3d& C7, const Eigen::Vector3d& T8) {
    const char* names = "IJ, PX, C7, T8";
    const Eigen::Vector3d lower = 0.5 * (PX + T8);
    const Eigen::Vector3d y = unitAxis(0.5 * (IJ + C7) - lower, "thorax", names);
    // Y lies in the plane of IJ, C7 and lower; remove the round-off that leaves Z off normal.
    Eigen::Vector3d z = unitAxis((C7 - IJ).cross(lower - IJ), "thorax", names);
    z = unitAxis(z - z.dot(y) * y, "thorax", names);
    return makePose(IJ, y.cross(z), y, z);
}

Eigen::Isometry3d IsbFrames::calcClavicleFrame(const Eigen::Vector3d& SC, const Eigen::Vector3d& AC,
                                               const Eigen::Vector3d& yThorax) {
    const char* names = "SC, AC (with the thorax's Y axis)";
    const Eigen::Vector3d z = unitAxis(AC - SC, "clavicle", names);
    const Eigen::Vector3d x = unitAxis(yThorax.cross(z), "clavicle", names);
    return makePose(SC, x, z.cross(x), z);
}

Eigen::Isometry3d IsbFrames::calcScapulaFrame(const Eigen::Vector3d& AA, const Eigen::Vector3d& TS,
                                              const Eigen::Vector3d& AI) {
    const char* names = "AA, TS, AI";
    const Eigen::Vector3d z = unitAxis(AA - TS, "scapula", names);
    const Eigen::Vector3d x = unitAxis((AA - TS).cross(AI - TS), "scapula", names);
    return makePose(AA, x, z.cross(x), z);
}

Eigen::Isometry3d IsbFrames::calcHumerusFrame(const Eigen::Vector3d& GH, const Eigen::Vector3d& EL,
                                              const Eigen::Vector3d& EM) {
    const char* names = "GH, EL, EM";
    const Eigen::Vector3d y = unitAxis(GH - 0.5 * (EM + EL), "humerus", names);
    const Eigen::Vector3d x = unitAxis(y.cross(EL - EM), "humerus", names);
    return makePose(GH, x, y, x.cross(y));
}

Eigen::Isometry3d IsbFrames::calcForearmFrame(const Eigen::Vector3d& US, const Eigen::Vector3d& RS,
                                              const Eigen::Vector3d& EL,
                                              const Eigen::Vector3d& EM) {
    const char* names = "US, RS (with the humerus's EL, EM)";
    const Eigen::Vector3d elbow = 0.5 * (EM + EL);
    const Eigen::Vector3d y = unitAxis(elbow - US, "forearm", names);
    const Eigen::Vector3d x = unitAxis((elbow - US).cross(RS - US), "forearm", names);
    return makePose(US, x, y, x.cross(y));
}

}  // namespace shellmuscle
