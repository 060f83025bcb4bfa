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

std::map<std::string, std::shared_ptr<const ContactSurface>> makeSkeletonContactSurfaces(
    const ShoulderModelDescription& description, const SignedDistanceGridOptions& thoraxGrid) {
    std::map<std::string, std::shared_ptr<const ContactSurface>> surfaces =
        makeMeshContactSurfaces(description);
    const auto it = surfaces.find(bone::kThorax);
    if (it != surfaces.end()) {
        auto exact = std::dynamic_pointer_cast<const MeshSignedDistance>(it->second);
        it->second = std::make_shared<SignedDistanceGrid>(exact, thoraxGrid);
    }
    return surfaces;
}

}  // namespace shellmuscle
