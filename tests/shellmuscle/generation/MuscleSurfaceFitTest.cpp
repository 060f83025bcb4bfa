#include <shellmuscle/contact/PlaneContactSurface.h>
#include <shellmuscle/generation/MuscleSurfaceFit.h>
#include <shellmuscle/generation/Polyline.h>

#include <gtest/gtest.h>

#include <memory>

using namespace shellmuscle;

namespace {

constexpr double kTolerance_m = 1e-12;
constexpr double kHeight_m = 5e-3;

// A strap 4 cm long (x) and 2 cm wide (y) at 5 mm over the plate z = 0, its attachment curves
// running across in +y (or -y when `reversed`): the straight path is flat.
struct Strap {
    MuscleBoneSet bones{{{"plate", std::make_shared<PlaneContactSurface>()}}};
    MuscleGeneratorOptions options;
    MuscleResolution resolution = getMuscleResolution(MuscleShape::NarrowToNarrow);
    Eigen::Matrix3Xd origin_G, insertion_G;
    MuscleSegmentDefinition def;
    explicit Strap(bool reversed) {
        const double y0 = reversed ? 0.01 : -0.01;
        Eigen::Matrix3Xd o(3, 2), i(3, 2);
        o << -0.02, -0.02, y0, -y0, kHeight_m, kHeight_m;
        i << 0.02, 0.02, y0, -y0, kHeight_m, kHeight_m;
        origin_G = Polyline::resample(o, 121);
        insertion_G = Polyline::resample(i, 121);
        def.name = "strap";
        def.origin = {"plate", o};
        def.insertion = {"plate", i};
        options.pathPush = MusclePathPush::Gradient;
    }
};

}  // namespace

TEST(MuscleSurfaceFit, EveryKnotSpanAcrossHoldsThreeSamples) {
    const KnotVector knots = KnotVector::openUniform(2, 4);  // spans of 1/4
    EXPECT_EQ(MuscleSurfaceFit::calcNumSamplesAcross(knots, 3), 13);
    EXPECT_EQ(MuscleSurfaceFit::calcNumSamplesAcross(knots, 20), 20);
}

TEST(MuscleSurfaceFit, FitsAFlatPathWithTheNormalAwayFromTheBone) {
    for (const bool reversed : {false, true}) {
        const Strap s(reversed);
        const KnotVector knotsV =
            MuscleSurfaceFit::calcKnotsAcross(s.origin_G, s.insertion_G, s.resolution, s.options);
        // straight attachment curves need no refinement
        EXPECT_EQ(knotsV.getNumBasis(), s.resolution.numControlAcross);
        const int numAcross =
            MuscleSurfaceFit::calcNumSamplesAcross(knotsV, s.resolution.numSamplesAcross);
        const MuscleInitialPath path(s.bones, s.options, s.def, s.origin_G, s.insertion_G,
                                     s.resolution.numSamplesAlong, numAcross, {"plate"});
        const MuscleSurfaceFit fit(s.bones, s.options, s.def.name, path, s.origin_G, s.insertion_G,
                                   knotsV, s.resolution.numControlAlong, {"plate"});
        EXPECT_EQ(fit.isFlipped(), reversed);
        const BSplineSurface& surface = fit.getSurface();
        EXPECT_LT((surface.getControlPoints().row(2).array() - kHeight_m).abs().maxCoeff(),
                  kTolerance_m);
        const SurfaceDerivatives d = surface.calcDerivatives(0.5, 0.5);
        EXPECT_GT(d.xu.cross(d.xv).z(), 0.0) << reversed;
        // the attachment rows are the edges u = 0 and u = 1
        ASSERT_EQ(fit.getOriginControlPoints().size(), static_cast<size_t>(surface.getNumV()));
        for (const int k : fit.getOriginControlPoints())
            EXPECT_NEAR(surface.getControlPoints()(0, k), -0.02, kTolerance_m);
        for (const int k : fit.getInsertionControlPoints())
            EXPECT_NEAR(surface.getControlPoints()(0, k), 0.02, kTolerance_m);
        // the same fit of the path again: the fitted surface, oriented alike
        EXPECT_LT((fit.calcControlPointsThrough(path.getGrid_G()) - surface.getControlPoints())
                      .cwiseAbs()
                      .maxCoeff(),
                  kTolerance_m);
    }
}
