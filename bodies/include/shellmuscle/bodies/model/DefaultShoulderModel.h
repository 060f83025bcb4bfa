#pragma once
/// @file
/// The embedded default shoulder model (assets/default_model/), found in the source tree or the
/// installation.

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>

#include <string>

namespace shellmuscle {

/// The folder holding the default model's model.json, searched in this order:
///  1. `$SHELLMUSCLE_ASSETS_DIR/default_model` when the environment variable is set (an error if
///     it holds no model.json, so a wrong setting is not silently ignored);
///  2. the source tree the library was built from (`<source>/assets/default_model`);
///  3. the installation (`<prefix>/share/shellmuscle/assets/default_model`).
/// @throws shellmuscle::Error listing the places tried if none holds the model
std::string findDefaultShoulderModelDirectory();

/// Reads the default model (meshes included) with ModelJson::read.
/// @throws shellmuscle::Error as findDefaultShoulderModelDirectory() and ModelJson::read do
ShoulderModelDescription loadDefaultShoulderModel();

}  // namespace shellmuscle
