#pragma once
// The thoracoscapular subject model of the shared data, as the generation tests use it: its
// path, and the import at the pose of `shellmuscle-verify generation` (0 degrees of elevation,
// the other coordinates at the file's defaults). A test requires the file with
// SHELLMUSCLE_REQUIRE_SHARED_DATA (support/SharedData.h).

#include "support/SharedData.h"

#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>

#include <filesystem>

namespace shellmuscle::tsmtest {

/// The subject model without hand weight (may not exist: check before importing).
inline std::filesystem::path getModelFile() {
    return test::getSharedDataPath("thoracoscapular-seth2019/TSM_subject_noWeight.osim");
}

/// The model imported at 0 degrees of elevation (shoulder_elv = 0).
inline ShoulderModelDescription importAtZeroElevation(const std::filesystem::path& file) {
    OpenSimShoulderImportOptions options;
    options.coordinateOverrides["shoulder_elv"] = 0.0;
    return OpenSimShoulderImporter(options).importFile(file.string());
}

}  // namespace shellmuscle::tsmtest
