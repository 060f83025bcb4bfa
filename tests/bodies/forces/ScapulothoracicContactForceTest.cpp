// Scapulothoracic contact against a spherical "thorax": zero when separated, Hunt–Crossley force
// along the thorax normal when penetrating, equal and opposite on the thorax, dissipation only
// while approaching and never adhesive, potential energy consistent with the force.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/EllipsoidContactSurface.h>
#include <shellmuscle/bodies/forces/ScapulothoracicContactForce.h>

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-10;
constexpr double kRadius_m = 0.12;

class ContactFixture : public ::testing::Test {
protected:
    void build(const ScapulothoracicContactParameters& parameters) {
        // thorax welded at an offset pose so that T differs from ground
        SimTK::Body::Rigid heavy(SimTK::MassProperties(20.0, SimTK::Vec3(0), SimTK::Inertia(1)));
        SimTK::MobilizedBody::Weld thorax(matter_.Ground(), X_GT_, heavy, SimTK::Transform());
        SimTK::Body::Rigid plate(SimTK::MassProperties(0.7, SimTK::Vec3(0), SimTK::Inertia(0.001)));
        SimTK::MobilizedBody::Free scapula(matter_.Ground(), SimTK::Transform(), plate,
                                           SimTK::Transform());
        thorax_ = thorax.getMobilizedBodyIndex();
        scapula_ = scapula.getMobilizedBodyIndex();
        Eigen::Isometry3d X_TE = Eigen::Isometry3d::Identity();
        X_TE.translation() = Eigen::Vector3d(0.0, -0.1, 0.0);
        auto sphere =
            std::make_shared<EllipsoidContactSurface>(Eigen::Vector3d::Constant(kRadius_m), X_TE);
        centre_T_ = SimTK::Vec3(0, -0.1, 0);
        contact_ = new ScapulothoracicContactForce(matter_, thorax_, sphere, scapula_, points_,
                                                   parameters);
        SimTK::Force::Custom(forces_, contact_);
        state_ = system_.realizeTopology();
    }
    // Put the scapula so that point 0 is at distance d from the sphere along direction e_T.
    void place(double distance_m, const SimTK::UnitVec3& e_T, const SimTK::Vec3& v_G) {
        const SimTK::Vec3 p_GQ = X_GT_ * (centre_T_ + (kRadius_m + distance_m) * e_T);
        // the scapula's Y axis along the outward normal keeps the other points clear
        const SimTK::Rotation R_GSc(SimTK::UnitVec3(X_GT_.R() * e_T), SimTK::YAxis);
        const auto& scapula = matter_.getMobilizedBody(scapula_);
        scapula.setQToFitTransform(state_, SimTK::Transform(R_GSc, p_GQ - R_GSc * points_[0]));
        scapula.setUToFitLinearVelocity(state_, v_G);
        system_.realize(state_, SimTK::Stage::Velocity);
    }
    // Force on the scapula (N, ground); checks the thorax gets the opposite force and moment.
    SimTK::Vec3 forceOnScapula() const {
        SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter_.getNumBodies(), SimTK::SpatialVec(0));
        SimTK::Vector_<SimTK::Vec3> particles;
        SimTK::Vector mobility(state_.getNU(), 0.0);
        contact_->calcForce(state_, bodyForces, particles, mobility);
        const SimTK::Vec3 p_GSc = matter_.getMobilizedBody(scapula_).getBodyOriginLocation(state_);
        const SimTK::Vec3 p_GT = X_GT_.p();
        const SimTK::SpatialVec& fs = bodyForces[scapula_];
        const SimTK::SpatialVec& ft = bodyForces[thorax_];
        EXPECT_NEAR((fs[1] + ft[1]).norm(), 0, kTolerance);
        EXPECT_NEAR((fs[0] + SimTK::cross(p_GSc, fs[1]) + ft[0] + SimTK::cross(p_GT, ft[1])).norm(),
                    0, kTolerance);
        return fs[1];
    }

    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_{system_};
    SimTK::GeneralForceSubsystem forces_{system_};
    SimTK::MobilizedBodyIndex thorax_, scapula_;
    ScapulothoracicContactForce* contact_ = nullptr;
    SimTK::State state_;
    SimTK::Vec3 centre_T_;
    const SimTK::Transform X_GT_{SimTK::Rotation(0.3, SimTK::ZAxis), SimTK::Vec3(0.1, 0.2, -0.05)};
    // point 0 is the probe; the others sit 5 cm out along the normal, clear of the sphere
    const std::vector<SimTK::Vec3> points_{{0.01, 0.0, 0.0}, {0.01, 0.05, 0.0}, {0.01, 0.05, 0.03}};
};

TEST_F(ContactFixture, NoForceWhenSeparated) {
    build({2e7, 2.0});
    const SimTK::UnitVec3 e_T(-1, 0.2, 0.1);
    place(0.001, e_T, SimTK::Vec3(0.0));
    EXPECT_EQ(forceOnScapula().norm(), 0.0);
    EXPECT_EQ(contact_->calcMaxPenetration_m(state_), 0.0);
    EXPECT_EQ(contact_->calcNumPointsInContact(state_), 0);
    EXPECT_EQ(contact_->calcPotentialEnergy(state_), 0.0);
    EXPECT_NEAR(contact_->calcSignedDistance_m(state_, 0), 0.001, 1e-12);
}

TEST_F(ContactFixture, PenetrationPushesAlongThoraxNormal) {
    const double k = 2e7, delta = 0.0008;
    build({k, 0.0});
    const SimTK::UnitVec3 e_T(-1, 0.2, 0.1);
    place(-delta, e_T, SimTK::Vec3(0.0));
    const SimTK::Vec3 expected_G = k * std::pow(delta, 1.5) * (X_GT_.R() * e_T);
    EXPECT_NEAR((forceOnScapula() - expected_G).norm(), 0, 1e-9 * expected_G.norm());
    EXPECT_NEAR(contact_->calcMaxPenetration_m(state_), delta, 1e-12);
    EXPECT_EQ(contact_->calcNumPointsInContact(state_), 1);
    EXPECT_NEAR((contact_->calcTotalForceOnScapula_G(state_) - expected_G).norm(), 0,
                1e-9 * expected_G.norm());
    EXPECT_NEAR(contact_->calcPotentialEnergy(state_), k * std::pow(delta, 2.5) / 2.5,
                1e-12 * k * std::pow(delta, 2.5));
}

TEST_F(ContactFixture, DissipationWhileApproachingNoAdhesion) {
    const double k = 2e7, c = 2.0, delta = 0.0005;
    build({k, c});
    const SimTK::UnitVec3 e_T(0.3, -1, 0.2);
    const SimTK::UnitVec3 n_G(X_GT_.R() * e_T);
    const double elastic = k * std::pow(delta, 1.5);
    // moving in at 0.1 m/s: penetration rate +0.1
    place(-delta, e_T, -0.1 * n_G);
    EXPECT_NEAR(~forceOnScapula() * n_G, elastic * (1 + c * 0.1), 1e-9 * elastic);
    // moving out at 0.1 m/s
    place(-delta, e_T, 0.1 * n_G);
    EXPECT_NEAR(~forceOnScapula() * n_G, elastic * (1 - c * 0.1), 1e-9 * elastic);
    // moving out fast: the force would pull, so it is zero
    place(-delta, e_T, 1.0 * n_G);
    EXPECT_EQ(forceOnScapula().norm(), 0.0);
    // tangential sliding changes nothing (frictionless)
    const SimTK::Vec3 tangent = SimTK::cross(n_G, SimTK::UnitVec3(1, 0, 0));
    place(-delta, e_T, tangent);
    EXPECT_NEAR((forceOnScapula() - elastic * n_G).norm(), 0, 1e-8 * elastic);
}

TEST_F(ContactFixture, PotentialEnergyGradientIsTheForce) {
    build({2e7, 0.0});
    const SimTK::UnitVec3 e_T(-0.5, 0.5, 1);
    place(-0.001, e_T, SimTK::Vec3(0));
    const SimTK::Vec3 f = forceOnScapula();
    const auto& scapula = matter_.getMobilizedBody(scapula_);
    const SimTK::Transform X0 = scapula.getBodyTransform(state_);
    const double h = 1e-8;
    for (int i = 0; i < 3; ++i) {
        SimTK::Vec3 d(0);
        d[i] = h;
        scapula.setQToFitTransform(state_, SimTK::Transform(X0.R(), X0.p() + d));
        system_.realize(state_, SimTK::Stage::Position);
        const double plus = contact_->calcPotentialEnergy(state_);
        scapula.setQToFitTransform(state_, SimTK::Transform(X0.R(), X0.p() - d));
        system_.realize(state_, SimTK::Stage::Position);
        const double minus = contact_->calcPotentialEnergy(state_);
        EXPECT_NEAR(-(plus - minus) / (2 * h), f[i], 1e-6 * f.norm());
    }
}

TEST_F(ContactFixture, RejectsMissingSurfaceAndBadParameters) {
    build({2e7, 0.0});
    EXPECT_THROW(ScapulothoracicContactForce(matter_, thorax_, nullptr, scapula_, points_, {1, 0}),
                 Error);
    auto sphere = std::make_shared<EllipsoidContactSurface>(Eigen::Vector3d::Constant(0.1));
    EXPECT_THROW(ScapulothoracicContactForce(matter_, thorax_, sphere, scapula_, points_, {0, 0}),
                 Error);
    EXPECT_THROW(ScapulothoracicContactForce(matter_, thorax_, sphere, scapula_, points_, {1, -1}),
                 Error);
    EXPECT_THROW(contact_->calcSignedDistance_m(state_, 3), Error);
}

}  // namespace
}  // namespace shellmuscle
