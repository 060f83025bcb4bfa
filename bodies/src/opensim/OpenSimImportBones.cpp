#include "OpenSimImportBones.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

namespace {

using State = OpenSimImportState;

void addBone(OpenSimImportState& state, const std::string& bone, std::vector<std::string> bodies) {
    State::Bone w;
    w.name = bone;
    w.bodies = std::move(bodies);
    for (const auto& b : w.bodies) {
        if (!state.poses.count(b))
            state.fail("body '" + b + "' of bone '" + bone +
                       "' has no rest pose (see the warnings about its joints)");
        state.boneOfBody[b] = bone;
    }
    w.X_GS = state.poses.at(w.bodies.front());
    state.bones[bone] = w;
    state.boneOrder.push_back(bone);
}

// Simbody accepts only inertias whose principal moments obey the triangle inequality; some
// published models violate it. The smallest principal moment is raised just enough.
Eigen::Matrix3d repairInertia(OpenSimImportState& state, const std::string& bone,
                              const Eigen::Matrix3d& I) {
    if (!state.options.repairInertias)
        return I;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(I);
    Eigen::Vector3d moments = eigen.eigenvalues();  // ascending
    const Eigen::Vector3d before = moments;
    moments(1) = std::max(moments(1), 0.0);
    moments(2) = std::max(moments(2), 0.0);
    moments(0) = std::max({moments(0), moments(2) - moments(1), 0.0});
    if (moments == before)
        return I;
    state.warn("the " + bone + "'s inertia had principal moments " + State::formatVector(before) +
               " kg m^2, which Simbody rejects; the smallest raised to " +
               State::formatVector(moments) + " (repairInertias)");
    return eigen.eigenvectors() * moments.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace

void OpenSimImportBones::identify(OpenSimImportState& state) {
    const std::pair<const char*, const std::vector<std::string>*> required[] = {
        {bone::kThorax, &state.options.thoraxBodies},
        {bone::kClavicle, &state.options.clavicleBodies},
        {bone::kScapula, &state.options.scapulaBodies},
        {bone::kHumerus, &state.options.humerusBodies}};
    for (const auto& [bone, names] : required) {
        const OpenSimBody* body = state.findBodyNamed(*names);
        if (!body)
            state.fail("model '" + state.model.name + "' has no body for the " + bone + " (tried " +
                       State::joinNames(*names) + "; set OpenSimShoulderImportOptions to map it)");
        if (state.boneOfBody.count(body->path))
            state.fail("body '" + body->name + "' is mapped to two bones");
        addBone(state, bone, {body->path});
    }
    std::vector<std::string> forearm;
    for (const auto& n : state.options.forearmBodies)
        for (const auto& b : state.model.bodies)
            if (State::sameName(b.name, n) && !state.boneOfBody.count(b.path) &&
                std::find(forearm.begin(), forearm.end(), b.path) == forearm.end())
                forearm.push_back(b.path);
    if (forearm.empty()) {
        state.warn("no forearm body (tried " + State::joinNames(state.options.forearmBodies) +
                   "): the description has no forearm");
        return;
    }
    if (state.options.forearmIncludesDescendants) {
        for (const auto& b : state.model.bodies) {
            if (state.boneOfBody.count(b.path) ||
                std::find(forearm.begin(), forearm.end(), b.path) != forearm.end())
                continue;
            for (const auto& root : forearm)
                if (!state.kinematics.findJointChain(root, b.path).empty()) {
                    forearm.push_back(b.path);
                    break;
                }
        }
    }
    addBone(state, bone::kForearm, forearm);
}

void OpenSimImportBones::describe(OpenSimImportState& state) {
    for (const auto& name : state.boneOrder) {
        const State::Bone& w = state.bones.at(name);
        BoneDescription b;
        b.name = name;
        const Eigen::Isometry3d X_BS = w.X_SB.inverse();
        // Mass properties of the bone's bodies at rest, about the common centre of mass.
        double mass = 0;
        Eigen::Vector3d moment = Eigen::Vector3d::Zero();
        std::vector<std::pair<double, Eigen::Vector3d>> parts;
        std::vector<Eigen::Matrix3d> inertias;
        std::string invalid;
        for (const auto& bodyPath : w.bodies) {
            const OpenSimBody* body = nullptr;
            for (const auto& ob : state.model.bodies)
                if (ob.path == bodyPath)
                    body = &ob;
            const Eigen::Vector3d principal =
                Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(body->getInertiaMatrix())
                    .eigenvalues();
            if (body->mass_kg > 0 &&
                (principal(0) < 0 || principal(0) + principal(1) < principal(2) * (1 - 1e-9)))
                invalid += (invalid.empty() ? "" : ", ") + body->name + " " +
                           State::formatVector(principal);
            const Eigen::Isometry3d X_SBody = w.X_GS.inverse() * state.poses.at(bodyPath);
            const Eigen::Vector3d com_S = X_SBody * body->massCenter_m;
            const Eigen::Matrix3d R = X_SBody.linear();
            parts.emplace_back(body->mass_kg, com_S);
            inertias.push_back(R * body->getInertiaMatrix() * R.transpose());
            mass += body->mass_kg;
            moment += body->mass_kg * com_S;
        }
        const Eigen::Vector3d com_S =
            mass > 0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();
        Eigen::Matrix3d I_S = Eigen::Matrix3d::Zero();
        for (std::size_t i = 0; i < parts.size(); ++i) {
            const Eigen::Vector3d d = parts[i].second - com_S;
            I_S += inertias[i] + parts[i].first * (d.squaredNorm() * Eigen::Matrix3d::Identity() -
                                                   d * d.transpose());
        }
        b.mass_kg = mass;
        if (!invalid.empty())
            state.warn("inertias of the " + name +
                       "'s bodies that violate the triangle inequality " +
                       "(principal moments, kg m^2): " + invalid);
        I_S = repairInertia(state, name, I_S);
        b.p_BCom_m = X_BS * com_S;
        b.I_BCom_kgm2 = X_BS.linear() * I_S * X_BS.linear().transpose();
        for (const auto& [lname, p_S] : w.landmarks_S)
            b.landmarks_B_m[lname] = X_BS * p_S;
        b.X_TB = state.X_GT.inverse() * w.X_GS * w.X_SB;
        if (w.bodies.size() > 1) {
            std::string names;
            for (const auto& p : w.bodies)
                names += (names.empty() ? "" : ", ") + p;
            state.warn("the " + name + " merges " + std::to_string(w.bodies.size()) + " bodies (" +
                       names + ") rigidly at the rest pose: " + std::to_string(mass) + " kg");
        }
        state.out.bones.push_back(b);
    }
}

}  // namespace shellmuscle
