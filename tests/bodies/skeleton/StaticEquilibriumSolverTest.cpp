// Static equilibrium by Newton on q: a pendulum against a torsional spring (scalar equation solved
// independently), a free body on a bushing (closed form), and failure reporting.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/skeleton/StaticEquilibriumSolver.h>

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

constexpr double kG = 9.81;

TEST(StaticEquilibriumSolver, PendulumAgainstTorsionalSpring) {
    // Pin about Z, point mass m at (L, 0, 0) of the body, spring torque -k q:
    // equilibrium k q + m g L cos q = 0.
    const double m = 2.0, L = 0.3, k = 10.0;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Force::Gravity(forces, matter, SimTK::UnitVec3(0, -1, 0), kG);
    SimTK::Body::Rigid body(
        SimTK::MassProperties(m, SimTK::Vec3(L, 0, 0), SimTK::Inertia(SimTK::Vec3(L, 0, 0), m)));
    SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    SimTK::Force::MobilityLinearSpring(forces, pin, SimTK::MobilizerQIndex(0), k, 0.0);
    SimTK::Force::MobilityLinearDamper(forces, pin, SimTK::MobilizerUIndex(0), 0.5);
    SimTK::State state = system.realizeTopology();
    pin.setOneU(state, 0, 3.0);  // moving: the solver must bring u to zero

    // reference by bisection on [-pi/2, 0]
    double lo = -M_PI / 2, hi = 0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (k * mid + m * kG * L * std::cos(mid) > 0 ? hi : lo) = mid;
    }
    StaticEquilibriumSolver::Options options;
    options.settleTime_s = 0.5;
    const auto result = StaticEquilibriumSolver(system, options).solve(state);
    EXPECT_NEAR(pin.getOneQ(state, 0), 0.5 * (lo + hi), 1e-10);
    EXPECT_EQ(pin.getOneU(state, 0), 0.0);
    EXPECT_LE(result.residualNorm, options.tolerance);
    EXPECT_GE(result.iterations, 1);
    EXPECT_EQ(state.getTime(), 0.0);  // settling does not advance the caller's time
}

TEST(StaticEquilibriumSolver, FreeBodyOnBushingWithQuaternions) {
    // A free body held at its COM by a bushing: translation sags by m g / k_y, no rotation.
    const double m = 3.0, ky = 2e4;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Force::Gravity(forces, matter, SimTK::UnitVec3(0, -1, 0), kG);
    SimTK::Body::Rigid body(
        SimTK::MassProperties(m, SimTK::Vec3(0), SimTK::Inertia(SimTK::Vec3(0.02, 0.03, 0.04))));
    SimTK::MobilizedBody::Free free(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    SimTK::Force::LinearBushing(forces, matter.Ground(), SimTK::Transform(), free,
                                SimTK::Transform(), SimTK::Vec6(5, 6, 7, 1e4, ky, 3e4),
                                SimTK::Vec6(0));
    SimTK::State state = system.realizeTopology();
    // start rotated and displaced
    free.setQToFitTransform(state, SimTK::Transform(SimTK::Rotation(0.4, SimTK::UnitVec3(1, 2, 3)),
                                                    SimTK::Vec3(0.01, 0.02, -0.01)));
    const auto result = StaticEquilibriumSolver(system).solve(state);
    system.realize(state, SimTK::Stage::Position);
    const SimTK::Transform& X = free.getBodyTransform(state);
    EXPECT_NEAR((X.p() - SimTK::Vec3(0, -m * kG / ky, 0)).norm(), 0, 1e-12);
    EXPECT_NEAR(SimTK::Vec3(X.R().convertRotationToBodyFixedXYZ()).norm(), 0, 1e-10);
    EXPECT_EQ(state.getNQ(), 7);  // back to a quaternion
    EXPECT_LE(result.residualNorm, 1e-9);
}

TEST(StaticEquilibriumSolver, ReportsNonConvergence) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Force::Gravity(forces, matter, SimTK::UnitVec3(0, -1, 0), kG);
    SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0.2, 0, 0),
                                                  SimTK::Inertia(SimTK::Vec3(0.2, 0, 0), 1.0)));
    SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    SimTK::Force::MobilityLinearSpring(forces, pin, SimTK::MobilizerQIndex(0), 1.0, 0.0);
    SimTK::State state = system.realizeTopology();
    StaticEquilibriumSolver::Options options;
    options.maxIterations = 1;
    options.tolerance = 1e-14;
    EXPECT_THROW(StaticEquilibriumSolver(system, options).solve(state), ConvergenceError);
    options.tolerance = -1;
    EXPECT_THROW(StaticEquilibriumSolver(system, options), Error);
}

}  // namespace
}  // namespace shellmuscle
