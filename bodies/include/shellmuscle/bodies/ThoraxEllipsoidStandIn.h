#pragma once
/// @file
/// A stand-in contact surface for a thorax whose mesh gives no signed distance (open,
/// non-manifold or self-intersecting, as in the imported OpenSim shoulder models).

#include <shellmuscle/bodies/EllipsoidContactSurface.h>
#include <shellmuscle/bodies/EllipsoidFit.h>
#include <shellmuscle/bodies/ShoulderModelDescription.h>

#include <memory>

namespace shellmuscle {

/// The ellipsoid that stands in for the thorax, with how it was made.
struct ThoraxEllipsoidStandIn {
    /// Least-squares fit to the thorax mesh vertices (thorax frame; see EllipsoidFit).
    EllipsoidFit fit;
    /// Factor on the fit's radii about its centre: the smallest ellipsoidal radius of the
    /// scapulothoracic contact points in the rest posture, so the closest one just touches.
    double scale = 1;
    /// The scaled ellipsoid as a ContactSurface in the thorax frame.
    std::shared_ptr<const EllipsoidContactSurface> surface;

    /// Makes the stand-in from the description's thorax mesh and contact points. The ribcage
    /// fit alone sits inside the scapula's medial border (the mesh also holds spine and sternum,
    /// and the scapula lies on the ribs' outer surface), hence the scale.
    /// @throws shellmuscle::Error naming the model if the thorax has no mesh, there are no
    /// scapulothoracic contact points, or the fit fails (EllipsoidFit::calcAxisAligned)
    static ThoraxEllipsoidStandIn calcFromDescription(const ShoulderModelDescription& d);
};

}  // namespace shellmuscle
