#include <shellmuscle/Error.h>
#include <shellmuscle/fields/Image.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/MuscleShellMaterial.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

using namespace shellmuscle;
namespace fs = std::filesystem;

namespace {

constexpr double kTolerance = 1e-12;

// Parameter domain [0, 2] x [1, 3] (not the unit square) to test the normalisation.
BSplineSurface makeShiftedRectangle(double lengthX, double lengthY) {
    const BSplineSurface unit = makeRectangle(lengthX, lengthY, 2, 2).refine(4, 2);
    auto rescale = [](const KnotVector& k, double a, double b) {
        std::vector<double> knots = k.getKnots();
        for (double& x : knots)
            x = a + (b - a) * x;
        return KnotVector(k.getDegree(), knots);
    };
    return BSplineSurface(rescale(unit.getKnotsU(), 0, 2), rescale(unit.getKnotsV(), 1, 3),
                          unit.getControlPoints());
}

Image makeImage(int width, int height, int channels, float value) {
    Image im;
    im.width = width;
    im.height = height;
    im.channels = channels;
    im.data.assign(static_cast<size_t>(width) * height * channels, value);
    return im;
}

template <class F>
void expectErrorMentioning(F&& f, const std::string& text) {
    try {
        f();
        ADD_FAILURE() << "no error; expected one mentioning '" << text << "'";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

}  // namespace

TEST(MuscleFieldsTest, DefaultsWithoutTextures) {
    const BSplineSurface s = makeShiftedRectangle(0.1, 0.02);
    MuscleFields fields;
    fields.setActivation(0.3);
    const ShellMaterialParameters p = fields.calcParameters(s, 1.0, 2.0);
    EXPECT_DOUBLE_EQ(p.thickness_m, 5e-3);
    EXPECT_DOUBLE_EQ(p.sigmaMax_Pa, 3e5);
    EXPECT_DOUBLE_EQ(p.activation, 0.3);
    EXPECT_DOUBLE_EQ(p.tendonRatio, 0.0);
    EXPECT_DOUBLE_EQ(p.extra[MuscleShellMaterial::kParalysisSlot], 0.0);
    // default fibres along u, unit in the reference metric: |A1| = 0.1 / 2 per unit u
    EXPECT_NEAR(p.fibreDirection[0], 1.0 / 0.05, 1e-9);
    EXPECT_NEAR(p.fibreDirection[1], 0.0, kTolerance);
}

TEST(MuscleFieldsTest, TextureCoordinatesFollowTheDocumentedOrientation) {
    const BSplineSurface s = makeShiftedRectangle(0.1, 0.02);
    const Eigen::Vector2d st = MuscleFields::calcTextureCoordinates(s, 0.5, 2.5);
    EXPECT_NEAR(st[0], 0.25, kTolerance);
    EXPECT_NEAR(st[1], 0.75, kTolerance);

    // 4 x 2 image: top row (t = 0, i.e. v = 1) is tendon on the left half only.
    Image im = makeImage(4, 2, 1, 0.0f);
    im.at(0, 0, 0) = 1.0f;
    im.at(1, 0, 0) = 1.0f;
    MuscleFields fields;
    fields.setTendonRatioTexture(Texture::fromImage(im, "tendon"));
    EXPECT_NEAR(fields.calcParameters(s, 0.0, 1.0).tendonRatio, 1.0, 1e-7);  // s = 0, t = 0
    EXPECT_NEAR(fields.calcParameters(s, 2.0, 1.0).tendonRatio, 0.0, 1e-7);  // s = 1, t = 0
    EXPECT_NEAR(fields.calcParameters(s, 0.0, 3.0).tendonRatio, 0.0, 1e-7);  // s = 0, t = 1
    // half-way between pixel centres x = 1 and x = 2 (s = 0.5), top row: bilinear 0.5
    EXPECT_NEAR(fields.calcParameters(s, 1.0, 1.0).tendonRatio, 0.5, 1e-7);
}

TEST(MuscleFieldsTest, ScalarFieldsAreScaledAndStored) {
    const BSplineSurface s = makeShiftedRectangle(0.1, 0.02);
    MuscleFields fields;
    fields.setThicknessTexture(
        Texture::fromFunction(
            1, [](double s, double t, double* v) { v[0] = 1.0 + s + t; }, "thickness"),
        2e-3);
    fields.setSigmaMaxTexture(Texture::constant({0.5}), 4e5);
    fields.setActivationScaleTexture(Texture::fromFunction(
        1, [](double s, double, double* v) { v[0] = s < 0.5 ? 1.0 : 0.25; }, "paralysis"));
    const ShellMaterialParameters a = fields.calcParameters(s, 0.5, 1.5);  // s = .25, t = .25
    EXPECT_NEAR(a.thickness_m, 2e-3 * 1.5, kTolerance);
    EXPECT_NEAR(a.sigmaMax_Pa, 2e5, 1e-9);
    EXPECT_DOUBLE_EQ(a.extra[MuscleShellMaterial::kParalysisSlot], 0.0);
    const ShellMaterialParameters b = fields.calcParameters(s, 1.5, 1.5);
    EXPECT_DOUBLE_EQ(b.extra[MuscleShellMaterial::kParalysisSlot], 0.75);
}

TEST(MuscleFieldsTest, RgbFibreDirectionIsDecodedProjectedAndNormalised) {
    // A sheared flat patch: A1 along x, A2 at 45 degrees, so the unit basis is not orthogonal.
    const BSplineSurface unit = makeRectangle(1.0, 1.0, 2, 2);
    Eigen::Matrix3Xd P = unit.getControlPoints();
    for (int k = 0; k < P.cols(); ++k) {
        const double y = P(1, k);
        P(0, k) += y;  // x = u + v, y = v
        P(0, k) *= 0.2;
        P(1, k) *= 0.2;
    }
    const BSplineSurface sheared(unit.getKnotsU(), unit.getKnotsV(), P);
    // RGB (1, 0.5, 0.9): d = (1, 0, 0.8): along A1/|A1| plus a normal part that is dropped
    MuscleFields fields;
    fields.setFibreDirectionTexture(Texture::constant({1.0, 0.5, 0.9}));
    const SurfaceDerivatives d = sheared.calcDerivatives(0.3, 0.6);
    Eigen::Vector2d f = fields.calcFibreDirection(sheared, 0.3, 0.6);
    Eigen::Vector3d f_G = f[0] * d.xu + f[1] * d.xv;
    EXPECT_NEAR(f_G.norm(), 1.0, kTolerance);
    EXPECT_NEAR(f_G.normalized().dot(d.xu.normalized()), 1.0, kTolerance);
    // signed components (0.5, 0.5) in the unit basis: the bisector of A1 and A2
    fields.setFibreDirectionTexture(Texture::constant({0.5, 0.5}), FibreDirectionEncoding::Signed);
    f = fields.calcFibreDirection(sheared, 0.3, 0.6);
    f_G = f[0] * d.xu + f[1] * d.xv;
    const Eigen::Vector3d bisector = (d.xu.normalized() + d.xv.normalized()).normalized();
    EXPECT_NEAR(f_G.norm(), 1.0, kTolerance);
    EXPECT_NEAR(f_G.dot(bisector), 1.0, kTolerance);
    // unit in the reference metric A_ab
    const double A11 = d.xu.dot(d.xu), A22 = d.xv.dot(d.xv), A12 = d.xu.dot(d.xv);
    EXPECT_NEAR(A11 * f[0] * f[0] + A22 * f[1] * f[1] + 2 * A12 * f[0] * f[1], 1.0, kTolerance);
}

TEST(MuscleFieldsTest, ParametricAndLaplaceDirections) {
    const BSplineSurface s = makeShiftedRectangle(0.1, 0.02);
    MuscleFields fields;
    fields.setFibreDirectionFromEdges(ShellEdge::VMax, ShellEdge::VMin);
    Eigen::Vector2d f = fields.calcFibreDirection(s, 0.7, 2.2);
    EXPECT_NEAR(f[0], 0.0, kTolerance);
    EXPECT_NEAR(f[1], -1.0 / 0.01, 1e-9);  // towards VMin, |A2| = 0.02 / 2
    EXPECT_THROW(fields.setFibreDirectionFromEdges(ShellEdge::UMin, ShellEdge::VMax), Error);

    auto laplace = std::make_shared<LaplaceFibreField>(s, ShellEdge::UMax, ShellEdge::UMin);
    fields.setFibreDirectionField(laplace);
    f = fields.calcFibreDirection(s, 0.7, 2.2);
    EXPECT_NEAR(f[0], -1.0 / 0.05, 1e-8);
    EXPECT_NEAR(f[1], 0.0, 1e-8);
    // a texture wins over the field
    fields.setFibreDirectionTexture(Texture::constant({0.5, 1.0, 0.5}));
    f = fields.calcFibreDirection(s, 0.7, 2.2);
    EXPECT_NEAR(f[0], 0.0, kTolerance);
    EXPECT_NEAR(f[1], 1.0 / 0.01, 1e-9);
}

TEST(MuscleFieldsTest, ApplyToSetsEveryQuadraturePointAndActivationKeepsParalysis) {
    const BSplineSurface s = makeRectangle(0.1, 0.02, 2, 2).refine(4, 2);
    ShellModelOptions options;
    options.bending = false;
    ShellModel model(s, std::make_shared<MuscleShellMaterial>(), ShellMaterialParameters{},
                     options);
    MuscleFields fields;
    fields.setActivation(0.5);
    fields.setTendonRatioTexture(Texture::fromFunction(
        1, [](double s, double, double* v) { v[0] = s; }, "ramp"));
    fields.setActivationScaleTexture(Texture::fromFunction(
        1, [](double, double t, double* v) { v[0] = 1 - t; }, "fade"));
    fields.applyTo(model);
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q) {
        const ShellQuadraturePoint& point = model.getQuadraturePoint(q);
        EXPECT_NEAR(model.getParameters(q).tendonRatio, point.u, kTolerance);
        EXPECT_NEAR(model.getParameters(q).extra[MuscleShellMaterial::kParalysisSlot], point.v,
                    kTolerance);
        EXPECT_DOUBLE_EQ(model.getParameters(q).activation, 0.5);
    }
    MuscleFields::setModelActivation(model, 1.0);
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q) {
        EXPECT_DOUBLE_EQ(model.getParameters(q).activation, 1.0);
        EXPECT_NEAR(model.getParameters(q).extra[MuscleShellMaterial::kParalysisSlot],
                    model.getQuadraturePoint(q).v, kTolerance);
    }
    EXPECT_THROW(MuscleFields::setModelActivation(model, 1.2), Error);

    // a Laplace field from another surface is refused
    MuscleFields other;
    other.setFibreDirectionField(std::make_shared<LaplaceFibreField>(
        makeRectangle(0.2, 0.02, 2, 2).refine(4, 2), ShellEdge::UMin, ShellEdge::UMax));
    expectErrorMentioning([&] { other.applyTo(model); }, "different surface");
}

TEST(MuscleFieldsTest, BadTexturesAreClearErrors) {
    const BSplineSurface s = makeShiftedRectangle(0.1, 0.02);
    MuscleFields fields;
    // missing and unreadable files
    const fs::path dir =
        fs::temp_directory_path() /
        ("shellmuscle_fields_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::create_directories(dir);
    const std::string missing = (dir / "missing.png").string();
    expectErrorMentioning([&] { fields.setTendonRatioTexture(Texture::fromPngFile(missing)); },
                          "missing.png");
    const std::string garbage = (dir / "garbage.png").string();
    std::ofstream(garbage) << "not a png";
    expectErrorMentioning([&] { fields.setTendonRatioTexture(Texture::fromPngFile(garbage)); },
                          "garbage.png");
    fs::remove_all(dir);

    // wrong channels and sizes
    expectErrorMentioning(
        [&] { fields.setTendonRatioTexture(Texture::fromImage(makeImage(4, 4, 3, 0.f), "rgb")); },
        "tendon ratio needs 1 to 2");
    expectErrorMentioning(
        [&] {
            fields.setFibreDirectionTexture(Texture::fromImage(makeImage(4, 4, 1, 0.f), "gray"));
        },
        "needs 3 to 4");
    expectErrorMentioning(
        [&] {
            fields.setActivationScaleTexture(Texture::fromImage(makeImage(1, 8, 1, 1.f), "thin"));
        },
        "1x8 pixels");
    fields.setRequiredImageSize(8, 8);
    expectErrorMentioning(
        [&] { fields.setSigmaMaxTexture(Texture::fromImage(makeImage(8, 4, 1, 1.f), "small")); },
        "must be 8x8");
    fields.setSigmaMaxTexture(Texture::fromImage(makeImage(8, 8, 1, 1.f), "right"), 3e5);
    expectErrorMentioning([&] { fields.setRequiredImageSize(16, 16); }, "must be 16x16");

    // values outside a field's range, reported where they are sampled
    MuscleFields ranges;
    ranges.setTendonRatioTexture(Texture::fromFunction(
        1, [](double s, double, double* v) { v[0] = 2 * s; }, "too much tendon"));
    EXPECT_NO_THROW(ranges.calcParameters(s, 0.2, 2.0));
    expectErrorMentioning([&] { ranges.calcParameters(s, 1.8, 2.0); }, "too much tendon");
    MuscleFields zeroThickness;
    zeroThickness.setThicknessTexture(Texture::constant({0.0}), 1e-3);
    expectErrorMentioning([&] { zeroThickness.calcParameters(s, 1, 2); }, "zero thickness");
    MuscleFields normal;
    normal.setFibreDirectionTexture(Texture::constant({0.5, 0.5, 1.0}));  // d = (0, 0, 1)
    expectErrorMentioning([&] { normal.calcParameters(s, 1, 2); }, "no tangential part");
    // out-of-range set values
    EXPECT_THROW(fields.setThickness_m(0), Error);
    EXPECT_THROW(fields.setSigmaMax_Pa(-1), Error);
    EXPECT_THROW(fields.setActivation(-0.1), Error);
    EXPECT_THROW(fields.setTendonRatio(1.1), Error);
    EXPECT_THROW(fields.setFibreDirectionField(nullptr), Error);
}
