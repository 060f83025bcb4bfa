// Fuzz target: the model file reader (ModelJson::parse); the meshes it names are looked up in
// the embedded default model's folder, so the seed (its model.json) reads completely.
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/ModelJson.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string meshFolder = shellmuscle::findDefaultShoulderModelDirectory();
    try {
        shellmuscle::ModelJson::parse(shellmuscle::fuzz::asText(data, size), "model.json",
                                      meshFolder);
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
