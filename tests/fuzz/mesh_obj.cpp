// Fuzz target: MeshLoader::load on a .obj file, the path through Debian's assimp (not
// instrumented, so coverage counts only the loader's own code after assimp's parse).
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshLoader.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = shellmuscle::fuzz::writeInput(data, size, ".obj");
    try {
        shellmuscle::MeshLoader::load(path);
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
