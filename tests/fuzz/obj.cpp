// Fuzz target: the project's Wavefront OBJ reader (ObjFile, the reader of the model file's
// meshes). MeshLoader::load reads .obj files with assimp instead, which is Debian's code.
#include "FuzzInput.h"
#include "mesh/ObjFile.h"

#include <shellmuscle/Error.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = shellmuscle::fuzz::writeInput(data, size, ".obj");
    try {
        shellmuscle::ObjFile::read(path, 1e-3);
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
