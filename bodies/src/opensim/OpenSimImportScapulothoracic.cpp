#include "OpenSimImportScapulothoracic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

using State = OpenSimImportState;

void OpenSimImportScapulothoracic::describe(OpenSimImportState& state) {
    const BoneDescription& scapula = state.out.getBone(bone::kScapula);
    const BoneDescription& thorax = state.out.getBone(bone::kThorax);
    const std::vector<Eigen::Vector3d> vertices = State::getVertices(scapula);
    auto& points = state.out.scapulothoracic.p_ScPoints_m;
    const auto addPoint = [&](const Eigen::Vector3d& p) {
        for (const auto& q : points)
            if ((q - p).norm() < 1e-3)
                return;
        points.push_back(p);
    };
    const auto snap = [&](const Eigen::Vector3d& p) {
        Eigen::Vector3d best = p;
        double d = std::numeric_limits<double>::infinity();
        for (const auto& v : vertices)
            if ((v - p).norm() < d) {
                d = (v - p).norm();
                best = v;
            }
        return best;
    };
    const auto ts = scapula.landmarks_B_m.find("TS"), ai = scapula.landmarks_B_m.find("AI");
    if (ts != scapula.landmarks_B_m.end() && ai != scapula.landmarks_B_m.end()) {
        for (int k = 0; k <= 6; ++k)
            addPoint(snap(ts->second + (k / 6.0) * (ai->second - ts->second)));
    } else {
        state.warn("no TS/AI landmarks on the scapula: no medial-border contact points");
    }
    const std::vector<Eigen::Vector3d> ribs = State::getVertices(thorax);
    if (vertices.empty() || ribs.empty()) {
        state.warn("scapulothoracic contact points: " + std::to_string(points.size()) +
                   " on the medial border only (scapula or thorax mesh missing)");
        return;
    }
    std::vector<std::pair<double, Eigen::Vector3d>> near;
    for (const auto& v : vertices) {
        const Eigen::Vector3d v_T = scapula.X_TB * v;
        double d = std::numeric_limits<double>::infinity();
        for (const auto& r : ribs)
            d = std::min(d, (r - v_T).squaredNorm());
        near.emplace_back(std::sqrt(d), v);
    }
    std::sort(near.begin(), near.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    const double limit = near.front().first + 0.010;
    std::vector<Eigen::Vector3d> chosen;
    for (const auto& [d, v] : near) {
        if (d > limit || chosen.size() >= 16)
            break;
        bool farEnough = true;
        for (const auto& c : chosen)
            farEnough &= (c - v).norm() >= 0.010;
        if (farEnough)
            chosen.push_back(v);
    }
    for (const auto& c : chosen)
        addPoint(c);
    state.warn("scapulothoracic contact points: " + std::to_string(points.size()) +
               " (medial border and scapula vertices nearest the thorax mesh; smallest distance " +
               std::to_string(near.front().first) + " m at rest)");
}

}  // namespace shellmuscle
