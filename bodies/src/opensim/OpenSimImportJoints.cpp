#include "OpenSimImportJoints.h"

#include <string>

namespace shellmuscle {

namespace {

using State = OpenSimImportState;

State::JointCentre findChainCentre(const OpenSimImportState& state, const std::string& parentBone,
                                   const std::string& childBone) {
    State::JointCentre centre;
    if (!state.hasBone(parentBone) || !state.hasBone(childBone))
        return centre;
    const auto chain = state.kinematics.findJointChain(state.bones.at(parentBone).bodies.front(),
                                                       state.bones.at(childBone).bodies.front());
    if (chain.empty())
        return centre;
    std::string bone;
    Eigen::Isometry3d X_SC;
    if (!state.locateFrame(chain.back()->childFrame, bone, X_SC) || bone != childBone)
        return centre;
    centre.found = true;
    centre.p_ChildS = X_SC.translation();
    centre.lastJoint = chain.back();
    centre.firstJoint = chain.front();
    for (const auto* j : chain)
        centre.name += (centre.name.empty() ? "" : "+") + j->name;
    return centre;
}

BallJointDescription makeBall(const OpenSimImportState& state, const State::JointCentre& c,
                              const std::string& parent, const std::string& child) {
    BallJointDescription j;
    j.name = c.name;
    j.parent = parent;
    j.child = child;
    j.p_ChildCentre_m = state.toB(child, c.p_ChildS);
    j.p_ParentCentre_m = state.toB(parent, state.transferPoint(child, parent, c.p_ChildS));
    return j;
}

}  // namespace

void OpenSimImportJoints::calcCentres(OpenSimImportState& state) {
    state.sc = findChainCentre(state, bone::kThorax, bone::kClavicle);
    if (!state.sc.found) {
        state.sc.name = "sternoclavicular";
        Eigen::Vector3d p;
        if (state.getLandmark(bone::kClavicle, "SC", p)) {
            state.sc.p_ChildS = p;
            state.warn("no joint chain from thorax to clavicle: the SC centre is the SC landmark");
        } else {
            state.warn(
                "no joint chain from thorax to clavicle and no SC landmark: the SC centre is "
                "the clavicle's origin");
        }
        state.sc.found = true;
    }
    state.ac = findChainCentre(state, bone::kClavicle, bone::kScapula);
    if (!state.ac.found) {
        state.ac.name = "acromioclavicular";
        // The thoracoscapular model closes the shoulder girdle with a PointConstraint.
        for (const auto& c : state.model.constraints) {
            if (c.type != "PointConstraint" || !c.isEnforced)
                continue;
            std::string bone1, bone2;
            Eigen::Isometry3d X1, X2;
            if (!state.locateFrame(c.frame1, bone1, X1) || !state.locateFrame(c.frame2, bone2, X2))
                continue;
            if (bone1 == bone::kClavicle && bone2 == bone::kScapula)
                state.ac.p_ChildS = X2 * c.location2_m;
            else if (bone2 == bone::kClavicle && bone1 == bone::kScapula)
                state.ac.p_ChildS = X1 * c.location1_m;
            else
                continue;
            state.ac.found = true;
            state.ac.name = c.name;
            state.usedConstraints.insert(&c);
            state.warnAt(c.line, "PointConstraint '" + c.name +
                                     "' between clavicle and scapula gives the AC joint centre");
            break;
        }
        Eigen::Vector3d p;
        if (!state.ac.found && state.getLandmark(bone::kScapula, "AC", p)) {
            state.ac.p_ChildS = p;
            state.ac.found = true;
            state.warn(
                "no joint or PointConstraint between clavicle and scapula: the AC centre is "
                "the scapula's AC landmark");
        }
        if (!state.ac.found)
            state.fail(
                "cannot place the acromioclavicular joint: no joint chain or PointConstraint "
                "between clavicle and scapula and no AC landmark on the scapula");
    }
    state.gh = findChainCentre(state, bone::kScapula, bone::kHumerus);
    if (!state.gh.found) {
        state.gh.name = "glenohumeral";
        Eigen::Vector3d p;
        if (state.getLandmark(bone::kHumerus, "GH", p))
            state.gh.p_ChildS = p;
        else
            state.warn(
                "no joint chain from scapula to humerus and no GH landmark: GH is the humerus "
                "origin");
        state.gh.found = true;
    }
    state.elbow = findChainCentre(state, bone::kHumerus, bone::kForearm);
    if (state.hasBone(bone::kForearm) && !state.elbow.found)
        state.warn(
            "no joint chain from humerus to forearm: the elbow centre is the forearm's origin");

    // Joint centres stand in for missing landmarks; AC is shared by clavicle and scapula.
    auto& clavicle = state.bones.at(bone::kClavicle).landmarks_S;
    auto& scapula = state.bones.at(bone::kScapula).landmarks_S;
    auto& humerus = state.bones.at(bone::kHumerus).landmarks_S;
    if (!clavicle.count("SC")) {
        clavicle["SC"] = state.sc.p_ChildS;
        state.warn("landmark SC on the clavicle is the sternoclavicular joint centre");
    }
    if (!humerus.count("GH")) {
        humerus["GH"] = state.gh.p_ChildS;
        state.warn("landmark GH on the humerus is the glenohumeral joint centre");
    }
    if (!clavicle.count("AC") && scapula.count("AC")) {
        clavicle["AC"] = state.transferPoint(bone::kScapula, bone::kClavicle, scapula.at("AC"));
        state.warn("landmark AC on the clavicle is the scapula's AC at the rest pose");
    } else if (clavicle.count("AC") && !scapula.count("AC")) {
        scapula["AC"] = state.transferPoint(bone::kClavicle, bone::kScapula, clavicle.at("AC"));
        state.warn("landmark AC on the scapula is the clavicle's AC at the rest pose");
    }
}

void OpenSimImportJoints::describe(OpenSimImportState& state) {
    state.out.sternoclavicular = makeBall(state, state.sc, bone::kThorax, bone::kClavicle);
    state.out.acromioclavicular = makeBall(state, state.ac, bone::kClavicle, bone::kScapula);
    if (!state.hasBone(bone::kForearm))
        return;
    ElbowDescription& elbow = state.out.elbow;
    const Eigen::Vector3d p_ForearmS =
        state.elbow.found ? state.elbow.p_ChildS : Eigen::Vector3d::Zero();
    elbow.p_ForearmCentre_m = state.toB(bone::kForearm, p_ForearmS);
    elbow.p_HCentre_m =
        state.toB(bone::kHumerus, state.transferPoint(bone::kForearm, bone::kHumerus, p_ForearmS));
    bool axisFound = false;
    if (state.elbow.found) {
        for (const OpenSimJoint* j :
             state.kinematics.findJointChain(state.bones.at(bone::kHumerus).bodies.front(),
                                             state.bones.at(bone::kForearm).bodies.front())) {
            if (j->coordinates.empty())
                continue;
            Eigen::Vector3d axis_P;
            if (!state.kinematics.findRotationAxisInParent(*j, j->coordinates[0], state.q, axis_P))
                continue;
            std::string bone;
            Eigen::Isometry3d X_SP;
            if (!state.locateFrame(j->parentFrame, bone, X_SP) || bone != bone::kHumerus)
                continue;
            elbow.axis_H =
                (state.bones.at(bone::kHumerus).X_SB.linear().transpose() * X_SP.linear() * axis_P)
                    .normalized();
            elbow.flexion_rad = state.q.at(j->coordinates[0]);
            axisFound = true;
            state.warnAt(j->line, "the elbow is a hinge about the axis of coordinate '" +
                                      j->coordinates[0] + "' of joint '" + j->name +
                                      "' (rest value " + std::to_string(elbow.flexion_rad) +
                                      " rad as the flexion)");
            break;
        }
    }
    Eigen::Vector3d el, em;
    if (!axisFound && state.getLandmark(bone::kHumerus, "EL", el) &&
        state.getLandmark(bone::kHumerus, "EM", em)) {
        elbow.axis_H =
            state.bones.at(bone::kHumerus).X_SB.linear().transpose() * (el - em).normalized();
        state.warn("no elbow rotation axis found in the joints: the elbow axis is the line EM-EL");
    } else if (!axisFound) {
        state.warn(
            "no elbow rotation axis found in the joints or landmarks: the default z axis is "
            "kept");
    }
    // Where a load in the hand acts.
    const OpenSimBody* hand = state.findBodyNamed(state.options.handBodies);
    if (hand && state.boneOfBody.count(hand->path) &&
        state.boneOfBody.at(hand->path) == bone::kForearm) {
        const Eigen::Vector3d p_S = state.bones.at(bone::kForearm).X_GS.inverse() *
                                    (state.poses.at(hand->path) * hand->massCenter_m);
        elbow.p_ForearmHand_m = state.toB(bone::kForearm, p_S);
    } else {
        elbow.p_ForearmHand_m = state.out.getBone(bone::kForearm).p_BCom_m;
        state.warn("no hand body (tried " + State::joinNames(state.options.handBodies) +
                   "): the hand load point is the forearm's centre of mass");
    }
}

}  // namespace shellmuscle
