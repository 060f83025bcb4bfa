#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/model/MeshContactSurfaces.h>

namespace shellmuscle {

std::map<std::string, std::shared_ptr<const ContactSurface>> makeMeshContactSurfaces(
    const ShoulderModelDescription& description) {
    std::map<std::string, std::shared_ptr<const ContactSurface>> surfaces;
    for (const BoneDescription& bone : description.bones) {
        if (bone.mesh.getNumTriangles() == 0)
            continue;
        try {
            surfaces[bone.name] = std::make_shared<MeshSignedDistance>(bone.mesh);
        } catch (const Error& e) {
            throw Error("makeMeshContactSurfaces: model '" + description.name + "', bone '" +
                        bone.name + "': " + e.what());
        }
    }
    return surfaces;
}

}  // namespace shellmuscle
