#pragma once
/// @file
/// Contact surfaces of a model's bones from their meshes, e.g. for the default model, whose
/// meshes are closed, outward-oriented solids.

#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/contact/ContactSurface.h>

#include <map>
#include <memory>
#include <string>

namespace shellmuscle {

/// The exact signed distance (MeshSignedDistance, in each bone's frame) of every bone of
/// `description` that has a mesh, keyed by bone name, as ShoulderModel takes them. Bones without
/// a mesh get no entry.
/// @throws shellmuscle::Error naming the model, the bone and the mesh problems when a mesh is
/// not a closed, outward-oriented, self-intersection-free surface (imported OpenSim meshes
/// usually are not: use a stand-in surface such as a fitted ellipsoid for those)
std::map<std::string, std::shared_ptr<const ContactSurface>> makeMeshContactSurfaces(
    const ShoulderModelDescription& description);

/// The surfaces of makeMeshContactSurfaces, except the thorax's, which the scapula's contact
/// points touch: a SignedDistanceGrid of its mesh, whose C1 interpolation turns the contact
/// normal smoothly as a point slides over the ribs. Inside a mesh the exact distance's gradient
/// jumps across the bisector planes of its edges, so a pressed contact point crossing one has
/// the direction of its force turned by the edge's dihedral angle at once, a kick that the
/// inverse-controlled free girdle does not always recover from (docs/results.md, "Full
/// shoulder"). What FullShoulderModel::makeDefault uses.
/// @throws shellmuscle::Error as makeMeshContactSurfaces, or for bad grid options
std::map<std::string, std::shared_ptr<const ContactSurface>> makeSkeletonContactSurfaces(
    const ShoulderModelDescription& description, const SignedDistanceGridOptions& thoraxGrid = {});

}  // namespace shellmuscle
