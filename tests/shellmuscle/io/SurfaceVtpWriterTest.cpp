#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/io/SurfaceVtpWriter.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

using namespace shellmuscle;
namespace fs = std::filesystem;

namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

// Numbers inside the DataArray named `name` (or the first Points array for "Points").
std::vector<double> readArray(const std::string& text, const std::string& name) {
    std::string::size_type start;
    if (name == "Points")
        start = text.find("<DataArray", text.find("<Points>"));
    else
        start = text.find("Name=\"" + name + "\"");
    EXPECT_NE(start, std::string::npos) << name;
    const auto open = text.find('>', start) + 1;
    const auto close = text.find("</DataArray>", open);
    std::istringstream in(text.substr(open, close - open));
    std::vector<double> values;
    double x;
    while (in >> x)
        values.push_back(x);
    return values;
}

class SurfaceVtpWriterTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("shellmuscle_vtp_" +
                 std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }
    std::string path(const std::string& name) const { return (m_dir / name).string(); }
    fs::path m_dir;
};

}  // namespace

TEST_F(SurfaceVtpWriterTest, WritesPointsTrianglesAndFields) {
    const BSplineSurface cylinder = makeCylinderPatch(0.03, 0.1, 0.0, M_PI / 2);
    SurfaceVtpWriter writer(cylinder, 5, 4);
    EXPECT_EQ(writer.getNumPoints(), 20);
    EXPECT_EQ(writer.getNumTriangles(), 24);
    writer.addScalarField("u times v", [](double u, double v) { return u * v; });
    writer.addVectorField("position", [&](double u, double v) { return cylinder.calcPoint(u, v); });
    Eigen::Matrix3Xd moved = cylinder.getControlPoints();
    moved.row(2).array() += 0.5;
    writer.write(path("cylinder.vtp"), moved);

    const std::string text = readFile(path("cylinder.vtp"));
    EXPECT_NE(text.find("<VTKFile type=\"PolyData\""), std::string::npos);
    EXPECT_NE(text.find("NumberOfPoints=\"20\""), std::string::npos);
    EXPECT_NE(text.find("NumberOfPolys=\"24\""), std::string::npos);
    const std::vector<double> points = readArray(text, "Points");
    const std::vector<double> uv = readArray(text, "u times v");
    const std::vector<double> position = readArray(text, "position");
    ASSERT_EQ(points.size(), 60u);
    ASSERT_EQ(uv.size(), 20u);
    ASSERT_EQ(position.size(), 60u);
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 5; ++i) {
            const int k = i + 5 * j;
            const Eigen::Vector2d p = writer.getParameters(i, j);
            EXPECT_NEAR(p[0], i / 4.0, 1e-15);
            EXPECT_NEAR(p[1], j / 3.0, 1e-15);
            const Eigen::Vector3d x = cylinder.calcPoint(p[0], p[1]);
            EXPECT_NEAR(points[3 * k + 0], x[0], 1e-10);
            EXPECT_NEAR(points[3 * k + 1], x[1], 1e-10);
            EXPECT_NEAR(points[3 * k + 2], x[2] + 0.5, 1e-10);  // the given control points
            EXPECT_NEAR(position[3 * k + 2], x[2], 1e-9);       // the field's own values
            EXPECT_NEAR(uv[k], p[0] * p[1], 1e-9);
        }
    }
    const std::vector<double> connectivity = readArray(text, "connectivity");
    const std::vector<double> offsets = readArray(text, "offsets");
    ASSERT_EQ(connectivity.size(), 72u);
    ASSERT_EQ(offsets.size(), 24u);
    EXPECT_EQ(offsets.back(), 72);
    for (double c : connectivity)
        EXPECT_TRUE(c >= 0 && c < 20);
    // first triangle follows x_u x x_v (the patch normal points towards the axis)
    auto pointAt = [&](int k) {
        return Eigen::Vector3d(points[3 * k], points[3 * k + 1], points[3 * k + 2]);
    };
    const Eigen::Vector3d a = pointAt(int(connectivity[0])), b = pointAt(int(connectivity[1])),
                          c = pointAt(int(connectivity[2]));
    const SurfaceDerivatives d = cylinder.calcDerivatives(0.1, 0.1);
    EXPECT_GT((b - a).cross(c - a).dot(d.xu.cross(d.xv)), 0.0);
}

TEST_F(SurfaceVtpWriterTest, ErrorsAreClear) {
    const BSplineSurface s = makeRectangle(1, 1, 2, 2);
    EXPECT_THROW(SurfaceVtpWriter(s, 1, 4), Error);
    SurfaceVtpWriter writer(s, 3, 3);
    writer.addScalarField("a", [](double, double) { return 1.0; });
    EXPECT_THROW(writer.addScalarField("a", [](double, double) { return 1.0; }), Error);
    EXPECT_THROW(writer.addScalarField("", [](double, double) { return 1.0; }), Error);
    EXPECT_THROW(writer.write(path("wrong.vtp"), Eigen::Matrix3Xd::Zero(3, 4)), Error);
    EXPECT_THROW(writer.write((m_dir / "no" / "such" / "dir.vtp").string()), Error);
    writer.addScalarField("bad", [](double u, double) { return u > 0.7 ? std::nan("") : 0.0; });
    try {
        writer.write(path("nan.vtp"));
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'bad' is not finite"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path("nan.vtp")));  // nothing half-written
    writer.clearFields();
    writer.addScalarField("name with <&\"> characters", [](double, double) { return 0.0; });
    writer.write(path("escaped.vtp"));
    EXPECT_NE(readFile(path("escaped.vtp")).find("name with &lt;&amp;&quot;&gt; characters"),
              std::string::npos);
}
