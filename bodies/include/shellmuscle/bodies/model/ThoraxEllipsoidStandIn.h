#pragma once
/// @file
/// A stand-in contact surface for a thorax whose mesh gives no signed distance (open,
/// non-manifold or self-intersecting, as in the imported OpenSim shoulder models).

#include <shellmuscle/bodies/distance/EllipsoidContactSurface.h>
#include <shellmuscle/bodies/mesh/EllipsoidFit.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/contact/ContactSurface.h>

#include <memory>

namespace shellmuscle {

/// The ellipsoid that stands in for the thorax, with how it was made.
struct ThoraxEllipsoidStandIn {
    /// Least-squares fit to the thorax mesh vertices (thorax frame; see EllipsoidFit).
    EllipsoidFit fit;
    /// Factor on the fit's radii about its centre: the smallest ellipsoidal radius of the
    /// scapulothoracic contact points in the rest posture, so the closest one just touches.
    double scale = 1;
    /// The scaled ellipsoid as a ContactSurface in the thorax frame (scapulothoracic contact).
    std::shared_ptr<const EllipsoidContactSurface> surface;

    /// Shift (m, >= 0) along -y of the thorax frame of the second copy of the scaled ellipsoid
    /// in muscleSurface: the smallest multiple of 1 mm for which every vertex of the other
    /// bones' meshes (clavicle, scapula, humerus, ... in the description's rest pose) in the
    /// upper half of the ellipsoid (above its centre) lies at least 2 mm outside muscleSurface
    /// (their offset surfaces are 1 mm larger). Below the centre the copy cannot clear a vertex
    /// without cutting the whole upper half (a humerus hanging along the side). Searched up to
    /// twice the scaled y radius; 0 if none clears them.
    double muscleShift_m = 0;
    /// Vertices of the other bones (all, not only the upper half) inside muscleSurface or less
    /// than 2 mm outside it.
    int muscleBoneVerticesInside = 0;
    /// The surface that muscle generation touches and measures against
    /// (makeImportedMuscleGeneratorBones): the intersection (IntersectionContactSurface) of
    /// `surface` with its copy shifted down by muscleShift_m. Why: the fit is stretched upwards
    /// by the cervical spine in the thorax mesh, and scaled to touch the scapula on the back, so
    /// in front its top contains the sternal end of the clavicle, the coracoid and the front of
    /// the sternum. A muscle attached to a bone inside its contact surface cannot avoid
    /// penetrating it. The shifted copy lowers the top in front and on the sides and follows the
    /// sternum, while below the crease, where the two copies meet (muscleShift_m / 2 below the
    /// fit's centre), the ellipsoid is unchanged.
    std::shared_ptr<const ContactSurface> muscleSurface;

    /// Makes the stand-in from the description's thorax mesh and contact points. The ribcage
    /// fit alone sits inside the scapula's medial border (the mesh also holds spine and sternum,
    /// and the scapula lies on the ribs' outer surface), hence the scale. muscleSurface comes
    /// from the same ellipsoid and the other bones' meshes.
    /// @throws shellmuscle::Error naming the model if the thorax has no mesh, there are no
    /// scapulothoracic contact points, or the fit fails (EllipsoidFit::calcAxisAligned)
    static ThoraxEllipsoidStandIn calcFromDescription(const ShoulderModelDescription& d);
};

}  // namespace shellmuscle
