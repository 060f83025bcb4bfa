#include <shellmuscle/controllers/loop/StateCheck.h>

#include <cmath>

namespace shellmuscle {
namespace {

// The index of the first non-finite entry of v, or -1.
int findNonFinite(const SimTK::Vector& v) {
    for (int i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            return i;
    return -1;
}

}  // namespace

std::string findNonFiniteStateValue(const SimTK::MultibodySystem& system, const SimTK::State& state,
                                    const BodyNames& bodyNames) {
    const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    const bool haveAccelerations = state.getSystemStage() >= SimTK::Stage::Acceleration;
    for (SimTK::MobilizedBodyIndex b(0); b < matter.getNumBodies(); ++b) {
        const SimTK::MobilizedBody& body = matter.getMobilizedBody(b);
        std::string what;
        int i = -1;
        if ((i = findNonFinite(body.getQAsVector(state))) >= 0)
            what = "coordinate q[" + std::to_string(i) + "]";
        else if ((i = findNonFinite(body.getUAsVector(state))) >= 0)
            what = "speed u[" + std::to_string(i) + "]";
        else if (haveAccelerations && (i = findNonFinite(body.getUDotAsVector(state))) >= 0)
            what = "acceleration udot[" + std::to_string(i) + "] (from the forces on it)";
        if (what.empty())
            continue;
        return what + " of " + describeBody(b, bodyNames);
    }
    if (const int i = findNonFinite(state.getZ()); i >= 0)
        return "an auxiliary state variable z[" + std::to_string(i) + "]";
    return {};
}

}  // namespace shellmuscle
