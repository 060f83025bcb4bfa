// The shoulder skeleton built from the primitive description: structure and rest posture, input
// errors, prescribed elbow, energy conservation without damping, dissipation with it, internal
// force balance, the static hanging arm whose GH force carries the arm's weight, prescribed thorax
// motion, gravity from the description, and the OpenSim models of the shared data.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/EllipsoidContactSurface.h>
#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/model/PrimitiveShoulderDescription.h>
#include <shellmuscle/bodies/model/ThoraxEllipsoidStandIn.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>
#include <shellmuscle/bodies/skeleton/ShoulderModel.h>
#include <shellmuscle/bodies/skeleton/StaticEquilibriumSolver.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include "support/SharedData.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace shellmuscle {
namespace {

constexpr double kG = 9.81;

ShoulderModelOptions undampedOptions() {
    ShoulderModelOptions options;
    options.passive = options.passive.withoutDamping();
    return options;
}

ShoulderModelDescription undampedDescription() {
    ShoulderModelDescription d = makePrimitiveShoulderDescription();
    for (auto& l : d.ligaments)
        l.damping_Nspm = 0;
    return d;
}

// Spatial forces of the skeleton's internal force elements (everything but gravity), summed as
// a net force and a net moment about the ground origin.
SimTK::SpatialVec sumInternalForces(const ShoulderModel& model, const SimTK::State& state) {
    const auto& matter = model.getMatterSubsystem();
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter.getNumBodies(), SimTK::SpatialVec(0));
    SimTK::Vector_<SimTK::Vec3> particles;
    SimTK::Vector mobility(state.getNU(), 0.0);
    for (const auto* capsule : model.getJointCapsules())
        capsule->calcForce(state, bodyForces, particles, mobility);
    for (const auto* ligament : model.getLigaments())
        ligament->calcForce(state, bodyForces, particles, mobility);
    model.getGlenohumeralJoint().calcForce(state, bodyForces, particles, mobility);
    model.findScapulothoracicContact()->calcForce(state, bodyForces, particles, mobility);
    SimTK::SpatialVec total(SimTK::Vec3(0), SimTK::Vec3(0));
    for (SimTK::MobilizedBodyIndex b(0); b < matter.getNumBodies(); ++b) {
        const SimTK::Vec3 p_GB = matter.getMobilizedBody(b).getBodyOriginLocation(state);
        total[0] += bodyForces[b][0] + SimTK::cross(p_GB, bodyForces[b][1]);
        total[1] += bodyForces[b][1];
    }
    EXPECT_EQ(mobility.norm(), 0.0);
    return total;
}

TEST(ShoulderModel, BuildsPrimitiveModelAtRestPosture) {
    const ShoulderModelDescription d = makePrimitiveShoulderDescription();
    ShoulderModel model(d, makePrimitiveShoulderContactSurfaces());
    const SimTK::State state = model.initializeState();
    EXPECT_EQ(model.getBoneNames(),
              (std::vector<std::string>{bone::kThorax, bone::kClavicle, bone::kScapula,
                                        bone::kHumerus, bone::kForearm}));
    EXPECT_EQ(state.getNU(), 3 + 3 + 6 + 1);  // two balls, a free humerus, the elbow pin
    EXPECT_EQ(model.getLigaments().size(), 2u);
    EXPECT_EQ(model.getJointCapsules().size(), 3u);
    ASSERT_NE(model.findScapulothoracicContact(), nullptr);
    EXPECT_EQ(model.findScapulothoracicContact()->getNumPoints(),
              static_cast<int>(d.scapulothoracic.p_ScPoints_m.size()));
    EXPECT_NE(model.findContactSurface(bone::kThorax), nullptr);
    EXPECT_EQ(model.findContactSurface(bone::kHumerus), nullptr);
    // every landmark where the description's rest posture puts it
    for (const auto& b : d.bones)
        for (const auto& [name, p_B] : b.landmarks_B_m)
            EXPECT_NEAR(
                (model.findLandmarkLocationInGround(state, b.name, name) - b.X_TB * p_B).norm(), 0,
                1e-12)
                << b.name << " " << name;
    // and the bone frames too
    for (const auto& b : d.bones) {
        const SimTK::Transform& X_GB = model.getMobilizedBody(b.name).getBodyTransform(state);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                EXPECT_NEAR(X_GB.R().asMat33()(i, j), b.X_TB.linear()(i, j), 1e-12) << b.name;
    }
    // rest posture: the head sits in its socket, ligaments are just slack, capsules unloaded
    model.getSystem().realize(state, SimTK::Stage::Velocity);
    EXPECT_NEAR(model.calcGlenohumeralForce(state).getMagnitude_N(), 0, 1e-12);
    for (const auto* l : model.getLigaments())
        EXPECT_NEAR(l->calcLength_m(state), l->getSlackLength_m(), 1e-12);
    for (const auto* c : model.getJointCapsules())
        EXPECT_NEAR(c->calcRotationAngle_rad(state), 0, 1e-7);
    EXPECT_EQ(model.calcMaxScapulothoracicPenetration_m(state), 0.0);
}

TEST(ShoulderModel, RejectsInconsistentInput) {
    const auto surfaces = makePrimitiveShoulderContactSurfaces();
    {
        ShoulderModelDescription d = makePrimitiveShoulderDescription();
        d.bones.erase(d.bones.begin() + 2);  // no scapula
        EXPECT_THROW(ShoulderModel(d, surfaces), Error);
    }
    {
        ShoulderModelDescription d = makePrimitiveShoulderDescription();
        d.acromioclavicular.p_ChildCentre_m.x() += 0.005;
        try {
            ShoulderModel model(d, surfaces);
            FAIL() << "joint centres 5 mm apart were accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("acromioclavicular"), std::string::npos)
                << e.what();
        }
    }
    {
        ShoulderModelDescription d = makePrimitiveShoulderDescription();
        d.updBone(bone::kHumerus).mass_kg = 0;
        EXPECT_THROW(ShoulderModel(d, surfaces), Error);
    }
    {
        ShoulderModelDescription d = makePrimitiveShoulderDescription();
        d.updBone(bone::kHumerus).I_BCom_kgm2(0, 0) = -1;
        EXPECT_THROW(ShoulderModel(d, surfaces), Error);
    }
    {
        ShoulderModelDescription d = makePrimitiveShoulderDescription();
        d.ligaments[0].insertion.bone = "sternum";
        EXPECT_THROW(ShoulderModel(d, surfaces), Error);
    }
    EXPECT_THROW(ShoulderModel(makePrimitiveShoulderDescription(), {}), Error);  // no thorax
    EXPECT_THROW(
        ShoulderModel(makePrimitiveShoulderDescription(), {{"pelvis", surfaces.begin()->second}}),
        Error);
    ShoulderModelOptions options;
    options.handLoad_kg = -1;
    EXPECT_THROW(ShoulderModel(makePrimitiveShoulderDescription(), surfaces, options), Error);
    ShoulderModel model(makePrimitiveShoulderDescription(), surfaces);
    const SimTK::State state = model.initializeState();
    EXPECT_THROW(model.getBodyIndex("pelvis"), Error);
    EXPECT_THROW(model.findLandmarkLocationInGround(state, bone::kHumerus, "XX"), Error);
}

TEST(ShoulderModel, ElbowFollowsPrescribedFunction) {
    ShoulderModelOptions options;
    const double amplitude = 0.6, omega = 2.0, phase = 0.3;
    options.elbowFlexion_rad = std::make_shared<SimTK::Function::Sinusoid>(amplitude, omega, phase);
    ShoulderModel model(makePrimitiveShoulderDescription(), makePrimitiveShoulderContactSurfaces(),
                        options);
    SimTK::State state = model.initializeState();
    const auto& elbow = model.getMatterSubsystem().getMobilizedBody(model.getElbowIndex());
    for (double t : {0.0, 0.4, 1.3}) {
        state.setTime(t);
        // integrators do this at every step; a hand-made state needs it too
        model.getSystem().realize(state, SimTK::Stage::Time);
        model.getSystem().prescribe(state);
        model.getSystem().realize(state, SimTK::Stage::Velocity);
        EXPECT_NEAR(elbow.getOneQ(state, 0), amplitude * std::sin(omega * t + phase), 1e-14);
        EXPECT_NEAR(elbow.getOneU(state, 0), amplitude * omega * std::cos(omega * t + phase),
                    1e-14);
    }
    // constant flexion from the description by default; positive flexion brings the hand forward
    ShoulderModelDescription d = makePrimitiveShoulderDescription();
    d.elbow.flexion_rad = M_PI / 2;
    ShoulderModel flexed(d, makePrimitiveShoulderContactSurfaces());
    SimTK::State s = flexed.initializeState();
    flexed.getSystem().realize(s, SimTK::Stage::Position);
    const Eigen::Vector3d hand = flexed.findLandmarkLocationInGround(s, bone::kForearm, "HAND");
    const Eigen::Vector3d elbowCentre =
        d.getBone(bone::kForearm).X_TB.translation();  // forearm origin = elbow centre
    EXPECT_NEAR((hand - elbowCentre).x(), 0.33, 1e-12);
    EXPECT_NEAR((hand - elbowCentre).y(), 0.0, 1e-12);
}

TEST(ShoulderModel, HandLoadIsAPointMassInTheForearm) {
    ShoulderModelOptions options;
    options.handLoad_kg = 2.0;
    ShoulderModel model(makePrimitiveShoulderDescription(), makePrimitiveShoulderContactSurfaces(),
                        options);
    const SimTK::State state = model.initializeState();
    const auto& forearm = model.getMobilizedBody(bone::kForearm);
    const SimTK::MassProperties& mp = forearm.getBodyMassProperties(state);
    EXPECT_NEAR(mp.getMass(), 1.65 + 2.0, 1e-14);
    EXPECT_NEAR(mp.getMassCenter()[1], (1.65 * -0.167 + 2.0 * -0.33) / 3.65, 1e-14);
    EXPECT_NEAR(model.getMassBelowGlenohumeral_kg(), 2.0 + 1.65 + 2.0, 1e-14);
}

// The clavicle's least principal inertia is raised to the floor by an isotropic inertia about
// its centre of mass: mass and centre unchanged, the larger moments raised by the same amount.
TEST(ShoulderModel, ClavicleInertiaFloorRaisesItsLeastMoment) {
    const ShoulderModelDescription d = makePrimitiveShoulderDescription();
    const auto principal = [&](double floor) {
        ShoulderModelOptions options;
        options.clavicleMinInertia_kgm2 = floor;
        ShoulderModel model(d, makePrimitiveShoulderContactSurfaces(), options);
        const SimTK::State state = model.initializeState();
        const SimTK::MassProperties& mp =
            model.getMobilizedBody(bone::kClavicle).getBodyMassProperties(state);
        const SimTK::Inertia I_com = mp.calcCentralInertia();
        EXPECT_NEAR(mp.getMass(), d.getBone(bone::kClavicle).mass_kg, 1e-15);
        return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(toEigen(I_com.toMat33()))
            .eigenvalues()
            .eval();
    };
    const Eigen::Vector3d before = principal(0);
    const double floor = 10 * before[0];
    const Eigen::Vector3d after = principal(floor);
    EXPECT_NEAR(after[0], floor, 1e-12 * floor);
    EXPECT_NEAR(after[2] - before[2], floor - before[0], 1e-12 * floor);
    EXPECT_LT((principal(0.5 * before[0]) - before).norm(), 1e-15);
    ShoulderModelOptions bad;
    bad.clavicleMinInertia_kgm2 = -1;
    EXPECT_THROW(ShoulderModel(d, makePrimitiveShoulderContactSurfaces(), bad), Error);
}

TEST(ShoulderModel, EnergyIsConservedWithoutDamping) {
    ShoulderModel model(undampedDescription(), makePrimitiveShoulderContactSurfaces(),
                        undampedOptions());
    SimTK::State state = model.initializeState();
    // released from the rest posture with some speed: the girdle sags onto the springs, the arm
    // swings, the scapula touches the thorax
    const auto& humerus = model.getMobilizedBody(bone::kHumerus);
    humerus.setUToFitAngularVelocity(state, SimTK::Vec3(0.5, 0.2, -0.8));
    model.getMobilizedBody(bone::kScapula).setUToFitAngularVelocity(state, SimTK::Vec3(0, 0, -0.5));
    model.getSystem().realize(state, SimTK::Stage::Dynamics);
    const double e0 = model.getSystem().calcEnergy(state);
    const double ke0 = model.getSystem().calcKineticEnergy(state);

    SimTK::RungeKuttaMersonIntegrator integrator(model.getSystem());
    integrator.setAccuracy(1e-9);
    SimTK::TimeStepper stepper(model.getSystem(), integrator);
    stepper.initialize(state);
    double maxDrift = 0, maxKe = ke0;
    int contactSamples = 0;
    for (int i = 1; i <= 15; ++i) {
        stepper.stepTo(0.01 * i);
        const SimTK::State& s = integrator.getState();
        model.getSystem().realize(s, SimTK::Stage::Dynamics);
        maxDrift = std::max(maxDrift, std::abs(model.getSystem().calcEnergy(s) - e0));
        maxKe = std::max(maxKe, model.getSystem().calcKineticEnergy(s));
        if (model.calcMaxScapulothoracicPenetration_m(s) > 0)
            ++contactSamples;
    }
    char text[64];
    std::snprintf(text, sizeof text, "%.3e J drift, %.3e J max kinetic energy", maxDrift, maxKe);
    RecordProperty("energy", text);
    EXPECT_GT(maxKe, 0.05);        // something moved
    EXPECT_GT(contactSamples, 0);  // and the contact took part
    EXPECT_LT(maxDrift, 1e-8 * maxKe) << "max energy drift " << maxDrift << " J";
}

TEST(ShoulderModel, DampingOnlyDissipates) {
    ShoulderModel model(makePrimitiveShoulderDescription(), makePrimitiveShoulderContactSurfaces());
    SimTK::State state = model.initializeState();
    model.getMobilizedBody(bone::kHumerus).setUToFitAngularVelocity(state, SimTK::Vec3(1, 0, 0));
    model.getSystem().realize(state, SimTK::Stage::Dynamics);
    SimTK::RungeKuttaMersonIntegrator integrator(model.getSystem());
    integrator.setAccuracy(1e-8);
    SimTK::TimeStepper stepper(model.getSystem(), integrator);
    stepper.initialize(state);
    double previous = model.getSystem().calcEnergy(state);
    for (int i = 1; i <= 20; ++i) {
        stepper.stepTo(0.01 * i);
        const SimTK::State& s = integrator.getState();
        model.getSystem().realize(s, SimTK::Stage::Dynamics);
        const double e = model.getSystem().calcEnergy(s);
        EXPECT_LE(e, previous + 1e-7) << "t = " << s.getTime();
        previous = e;
    }
    EXPECT_LT(previous, model.getSystem().calcEnergy(state) - 1e-3);
}

TEST(ShoulderModel, InternalForcesHaveNoNetForceOrMoment) {
    ShoulderModel model(makePrimitiveShoulderDescription(), makePrimitiveShoulderContactSurfaces());
    SimTK::State state = model.initializeState();
    // a deformed, moving posture: ligaments taut, contact active, GH displaced
    model.getMobilizedBody(bone::kScapula)
        .setQToFitRotation(state, SimTK::Rotation(-0.05, SimTK::XAxis));
    model.getMobilizedBody(bone::kHumerus)
        .setQToFitTransform(state, SimTK::Transform(SimTK::Rotation(0.3, SimTK::XAxis),
                                                    SimTK::Vec3(0.001, -0.002, 0.0005)));
    model.getMobilizedBody(bone::kClavicle)
        .setUToFitAngularVelocity(state, SimTK::Vec3(0.2, -0.4, 0.1));
    model.getMobilizedBody(bone::kHumerus)
        .setUToFitLinearVelocity(state, SimTK::Vec3(0.01, 0, 0.02));
    model.getSystem().realize(state, SimTK::Stage::Velocity);
    ASSERT_GT(model.calcMaxScapulothoracicPenetration_m(state), 0);
    double tension = 0;
    for (const auto* l : model.getLigaments())
        tension += l->calcTension_N(state);
    ASSERT_GT(tension, 0);
    const SimTK::SpatialVec total = sumInternalForces(model, state);
    EXPECT_NEAR(total[1].norm(), 0, 1e-9);
    EXPECT_NEAR(total[0].norm(), 0, 1e-9);
}

TEST(ShoulderModel, HangingArmGlenohumeralForceCarriesTheWeight) {
    for (double load_kg : {0.0, 2.0}) {
        ShoulderModelOptions options;
        options.handLoad_kg = load_kg;
        ShoulderModel model(makePrimitiveShoulderDescription(),
                            makePrimitiveShoulderContactSurfaces(), options);
        SimTK::State state = model.initializeState();
        StaticEquilibriumSolver::Options solverOptions;
        solverOptions.tolerance = 1e-9;
        StaticEquilibriumSolver(model.getSystem(), solverOptions).solve(state);
        model.getSystem().realize(state, SimTK::Stage::Velocity);
        const GlenohumeralForce f = model.calcGlenohumeralForce(state);
        const double weight_N = kG * model.getMassBelowGlenohumeral_kg();
        EXPECT_EQ(model.getGravity_G_mps2(), Eigen::Vector3d(0, -kG, 0));
        EXPECT_NEAR((f.f_G_N - Eigen::Vector3d(0, weight_N, 0)).norm() / weight_N, 0, 1e-9)
            << "load " << load_kg;
        EXPECT_NEAR(f.getMagnitude_N(), weight_N, 1e-9 * weight_N);
        EXPECT_LE(model.calcMaxScapulothoracicPenetration_m(state), 1e-3);
        // a settled state does not move
        model.getSystem().realize(state, SimTK::Stage::Acceleration);
        EXPECT_LT(state.getUDot().normInf(), 1e-6);
    }
}

// The rigid ball option: three mobilities fewer, no translation, and the joint force is the
// mobilizer's reaction: it carries the hanging arm's weight in equilibrium and, in motion, balances
// the momentum of the arm (humerus and forearm) with gravity, the only other external force on it
// (the GH capsule acts as a pure moment).
TEST(ShoulderModel, BallGlenohumeralJointForceIsTheReaction) {
    ShoulderModelOptions options;
    options.glenohumeralJoint = GlenohumeralJointType::Ball;
    options.handLoad_kg = 2.0;
    ShoulderModel model(makePrimitiveShoulderDescription(), makePrimitiveShoulderContactSurfaces(),
                        options);
    SimTK::State state = model.initializeState();
    EXPECT_EQ(state.getNU(), 3 + 3 + 3 + 1);
    EXPECT_THROW(model.getGlenohumeralJoint(), Error);
    StaticEquilibriumSolver::Options solverOptions;
    solverOptions.tolerance = 1e-9;
    StaticEquilibriumSolver(model.getSystem(), solverOptions).solve(state);
    model.getSystem().realize(state, SimTK::Stage::Acceleration);
    const double weight_N = kG * model.getMassBelowGlenohumeral_kg();
    GlenohumeralForce f = model.calcGlenohumeralForce(state);
    EXPECT_NEAR((f.f_G_N - Eigen::Vector3d(0, weight_N, 0)).norm() / weight_N, 0, 1e-9);
    EXPECT_LT(f.displacement_m.norm(), 1e-12);

    // moving: the reaction plus gravity is the arm's rate of momentum
    model.getMobilizedBody(bone::kHumerus).setUToFitAngularVelocity(state, SimTK::Vec3(1, -0.5, 2));
    model.getMobilizedBody(bone::kScapula).setUToFitAngularVelocity(state, SimTK::Vec3(0.3, 0, 0));
    model.getSystem().realize(state, SimTK::Stage::Acceleration);
    f = model.calcGlenohumeralForce(state);
    Eigen::Vector3d momentumRate = Eigen::Vector3d::Zero();
    double mass = 0;
    for (const char* bone : {bone::kHumerus, bone::kForearm}) {
        const SimTK::MobilizedBody& b = model.getMobilizedBody(bone);
        const SimTK::Vec3 a =
            b.findStationAccelerationInGround(state, b.getBodyMassCenterStation(state));
        momentumRate += b.getBodyMass(state) * toEigen(a);
        mass += b.getBodyMass(state);
    }
    const Eigen::Vector3d expected = momentumRate - mass * model.getGravity_G_mps2();
    ASSERT_GT((expected - Eigen::Vector3d(0, weight_N, 0)).norm(), 1.0);  // it did change
    EXPECT_LE((f.f_G_N - expected).norm(), 1e-9 * expected.norm())
        << f.f_G_N.transpose() << " vs " << expected.transpose();
}

TEST(ShoulderModel, PrescribedThoraxMotionCarriesTheShoulder) {
    // trunk rotating about its vertical axis and swaying forward
    ShoulderModelOptions options;
    const auto zero = std::make_shared<SimTK::Function::Constant>(0.0, 1);
    options.thoraxMotion = {zero, std::make_shared<SimTK::Function::Sinusoid>(0.3, 2.0, 0.0),
                            zero, std::make_shared<SimTK::Function::Sinusoid>(0.05, 3.0, 0.0),
                            zero, zero};
    ShoulderModel model(makePrimitiveShoulderDescription(), makePrimitiveShoulderContactSurfaces(),
                        options);
    SimTK::State state = model.initializeState();
    EXPECT_EQ(state.getNU(), 6 + 13);
    SimTK::RungeKuttaMersonIntegrator integrator(model.getSystem());
    integrator.setAccuracy(1e-5);
    SimTK::TimeStepper stepper(model.getSystem(), integrator);
    stepper.initialize(state);
    double maxHeadOffset_m = 0;
    for (int i = 1; i <= 10; ++i) {
        stepper.stepTo(0.05 * i);
        const SimTK::State& s = integrator.getState();
        const double t = s.getTime();
        // the thorax follows the functions exactly
        const SimTK::Transform& X_GT = model.getMobilizedBody(bone::kThorax).getBodyTransform(s);
        EXPECT_NEAR(X_GT.p()[0], 0.05 * std::sin(3.0 * t), 1e-12);
        const SimTK::Vec3 angles = X_GT.R().convertRotationToBodyFixedXYZ();
        EXPECT_NEAR(angles[1], 0.3 * std::sin(2.0 * t), 1e-12);
        // and the arm stays in the shoulder
        maxHeadOffset_m =
            std::max(maxHeadOffset_m, model.calcGlenohumeralForce(s).displacement_m.norm());
    }
    EXPECT_LT(maxHeadOffset_m, 2e-3);
    ShoulderModelOptions bad;
    bad.thoraxMotion = {zero, zero};
    EXPECT_THROW(ShoulderModel(makePrimitiveShoulderDescription(),
                               makePrimitiveShoulderContactSurfaces(), bad),
                 Error);
}

TEST(ShoulderModel, GravityComesFromTheDescription) {
    // a tilted gravity (as from an imported model whose thorax leans): the settled GH force is
    // minus the arm's weight along it
    ShoulderModelDescription d = makePrimitiveShoulderDescription();
    d.gravity_T_mps2 = Eigen::Vector3d(1.0, -9.7, 0.8);
    ShoulderModel model(d, makePrimitiveShoulderContactSurfaces());
    EXPECT_NEAR((model.getGravity_G_mps2() - d.gravity_T_mps2).norm(), 0, 1e-15);
    SimTK::State state = model.initializeState();
    StaticEquilibriumSolver(model.getSystem()).solve(state);
    model.getSystem().realize(state, SimTK::Stage::Velocity);
    const Eigen::Vector3d expected = -model.getMassBelowGlenohumeral_kg() * d.gravity_T_mps2;
    EXPECT_NEAR((model.calcGlenohumeralForce(state).f_G_N - expected).norm(), 0,
                1e-9 * expected.norm());
    d.gravity_T_mps2.x() = NAN;
    EXPECT_THROW(ShoulderModel(d, makePrimitiveShoulderContactSurfaces()), Error);
}

TEST(ShoulderModel, ForceSubsystemsAddedBeforeInitializationAct) {
    // The muscle subsystem will join this way: a second force subsystem pulling the humerus
    // forward must show up in the settled GH force.
    ShoulderModel model(makePrimitiveShoulderDescription(), makePrimitiveShoulderContactSurfaces());
    SimTK::GeneralForceSubsystem extra(model.updSystem());
    const SimTK::Vec3 pull_G(5.0, 2.0, -1.0);
    SimTK::Force::ConstantForce(extra, model.getMobilizedBody(bone::kHumerus),
                                SimTK::Vec3(0, -0.1, 0), pull_G);
    SimTK::State state = model.initializeState();
    StaticEquilibriumSolver(model.getSystem()).solve(state);
    model.getSystem().realize(state, SimTK::Stage::Velocity);
    const Eigen::Vector3d expected =
        -model.getMassBelowGlenohumeral_kg() * model.getGravity_G_mps2() - toEigen(pull_G);
    EXPECT_NEAR((model.calcGlenohumeralForce(state).f_G_N - expected).norm(), 0,
                1e-9 * expected.norm());
}

TEST(ShoulderModel, MeshThoraxAgreesWithAnalyticEllipsoid) {
    // The same hanging arm against the thorax as the exact ellipsoid and as its mesh (signed
    // distance of the mesh layer): the settled scapula differs by the faceting only.
    const ShoulderModelDescription d = makePrimitiveShoulderDescription();
    const auto mesh = std::make_shared<MeshSignedDistance>(d.getBone(bone::kThorax).mesh);
    ShoulderModelOptions options;
    options.handLoad_kg = 2.0;
    std::vector<Eigen::Vector3d> ai;
    std::vector<double> penetration;
    for (const std::shared_ptr<const ContactSurface>& surface :
         {makePrimitiveShoulderContactSurfaces().at(bone::kThorax),
          std::shared_ptr<const ContactSurface>(mesh)}) {
        ShoulderModel model(d, {{bone::kThorax, surface}}, options);
        SimTK::State state = model.initializeState();
        StaticEquilibriumSolver(model.getSystem()).solve(state);
        ai.push_back(model.findLandmarkLocationInGround(state, bone::kScapula, "AI"));
        penetration.push_back(model.calcMaxScapulothoracicPenetration_m(state));
        ASSERT_GT(model.findScapulothoracicContact()->calcNumPointsInContact(state), 0);
    }
    EXPECT_LT((ai[0] - ai[1]).norm(), 1e-3);
    EXPECT_NEAR(penetration[0], penetration[1], 2e-5);
}

TEST(ShoulderModel, BuildsAndSettlesImportedOpenSimModels) {
    namespace fs = std::filesystem;
    const fs::path data = shellmuscle::test::getSharedDataDir();
    SHELLMUSCLE_REQUIRE_SHARED_DATA(data);
    // The bone meshes of these models are open surfaces, so they give no signed distance; the
    // scapula rests on an ellipsoid fitted to the thorax mesh (ThoraxEllipsoidStandIn).
    for (const char* file :
         {"das3-arm-model/das4_v4.osim", "thoracoscapular-seth2019/TSM_subject_noWeight.osim",
          "opensim-core-thoracoscapular/ThoracoscapularShoulderModel.osim"}) {
        const fs::path path = data / file;
        if (!fs::exists(path)) {
            ADD_FAILURE() << path << " missing from the shared data";
            continue;
        }
        // the generic thoracoscapular model shares the subject model's meshes
        OpenSimShoulderImportOptions importOptions;
        importOptions.readOptions.geometrySearchPaths.push_back(
            (data / "thoracoscapular-seth2019").string());
        const ShoulderModelDescription d =
            OpenSimShoulderImporter(importOptions).importFile(path.string());
        const ThoraxEllipsoidStandIn standIn = ThoraxEllipsoidStandIn::calcFromDescription(d);
        ShoulderModel model(d, {{bone::kThorax, standIn.surface}});
        SimTK::State state = model.initializeState();
        // the closest contact point touches the stand-in at rest, none is inside
        EXPECT_LT(model.calcMaxScapulothoracicPenetration_m(state), 1e-12) << file;
        StaticEquilibriumSolver::Options options;
        options.settleTime_s = 0.3;
        StaticEquilibriumSolver(model.getSystem(), options).solve(state);
        model.getSystem().realize(state, SimTK::Stage::Velocity);
        const Eigen::Vector3d expected = -model.getMassBelowGlenohumeral_kg() * d.gravity_T_mps2;
        EXPECT_NEAR((model.calcGlenohumeralForce(state).f_G_N - expected).norm(), 0,
                    1e-9 * expected.norm())
            << file;
        // the scapula rests on the thorax
        EXPECT_GT(model.findScapulothoracicContact()->calcNumPointsInContact(state), 0) << file;
        EXPECT_LT(model.calcMaxScapulothoracicPenetration_m(state), 1e-3) << file;
        // the passive joints hold the hanging arm within 20 degrees of the rest posture
        for (const auto* capsule : model.getJointCapsules())
            EXPECT_LT(capsule->calcRotationAngle_rad(state), 20 * M_PI / 180)
                << file << " " << capsule->getName();
    }
}

}  // namespace
}  // namespace shellmuscle
