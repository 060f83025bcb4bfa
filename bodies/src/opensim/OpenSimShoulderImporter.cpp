#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>

#include "OpenSimImportBones.h"
#include "OpenSimImportGlenohumeral.h"
#include "OpenSimImportIsbFrames.h"
#include "OpenSimImportJoints.h"
#include "OpenSimImportLandmarks.h"
#include "OpenSimImportLigaments.h"
#include "OpenSimImportMeshes.h"
#include "OpenSimImportMusclePaths.h"
#include "OpenSimImportRestPose.h"
#include "OpenSimImportScapulothoracic.h"
#include "OpenSimImportState.h"
#include "OpenSimImportUnusedElements.h"

#include <utility>

namespace shellmuscle {

OpenSimShoulderImporter::OpenSimShoulderImporter(OpenSimShoulderImportOptions options)
    : m_options(std::move(options)) {}

ShoulderModelDescription OpenSimShoulderImporter::importModel(const OpenSimModel& model) const {
    OpenSimImportState state(model, m_options);
    state.out.name = model.name;
    state.out.source = model.sourcePath;
    // 1. rest pose
    OpenSimImportRestPose::calc(state);
    // 2. bones from the bodies
    OpenSimImportBones::identify(state);
    // 3. landmarks from the markers
    OpenSimImportLandmarks::collect(state);
    // 5. joint centres, standing in for missing landmarks (before the frames built on them)
    OpenSimImportJoints::calcCentres(state);
    // 4. ISB frames
    OpenSimImportIsbFrames::calc(state);
    // the bone descriptions in their frames: mass properties, landmarks, pose; meshes
    OpenSimImportBones::describe(state);
    OpenSimImportMeshes::load(state);
    // 5. joints
    OpenSimImportJoints::describe(state);
    // 6.-8. geometry derived from the meshes: glenoid and humeral head, scapulothoracic contact
    // points, coracoclavicular ligaments
    OpenSimImportGlenohumeral::describe(state);
    OpenSimImportScapulothoracic::describe(state);
    OpenSimImportLigaments::describe(state);
    // 9. muscle paths
    OpenSimImportMusclePaths::describe(state);
    // 10. gravity in the thorax frame at rest
    state.out.gravity_T_mps2 = state.X_GT.linear().transpose() * model.gravity_G;
    // 11. what was not used
    OpenSimImportUnusedElements::warn(state);
    return std::move(state.out);
}

ShoulderModelDescription OpenSimShoulderImporter::importFile(const std::string& path) const {
    const OpenSimModel model = readOpenSimModel(path, m_options.readOptions);
    ShoulderModelDescription description = importModel(model);
    description.warnings.insert(description.warnings.begin(), model.warnings.begin(),
                                model.warnings.end());
    return description;
}

}  // namespace shellmuscle
