#include <shellmuscle/Error.h>
#include <shellmuscle/fields/FibreStretchTracker.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/MuscleShellMaterial.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace shellmuscle;

namespace {

ShellModel makeStripModel(const MuscleFields& fields) {
    ShellModelOptions options;
    options.bending = false;
    ShellModel model(makeRectangle(0.1, 0.02, 2, 2).refine(3, 2),
                     std::make_shared<MuscleShellMaterial>(), ShellMaterialParameters{}, options);
    fields.applyTo(model);
    return model;
}

}  // namespace

TEST(FibreStretchTrackerTest, HomogeneousStretchAndRate) {
    MuscleFields fields;
    // fibres at 30 degrees to the x axis in the rectangle's unit basis
    fields.setFibreDirectionTexture(Texture::constant({std::cos(M_PI / 6), std::sin(M_PI / 6)}),
                                    FibreDirectionEncoding::Signed);
    ShellModel model = makeStripModel(fields);
    // homogeneous deformation x' = F x with stretch 1.2 along x and 0.9 along y
    auto deform = [&](double sx, double sy) {
        Eigen::Matrix3Xd x = model.getReferenceControlPoints();
        x.row(0) *= sx;
        x.row(1) *= sy;
        return x;
    };
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    auto exact = [&](double sx, double sy) { return std::hypot(sx * c, sy * s); };

    std::vector<double> stretches;
    FibreStretchTracker::calcFibreStretches(model, deform(1.2, 0.9), stretches);
    ASSERT_EQ(static_cast<int>(stretches.size()), model.getNumQuadraturePoints());
    for (double l : stretches)
        EXPECT_NEAR(l, exact(1.2, 0.9), 1e-12);

    FibreStretchTracker tracker;
    EXPECT_FALSE(tracker.hasRecord());
    tracker.updateRates(model, deform(1.0, 1.0), 0.01);  // no previous record: rate 0
    EXPECT_EQ(model.getParameters(0).fibreStretchRate_per_s, 0.0);
    tracker.updateRates(model, deform(1.2, 0.9), 0.01);
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q)
        EXPECT_NEAR(model.getParameters(q).fibreStretchRate_per_s, (exact(1.2, 0.9) - 1.0) / 0.01,
                    1e-9);
    EXPECT_NEAR(tracker.getStretches()[0], exact(1.2, 0.9), 1e-12);

    EXPECT_THROW(tracker.updateRates(model, deform(1, 1), 0.0), Error);
    EXPECT_THROW(
        FibreStretchTracker::calcFibreStretches(model, Eigen::Matrix3Xd::Zero(3, 2), stretches),
        Error);
}

TEST(FibreStretchTrackerTest, ForceVelocityUsesTheTrackedRate) {
    MuscleMaterialProperties props;
    props.useForceVelocity = true;
    const MuscleShellMaterial material(props);
    MuscleFields fields;
    fields.setActivation(1.0);
    ShellModel model = makeStripModel(fields);
    FibreStretchTracker tracker;
    tracker.record(model, model.getReferenceControlPoints());
    Eigen::Matrix3Xd x = model.getReferenceControlPoints();
    x.row(0) *= 0.98;  // shortening by 2 % in 10 ms: -2 optimal lengths per second
    tracker.updateRates(model, x, 0.01);
    const ShellMaterialParameters& p = model.getParameters(0);
    EXPECT_NEAR(p.fibreStretchRate_per_s, -2.0, 1e-9);
    const double isometric = 3e5 * ActiveForceLength().calcValue(0.98).value;
    EXPECT_NEAR(material.calcFibreStress(0.98, p).active,
                isometric * ForceVelocity().calcValue(-2.0).value, 1e-6);
}
