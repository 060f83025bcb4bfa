// Fuzz target: the OpenSim model reader (parseOpenSimModel); mesh files named in the input are
// looked for in the process's scratch folder, which holds none.
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string source = (shellmuscle::fuzz::getScratchFolder() / "input.osim").string();
    try {
        shellmuscle::parseOpenSimModel(shellmuscle::fuzz::asText(data, size), source);
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
