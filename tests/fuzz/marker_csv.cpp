// Fuzz target: the CSV marker reader (readMarkerCsvFile), coordinates in mm.
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/TrcFile.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = shellmuscle::fuzz::writeInput(data, size, ".csv");
    try {
        shellmuscle::readMarkerCsvFile(path, 1e-3);
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
