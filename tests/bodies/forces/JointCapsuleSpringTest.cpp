// Joint capsule: restoring couple -k (phi - phi0) a about the rotation axis, zero in the neutral
// zone, damping on the relative angular velocity, potential energy consistent with the torque.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/JointCapsuleSpring.h>

#include <gtest/gtest.h>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-10;

// Parent on a Ball in ground (so it can have its own rotation), child on a Ball on the parent;
// the capsule's rest frames are rotated arbitrarily on both bodies.
class CapsuleFixture : public ::testing::Test {
protected:
    void build(const JointCapsuleParameters& parameters) {
        SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(0.01)));
        SimTK::MobilizedBody::Ball parent(matter_.Ground(), SimTK::Transform(), body,
                                          SimTK::Transform());
        SimTK::MobilizedBody::Ball child(parent, SimTK::Transform(R_PF_), body,
                                         SimTK::Transform(R_CM_));
        parent_ = parent.getMobilizedBodyIndex();
        child_ = child.getMobilizedBodyIndex();
        capsule_ =
            new JointCapsuleSpring(matter_, "test", parent_, R_PF_, child_, R_CM_, parameters);
        SimTK::Force::Custom(forces_, capsule_);
        state_ = system_.realizeTopology();
    }
    // Parent at some rotation; child rotated by angle about axis_F relative to rest.
    void pose(double angle_rad, const SimTK::UnitVec3& axis_F, const SimTK::Vec3& w_FM_F) {
        matter_.getMobilizedBody(parent_).setQToFitRotation(state_, R_GP_);
        matter_.getMobilizedBody(child_).setQToFitRotation(state_,
                                                           SimTK::Rotation(angle_rad, axis_F));
        matter_.getMobilizedBody(parent_).setUToFitAngularVelocity(state_,
                                                                   SimTK::Vec3(0.3, -0.1, 0.2));
        matter_.getMobilizedBody(child_).setUToFitAngularVelocity(state_, w_FM_F);
        system_.realize(state_, SimTK::Stage::Velocity);
    }
    SimTK::Vec3 torqueOnChild() const {
        SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter_.getNumBodies(), SimTK::SpatialVec(0));
        SimTK::Vector_<SimTK::Vec3> particles;
        SimTK::Vector mobility(state_.getNU(), 0.0);
        capsule_->calcForce(state_, bodyForces, particles, mobility);
        // a pure couple: no forces, opposite torques
        EXPECT_EQ(bodyForces[child_][1].norm(), 0.0);
        EXPECT_EQ(bodyForces[parent_][1].norm(), 0.0);
        EXPECT_NEAR((bodyForces[child_][0] + bodyForces[parent_][0]).norm(), 0, kTolerance);
        return bodyForces[child_][0];
    }
    SimTK::Rotation R_GF() const {
        return matter_.getMobilizedBody(parent_).getBodyRotation(state_) * R_PF_;
    }

    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_{system_};
    SimTK::GeneralForceSubsystem forces_{system_};
    SimTK::MobilizedBodyIndex parent_, child_;
    JointCapsuleSpring* capsule_ = nullptr;
    SimTK::State state_;
    const SimTK::Rotation R_PF_{
        SimTK::BodyRotationSequence, 0.3, SimTK::XAxis, -0.2, SimTK::YAxis, 0.5, SimTK::ZAxis};
    const SimTK::Rotation R_CM_{
        SimTK::BodyRotationSequence, -0.4, SimTK::ZAxis, 0.1, SimTK::XAxis, 0.2, SimTK::YAxis};
    const SimTK::Rotation R_GP_{
        SimTK::BodyRotationSequence, 0.7, SimTK::YAxis, 0.2, SimTK::XAxis, -0.3, SimTK::ZAxis};
};

TEST_F(CapsuleFixture, RestoringTorqueAboutRotationAxis) {
    build({20.0, 0.0, 0.0});
    const SimTK::UnitVec3 axis_F(1, -2, 0.5);
    for (double angle : {1e-9, 0.1, 1.0, 2.5}) {
        pose(angle, axis_F, SimTK::Vec3(0));
        EXPECT_NEAR(capsule_->calcRotationAngle_rad(state_), angle, 1e-12);
        const SimTK::Vec3 expected_G = -20.0 * angle * (R_GF() * axis_F);
        EXPECT_NEAR((torqueOnChild() - expected_G).norm(), 0, 1e-9) << "angle " << angle;
        EXPECT_NEAR(capsule_->calcPotentialEnergy(state_), 10.0 * angle * angle, 1e-10);
    }
}

TEST_F(CapsuleFixture, NeutralZoneIsFree) {
    build({20.0, 0.2, 0.0});
    const SimTK::UnitVec3 axis_F(0, 1, 1);
    pose(0.15, axis_F, SimTK::Vec3(0));
    EXPECT_EQ(torqueOnChild().norm(), 0.0);
    EXPECT_EQ(capsule_->calcPotentialEnergy(state_), 0.0);
    pose(0.5, axis_F, SimTK::Vec3(0));
    EXPECT_NEAR((torqueOnChild() + 20.0 * 0.3 * (R_GF() * axis_F)).norm(), 0, 1e-9);
    EXPECT_NEAR(capsule_->calcPotentialEnergy(state_), 10.0 * 0.3 * 0.3, 1e-12);
}

TEST_F(CapsuleFixture, DampingOpposesRelativeAngularVelocity) {
    build({0.0, 0.0, 0.7});
    const SimTK::Vec3 w_FM_F(0.4, -1.0, 2.0);
    pose(0.3, SimTK::UnitVec3(1, 0, 0), w_FM_F);
    const SimTK::Vec3 w_rel_G = matter_.getMobilizedBody(child_).getBodyAngularVelocity(state_) -
                                matter_.getMobilizedBody(parent_).getBodyAngularVelocity(state_);
    EXPECT_NEAR((torqueOnChild() + 0.7 * w_rel_G).norm(), 0, 1e-12);
    EXPECT_NEAR(w_rel_G.norm(), w_FM_F.norm(), 1e-12);  // ball u is w_FM in F
}

TEST_F(CapsuleFixture, PotentialEnergyDecreasesAlongTheTorque) {
    // Virtual work: dU = -tau . (w dt) for a small rotation of the child.
    build({13.0, 0.1, 0.0});
    pose(0.8, SimTK::UnitVec3(0.3, 1, -0.2), SimTK::Vec3(0));
    const SimTK::Vec3 tau_G = torqueOnChild();
    const double h = 1e-6;
    const SimTK::Rotation R_GC0 = matter_.getMobilizedBody(child_).getBodyRotation(state_);
    const SimTK::Rotation R_GP = matter_.getMobilizedBody(parent_).getBodyRotation(state_);
    for (int i = 0; i < 3; ++i) {
        double U[2];
        for (int sign = 0; sign < 2; ++sign) {
            const SimTK::Rotation dR((sign ? -h : h), SimTK::CoordinateAxis(i));
            const SimTK::Rotation R_GC = dR * R_GC0;
            // child's q: R_FM = ~(R_GP R_PF) R_GC R_CM
            matter_.getMobilizedBody(child_).setQToFitRotation(state_,
                                                               ~(R_GP * R_PF_) * R_GC * R_CM_);
            system_.realize(state_, SimTK::Stage::Position);
            U[sign] = capsule_->calcPotentialEnergy(state_);
        }
        EXPECT_NEAR(-(U[0] - U[1]) / (2 * h), tau_G[i], 1e-6 * tau_G.norm());
    }
}

TEST_F(CapsuleFixture, RejectsInvalidParameters) {
    build({1.0, 0.0, 0.0});
    EXPECT_THROW(JointCapsuleSpring(matter_, "bad", parent_, R_PF_, child_, R_CM_, {-1, 0, 0}),
                 Error);
    EXPECT_THROW(JointCapsuleSpring(matter_, "bad", parent_, R_PF_, child_, R_CM_, {1, 4.0, 0}),
                 Error);
    EXPECT_THROW(JointCapsuleSpring(matter_, "bad", parent_, R_PF_, child_, R_CM_, {1, 0, -1}),
                 Error);
}

}  // namespace
}  // namespace shellmuscle
