// Several actuator models as one: the composite's actuators are its parts' in order, every vector
// and column lands on its part's slice, the interval hooks reach every part, and a name used twice
// is an error.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/actuators/CompositeActuatorModel.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace shellmuscle {
namespace {

// A free point mass between fixed anchors: three line muscles in one model, two in another.
struct TwoModels {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    std::unique_ptr<LineMuscleActuatorModel> first, second;
    SimTK::MobilizedBodyIndex mass;

    TwoModels() {
        SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(1e-3)));
        mass = SimTK::MobilizedBody::Translation(matter.updGround(), SimTK::Transform(), body,
                                                 SimTK::Transform())
                   .getMobilizedBodyIndex();
        first = std::make_unique<LineMuscleActuatorModel>(matter, forces);
        second = std::make_unique<LineMuscleActuatorModel>(matter, forces);
        const SimTK::MobilizedBodyIndex ground = matter.getGround().getMobilizedBodyIndex();
        const SimTK::Vec3 anchors[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}};
        for (int i = 0; i < 5; ++i) {
            LineMuscle m;
            m.name = "m" + std::to_string(i);
            m.originBody = ground;
            m.p_AO_m = anchors[i];
            m.insertionBody = mass;
            m.p_BI_m = SimTK::Vec3(0);
            m.maxForce_N = 10.0 * (i + 1);
            (i < 3 ? *first : *second).addMuscle(m);
        }
    }
};

// Records the interval hooks it receives.
class RecordingModel : public LineMuscleActuatorModel {
public:
    using LineMuscleActuatorModel::LineMuscleActuatorModel;
    void beginInterval(SimTK::State&, double h_s) const override { begun.push_back(h_s); }
    void endInterval(SimTK::State&) const override { ++ended; }
    mutable std::vector<double> begun;
    mutable int ended = 0;
};

TEST(CompositeActuatorModel, ForwardsEverySliceToItsPart) {
    TwoModels models;
    CompositeActuatorModel composite({models.first.get(), models.second.get()});
    SimTK::State state = models.system.realizeTopology();
    models.matter.getMobilizedBody(models.mass)
        .setQToFitTranslation(state, SimTK::Vec3(0.1, 0.2, 0.3));
    ASSERT_EQ(composite.getNumActuators(), 5);
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(composite.getActuatorName(i), "m" + std::to_string(i));
    EXPECT_EQ(composite.findPart(3).first, models.second.get());
    EXPECT_EQ(composite.findPart(3).second, 0);
    EXPECT_THROW(composite.findPart(5), Error);

    Eigen::VectorXd a(5), e(5);
    a << 0.1, 0.2, 0.3, 0.4, 0.5;
    e << 0.9, 0.8, 0.7, 0.6, 0.5;
    composite.setActivations(state, a);
    composite.setExcitations(state, e);
    Eigen::VectorXd a1, e1, a2;
    models.second->getActivations(state, a2);
    EXPECT_EQ(a2, a.tail(2));
    composite.getActivations(state, a1);
    composite.getExcitations(state, e1);
    EXPECT_EQ(a1, a);
    EXPECT_EQ(e1, e);

    models.system.realize(state, SimTK::Stage::Velocity);
    Eigen::MatrixXd T, T1, T2;
    composite.calcGeneralizedForcesPerUnitActivation(state, T);
    models.first->calcGeneralizedForcesPerUnitActivation(state, T1);
    models.second->calcGeneralizedForcesPerUnitActivation(state, T2);
    ASSERT_EQ(T.rows(), 3);
    ASSERT_EQ(T.cols(), 5);
    EXPECT_EQ(T.leftCols(3), T1);
    EXPECT_EQ(T.rightCols(2), T2);
    // muscle 1 pulls the mass toward (0, 1, 0) with 20 N per unit activation
    const Eigen::Vector3d towardAnchor =
        (Eigen::Vector3d(0, 1, 0) - Eigen::Vector3d(0.1, 0.2, 0.3));
    EXPECT_LT((T.col(1) - 20.0 * towardAnchor.normalized()).norm(), 1e-12);
    Eigen::VectorXd passive;
    composite.calcPassiveGeneralizedForces(state, passive);
    EXPECT_EQ(passive, Eigen::VectorXd::Zero(3));
    EXPECT_EQ(&composite.getActivationDynamics(4), &models.second->getActivationDynamics(1));
}

TEST(CompositeActuatorModel, NamesTheNonFiniteValueOfAnyPart) {
    TwoModels models;
    CompositeActuatorModel composite({models.first.get(), models.second.get()});
    SimTK::State state = models.system.realizeTopology();
    EXPECT_EQ(composite.findNonFiniteValue(state, {}), "");
    Eigen::VectorXd a = Eigen::VectorXd::Constant(2, 0.1);
    a[1] = std::nan("");
    models.second->setActivations(state, a);
    EXPECT_EQ(composite.findNonFiniteValue(state, {}), "activation of muscle 'm4'");
}

TEST(CompositeActuatorModel, IntervalHooksReachEveryPart) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    RecordingModel a(matter, forces), b(matter, forces);
    CompositeActuatorModel composite({&a, &b});
    SimTK::State state = system.realizeTopology();
    composite.beginInterval(state, 0.01);
    composite.endInterval(state);
    EXPECT_EQ(a.begun, std::vector<double>{0.01});
    EXPECT_EQ(b.begun, std::vector<double>{0.01});
    EXPECT_EQ(a.ended, 1);
    EXPECT_EQ(b.ended, 1);
    EXPECT_EQ(composite.getNumActuators(), 0);
}

TEST(CompositeActuatorModel, RejectsNullPartsAndNamesUsedTwice) {
    TwoModels models;
    EXPECT_THROW(CompositeActuatorModel({models.first.get(), nullptr}), Error);
    try {
        CompositeActuatorModel({models.first.get(), models.first.get()});
        FAIL() << "a name used twice was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'m0'"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace shellmuscle
