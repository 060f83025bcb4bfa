#include "OpenSimImportIsbFrames.h"

#include <string>
#include <vector>

namespace shellmuscle {

namespace {

using State = OpenSimImportState;

// A frame from an origin and two (not necessarily orthogonal) axis directions: the first is
// kept, the second orthogonalised, the third completes a right-handed set. Order of axes given
// by the indices (e.g. y first then z).
bool makeFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& first, int firstAxis,
               const Eigen::Vector3d& second, int secondAxis, Eigen::Isometry3d& X) {
    if (first.norm() < 1e-9 || second.norm() < 1e-9)
        return false;
    const Eigen::Vector3d a = first.normalized();
    Eigen::Vector3d b = second - second.dot(a) * a;
    if (b.norm() < 1e-9 * second.norm())
        return false;
    b.normalize();
    Eigen::Matrix3d R;
    R.col(firstAxis) = a;
    R.col(secondAxis) = b;
    const int third = 3 - firstAxis - secondAxis;
    // Right-handed: e_third = e_(third+1) x e_(third+2) cyclically.
    R.col(third) = R.col((third + 1) % 3).cross(R.col((third + 2) % 3));
    X.setIdentity();
    X.linear() = R;
    X.translation() = origin;
    return true;
}

bool needLandmarks(OpenSimImportState& state, const std::string& bone,
                   const std::vector<std::string>& names, std::vector<Eigen::Vector3d>& points) {
    points.clear();
    std::string missing;
    for (const auto& n : names) {
        Eigen::Vector3d p;
        if (state.getLandmark(bone, n, p))
            points.push_back(p);
        else
            missing += (missing.empty() ? "" : ", ") + n;
    }
    if (!missing.empty()) {
        state.warn("the " + bone + " keeps its OpenSim frame: landmark(s) " + missing +
                   " missing for its ISB frame");
        return false;
    }
    return true;
}

void setIsb(OpenSimImportState& state, const std::string& bone, bool ok,
            const Eigen::Isometry3d& X_SIsb) {
    State::Bone& w = state.bones.at(bone);
    if (!ok) {
        state.warn("the " + bone +
                   "'s ISB frame is degenerate (collinear landmarks): it keeps its "
                   "OpenSim frame");
        return;
    }
    w.hasIsb = true;
    w.X_SIsb = X_SIsb;
}

}  // namespace

void OpenSimImportIsbFrames::calc(OpenSimImportState& state) {
    std::vector<Eigen::Vector3d> p;
    Eigen::Isometry3d X;
    // Thorax: y from mid(PX,T8) to mid(IJ,C7); z normal to (IJ, C7, mid(PX,T8)) to the
    // right; origin IJ.
    if (needLandmarks(state, bone::kThorax, {"IJ", "PX", "C7", "T8"}, p)) {
        const Eigen::Vector3d upper = 0.5 * (p[0] + p[2]), lower = 0.5 * (p[1] + p[3]);
        const Eigen::Vector3d z = (p[2] - p[0]).cross(lower - p[0]);
        setIsb(state, bone::kThorax, makeFrame(p[0], upper - lower, 1, z, 2, X), X);
    }
    // Clavicle: z from SC to AC; x normal to z and the thorax's y, forward; origin SC.
    if (needLandmarks(state, bone::kClavicle, {"SC", "AC"}, p)) {
        const State::Bone& thorax = state.bones.at(bone::kThorax);
        const Eigen::Vector3d yThorax_G =
            thorax.X_GS.linear() *
            (thorax.hasIsb ? thorax.X_SIsb.linear().col(1) : Eigen::Vector3d::UnitY().eval());
        const Eigen::Vector3d yThorax_S =
            state.bones.at(bone::kClavicle).X_GS.linear().transpose() * yThorax_G;
        const Eigen::Vector3d z = p[1] - p[0];
        setIsb(state, bone::kClavicle, makeFrame(p[0], z, 2, yThorax_S.cross(z), 0, X), X);
    }
    // Scapula: z from TS to AA; x normal to (AI, AA, TS), forward; origin AA.
    if (needLandmarks(state, bone::kScapula, {"AA", "TS", "AI"}, p)) {
        const Eigen::Vector3d z = p[0] - p[1];
        const Eigen::Vector3d x = (p[1] - p[2]).cross(p[0] - p[2]);
        setIsb(state, bone::kScapula, makeFrame(p[0], z, 2, x, 0, X), X);
    }
    // Humerus: y from mid(EL,EM) to GH; x normal to (EL, EM, GH), forward; origin GH.
    if (needLandmarks(state, bone::kHumerus, {"GH", "EL", "EM"}, p)) {
        const Eigen::Vector3d mid = 0.5 * (p[1] + p[2]);
        const Eigen::Vector3d x = (p[0] - p[2]).cross(p[1] - p[2]);
        setIsb(state, bone::kHumerus, makeFrame(p[0], p[0] - mid, 1, x, 0, X), X);
    }
    // Forearm: y from US to mid(EL,EM); x normal to (US, RS, mid), forward; origin US.
    if (state.hasBone(bone::kForearm)) {
        Eigen::Vector3d us, rs, el, em;
        if (state.getLandmark(bone::kForearm, "US", us) &&
            state.getLandmark(bone::kForearm, "RS", rs) &&
            state.getLandmark(bone::kHumerus, "EL", el) &&
            state.getLandmark(bone::kHumerus, "EM", em)) {
            const Eigen::Vector3d mid =
                state.transferPoint(bone::kHumerus, bone::kForearm, 0.5 * (el + em));
            const Eigen::Vector3d x = (mid - us).cross(rs - us);
            setIsb(state, bone::kForearm, makeFrame(us, mid - us, 1, x, 0, X), X);
        } else {
            state.warn("the forearm keeps the frame of OpenSim body '" +
                       state.bones.at(bone::kForearm).bodies.front() +
                       "': landmarks US and RS (forearm) with EL and EM (humerus) are needed for "
                       "its ISB frame");
        }
    }
    for (auto& [name, w] : state.bones)
        w.X_SB = state.options.useIsbFrames && w.hasIsb ? w.X_SIsb : Eigen::Isometry3d::Identity();
    state.X_GT = state.bones.at(bone::kThorax).X_GS * state.bones.at(bone::kThorax).X_SB;
}

}  // namespace shellmuscle
