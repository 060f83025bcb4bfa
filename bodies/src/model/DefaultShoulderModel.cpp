#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/ModelJson.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#ifndef SHELLMUSCLE_SOURCE_ASSETS_DIR
#define SHELLMUSCLE_SOURCE_ASSETS_DIR ""
#endif
#ifndef SHELLMUSCLE_INSTALL_ASSETS_DIR
#define SHELLMUSCLE_INSTALL_ASSETS_DIR ""
#endif

namespace shellmuscle {

namespace {
namespace fs = std::filesystem;
constexpr const char* kModelFolder = "default_model";

bool holdsModel(const fs::path& folder) {
    std::error_code ec;
    return fs::is_regular_file(folder / "model.json", ec);
}
}  // namespace

std::string findDefaultShoulderModelDirectory() {
    if (const char* env = std::getenv("SHELLMUSCLE_ASSETS_DIR"); env && *env) {
        const fs::path folder = fs::path(env) / kModelFolder;
        if (!holdsModel(folder))
            throw Error("SHELLMUSCLE_ASSETS_DIR is set to '" + std::string(env) + "' but '" +
                        (folder / "model.json").string() + "' does not exist");
        return folder.string();
    }
    std::vector<fs::path> tried;
    for (const char* base : {SHELLMUSCLE_SOURCE_ASSETS_DIR, SHELLMUSCLE_INSTALL_ASSETS_DIR}) {
        if (!*base)
            continue;
        const fs::path folder = fs::path(base) / kModelFolder;
        if (holdsModel(folder))
            return folder.string();
        tried.push_back(folder);
    }
    std::string message =
        "The default shoulder model was not found; set SHELLMUSCLE_ASSETS_DIR to the folder "
        "holding default_model/ (tried:";
    for (const fs::path& p : tried)
        message += " '" + p.string() + "'";
    throw Error(message + ")");
}

ShoulderModelDescription loadDefaultShoulderModel() {
    return ModelJson::read((fs::path(findDefaultShoulderModelDirectory()) / "model.json").string());
}

}  // namespace shellmuscle
