// Fuzz target: the OpenSim motion and storage reader (readMotFile), which reads the .mot
// coordinate files of `shellmuscle run`.
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/MotFile.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = shellmuscle::fuzz::writeInput(data, size, ".mot");
    try {
        const shellmuscle::MotTable table = shellmuscle::readMotFile(path);
        table.findColumn("time");
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
