// Fuzz target: the PNG texture reader (Image::readPng, libpng).
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/fields/Image.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = shellmuscle::fuzz::writeInput(data, size, ".png");
    try {
        shellmuscle::Image::readPng(path);
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
