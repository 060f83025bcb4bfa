#include "OpenSimImportLigaments.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace shellmuscle {

using State = OpenSimImportState;

void OpenSimImportLigaments::describe(OpenSimImportState& state) {
    if (!state.options.addCoracoclavicularLigaments) {
        state.warn("conoid and trapezoid ligaments not added (option off)");
        return;
    }
    BoneDescription& scapula = state.updBone(bone::kScapula);
    const BoneDescription& clavicle = state.out.getBone(bone::kClavicle);
    const std::vector<Eigen::Vector3d> sv = State::getVertices(scapula),
                                       cv = State::getVertices(clavicle);
    const auto sc = clavicle.landmarks_B_m.find("SC"), ac = clavicle.landmarks_B_m.find("AC");
    if (sv.empty() || cv.empty() || sc == clavicle.landmarks_B_m.end() ||
        ac == clavicle.landmarks_B_m.end()) {
        state.warn(
            "conoid and trapezoid ligaments not added: they need the clavicle and scapula "
            "meshes "
            "and the SC and AC landmarks");
        return;
    }
    // Coracoid: a PC marker, else the most ventral scapula vertex (largest ISB x).
    Eigen::Vector3d pc;
    const auto pcIt = scapula.landmarks_B_m.find("PC");
    if (pcIt != scapula.landmarks_B_m.end()) {
        pc = pcIt->second;
    } else {
        const State::Bone& w = state.bones.at(bone::kScapula);
        if (!w.hasIsb) {
            state.warn(
                "conoid and trapezoid ligaments not added: no PC landmark and no ISB scapula "
                "frame to "
                "find the coracoid");
            return;
        }
        const Eigen::Vector3d ventral_B = w.X_SB.linear().transpose() * w.X_SIsb.linear().col(0);
        double best = -std::numeric_limits<double>::infinity();
        for (const auto& v : sv)
            if (v.dot(ventral_B) > best) {
                best = v.dot(ventral_B);
                pc = v;
            }
        scapula.landmarks_B_m["PC"] = pc;
        state.warn("landmark PC (coracoid) estimated as the most ventral scapula mesh vertex " +
                   State::formatVector(pc) + " m");
    }
    const Eigen::Isometry3d X_TC = clavicle.X_TB, X_TSc = scapula.X_TB;
    const Eigen::Isometry3d X_CSc = X_TC.inverse() * X_TSc;
    // Clavicle ends: along the clavicle's own extent on the SC-AC direction, at the
    // fraction of its length from the lateral end given by Rios et al. (2007), the most
    // inferior vertex within a 4 mm slab.
    const Eigen::Vector3d axis = (ac->second - sc->second).normalized();
    double sMin = std::numeric_limits<double>::infinity(), sMax = -sMin;
    for (const auto& v : cv) {
        sMin = std::min(sMin, (v - sc->second).dot(axis));
        sMax = std::max(sMax, (v - sc->second).dot(axis));
    }
    const struct {
        const char* name;
        double fromLateralEnd;
    } kLigaments[] = {{"conoid", 42.0 / 149.0}, {"trapezoid", 25.4 / 149.0}};
    for (const auto& spec : kLigaments) {
        const double target = sMax - spec.fromLateralEnd * (sMax - sMin);
        Eigen::Vector3d origin = cv.front();
        double lowest = std::numeric_limits<double>::infinity();
        double nearest = lowest;
        bool inSlab = false;
        for (const auto& v : cv) {
            const double offset = std::abs((v - sc->second).dot(axis) - target);
            const double height = (X_TC * v).y();
            if (offset <= 0.004 && height < lowest) {
                lowest = height;
                origin = v;
                inSlab = true;
            } else if (!inSlab && offset < nearest) {
                nearest = offset;
                origin = v;
            }
        }
        // Scapula end: the scapula vertex nearest to it on the coracoid (within 50 mm of PC).
        const Eigen::Vector3d origin_Sc = X_CSc.inverse() * origin;
        Eigen::Vector3d insertion = pc;
        double closest = std::numeric_limits<double>::infinity();
        for (const auto& v : sv)
            if ((v - pc).norm() <= 0.050 && (v - origin_Sc).norm() < closest) {
                closest = (v - origin_Sc).norm();
                insertion = v;
            }
        LigamentDescription ligament;
        ligament.name = spec.name;
        ligament.origin = {bone::kClavicle, origin};
        ligament.insertion = {bone::kScapula, insertion};
        ligament.restLength_m = (X_TC * origin - X_TSc * insertion).norm();
        ligament.stiffness_Npm = state.options.coracoclavicularStiffness_Npm;
        ligament.damping_Nspm = state.options.coracoclavicularDamping_Nspm;
        state.out.ligaments.push_back(ligament);
        state.warn(std::string(spec.name) +
                   " ligament added by rule (not in the model): clavicle " +
                   State::formatVector(origin) + " to scapula " + State::formatVector(insertion) +
                   " m, slack length " + std::to_string(ligament.restLength_m) + " m, stiffness " +
                   std::to_string(ligament.stiffness_Npm) + " N/m");
    }
}

}  // namespace shellmuscle
