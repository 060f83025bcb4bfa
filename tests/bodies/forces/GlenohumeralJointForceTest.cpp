// Soft glenohumeral joint: the spring force for a known head displacement resolved in the glenoid
// frame (compression, shear, deviation angle, force line inside or outside the rim ellipse),
// damping on the relative velocity, action-reaction on the two bones, energy consistency.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/GlenohumeralJointForce.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-9;
constexpr double kStiffness_Npm = 2e5;
constexpr double kHeadRadius_m = 0.024;

class GlenohumeralFixture : public ::testing::Test {
protected:
    void SetUp() override { build(0.0); }
    void build(double damping_Nspm) {
        // a second build replaces the first: the subsystems go before the system that owns
        // them (assigning the new system first destroyed the old one under its subsystems'
        // handles, which a clang build with ASan ends in a SimTK assertion)
        forces_.reset();
        matter_.reset();
        system_.reset();
        system_ = std::make_unique<SimTK::MultibodySystem>();
        matter_ = std::make_unique<SimTK::SimbodyMatterSubsystem>(*system_);
        forces_ = std::make_unique<SimTK::GeneralForceSubsystem>(*system_);
        // scapula on a Free mobilizer in ground, so both bones can move
        SimTK::Body::Rigid bone(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(0.01)));
        SimTK::MobilizedBody::Free scapula(matter_->Ground(), SimTK::Transform(), bone,
                                           SimTK::Transform());
        SimTK::MobilizedBody::Free humerus(scapula, SimTK::Transform(), bone, SimTK::Transform());
        scapula_ = scapula.getMobilizedBodyIndex();
        humerus_ = humerus.getMobilizedBodyIndex();

        glenoid_.n_ScNormal = Eigen::Vector3d(0.2, 0.1, 1.0).normalized();
        glenoid_.e_ScSuperior =
            (Eigen::Vector3d::UnitY() -
             Eigen::Vector3d::UnitY().dot(glenoid_.n_ScNormal) * glenoid_.n_ScNormal)
                .normalized();
        glenoid_.p_ScCentre_m = Eigen::Vector3d(0.01, -0.035, -0.02);
        glenoid_.rimRadiusSuperiorInferior_m = 0.019;
        glenoid_.rimRadiusAnteriorPosterior_m = 0.013;
        n_ = toVec3(glenoid_.n_ScNormal);
        s_ = toVec3(glenoid_.e_ScSuperior);
        a_ = SimTK::cross(s_, n_);
        const SimTK::Vec3 centre = toVec3(glenoid_.p_ScCentre_m);
        socket_ = centre + kHeadRadius_m * n_;
        joint_ = new GlenohumeralJointForce(*matter_, scapula_, socket_, humerus_, p_HHead_,
                                            glenoid_, {kStiffness_Npm, damping_Nspm});
        SimTK::Force::Custom(*forces_, joint_);
        state_ = system_->realizeTopology();
        matter_->getMobilizedBody(scapula_).setQToFitTransform(state_, X_GSc_);
        matter_->getMobilizedBody(scapula_).setUToFitAngularVelocity(state_,
                                                                     SimTK::Vec3(0.5, -1, 0.3));
    }
    // Head centre at socket + r_Sc, humerus rotated arbitrarily, relative head velocity v_Sc.
    void place(const SimTK::Vec3& r_Sc, const SimTK::Vec3& v_Sc = SimTK::Vec3(0)) {
        const SimTK::Rotation R_ScH(0.6, SimTK::UnitVec3(1, -1, 2));
        const auto& humerus = matter_->getMobilizedBody(humerus_);
        humerus.setQToFitTransform(state_,
                                   SimTK::Transform(R_ScH, socket_ + r_Sc - R_ScH * p_HHead_));
        // the humerus' u are its velocity relative to the scapula, in the scapula frame
        humerus.setUToFitAngularVelocity(state_, SimTK::Vec3(0));
        humerus.setUToFitLinearVelocity(state_, v_Sc);
        system_->realize(state_, SimTK::Stage::Velocity);
    }
    SimTK::Vec3 forceOnHumerus_G() const {
        SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter_->getNumBodies(), SimTK::SpatialVec(0));
        SimTK::Vector_<SimTK::Vec3> particles;
        SimTK::Vector mobility(state_.getNU(), 0.0);
        joint_->calcForce(state_, bodyForces, particles, mobility);
        const SimTK::Vec3 p_GSc = matter_->getMobilizedBody(scapula_).getBodyOriginLocation(state_);
        const SimTK::Vec3 p_GH = matter_->getMobilizedBody(humerus_).getBodyOriginLocation(state_);
        const SimTK::SpatialVec& fs = bodyForces[scapula_];
        const SimTK::SpatialVec& fh = bodyForces[humerus_];
        EXPECT_NEAR((fs[1] + fh[1]).norm(), 0, kTolerance);
        EXPECT_NEAR((fs[0] + SimTK::cross(p_GSc, fs[1]) + fh[0] + SimTK::cross(p_GH, fh[1])).norm(),
                    0, kTolerance);
        return fh[1];
    }

    std::unique_ptr<SimTK::MultibodySystem> system_;
    std::unique_ptr<SimTK::SimbodyMatterSubsystem> matter_;
    std::unique_ptr<SimTK::GeneralForceSubsystem> forces_;
    SimTK::MobilizedBodyIndex scapula_, humerus_;
    GlenohumeralJointForce* joint_ = nullptr;
    GlenoidDescription glenoid_;
    SimTK::Vec3 n_, s_, a_, socket_;
    SimTK::State state_;
    const SimTK::Vec3 p_HHead_{0.0, 0.01, -0.005};
    const SimTK::Transform X_GSc_{SimTK::Rotation(0.8, SimTK::UnitVec3(0.2, 1, -0.3)),
                                  SimTK::Vec3(-0.08, 0.0, 0.19)};
};

TEST_F(GlenohumeralFixture, PureCompressionThroughTheCentre) {
    const double depth_m = 0.001;
    place(-depth_m * n_);  // head pushed into the glenoid
    const GlenohumeralForce f = joint_->calcGlenohumeralForce(state_);
    EXPECT_NEAR(f.compression_N, kStiffness_Npm * depth_m, kTolerance);
    EXPECT_NEAR(f.shearSuperior_N, 0, kTolerance);
    EXPECT_NEAR(f.shearAnterior_N, 0, kTolerance);
    EXPECT_NEAR(f.deviation_rad, 0, 1e-12);
    EXPECT_NEAR(f.rimRatio, 0, 1e-9);
    EXPECT_FALSE(f.outsideRim);
    EXPECT_NEAR(f.displacement_m.x(), -depth_m, 1e-15);
    // the ground-frame force is the same vector
    const SimTK::Vec3 f_G = forceOnHumerus_G();
    EXPECT_NEAR((f_G - X_GSc_.R() * (kStiffness_Npm * depth_m * n_)).norm(), 0, kTolerance);
    EXPECT_NEAR(f.f_G_N.x(), f_G[0], kTolerance);
}

TEST_F(GlenohumeralFixture, SuperiorShearAngleAndRim) {
    // Head displaced by -a n - b s: F = k (a n + b s); its line hits the glenoid plane at
    // -(b R / a) s from the centre (R = head radius), so rimRatio = b R / (a R_si).
    const double a = 0.001;
    for (double b : {0.0005, 0.0007, 0.0009}) {
        place(-a * n_ - b * s_);
        const GlenohumeralForce f = joint_->calcGlenohumeralForce(state_);
        EXPECT_NEAR(f.compression_N, kStiffness_Npm * a, kTolerance);
        EXPECT_NEAR(f.shearSuperior_N, kStiffness_Npm * b, kTolerance);
        EXPECT_NEAR(f.shearAnterior_N, 0, kTolerance);
        EXPECT_NEAR(f.deviation_rad, std::atan(b / a), 1e-12);
        const double expected = b * kHeadRadius_m / (a * 0.019);
        EXPECT_NEAR(f.rimRatio, expected, 1e-9);
        EXPECT_EQ(f.outsideRim, expected > 1) << "b = " << b;
    }
}

TEST_F(GlenohumeralFixture, AnteriorShearUsesTheNarrowRimAxis) {
    const double a = 0.001, b = 0.0006;  // 0.0006 * 24 / 1 = 14.4 mm: outside 13 mm, inside 19
    place(-a * n_ + b * a_);
    const GlenohumeralForce f = joint_->calcGlenohumeralForce(state_);
    EXPECT_NEAR(f.shearAnterior_N, -kStiffness_Npm * b, kTolerance);
    EXPECT_NEAR(f.rimRatio, b * kHeadRadius_m / (a * 0.013), 1e-9);
    EXPECT_TRUE(f.outsideRim);
    place(-a * n_ + b * s_);  // the same shear superiorly stays inside the taller axis
    EXPECT_FALSE(joint_->calcGlenohumeralForce(state_).outsideRim);
}

TEST_F(GlenohumeralFixture, DistractionIsOutsideTheRim) {
    place(0.0005 * n_);
    const GlenohumeralForce f = joint_->calcGlenohumeralForce(state_);
    EXPECT_NEAR(f.compression_N, -kStiffness_Npm * 0.0005, kTolerance);
    EXPECT_TRUE(std::isinf(f.rimRatio));
    EXPECT_TRUE(f.outsideRim);
}

TEST_F(GlenohumeralFixture, DampingOpposesRelativeVelocity) {
    build(300.0);
    const SimTK::Vec3 v_Sc(0.02, -0.01, 0.03);
    place(SimTK::Vec3(0), v_Sc);  // at the socket: only damping acts
    const SimTK::Vec3 f_G = forceOnHumerus_G();
    EXPECT_NEAR((f_G + 300.0 * (X_GSc_.R() * v_Sc)).norm(), 0, 1e-9);
    const GlenohumeralForce f = joint_->calcGlenohumeralForce(state_);
    EXPECT_NEAR(f.compression_N, -300.0 * (~v_Sc * n_), 1e-9);
}

TEST_F(GlenohumeralFixture, PotentialEnergyGradientIsTheForce) {
    const SimTK::Vec3 r0(0.0004, -0.0007, 0.0002);
    place(r0);
    const SimTK::Vec3 f_Sc = ~X_GSc_.R() * forceOnHumerus_G();
    EXPECT_NEAR(joint_->calcPotentialEnergy(state_), 0.5 * kStiffness_Npm * r0.normSqr(), 1e-15);
    const double h = 1e-7;
    for (int i = 0; i < 3; ++i) {
        SimTK::Vec3 d(0);
        d[i] = h;
        place(r0 + d);
        const double plus = joint_->calcPotentialEnergy(state_);
        place(r0 - d);
        const double minus = joint_->calcPotentialEnergy(state_);
        EXPECT_NEAR(-(plus - minus) / (2 * h), f_Sc[i], 1e-6 * f_Sc.norm());
    }
}

TEST_F(GlenohumeralFixture, CsvValuesMatchColumns) {
    place(-0.001 * n_ - 0.0005 * s_);
    const GlenohumeralForce f = joint_->calcGlenohumeralForce(state_);
    const auto values = f.getCsvValues();
    ASSERT_EQ(values.size(), GlenohumeralForce::getCsvColumnNames().size());
    EXPECT_EQ(GlenohumeralForce::getCsvColumnNames()[4], "deviation_deg");
    EXPECT_NEAR(values[4], std::atan(0.5) * 180 / M_PI, 1e-9);
    EXPECT_NEAR(values[3], f.getMagnitude_N(), 1e-12);
}

TEST_F(GlenohumeralFixture, RejectsBadGlenoidAndParameters) {
    GlenoidDescription bad = glenoid_;
    bad.n_ScNormal *= 2;
    EXPECT_THROW(GlenohumeralJointForce(*matter_, scapula_, socket_, humerus_, p_HHead_, bad,
                                        {kStiffness_Npm, 0}),
                 Error);
    bad = glenoid_;
    bad.e_ScSuperior = glenoid_.n_ScNormal;
    EXPECT_THROW(GlenohumeralJointForce(*matter_, scapula_, socket_, humerus_, p_HHead_, bad,
                                        {kStiffness_Npm, 0}),
                 Error);
    EXPECT_THROW(
        GlenohumeralJointForce(*matter_, scapula_, socket_, humerus_, p_HHead_, glenoid_, {0, 0}),
        Error);
}

}  // namespace
}  // namespace shellmuscle
