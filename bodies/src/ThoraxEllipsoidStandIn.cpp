#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/ThoraxEllipsoidStandIn.h>

#include <algorithm>

namespace shellmuscle {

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
    return s;
}

}  // namespace shellmuscle
