// Fuzz target: the VTK PolyData reader (parseVtpPolyData): XML, base64, zlib blocks, cells.
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/VtpReader.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        shellmuscle::parseVtpPolyData(shellmuscle::fuzz::asText(data, size), "input.vtp");
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
