#include <shellmuscle/controllers/loop/StateCheck.h>

#include <cmath>

namespace shellmuscle {
namespace {

bool isFinite(const SimTK::Vector& v) {
    for (int i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            return false;
    return true;
}

}  // namespace

std::string findNonFiniteStateValue(const SimTK::MultibodySystem& system,
                                    const SimTK::State& state) {
    const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    const bool haveAccelerations = state.getSystemStage() >= SimTK::Stage::Acceleration;
    for (SimTK::MobilizedBodyIndex b(0); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& body = matter.getMobilizedBody(b);
        const char* what = nullptr;
        if (!isFinite(body.getQAsVector(state)))
            what = "coordinates (q)";
        else if (!isFinite(body.getUAsVector(state)))
            what = "speeds (u)";
        else if (haveAccelerations && !isFinite(body.getUDotAsVector(state)))
            what = "accelerations (udot, from the forces on it)";
        if (what)
            return std::string(what) + " of mobilized body " + std::to_string(static_cast<int>(b));
    }
    if (!isFinite(state.getZ()))
        return "an auxiliary state variable (z)";
    return {};
}

}  // namespace shellmuscle
