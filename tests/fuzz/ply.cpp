// Fuzz target: the PLY reader (MeshLoader::load of a .ply file: ASCII and binary, both byte
// orders).
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshLoader.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = shellmuscle::fuzz::writeInput(data, size, ".ply");
    try {
        shellmuscle::MeshLoader::load(path);
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
