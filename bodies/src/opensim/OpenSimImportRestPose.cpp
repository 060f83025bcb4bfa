#include "OpenSimImportRestPose.h"

#include <string>
#include <vector>

namespace shellmuscle {

void OpenSimImportRestPose::calc(OpenSimImportState& state) {
    std::vector<std::string> notes;
    state.q = state.kinematics.calcDefaultCoordinateValues(&notes);
    for (const auto& [name, value] : state.options.coordinateOverrides) {
        if (!state.model.findCoordinate(name))
            state.fail("coordinate override '" + name + "' names no coordinate of the model");
        state.q[name] = value;
    }
    bool hasPointConstraints = false;
    for (const auto& c : state.model.constraints)
        hasPointConstraints |= c.type == "PointConstraint" && c.isEnforced;
    if (hasPointConstraints) {
        if (state.options.assembleConstraints)
            state.q = state.kinematics.calcAssembledCoordinateValues(state.q, 1e-12, &notes);
        else
            notes.push_back(state.model.sourcePath +
                            ": PointConstraints not assembled: violation " +
                            std::to_string(state.kinematics.calcPointConstraintViolation(state.q)) +
                            " m at the rest pose");
    }
    for (const auto& c : state.model.coordinates) {
        const double v = state.q.at(c.name);
        if (v < c.rangeMin - 1e-12 || v > c.rangeMax + 1e-12)
            notes.push_back(state.model.where(c.line) + ": rest value " + std::to_string(v) +
                            " of coordinate '" + c.name + "' is outside its range [" +
                            std::to_string(c.rangeMin) + ", " + std::to_string(c.rangeMax) + "]");
    }
    state.poses = state.kinematics.calcBodyPosesInGround(state.q, &notes);
    state.out.warnings.insert(state.out.warnings.end(), notes.begin(), notes.end());
}

}  // namespace shellmuscle
