// Activation dynamics: the closed-form step agrees with a fine numerical integration of the rate,
// the inverse reaches the wanted activation exactly, bounds of the reachable range, bad parameters.

#include <shellmuscle/Error.h>
#include <shellmuscle/material/ActivationDynamics.h>

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-10;
constexpr double kIntegrationTolerance = 1e-8;
constexpr double kStep_s = 0.01;

TEST(ActivationDynamics, ClosedFormStepMatchesIntegratedRate) {
    const ActivationDynamics dynamics;
    for (double a0 : {0.01, 0.3, 0.9}) {
        for (double e : {0.0, 0.2, 0.5, 1.0}) {
            // RK4 with 10000 sub-steps
            double a = a0;
            const int n = 10000;
            const double h = kStep_s / n;
            for (int i = 0; i < n; ++i) {
                const double k1 = dynamics.calcActivationRate(e, a);
                const double k2 = dynamics.calcActivationRate(e, a + 0.5 * h * k1);
                const double k3 = dynamics.calcActivationRate(e, a + 0.5 * h * k2);
                const double k4 = dynamics.calcActivationRate(e, a + h * k3);
                a += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            }
            EXPECT_NEAR(dynamics.calcActivationAfter(a0, e, kStep_s), a, kIntegrationTolerance)
                << "a0 " << a0 << " e " << e;
        }
    }
}

TEST(ActivationDynamics, InverseReachesWantedActivation) {
    const ActivationDynamics dynamics;
    for (double a0 : {0.01, 0.3, 0.9}) {
        double lo, hi;
        dynamics.calcReachableActivationRange(a0, kStep_s, lo, hi);
        EXPECT_NEAR(lo, dynamics.calcActivationAfter(a0, 0.0, kStep_s), kTolerance);
        EXPECT_NEAR(hi, dynamics.calcActivationAfter(a0, 1.0, kStep_s), kTolerance);
        for (double s : {0.0, 0.1, 0.5, 0.99, 1.0}) {
            const double wanted = lo + s * (hi - lo);
            const double e = dynamics.calcExcitationForActivation(a0, wanted, kStep_s);
            EXPECT_GE(e, 0.0);
            EXPECT_LE(e, 1.0);
            EXPECT_NEAR(dynamics.calcActivationAfter(a0, e, kStep_s), wanted, 1e-9);
        }
        // beyond the range: clamped excitations
        EXPECT_EQ(dynamics.calcExcitationForActivation(a0, hi + 0.1, kStep_s), 1.0);
        EXPECT_EQ(dynamics.calcExcitationForActivation(a0, lo - 0.1, kStep_s), 0.0);
    }
}

TEST(ActivationDynamics, ActivationRisesFasterThanItFalls) {
    const ActivationDynamics dynamics;
    const double rise = dynamics.calcActivationAfter(0.01, 1.0, kStep_s) - 0.01;
    const double fall = 1.0 - dynamics.calcActivationAfter(1.0, 0.0, kStep_s);
    EXPECT_NEAR(rise, 0.99 * (1 - std::exp(-1.0)), kTolerance);   // tau 10 ms
    EXPECT_NEAR(fall, 0.99 * (1 - std::exp(-0.25)), kTolerance);  // tau 40 ms
}

TEST(ActivationDynamics, BadParametersAreErrors) {
    ActivationDynamicsParameters p;
    p.activationTimeConstant_s = 0;
    EXPECT_THROW(ActivationDynamics{p}, Error);
    p = ActivationDynamicsParameters();
    p.minimumActivation = 1.0;
    EXPECT_THROW(ActivationDynamics{p}, Error);
}

}  // namespace
}  // namespace shellmuscle
