// VtpWriter: the .vtp text holds the mesh and fields exactly (parsed back here), collections
// list their files, and bad input is refused with a clear message.

#include "support/MeshTestUtilities.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>
#include <shellmuscle/bodies/mesh/VtpWriter.h>

#include <shellmuscle/bodies/mesh/MeshLoader.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace shellmuscle {
namespace {

// The whitespace-separated numbers of the DataArray whose opening tag contains `attribute`.
std::vector<double> dataArray(const std::string& xml, const std::string& attribute) {
    const size_t tag = xml.find(attribute);
    EXPECT_NE(tag, std::string::npos) << attribute;
    if (tag == std::string::npos)
        return {};
    const size_t begin = xml.find('>', tag) + 1;
    const size_t end = xml.find("</DataArray>", begin);
    std::istringstream in(xml.substr(begin, end - begin));
    std::vector<double> values;
    for (double v; in >> v;)
        values.push_back(v);
    return values;
}

TEST(VtpWriter, WritesMeshAndFieldsExactly) {
    TriangleMesh mesh = MeshPrimitives::makeIcosphere(0.0123456789, 1);
    mesh.source = "deltoid <frame 3> & more -- test";
    const int nv = mesh.getNumVertices(), nt = mesh.getNumTriangles();
    Eigen::VectorXd activation = Eigen::VectorXd::LinSpaced(nv, 0.0, 1.0 / 3.0);
    Eigen::Matrix3Xd fibre = mesh.vertices_m * 7.0;
    Eigen::VectorXd stress = Eigen::VectorXd::LinSpaced(nt, -1e5, 2e5);
    Eigen::Matrix3Xd normals(3, nt);
    for (int t = 0; t < nt; ++t)
        normals.col(t) = meshtest::faceNormal(mesh, t);
    const std::string xml = VtpWriter(mesh)
                                .addPointScalars("activation", activation)
                                .addPointVectors("fibre direction", fibre)
                                .addCellScalars("stress_Pa", stress)
                                .addCellVectors("normal", normals)
                                .toString();
    EXPECT_NE(xml.find("NumberOfPoints=\"" + std::to_string(nv) + "\""), std::string::npos);
    EXPECT_NE(xml.find("NumberOfPolys=\"" + std::to_string(nt) + "\""), std::string::npos);
    EXPECT_NE(xml.find("<PointData Scalars=\"activation\" Vectors=\"fibre direction\">"),
              std::string::npos);
    // The source goes into an XML comment, escaped and without "--".
    const size_t open = xml.find("<!--") + 4, close = xml.find("-->", open);
    const std::string comment = xml.substr(open, close - open);
    EXPECT_NE(comment.find("deltoid &lt;frame 3&gt; &amp; more"), std::string::npos) << comment;
    EXPECT_EQ(comment.find("--"), std::string::npos) << comment;
    // Points: the first array after <Points>.
    const std::vector<double> p = dataArray(xml.substr(xml.find("<Points>")), "Float64");
    ASSERT_EQ(p.size(), 3u * nv);
    for (int k = 0; k < nv; ++k)
        for (int i = 0; i < 3; ++i)
            ASSERT_EQ(p[3 * k + i], mesh.vertices_m(i, k));
    const std::vector<double> connectivity = dataArray(xml, "Name=\"connectivity\"");
    ASSERT_EQ(connectivity.size(), 3u * nt);
    for (int t = 0; t < nt; ++t)
        for (int c = 0; c < 3; ++c)
            ASSERT_EQ(connectivity[3 * t + c], mesh.triangles(c, t));
    const std::vector<double> offsets = dataArray(xml, "Name=\"offsets\"");
    ASSERT_EQ(offsets.size(), size_t(nt));
    EXPECT_EQ(offsets.back(), 3.0 * nt);
    const std::vector<double> a = dataArray(xml, "Name=\"activation\"");
    ASSERT_EQ(a.size(), size_t(nv));
    for (int k = 0; k < nv; ++k)
        ASSERT_EQ(a[k], activation[k]);  // 17 digits: exact round trip
    const std::vector<double> f = dataArray(xml, "Name=\"fibre direction\"");
    ASSERT_EQ(f.size(), 3u * nv);
    EXPECT_EQ(f[5], fibre(2, 1));
    const std::vector<double> s = dataArray(xml, "Name=\"stress_Pa\"");
    ASSERT_EQ(s.size(), size_t(nt));
    EXPECT_EQ(s[7], stress[7]);
    EXPECT_EQ(dataArray(xml, "Name=\"normal\"").size(), 3u * nt);
}

TEST(VtpWriter, WritesFilesAndCollections) {
    meshtest::TempDir dir;
    const TriangleMesh mesh = MeshPrimitives::makeBox(Eigen::Vector3d(1, 1, 1), 1);
    std::vector<std::pair<double, std::string>> frames;
    for (int i = 0; i < 3; ++i) {
        const std::string name = "scapula_" + std::to_string(i) + ".vtp";
        VtpWriter(mesh).write(dir.file(name));
        frames.emplace_back(0.01 * i, name);
    }
    VtpWriter::writeCollection(dir.file("scapula.pvd"), frames);
    std::ifstream in(dir.file("scapula.pvd"));
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("type=\"Collection\""), std::string::npos);
    EXPECT_NE(text.str().find("timestep=\"0.02\" group=\"\" part=\"0\" file=\"scapula_2.vtp\""),
              std::string::npos)
        << text.str();
    std::ifstream vtp(dir.file("scapula_1.vtp"));
    EXPECT_TRUE(vtp.good());
    // round trip through the mesh reader
    const TriangleMesh back = MeshLoader::load(dir.file("scapula_1.vtp"));
    EXPECT_EQ(back.getNumTriangles(), mesh.getNumTriangles());
    EXPECT_THROW(VtpWriter(mesh).write(dir.file("no_such_dir/x.vtp")), Error);
}

TEST(VtpWriter, RejectsBadFields) {
    const TriangleMesh mesh = MeshPrimitives::makeBox(Eigen::Vector3d(1, 1, 1), 1);
    VtpWriter writer(mesh);
    EXPECT_THROW(writer.addPointScalars("a", Eigen::VectorXd::Zero(3)), Error);  // wrong size
    EXPECT_THROW(writer.addCellVectors("n", Eigen::Matrix3Xd::Zero(3, 5)), Error);
    Eigen::VectorXd values = Eigen::VectorXd::Zero(mesh.getNumVertices());
    writer.addPointScalars("a", values);
    EXPECT_THROW(writer.addPointScalars("a", values), Error);  // duplicate
    EXPECT_THROW(writer.addPointScalars("", values), Error);
    values[2] = std::nan("");
    try {
        writer.addPointScalars("b", values);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("entry 2 is not finite"), std::string::npos)
            << e.what();
    }
    TriangleMesh bad = mesh;
    bad.triangles(0, 0) = 100;
    EXPECT_THROW(VtpWriter{bad}, Error);
}

}  // namespace
}  // namespace shellmuscle
