#include <shellmuscle/controllers/loop/StateCheck.h>

#include <cmath>
#include <sstream>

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

std::string findRunawayBody(const SimTK::MultibodySystem& system, const SimTK::State& state,
                            double maxAngularSpeed_radps, const BodyNames& bodyNames) {
    if (std::isinf(maxAngularSpeed_radps))
        return {};
    const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
        const double w = matter.getMobilizedBody(b).getBodyAngularVelocity(state).norm();
        if (!(w > maxAngularSpeed_radps))
            continue;
        std::ostringstream msg;
        msg << describeBody(b, bodyNames) << " turns at " << w << " rad/s ("
            << w * 180.0 / SimTK::Pi << " deg/s), more than the limit of " << maxAngularSpeed_radps
            << " rad/s";
        return msg.str();
    }
    return {};
}

}  // namespace shellmuscle
