#include <shellmuscle/Error.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/fields/MuscleStrengthProfile.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/MuscleShellMaterial.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace shellmuscle;

namespace {

constexpr double kForce_N = 100;
constexpr double kSigmaMax_Pa = 0.35e6;
// the widths are polylines of 64 chords across straight sections: exact up to round-off
constexpr double kWidthTolerance_m = 1e-12;

MuscleStrengthOptions makeOptions() {
    MuscleStrengthOptions o;
    o.maxIsometricForce_N = kForce_N;
    o.sigmaMax_Pa = kSigmaMax_Pa;
    o.tendonFraction = 0.2;
    o.transitionFraction = 0.1;
    return o;
}

// A flat trapezoid along x: 0.1 m long, width 0.04 m at the origin edge u = 0 and 0.01 m at the
// insertion edge u = 1 (bilinear, so the width is linear in u and the middle fibre is straight).
BSplineSurface makeTrapezoid() {
    BSplineSurface s = makeRectangle(0.1, 1.0, 1, 1);
    Eigen::Matrix3Xd x = s.getControlPoints();
    x.col(s.index(0, 0)) = Eigen::Vector3d(0, -0.02, 0);
    x.col(s.index(0, 1)) = Eigen::Vector3d(0, 0.02, 0);
    x.col(s.index(1, 0)) = Eigen::Vector3d(0.1, -0.005, 0);
    x.col(s.index(1, 1)) = Eigen::Vector3d(0.1, 0.005, 0);
    s.setControlPoints(x);
    return s;
}

}  // namespace

TEST(MuscleStrengthProfileTest, UniformStripCarriesTheForceInEverySection) {
    const BSplineSurface strip = makeRectangle(0.1, 0.02, 2, 2).refine(4, 2);
    const MuscleShellMaterial material;
    const MuscleStrengthProfile p = MuscleStrengthProfile::calc(strip, material, makeOptions());
    EXPECT_NEAR(p.getLength_m(), 0.1, 1e-12);
    ASSERT_EQ(p.getS().size(), 65u);
    // belly: t w = PCSA = F / sigma_max
    EXPECT_NEAR(p.getThickness_m().front(), kForce_N / (0.02 * kSigmaMax_Pa), 1e-12);
    EXPECT_DOUBLE_EQ(p.getTendonRatio().front(), 0.0);
    // tendon at the insertion: fully tendon, t w = F / sigma_t
    EXPECT_DOUBLE_EQ(p.getTendonRatio().back(), 1.0);
    EXPECT_NEAR(p.getThickness_m().back(), kForce_N / (0.02 * p.getTendonStress_Pa()), 1e-15);
    // the tendon's stress at the design strain is the material's
    ShellMaterialParameters tendon;
    tendon.tendonRatio = 1;
    EXPECT_DOUBLE_EQ(p.getTendonStress_Pa(), material.calcFibreStress(1.033, tendon).total);
    EXPECT_GT(p.getTendonStress_Pa(), 10 * kSigmaMax_Pa);
    // blend: smoothstep centred at 80 % of the length from the origin, from 75 % to 85 %
    for (size_t i = 0; i < p.getS().size(); ++i) {
        const double x = std::clamp((p.getS()[i] - 0.75) / 0.1, 0.0, 1.0);
        EXPECT_NEAR(p.getTendonRatio()[i], x * x * (3 - 2 * x), 1e-12) << p.getS()[i];
    }
    EXPECT_DOUBLE_EQ(p.calcTendonRatio(0.74), 0.0);
    EXPECT_DOUBLE_EQ(p.calcTendonRatio(0.86), 1.0);
    // every section carries F at the blended capacity (balance along the sheet)
    for (size_t i = 0; i < p.getS().size(); ++i) {
        const double r = p.getTendonRatio()[i];
        const double capacity_Pa = (1 - r) * kSigmaMax_Pa + r * p.getTendonStress_Pa();
        EXPECT_NEAR(p.getWidth_m()[i], 0.02, kWidthTolerance_m);
        EXPECT_NEAR(p.getThickness_m()[i] * p.getWidth_m()[i] * capacity_Pa, kForce_N, 1e-9);
    }
}

TEST(MuscleStrengthProfileTest, TaperedSheetIsThickerWhereItIsNarrow) {
    const BSplineSurface sheet = makeTrapezoid();
    MuscleStrengthOptions o = makeOptions();
    o.tendonFraction = 0;
    const MuscleStrengthProfile p = MuscleStrengthProfile::calc(sheet, MuscleShellMaterial(), o);
    for (size_t i = 0; i < p.getS().size(); ++i) {
        const double s = p.getS()[i];
        const double width_m = 0.04 + (0.01 - 0.04) * s;
        EXPECT_NEAR(p.getWidth_m()[i], width_m, kWidthTolerance_m);
        EXPECT_DOUBLE_EQ(p.getTendonRatio()[i], 0.0);
        EXPECT_NEAR(p.getThickness_m()[i], kForce_N / (width_m * kSigmaMax_Pa), 1e-12);
    }
    // between samples: linear
    const double s = 0.5 / 64;
    EXPECT_NEAR(p.calcThickness_m(s), 0.5 * (p.getThickness_m()[0] + p.getThickness_m()[1]), 1e-15);
}

TEST(MuscleStrengthProfileTest, ObliqueFibresCountTheWidthAcrossThem) {
    // a parallelogram: sections along y, 0.02 m long; fibres along x_u = (0.1, 0.05), at
    // cos(theta) = 0.1 / |x_u| to the sections' normal
    BSplineSurface sheet = makeRectangle(0.1, 1.0, 1, 1);
    Eigen::Matrix3Xd x = sheet.getControlPoints();
    x.col(sheet.index(0, 0)) = Eigen::Vector3d(0, 0, 0);
    x.col(sheet.index(0, 1)) = Eigen::Vector3d(0, 0.02, 0);
    x.col(sheet.index(1, 0)) = Eigen::Vector3d(0.1, 0.05, 0);
    x.col(sheet.index(1, 1)) = Eigen::Vector3d(0.1, 0.07, 0);
    sheet.setControlPoints(x);
    MuscleStrengthOptions o = makeOptions();
    o.tendonFraction = 0;
    MuscleFields alongU;
    alongU.setFibreDirectionFromEdges(ShellEdge::UMin, ShellEdge::UMax);
    const MuscleStrengthProfile oblique =
        MuscleStrengthProfile::calc(sheet, MuscleShellMaterial(), o, &alongU);
    const MuscleStrengthProfile across =
        MuscleStrengthProfile::calc(sheet, MuscleShellMaterial(), o);
    const double cosTheta = 0.1 / std::hypot(0.1, 0.05);
    for (size_t i = 0; i < oblique.getS().size(); ++i) {
        EXPECT_NEAR(across.getWidth_m()[i], 0.02, kWidthTolerance_m);
        EXPECT_NEAR(oblique.getWidth_m()[i], 0.02 * cosTheta, kWidthTolerance_m);
        EXPECT_NEAR(oblique.getThickness_m()[i], kForce_N / (0.02 * cosTheta * kSigmaMax_Pa),
                    1e-12);
    }
}

TEST(MuscleStrengthProfileTest, MinimumWidthBoundsThicknessAtAPoint) {
    BSplineSurface sheet = makeTrapezoid();
    Eigen::Matrix3Xd x = sheet.getControlPoints();
    x.col(sheet.index(1, 0)) = Eigen::Vector3d(0.1, 0, 0);
    x.col(sheet.index(1, 1)) = Eigen::Vector3d(0.1, 0, 0);
    sheet.setControlPoints(x);
    MuscleStrengthOptions o = makeOptions();
    o.tendonFraction = 0;
    o.minWidth_m = 2e-3;
    const MuscleStrengthProfile p = MuscleStrengthProfile::calc(sheet, MuscleShellMaterial(), o);
    EXPECT_DOUBLE_EQ(p.getWidth_m().back(), 2e-3);
    EXPECT_NEAR(p.getThickness_m().back(), kForce_N / (2e-3 * kSigmaMax_Pa), 1e-12);
}

TEST(MuscleStrengthProfileTest, AppliesThicknessTendonAndSigmaMaxToTheFields) {
    const BSplineSurface strip = makeRectangle(0.1, 0.02, 2, 2).refine(4, 2);
    const MuscleStrengthProfile p =
        MuscleStrengthProfile::calc(strip, MuscleShellMaterial(), makeOptions());
    MuscleFields fields;
    fields.setThickness_m(5e-3);
    fields.setSigmaMax_Pa(1e6);
    p.applyTo(fields);
    for (const double u : {0.0, 0.3, 0.8, 0.9, 1.0})
        for (const double v : {0.0, 0.5, 1.0}) {
            const ShellMaterialParameters q = fields.calcParameters(strip, u, v);
            EXPECT_NEAR(q.thickness_m, p.calcThickness_m(u), 1e-15) << u << " " << v;
            EXPECT_NEAR(q.tendonRatio, p.calcTendonRatio(u), 1e-12) << u << " " << v;
            EXPECT_DOUBLE_EQ(q.sigmaMax_Pa, kSigmaMax_Pa);
        }
}

TEST(MuscleStrengthProfileTest, RejectsOptionsOutOfRange) {
    const BSplineSurface strip = makeRectangle(0.1, 0.02, 2, 2);
    const MuscleShellMaterial material;
    const auto expectThrow = [&](auto change) {
        MuscleStrengthOptions o = makeOptions();
        change(o);
        EXPECT_THROW(MuscleStrengthProfile::calc(strip, material, o), Error);
    };
    expectThrow([](MuscleStrengthOptions& o) { o.maxIsometricForce_N = 0; });
    expectThrow([](MuscleStrengthOptions& o) { o.sigmaMax_Pa = -1; });
    expectThrow([](MuscleStrengthOptions& o) { o.tendonFraction = 0.9; });
    expectThrow([](MuscleStrengthOptions& o) { o.transitionFraction = 0; });
    expectThrow([](MuscleStrengthOptions& o) { o.tendonStrainAtMaxForce = 0; });
    expectThrow([](MuscleStrengthOptions& o) { o.numSamples = 1; });
    expectThrow([](MuscleStrengthOptions& o) { o.minWidth_m = 0; });
}
