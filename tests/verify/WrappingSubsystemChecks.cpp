// Suite "wrapping", muscle-subsystem part: surface muscles applied to Simbody bodies by
// ShellMuscleSubsystem (the contact-term checks are in WrappingContactChecks.cpp).
// - momentum: the loads one muscle puts on all bodies (attachments + contact) sum to zero, force
//   and moment about the ground origin, relative to the largest force (and force x length);
// - energy: the muscle's generalized force on the pin equals minus the central difference
//   (h = 1e-5 rad) of strain + contact energy of the re-solved shell, passive (a = 0) and active;
// - a thin straight strip between ground and an arm on a pin, no contact: moment arm by virtual
//   work and by excursion -dL/dq equal the line muscle's along the line through the attached
//   edges' mid-points (1 %);
// - a strip wrapping a cylinder of radius R about the pin axis, arm swept 0 -> -90 deg: moment
//   arm R + t/2 (2 %), largest second difference of the moment arm over 5 deg steps <= 1 % of
//   R + t/2 (no jump), penetration <= 1 % of R;
// - a strip over a sphere of radius R centred on the pin axis, arm swept 0 -> -120 deg: the
//   moment arm never changes sign (the strip stays on top instead of snapping through to the
//   other side) and penetration <= 1 % of R;
// - activation dynamics: integrated activation (RK-Merson, accuracy 1e-8) against the exact
//   first-order response, rise (tau 10 ms) and fall (tau 40 ms), absolute error <= 1e-6.
// Muscle: MuscleShellMaterial defaults, sigma_max 3e5 Pa, activation 0.5 unless said otherwise.

#include "VerifyRegistry.h"
#include "support/MuscleSubsystemRigs.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shellmuscle::verify {
namespace {

using rigs::PinStripRig;
using rigs::WrapRig;

constexpr double kMomentumTolerance = 1e-9;
constexpr double kEnergyTolerance = 1e-5;
constexpr double kLineArmTolerance = 0.01;
constexpr double kWrapArmTolerance = 0.02;
constexpr double kSecondDifferenceBound = 0.01;
constexpr double kPenetrationBound = 0.01;
constexpr double kActivationTolerance = 1e-6;

std::string degrees(double q) {
    std::ostringstream s;
    s << std::round(q * 180 / M_PI) << " deg";
    return s.str();
}

// Sum of one muscle's loads on all bodies: (|sum F| / max |F|, |sum M_O| / (max |F| L)).
std::pair<double, double> calcMomentumImbalance(const SimTK::SimbodyMatterSubsystem& matter,
                                                const SimTK::State& state,
                                                const ShellMuscleSolution& s, double length) {
    SimTK::Vec3 force(0), moment(0);
    double scale = 0;
    auto add = [&](const ShellMuscleBodyLoad& load) {
        const SimTK::Vec3 p = matter.getMobilizedBody(load.body).getBodyOriginLocation(state);
        force += load.force_G_N;
        moment += load.moment_G_Nm + p % load.force_G_N;
        scale = std::max(scale, load.force_G_N.norm());
    };
    for (const ShellMuscleBodyLoad& load : s.attachmentLoads)
        add(load);
    for (const ShellMuscleBodyLoad& load : s.contactLoads)
        add(load);
    return {force.norm() / scale, moment.norm() / (scale * length)};
}

template <class Rig>
SimTK::State makeState(Rig& rig, double q, double a) {
    SimTK::State state = rig.system.realizeTopology();
    rig.matter.getMobilizedBody(rig.arm).setOneQ(state, 0, q);
    rig.muscles.setActivation(state, 0, a);
    rig.system.realize(state, SimTK::Stage::Dynamics);
    return state;
}

template <class Rig>
Row energyRow(const std::string& name, Rig& rig, double q, double a, SimTK::State* warm) {
    const double h = 1e-5;
    auto energy = [&](double qq) {
        SimTK::State s = warm ? *warm : rig.system.realizeTopology();
        rig.matter.getMobilizedBody(rig.arm).setOneQ(s, 0, qq);
        rig.muscles.setActivation(s, 0, a);
        rig.system.realize(s, SimTK::Stage::Dynamics);
        return rig.muscles.calcStrainEnergy(s, 0) + rig.muscles.calcContactEnergy(s, 0);
    };
    SimTK::State s = warm ? *warm : rig.system.realizeTopology();
    rig.matter.getMobilizedBody(rig.arm).setOneQ(s, 0, q);
    rig.muscles.setActivation(s, 0, a);
    rig.system.realize(s, SimTK::Stage::Dynamics);
    const double tau = rig.muscles.calcGeneralizedForces(s, 0)[0];
    const double dE = (energy(q + h) - energy(q - h)) / (2 * h);
    return match(name, -dE, tau, kEnergyTolerance);
}

// Sweep of a wrap rig in accepted steps; records the moment arm and penetration.
struct Sweep {
    std::vector<double> q, arm, penetration;
    SimTK::State last;
    std::pair<double, double> momentum{0, 0};
};

Sweep sweep(WrapRig& rig, double end, int steps, double a) {
    Sweep out;
    SimTK::State state = rig.system.realizeTopology();
    rig.muscles.setActivation(state, 0, a);
    for (int i = 0; i <= steps; ++i) {
        const double q = end * i / steps;
        rig.matter.getMobilizedBody(rig.arm).setOneQ(state, 0, q);
        rig.muscles.acceptSolution(state);
        out.q.push_back(q);
        out.arm.push_back(std::abs(rig.muscles.calcMomentArms(state, 0)[0]) *
                          (rig.muscles.calcMomentArms(state, 0)[0] < 0 ? -1 : 1));
        const ShellMuscleSolution& s = rig.muscles.getSolution(state, 0);
        out.penetration.push_back(s.maxPenetration_m);
        const auto imbalance = calcMomentumImbalance(rig.matter, state, s, WrapRig::kLength_m);
        out.momentum.first = std::max(out.momentum.first, imbalance.first);
        out.momentum.second = std::max(out.momentum.second, imbalance.second);
    }
    out.last = state;
    return out;
}

std::vector<Row> momentumAndEnergy(const Options& options) {
    std::vector<Row> rows;
    {
        PinStripRig rig(options.quick ? 6 : 12, 2);
        const SimTK::State state = makeState(rig, 0.4, 0.5);
        const auto imbalance = calcMomentumImbalance(
            rig.matter, state, rig.muscles.getSolution(state, 0), PinStripRig::kLength_m);
        rows.push_back(bound("free strip, q = 0.4 rad: |sum of forces on all bodies| / max force",
                             kMomentumTolerance, imbalance.first));
        rows.push_back(bound("free strip, q = 0.4 rad: |sum of moments| / (max force * length)",
                             kMomentumTolerance, imbalance.second));
        rows.push_back(
            energyRow("free strip, passive (a = 0), q = -0.35 rad (stretched): tau vs "
                      "-dE/dq (N m)",
                      rig, -0.35, 0.0, nullptr));
        rows.push_back(energyRow("free strip, a = 0.6, q = 0.35 rad: tau vs -dE/dq (N m)", rig,
                                 0.35, 0.6, nullptr));
    }
    {
        WrapRig rig(false, 0.02, 0.01, options.quick ? 16 : 32, 2);
        Sweep s = sweep(rig, -M_PI / 4, 9, 0.5);
        rows.push_back(
            bound("strip on cylinder, 0..-45 deg: max |sum of forces| / max force "
                  "(attachments + contact)",
                  kMomentumTolerance, s.momentum.first));
        rows.push_back(
            bound("strip on cylinder, 0..-45 deg: max |sum of moments| / (max force * "
                  "length)",
                  kMomentumTolerance, s.momentum.second));
        // passive: the wrap stretches the strip; the warm start is the accepted -45 deg solution
        rows.push_back(
            energyRow("strip on cylinder, passive (a = 0), -45 deg: tau vs -d(strain "
                      "+ contact energy)/dq (N m)",
                      rig, -M_PI / 4, 0.0, &s.last));
    }
    return rows;
}

std::vector<Row> straightStrip(const Options& options) {
    std::vector<Row> rows;
    PinStripRig rig(options.quick ? 6 : 12, 1);
    for (double q : {-0.3, 0.0, 0.4}) {
        const SimTK::State state = makeState(rig, q, 0.5);
        const SimTK::Vec3 pO(-0.5 * PinStripRig::kLength_m, rig.offset_m, 0);
        const SimTK::Vec3 pI = rig.matter.getMobilizedBody(rig.arm).findStationLocationInGround(
            state, SimTK::Vec3(0.5 * PinStripRig::kLength_m, rig.offset_m, 0));
        const double lineArm = (pI % (pO - pI).normalize())[2];
        std::ostringstream name;
        name << "straight strip, q = " << q << " rad: moment arm (m) by virtual work vs line";
        rows.push_back(
            match(name.str(), lineArm, rig.muscles.calcMomentArms(state, 0)[0], kLineArmTolerance));
        std::ostringstream excursion;
        excursion << "straight strip, q = " << q << " rad: moment arm (m) -dL/dq vs line";
        rows.push_back(match(excursion.str(), lineArm,
                             rig.muscles.calcExcursionMomentArms(state, 0)[0], kLineArmTolerance));
    }
    return rows;
}

std::vector<Row> cylinderWrap(const Options& options) {
    WrapRig rig(false, 0.02, 0.01, options.quick ? 16 : 32, 2);
    const Sweep s = sweep(rig, -M_PI / 2, 18, 0.5);
    const double expected = rig.getEffectiveRadius_m();
    std::vector<Row> rows;
    double worst = 0, worstArm = expected, secondDifference = 0, penetration = 0;
    std::string worstAt;
    for (size_t i = 1; i < s.q.size(); ++i) {
        const double error = std::abs(std::abs(s.arm[i]) - expected) / expected;
        if (error >= worst) {
            worst = error;
            worstArm = std::abs(s.arm[i]);
            worstAt = degrees(s.q[i]);
        }
        penetration = std::max(penetration, s.penetration[i]);
        if (i + 1 < s.q.size())
            secondDifference = std::max(
                secondDifference, std::abs(s.arm[i + 1] - 2 * s.arm[i] + s.arm[i - 1]) / expected);
    }
    rows.push_back(
        match("strip on cylinder R = 20 mm, t = 2 mm, 0..-90 deg: worst moment arm (m, "
              "at " +
                  worstAt + ") vs R + t/2",
              expected, worstArm, kWrapArmTolerance));
    rows.push_back(
        bound("strip on cylinder, 5 deg steps: max |second difference of moment arm| "
              "/ (R + t/2)",
              kSecondDifferenceBound, secondDifference));
    rows.push_back(bound("strip on cylinder: max penetration / R", kPenetrationBound,
                         penetration / rig.radius_m));
    return rows;
}

std::vector<Row> sphereCrossing(const Options& options) {
    WrapRig rig(true, 0.02, 0.006, options.quick ? 16 : 32, 2);
    const Sweep s = sweep(rig, -2 * M_PI / 3, 24, 0.5);
    int signChanges = 0;
    double penetration = 0;
    for (size_t i = 1; i < s.q.size(); ++i) {
        if (s.arm[i] * s.arm[1] <= 0)
            ++signChanges;
        penetration = std::max(penetration, s.penetration[i]);
    }
    std::vector<Row> rows;
    rows.push_back(
        match("strip over sphere R = 20 mm, 0..-120 deg: samples whose moment arm "
              "changed sign (snapped through)",
              0.0, signChanges, 0.0, 1.0));
    rows.push_back(bound("strip over sphere: max penetration / R", kPenetrationBound,
                         penetration / rig.radius_m));
    return rows;
}

std::vector<Row> activationDynamics(const Options&) {
    PinStripRig rig(4, 1);
    SimTK::State state = makeState(rig, 0.0, 0.01);
    rig.muscles.setExcitation(state, 0, 1.0);
    SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
    integrator.setAccuracy(1e-8);
    SimTK::TimeStepper stepper(rig.system, integrator);
    stepper.initialize(state);
    const ActivationDynamics& dynamics = rig.muscles.getMuscle(0).getActivationDynamics();
    std::vector<Row> rows;
    for (double t : {0.005, 0.01, 0.03}) {
        stepper.stepTo(t);
        std::ostringstream name;
        name << "activation rise (e = 1 from a = 0.01), t = " << t * 1e3 << " ms";
        rows.push_back(match(name.str(), dynamics.calcActivationAfter(0.01, 1.0, t),
                             rig.muscles.getActivation(integrator.getState(), 0),
                             kActivationTolerance, 1.0));
    }
    const double a0 = rig.muscles.getActivation(integrator.getState(), 0);
    SimTK::State& s = integrator.updAdvancedState();
    rig.muscles.setExcitation(s, 0, 0.0);
    stepper.initialize(s);
    for (double dt : {0.01, 0.04, 0.1}) {
        stepper.stepTo(0.03 + dt);
        std::ostringstream name;
        name << "activation fall (e = 0 -> minimum 0.01), " << dt * 1e3 << " ms after switch-off";
        rows.push_back(match(name.str(), dynamics.calcActivationAfter(a0, 0.0, dt),
                             rig.muscles.getActivation(integrator.getState(), 0),
                             kActivationTolerance, 1.0));
    }
    return rows;
}

SHELLMUSCLE_VERIFY_CHECK("wrapping", "muscle subsystem: momentum and energy", momentumAndEnergy);
SHELLMUSCLE_VERIFY_CHECK("wrapping", "muscle subsystem: straight strip vs line muscle",
                         straightStrip);
SHELLMUSCLE_VERIFY_CHECK("wrapping", "muscle subsystem: strip wrapping a cylinder", cylinderWrap);
SHELLMUSCLE_VERIFY_CHECK("wrapping", "muscle subsystem: strip crossing a sphere", sphereCrossing);
SHELLMUSCLE_VERIFY_CHECK("wrapping", "muscle subsystem: activation dynamics", activationDynamics);

}  // namespace
}  // namespace shellmuscle::verify
