// Fuzz target: the .trc marker reader (readTrcFile).
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/TrcFile.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = shellmuscle::fuzz::writeInput(data, size, ".trc");
    try {
        shellmuscle::TrcHeader header;
        shellmuscle::readTrcFile(path, &header);
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
