#pragma once
/// @file
/// Contact surfaces of a model's bones from their meshes, e.g. for the default model, whose
/// meshes are closed, outward-oriented solids.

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

}  // namespace shellmuscle
