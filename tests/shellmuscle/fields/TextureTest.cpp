#include <shellmuscle/Error.h>
#include <shellmuscle/fields/Image.h>
#include <shellmuscle/fields/Texture.h>
#include "support/TempDir.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace shellmuscle;
namespace fs = std::filesystem;

namespace {

class TextureTest : public ::testing::Test {
protected:
    std::string path(const std::string& name) const { return m_dir.file(name); }

    // 2 x 2 gray image: top row 0, 1; bottom row 0.5, 0.25 (exact in 16 bit? no: tested with
    // tolerance)
    static Image gray2x2() {
        Image im;
        im.width = 2;
        im.height = 2;
        im.channels = 1;
        im.data = {0.0f, 1.0f, 0.5f, 0.25f};
        return im;
    }
    test::TempDir m_dir;
};

}  // namespace

TEST_F(TextureTest, PngRoundTripEightAndSixteenBit) {
    Image im;
    im.width = 3;
    im.height = 2;
    im.channels = 3;
    for (int i = 0; i < 18; ++i)
        im.data.push_back(static_cast<float>(i) / 17.0f);
    for (int bits : {8, 16}) {
        const std::string file = path("rgb" + std::to_string(bits) + ".png");
        im.writePng(file, bits);
        const Image back = Image::readPng(file);
        ASSERT_EQ(back.width, 3);
        ASSERT_EQ(back.height, 2);
        ASSERT_EQ(back.channels, 3);
        const double quantum = bits == 8 ? 0.5 / 255 : 0.5 / 65535;
        for (size_t i = 0; i < im.data.size(); ++i)
            EXPECT_NEAR(back.data[i], im.data[i], quantum + 1e-7);
    }
}

TEST_F(TextureTest, OrientationAndBilinearInterpolation) {
    const Texture tex = Texture::fromImage(gray2x2(), "gray");
    // Pixel centres at s, t = 0.25 and 0.75; row 0 (top) is t = 0.25.
    EXPECT_NEAR(tex.sampleScalar(0.25, 0.25), 0.0, 1e-7);
    EXPECT_NEAR(tex.sampleScalar(0.75, 0.25), 1.0, 1e-7);
    EXPECT_NEAR(tex.sampleScalar(0.25, 0.75), 0.5, 1e-7);
    EXPECT_NEAR(tex.sampleScalar(0.75, 0.75), 0.25, 1e-7);
    // Centre of the four pixels: their mean.
    EXPECT_NEAR(tex.sampleScalar(0.5, 0.5), (0.0 + 1.0 + 0.5 + 0.25) / 4, 1e-7);
    // Halfway along the top row.
    EXPECT_NEAR(tex.sampleScalar(0.5, 0.25), 0.5, 1e-7);
    // Clamped to edge pixels outside the centres and outside [0, 1].
    EXPECT_NEAR(tex.sampleScalar(0.0, 0.0), 0.0, 1e-7);
    EXPECT_NEAR(tex.sampleScalar(1.5, -2.0), 1.0, 1e-7);
}

TEST_F(TextureTest, ReadFromPngFile) {
    gray2x2().writePng(path("g.png"), 16);
    const Texture tex = Texture::fromPngFile(path("g.png"));
    EXPECT_EQ(tex.getNumChannels(), 1);
    EXPECT_TRUE(tex.isImage());
    EXPECT_NEAR(tex.sampleScalar(0.75, 0.25), 1.0, 1e-4);
}

TEST_F(TextureTest, FunctionAndConstantTextures) {
    const Texture f = Texture::fromFunction(
        2,
        [](double s, double t, double* v) {
            v[0] = s;
            v[1] = s * t;
        },
        "f");
    double v[2];
    f.sample(0.3, 0.5, v);
    EXPECT_DOUBLE_EQ(v[0], 0.3);
    EXPECT_DOUBLE_EQ(v[1], 0.15);
    const Texture c = Texture::constant({0.7});
    EXPECT_DOUBLE_EQ(c.sampleScalar(0.9, 0.1), 0.7);
}

TEST_F(TextureTest, MissingFileIsAClearError) {
    try {
        Texture::fromPngFile(path("absent.png"));
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("absent.png"), std::string::npos) << e.what();
    }
}

TEST_F(TextureTest, NotAPngIsAClearError) {
    std::ofstream(path("text.png")) << "this is not an image";
    try {
        Texture::fromPngFile(path("text.png"));
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not a PNG"), std::string::npos) << e.what();
    }
}

TEST_F(TextureTest, TruncatedPngIsAClearError) {
    Image im;
    im.width = 64;
    im.height = 64;
    im.channels = 1;
    im.data.assign(64 * 64, 0.5f);
    for (size_t i = 0; i < im.data.size(); ++i)
        im.data[i] = static_cast<float>(i % 7) / 7.0f;
    im.writePng(path("full.png"));
    std::ifstream in(path("full.png"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(path("cut.png"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    EXPECT_THROW(Texture::fromPngFile(path("cut.png")), Error);
}

TEST_F(TextureTest, HeaderClaimingTooManyPixelsIsAClearError) {
    // 69 bytes that claim 1e6 x 1e6 RGBA pixels (valid chunk CRCs): the reader took 16 TB for
    // them before it checked anything (the fuzz input tests/fuzz/regressions/png/)
    const std::string bytes(
        "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52"
        "\x00\x0f\x42\x40\x00\x0f\x42\x40\x08\x06\x00\x00\x00\x5c\x6d\x38"
        "\x7d\x00\x00\x00\x0c\x49\x44\x41\x54\x78\x9c\x63\x60\xa0\x3d\x00"
        "\x00\x00\x64\x00\x01\x86\x64\x3c\x35\x00\x00\x00\x00\x49\x45\x4e"
        "\x44\xae\x42\x60\x82",
        69);
    std::ofstream(path("huge.png"), std::ios::binary) << bytes;
    try {
        Image::readPng(path("huge.png"));
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("1000000 x 1000000 pixels"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find(path("huge.png")), std::string::npos) << e.what();
    }
}

TEST_F(TextureTest, WrongChannelsOrSizeAreClearErrors) {
    const Texture tex = Texture::fromImage(gray2x2(), "gray");
    try {
        tex.requireChannels(3, "fibre direction");
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("fibre direction"), std::string::npos);
    }
    EXPECT_THROW(tex.requireMinimumSize(4, 4, "tendon ratio"), Error);
    EXPECT_NO_THROW(tex.requireMinimumSize(2, 2, "tendon ratio"));
    Image empty;
    EXPECT_THROW(Texture::fromImage(empty, "empty"), Error);
    EXPECT_THROW(Texture::constant({}), Error);
}
