#include "OpenSimImportGlenohumeral.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace shellmuscle {

using State = OpenSimImportState;

void OpenSimImportGlenohumeral::describe(OpenSimImportState& state) {
    const BoneDescription& scapula = state.out.getBone(bone::kScapula);
    const BoneDescription& humerus = state.out.getBone(bone::kHumerus);
    const Eigen::Isometry3d X_ScH = scapula.X_TB.inverse() * humerus.X_TB;
    const Eigen::Vector3d gh_H = humerus.landmarks_B_m.at("GH");
    const Eigen::Vector3d gh_Sc = X_ScH * gh_H;
    state.out.humeralHead.p_HCentre_m = gh_H;

    GlenoidDescription& glenoid = state.out.glenoid;
    bool centreFound = false;
    for (const auto& name : state.options.glenoidCentreMarkers) {
        for (const auto& [lname, lp] : scapula.landmarks_B_m)
            if (State::sameName(lname, name)) {
                glenoid.p_ScCentre_m = lp;
                centreFound = true;
                state.warn("glenoid centre from marker '" + lname + "'");
                break;
            }
        if (centreFound)
            break;
    }
    // Face vertices: scapula vertices inside a 45 degree cone from GH around the direction
    // to the glenoid (to the marked centre, else medial: the ISB scapula's -z) and within
    // 6 mm of the smallest distance from GH in that cone. The cone leaves out the acromion
    // and the coracoid, which can come as close to the head.
    const State::Bone& sw = state.bones.at(bone::kScapula);
    const std::vector<Eigen::Vector3d> vertices = State::getVertices(scapula);
    std::vector<Eigen::Vector3d> face;
    if (!vertices.empty()) {
        Eigen::Vector3d towards = Eigen::Vector3d::UnitX();
        if (centreFound) {
            towards = (glenoid.p_ScCentre_m - gh_Sc).normalized();
        } else if (sw.hasIsb) {
            towards = -(sw.X_SB.linear().transpose() * sw.X_SIsb.linear().col(2));
        } else {
            double closest = std::numeric_limits<double>::infinity();
            for (const auto& v : vertices)
                if ((v - gh_Sc).norm() < closest) {
                    closest = (v - gh_Sc).norm();
                    towards = (v - gh_Sc).normalized();
                }
            state.warn(
                "no glenoid marker and no ISB scapula frame: the glenoid face is searched "
                "around the scapula vertex nearest to GH");
        }
        const auto inCone = [&](const Eigen::Vector3d& v) {
            const Eigen::Vector3d d = v - gh_Sc;
            return d.norm() > 0 && d.normalized().dot(towards) >= std::cos(M_PI / 4);
        };
        double closest = std::numeric_limits<double>::infinity();
        for (const auto& v : vertices)
            if (inCone(v))
                closest = std::min(closest, (v - gh_Sc).norm());
        for (const auto& v : vertices)
            if (inCone(v) && (v - gh_Sc).norm() <= closest + 0.006)
                face.push_back(v);
    }
    if (!centreFound) {
        if (face.empty()) {
            state.warn(
                "no glenoid centre marker and no scapula mesh: the glenoid centre is set 2.5 "
                "cm "
                "from GH towards the scapula's origin");
            const Eigen::Vector3d d = -gh_Sc;
            glenoid.p_ScCentre_m =
                gh_Sc + 0.025 * (d.norm() > 0 ? d.normalized() : Eigen::Vector3d::UnitX());
        } else {
            Eigen::Vector3d c = Eigen::Vector3d::Zero();
            for (const auto& v : face)
                c += v;
            glenoid.p_ScCentre_m = c / static_cast<double>(face.size());
            state.warn("glenoid centre = centroid of the " + std::to_string(face.size()) +
                       " scapula mesh vertices facing the humeral head");
        }
    }
    glenoid.n_ScNormal = (gh_Sc - glenoid.p_ScCentre_m).normalized();
    // The scapula's ISB y axis in the description's scapula frame.
    const Eigen::Vector3d yIsb_B = sw.X_SB.linear().transpose() * sw.X_SIsb.linear().col(1);
    Eigen::Vector3d sup = yIsb_B - yIsb_B.dot(glenoid.n_ScNormal) * glenoid.n_ScNormal;
    if (sup.norm() < 1e-6)
        sup = Eigen::Vector3d::UnitY() - glenoid.n_ScNormal.y() * glenoid.n_ScNormal;
    glenoid.e_ScSuperior = sup.normalized();
    double si = 0, ap = 0;
    const Eigen::Vector3d anterior = glenoid.n_ScNormal.cross(glenoid.e_ScSuperior);
    for (const auto& v : face) {
        si = std::max(si, std::abs((v - glenoid.p_ScCentre_m).dot(glenoid.e_ScSuperior)));
        ap = std::max(ap, std::abs((v - glenoid.p_ScCentre_m).dot(anterior)));
    }
    // Coarse meshes can leave one direction with hardly any vertices: keep only extents of
    // a plausible glenoid (8 to 30 mm half-axes).
    const auto plausible = [](double r) { return r >= 0.008 && r <= 0.030; };
    if (face.size() >= 6 && plausible(si) && plausible(ap)) {
        glenoid.rimRadiusSuperiorInferior_m = si;
        glenoid.rimRadiusAnteriorPosterior_m = ap;
        state.warn("glenoid rim half-axes " + std::to_string(si) + " m (superior-inferior), " +
                   std::to_string(ap) + " m (anterior-posterior) from the extents of " +
                   std::to_string(face.size()) + " face vertices");
    } else {
        state.warn("glenoid rim half-axes: defaults kept (" + std::to_string(face.size()) +
                   " face vertices spanning " + std::to_string(si) + " m by " + std::to_string(ap) +
                   " m, fewer than 6 or outside 8-30 mm)");
    }

    // Humeral head radius: a humeral-head wrap sphere, else the mesh.
    for (const auto& wrap : state.model.wrapObjects) {
        std::string bone;
        Eigen::Isometry3d X;
        if (wrap.type != "WrapSphere" || !state.locateFrame(wrap.frame, bone, X) ||
            bone != bone::kHumerus)
            continue;
        for (const auto& n : state.options.humeralHeadWrapNames)
            if (State::toLower(wrap.name).find(State::toLower(n)) != std::string::npos &&
                wrap.radius_m > 0) {
                state.out.humeralHead.radius_m = wrap.radius_m;
                state.usedWraps.insert(&wrap);
                state.warnAt(wrap.line, "humeral head radius " + std::to_string(wrap.radius_m) +
                                            " m from WrapSphere '" + wrap.name + "'");
                return;
            }
    }
    const std::vector<Eigen::Vector3d> head = State::getVertices(humerus);
    const Eigen::Vector3d towardsGlenoid_H = X_ScH.linear().transpose() * (-glenoid.n_ScNormal);
    std::vector<double> distances;
    for (const auto& v : head) {
        const Eigen::Vector3d d = v - gh_H;
        if (d.norm() > 0 && d.normalized().dot(towardsGlenoid_H) > std::cos(M_PI / 3))
            distances.push_back(d.norm());
    }
    if (distances.size() >= 5) {
        std::nth_element(distances.begin(), distances.begin() + distances.size() / 2,
                         distances.end());
        state.out.humeralHead.radius_m = distances[distances.size() / 2];
        state.warn("humeral head radius " + std::to_string(state.out.humeralHead.radius_m) +
                   " m: median distance from GH of " + std::to_string(distances.size()) +
                   " humerus mesh vertices towards the glenoid");
    } else {
        state.warn(
            "humeral head radius: default kept (no humeral-head wrap sphere and no humerus "
            "mesh)");
    }
}

}  // namespace shellmuscle
