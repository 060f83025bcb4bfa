#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/IntersectionContactSurface.h>
#include <shellmuscle/bodies/model/ThoraxEllipsoidStandIn.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace shellmuscle {

namespace {

// Step (m) of the search for the shift of the muscle surface's second ellipsoid.
constexpr double kShiftStep_m = 1e-3;
// Other bones' vertices must lie this far (m) outside the muscle surface: the generator's bones
// are the meshes' 1 mm offset surfaces (makeImportedMuscleGeneratorBones), plus 1 mm.
constexpr double kMuscleClearance_m = 2e-3;

// Vertices of the bones other than the thorax, in the thorax frame.
std::vector<Eigen::Vector3d> collectOtherBoneVertices(const ShoulderModelDescription& d,
                                                      const Eigen::Isometry3d& X_BT) {
    std::vector<Eigen::Vector3d> out;
    for (const BoneDescription& b : d.bones) {
        if (b.name == bone::kThorax)
            continue;
        for (int k = 0; k < b.mesh.vertices_m.cols(); ++k)
            out.push_back(X_BT * (b.X_TB * Eigen::Vector3d(b.mesh.vertices_m.col(k))));
    }
    return out;
}

}  // namespace

ThoraxEllipsoidStandIn ThoraxEllipsoidStandIn::calcFromDescription(
    const ShoulderModelDescription& d) {
    const BoneDescription& thorax = d.getBone(bone::kThorax);
    const BoneDescription& scapula = d.getBone(bone::kScapula);
    const std::string where = "ThoraxEllipsoidStandIn: model '" + d.name + "' (" + d.source + ")";
    if (thorax.mesh.getNumVertices() == 0)
        throw Error(where + ": the thorax has no mesh to fit");
    if (d.scapulothoracic.p_ScPoints_m.empty())
        throw Error(where + ": no scapulothoracic contact points to touch the ellipsoid");
    ThoraxEllipsoidStandIn s;
    s.fit = EllipsoidFit::calcAxisAligned(thorax.mesh.vertices_m, where + " thorax mesh");
    s.scale = 1e300;
    // the points in the thorax frame (the thorax's own X_TB is the identity for imported models;
    // composing with its inverse keeps the surface right for any)
    const Eigen::Isometry3d X_BT = thorax.X_TB.inverse();
    for (const Eigen::Vector3d& p_Sc : d.scapulothoracic.p_ScPoints_m)
        s.scale = std::min(s.scale, s.fit.calcEllipsoidalRadius(X_BT * (scapula.X_TB * p_Sc)));
    const EllipsoidFit scaled = s.fit.calcScaled(s.scale);
    Eigen::Isometry3d X_TE = Eigen::Isometry3d::Identity();
    X_TE.translation() = scaled.centre_m;
    s.surface = std::make_shared<EllipsoidContactSurface>(scaled.radii_m, X_TE);

    // the muscle surface: the lowest top (1 mm steps) that clears the other bones' vertices in
    // the upper half of the ellipsoid (the lowered copy cuts only above the crease, half the
    // shift below the centre; a vertex near the equator, e.g. of a hanging humerus, would ask
    // for a shift that removes the whole upper half)
    const std::vector<Eigen::Vector3d> others = collectOtherBoneVertices(d, X_BT);
    // exact distances only for the vertices near the ellipsoid: beyond the ellipsoidal radius
    // 1 + e a point is at least e times the smallest radius away from it
    const double nearRadius = 1 + 2 * kMuscleClearance_m / scaled.radii_m.minCoeff();
    std::vector<Eigen::Vector3d> near, upper;
    for (const Eigen::Vector3d& p : others)
        if (scaled.calcEllipsoidalRadius(p) < nearRadius) {
            near.push_back(p);
            if (p.y() > scaled.centre_m.y())
                upper.push_back(p);
        }
    const auto countClose = [&](const std::vector<Eigen::Vector3d>& points, double shift_m) {
        Eigen::Isometry3d X_TL = X_TE;
        X_TL.translation().y() -= shift_m;
        const EllipsoidContactSurface lowered(scaled.radii_m, X_TL);
        int close = 0;
        for (const Eigen::Vector3d& p : points)
            if (std::max(s.surface->findSignedDistance(p).distance_m,
                         lowered.findSignedDistance(p).distance_m) < kMuscleClearance_m)
                ++close;
        return close;
    };
    const int steps = static_cast<int>(std::ceil(2 * scaled.radii_m.y() / kShiftStep_m));
    for (int k = 0; k <= steps; ++k)
        if (countClose(upper, k * kShiftStep_m) == 0) {
            s.muscleShift_m = k * kShiftStep_m;
            break;
        }
    s.muscleBoneVerticesInside = countClose(near, s.muscleShift_m);
    if (s.muscleShift_m == 0) {
        s.muscleSurface = s.surface;
    } else {
        Eigen::Isometry3d X_TL = X_TE;
        X_TL.translation().y() -= s.muscleShift_m;
        s.muscleSurface = std::make_shared<IntersectionContactSurface>(
            s.surface, std::make_shared<EllipsoidContactSurface>(scaled.radii_m, X_TL));
    }
    return s;
}

}  // namespace shellmuscle
