#pragma once
/// @file
/// Reading OpenSim model files (.osim) into an OpenSimModel.

#include <shellmuscle/bodies/opensim/OpenSimModel.h>

#include <string>
#include <vector>

namespace shellmuscle {

/// Where mesh files are looked for besides the model's folder and its Geometry/ subfolder.
struct OpenSimReadOptions {
    std::vector<std::string> geometrySearchPaths;
};

/// Reads an OpenSim 4 model file (and the common OpenSim 3 forms: joints inside bodies,
/// `<body>` references in markers and path points, VisibleObject geometry).
///
/// Frame references are resolved as OpenSim does: absolute paths ("/bodyset/scapula"), paths
/// relative to the component that holds the socket ("thorax_offset" in a joint, ".." in an
/// offset frame or mesh, "../offset"), and, for OpenSim 3 files, bare body names. Properties
/// missing in an object are taken from the model's `<defaults>` for its type when present.
/// Mesh files are looked up next to the model, in its Geometry/ folder and in the search paths;
/// missing ones, non-mesh geometry and anything else not taken as it is go to `warnings`.
///
/// @throws shellmuscle::Error with "<file>:<line>: <what>" for unreadable files, bad XML, a
///         missing <Model>, malformed numbers or vectors, references to frames, bodies or
///         coordinates that do not exist, duplicate body names, negative masses.
OpenSimModel readOpenSimModel(const std::string& path, const OpenSimReadOptions& options = {});

/// Same as readOpenSimModel() for a file's contents in memory; `sourcePath` names it in messages
/// and its folder is where mesh files are looked for.
OpenSimModel parseOpenSimModel(const std::string& xml, const std::string& sourcePath,
                               const OpenSimReadOptions& options = {});

}  // namespace shellmuscle
