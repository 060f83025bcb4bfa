// Fuzz target: the muscle definition reader (MuscleDefinitionFile::parse) on the embedded
// default model's bones.
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const shellmuscle::ShoulderModelDescription model =
        shellmuscle::loadDefaultShoulderModel();
    try {
        shellmuscle::MuscleDefinitionFile::parse(shellmuscle::fuzz::asText(data, size),
                                                 "muscles.json", model);
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
