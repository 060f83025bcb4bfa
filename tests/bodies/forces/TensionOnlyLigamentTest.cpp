// Tension-only ligament: zero when slack, k (l - l0) along the line when taut, damping only while
// taut and never pushing, potential energy consistent with the force (finite differences).

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/TensionOnlyLigament.h>

#include <gtest/gtest.h>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-10;
constexpr double kStiffness_Npm = 5e4;
constexpr double kDamping_Nspm = 80;
constexpr double kSlack_m = 0.02;

// A body on a Free mobilizer in ground; the ligament runs from a ground point to a body point.
class LigamentFixture : public ::testing::Test {
protected:
    void SetUp() override {
        SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(0.01)));
        SimTK::MobilizedBody::Free free(matter_.Ground(), SimTK::Transform(), body,
                                        SimTK::Transform());
        bodyIndex_ = free.getMobilizedBodyIndex();
        ligament_ = new TensionOnlyLigament(matter_, "test", SimTK::GroundIndex, p_GO_, bodyIndex_,
                                            p_BI_, kSlack_m, kStiffness_Npm, kDamping_Nspm);
        SimTK::Force::Custom(forces_, ligament_);
        state_ = system_.realizeTopology();
    }
    // Place the body so that the insertion is at p_GI with the body rotated by `angle` about z.
    void place(const SimTK::Vec3& p_GI, double angle_rad, const SimTK::Vec3& v_G) {
        const SimTK::Rotation R(angle_rad, SimTK::ZAxis);
        const auto& mobod = matter_.getMobilizedBody(bodyIndex_);
        mobod.setQToFitTransform(state_, SimTK::Transform(R, p_GI - R * p_BI_));
        mobod.setUToFitLinearVelocity(state_, v_G);
        system_.realize(state_, SimTK::Stage::Velocity);
    }
    SimTK::SpatialVec forceOnBody() const {
        SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter_.getNumBodies(), SimTK::SpatialVec(0));
        SimTK::Vector_<SimTK::Vec3> particles;
        SimTK::Vector mobility(state_.getNU(), 0.0);
        ligament_->calcForce(state_, bodyForces, particles, mobility);
        // the reaction on ground must balance the body's force and moment about the origin
        const auto& mobod = matter_.getMobilizedBody(bodyIndex_);
        const SimTK::Vec3 p_GB = mobod.getBodyOriginLocation(state_);
        const SimTK::SpatialVec& fb = bodyForces[bodyIndex_];
        const SimTK::SpatialVec& fg = bodyForces[SimTK::GroundIndex];
        EXPECT_NEAR((fb[1] + fg[1]).norm(), 0, kTolerance);
        EXPECT_NEAR((fb[0] + SimTK::cross(p_GB, fb[1]) + fg[0]).norm(), 0, kTolerance);
        return fb;
    }

    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_{system_};
    SimTK::GeneralForceSubsystem forces_{system_};
    SimTK::MobilizedBodyIndex bodyIndex_;
    TensionOnlyLigament* ligament_ = nullptr;
    SimTK::State state_;
    const SimTK::Vec3 p_GO_{0.01, 0.02, -0.03};
    const SimTK::Vec3 p_BI_{0.05, -0.02, 0.01};
};

TEST_F(LigamentFixture, SlackLigamentCarriesNothing) {
    const SimTK::UnitVec3 e(1, 2, -1);
    place(p_GO_ + 0.9 * kSlack_m * e, 0.3, -5.0 * e);  // short and even stretching fast
    EXPECT_NEAR(ligament_->calcLength_m(state_), 0.9 * kSlack_m, kTolerance);
    EXPECT_EQ(ligament_->calcTension_N(state_), 0.0);
    EXPECT_EQ(forceOnBody()[1].norm(), 0.0);
    EXPECT_EQ(ligament_->calcPotentialEnergy(state_), 0.0);
}

TEST_F(LigamentFixture, TautLigamentPullsAlongItsLine) {
    const SimTK::UnitVec3 e(1, 2, -1);
    const double stretch_m = 0.002;
    place(p_GO_ + (kSlack_m + stretch_m) * e, 0.3, SimTK::Vec3(0));
    EXPECT_NEAR(ligament_->calcTension_N(state_), kStiffness_Npm * stretch_m, 1e-8);
    const SimTK::SpatialVec f = forceOnBody();
    EXPECT_NEAR((f[1] + kStiffness_Npm * stretch_m * e).norm(), 0, 1e-8);  // towards the origin
    EXPECT_NEAR(ligament_->calcPotentialEnergy(state_),
                0.5 * kStiffness_Npm * stretch_m * stretch_m, 1e-12);
}

TEST_F(LigamentFixture, DampingOnlyWhileTautAndNeverPushes) {
    const SimTK::UnitVec3 e(0, 1, 0);
    const double stretch_m = 0.001;
    // lengthening adds damping tension
    place(p_GO_ + (kSlack_m + stretch_m) * e, 0, 0.2 * e);
    EXPECT_NEAR(ligament_->calcTension_N(state_), kStiffness_Npm * stretch_m + kDamping_Nspm * 0.2,
                1e-8);
    // shortening reduces it
    place(p_GO_ + (kSlack_m + stretch_m) * e, 0, -0.2 * e);
    EXPECT_NEAR(ligament_->calcTension_N(state_), kStiffness_Npm * stretch_m - kDamping_Nspm * 0.2,
                1e-8);
    // shortening fast would push: clipped at zero
    place(p_GO_ + (kSlack_m + stretch_m) * e, 0, -2.0 * e);
    ASSERT_LT(kStiffness_Npm * stretch_m - kDamping_Nspm * 2.0, 0);
    EXPECT_EQ(ligament_->calcTension_N(state_), 0.0);
    EXPECT_EQ(forceOnBody()[1].norm(), 0.0);
}

TEST_F(LigamentFixture, PotentialEnergyGradientIsTheForce) {
    const SimTK::UnitVec3 e(-1, 0.5, 2);
    const SimTK::Vec3 p0 = p_GO_ + (kSlack_m + 0.003) * e;
    place(p0, 0.7, SimTK::Vec3(0));
    const SimTK::Vec3 f = forceOnBody()[1];
    const double h = 1e-7;
    for (int i = 0; i < 3; ++i) {
        SimTK::Vec3 d(0);
        d[i] = h;
        place(p0 + d, 0.7, SimTK::Vec3(0));
        const double plus = ligament_->calcPotentialEnergy(state_);
        place(p0 - d, 0.7, SimTK::Vec3(0));
        const double minus = ligament_->calcPotentialEnergy(state_);
        EXPECT_NEAR(-(plus - minus) / (2 * h), f[i], 1e-5 * f.norm());
    }
}

TEST_F(LigamentFixture, RejectsInvalidParameters) {
    EXPECT_THROW(TensionOnlyLigament(matter_, "bad", SimTK::GroundIndex, p_GO_, bodyIndex_, p_BI_,
                                     -0.01, kStiffness_Npm, 0),
                 Error);
    EXPECT_THROW(TensionOnlyLigament(matter_, "bad", SimTK::GroundIndex, p_GO_, bodyIndex_, p_BI_,
                                     0.01, -1, 0),
                 Error);
    EXPECT_THROW(
        TensionOnlyLigament(matter_, "bad", bodyIndex_, p_GO_, bodyIndex_, p_BI_, 0.01, 1, 0),
        Error);
}

}  // namespace
}  // namespace shellmuscle
