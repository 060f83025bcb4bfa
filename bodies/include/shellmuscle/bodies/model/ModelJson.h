#pragma once
/// @file
/// The shellmuscle model file: a ShoulderModelDescription as JSON (model.json) next to one mesh
/// file per bone.

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>

#include <map>
#include <string>

namespace shellmuscle {

/// Reads and writes model files.
///
/// Format (formatVersion 1): every key carries its unit or frame as the structs do (`mass_kg`,
/// `p_BCom_m`, `I_BCom_kgm2`, `restLength_m`, ...). Vectors are arrays of 3 numbers, matrices
/// arrays of 3 rows. Each bone has `name`, `mesh` (a file name relative to the JSON file, or
/// null), `mass_kg`, `p_BCom_m`, `I_BCom_kgm2`, `landmarks_B_m` (name to point) and
/// `X_TB` = {`R_TB`, `p_TB_m`}. Top-level objects: `sternoclavicular`, `acromioclavicular`,
/// `ligaments`, `glenoid`, `humeralHead`, `elbow`, `scapulothoracic`, `musclePaths`, `warnings`;
/// optional `meshScale_m_per_unit` (default 1) scales the coordinates of every mesh file.
/// Meshes are Wavefront OBJ (`v` and `f` records). Unknown keys are ignored.
class ModelJson {
public:
    /// Reads a model file and the meshes it names (relative to the file's folder).
    /// @throws shellmuscle::Error naming the file and the JSON path of a missing or malformed
    ///         field (e.g. "model.json: /bones/2/mass_kg: expected a number"), a bone name used
    ///         twice or referred to but absent, a rotation that is not orthonormal, or an
    ///         unreadable mesh (with its file and line)
    static ShoulderModelDescription read(const std::string& jsonPath);

    /// Parses JSON text; sourceName is used in messages and as the model's source, meshes are
    /// looked up in meshDirectory.
    static ShoulderModelDescription parse(const std::string& text, const std::string& sourceName,
                                          const std::string& meshDirectory);

    /// The JSON text of a model; meshFiles maps bone names to their mesh file names (bones not
    /// in it get `"mesh": null`).
    static std::string format(const ShoulderModelDescription& model,
                              const std::map<std::string, std::string>& meshFiles);

    /// Writes `model.json` and `<bone>.obj` for every bone with a mesh into directory (created
    /// if missing).
    /// @throws shellmuscle::Error if a file cannot be written
    static void writeModelDirectory(const ShoulderModelDescription& model,
                                    const std::string& directory);
};

}  // namespace shellmuscle
