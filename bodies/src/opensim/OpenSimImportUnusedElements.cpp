#include "OpenSimImportUnusedElements.h"

#include <string>

namespace shellmuscle {

using State = OpenSimImportState;

void OpenSimImportUnusedElements::warn(OpenSimImportState& state) {
    for (const auto& joint : state.model.joints) {
        if (joint.type == "ScapulothoracicJoint")
            state.warnAt(
                joint.line,
                "ScapulothoracicJoint '" + joint.name + "' (ellipsoid radii " +
                    State::formatVector(joint.ellipsoidRadii_m) +
                    " m) not used: the scapula hangs at AC and touches the thorax by contact");
        else if (joint.type == "EllipsoidJoint")
            state.warnAt(joint.line, "EllipsoidJoint '" + joint.name + "' not used");
    }
    const OpenSimJoint* thoraxJoint =
        state.kinematics.findParentJoint(state.bones.at(bone::kThorax).bodies.front());
    const Eigen::Vector3d& g_T = state.out.gravity_T_mps2;
    if (thoraxJoint) {
        state.warnAt(thoraxJoint->line,
                     "joint '" + thoraxJoint->name +
                         "' (ground to thorax) not used: the thorax is the fixed "
                         "base at its rest pose; gravity " +
                         State::formatVector(state.model.gravity_G) + " m/s^2 in ground is " +
                         State::formatVector(g_T) + " in the thorax frame at rest");
    }
    for (const auto& wrap : state.model.wrapObjects)
        if (!state.usedWraps.count(&wrap))
            state.warnAt(wrap.line, wrap.type + " '" + wrap.name + "' on '" + wrap.frame +
                                        "' not used (muscles wrap by contact)");
    int pathWraps = 0;
    for (const auto& a : state.model.pathActuators)
        pathWraps += static_cast<int>(a.wrapObjects.size());
    if (pathWraps > 0)
        state.warn(std::to_string(pathWraps) + " PathWrap(s) of the muscle paths not used");
    for (const auto& c : state.model.constraints)
        if (!state.usedConstraints.count(&c)) {
            std::string what = c.type + " '" + c.name + "' not used";
            if (c.type == "CoordinateCouplerConstraint")
                what += " as a constraint (its coupling only set the rest coordinates)";
            else if (c.type == "PointConstraint")
                what += " as a joint (it was assembled for the rest pose)";
            state.warnAt(c.line, what);
        }
    for (const auto& c : state.model.otherComponents)
        state.warnAt(c.line, c.set + " " + c.type + " '" + c.name + "' not used");
    std::string massless;
    for (const auto& b : state.model.bodies) {
        if (state.boneOfBody.count(b.path))
            continue;
        if (b.mass_kg > 0)
            state.warnAt(b.line, "body '" + b.name + "' (" + std::to_string(b.mass_kg) +
                                     " kg) is not part of any bone: not used");
        else
            massless += (massless.empty() ? "" : ", ") + b.name;
    }
    if (!massless.empty())
        state.warn("massless bodies between the bones not used (their joints are replaced): " +
                   massless);
}

}  // namespace shellmuscle
