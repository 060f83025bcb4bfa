// MeshLoader: OBJ/STL/PLY written here are read back with the right geometry, topology and unit
// scale; bad files give errors that name the file and the problem.

#include "support/MeshTestUtilities.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/mesh/MassProperties.h>
#include <shellmuscle/bodies/mesh/MeshCheck.h>
#include <shellmuscle/bodies/mesh/MeshLoader.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <gtest/gtest.h>

#include <string>

namespace shellmuscle {
namespace {

using meshtest::TempDir;

// assimp (as packaged by Debian) keeps OBJ/STL coordinates in single precision; our PLY reader
// keeps doubles.
constexpr double kFloatTolerance = 1e-6;    // relative
constexpr double kDoubleTolerance = 1e-12;  // relative, text written with 17 digits

// The loaded mesh must be the same closed surface: same counts, the same volume, and every
// loaded vertex must be one of the original vertices.
void expectSameSurface(const TriangleMesh& original, const TriangleMesh& loaded, double scale,
                       double relTolerance) {
    EXPECT_EQ(loaded.getNumVertices(), original.getNumVertices());
    EXPECT_EQ(loaded.getNumTriangles(), original.getNumTriangles());
    const MeshCheck check = MeshCheck::calc(loaded);
    EXPECT_TRUE(check.isClosedOutwardSurface())
        << ::testing::PrintToString(check.describeProblems());
    const double volume = MeshCheck::calc(original).signedVolume_m3 * scale * scale * scale;
    EXPECT_NEAR(check.signedVolume_m3, volume, relTolerance * 10 * std::abs(volume));
    const double size = scale * (original.vertices_m.rowwise().maxCoeff() -
                                 original.vertices_m.rowwise().minCoeff())
                                    .norm();
    for (int k = 0; k < loaded.getNumVertices(); ++k) {
        const double nearest = ((scale * original.vertices_m).colwise() - loaded.vertices_m.col(k))
                                   .colwise()
                                   .norm()
                                   .minCoeff();
        ASSERT_LE(nearest, relTolerance * size) << "vertex " << k;
    }
}

void expectErrorMentioning(const std::string& path, const MeshLoadOptions& options,
                           const std::string& what) {
    try {
        MeshLoader::load(path, options);
        ADD_FAILURE() << "no error for " << path;
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find(what), std::string::npos) << message;
    }
}

class MeshLoaderTest : public ::testing::Test {
protected:
    void SetUp() override {
        cube = MeshPrimitives::makeBox(Eigen::Vector3d(0.01, 0.02, 0.03), 2);
        sphere = MeshPrimitives::makeIcosphere(0.025, 3);
    }
    TempDir dir;
    TriangleMesh cube, sphere;
};

TEST_F(MeshLoaderTest, ReadsObj) {
    const std::string path = dir.file("cube.obj");
    meshtest::writeObj(path, cube);
    const TriangleMesh loaded = MeshLoader::load(path);
    EXPECT_EQ(loaded.source, path);
    expectSameSurface(cube, loaded, 1.0, kFloatTolerance);
    // OBJ keeps the vertex order and the triangles exactly.
    EXPECT_TRUE(loaded.vertices_m.isApprox(cube.vertices_m, kFloatTolerance));
    EXPECT_EQ(loaded.triangles, cube.triangles);
}

TEST_F(MeshLoaderTest, ReadsObjInMillimetres) {
    const std::string path = dir.file("sphere_mm.obj");
    meshtest::writeObj(path, sphere, 1000.0);
    const TriangleMesh loaded = MeshLoader::load(path, MeshLoadOptions::inMillimetres());
    expectSameSurface(sphere, loaded, 1.0, kFloatTolerance);
    const double radius = loaded.vertices_m.colwise().norm().maxCoeff();
    EXPECT_NEAR(radius, 0.025, 0.025 * kFloatTolerance);
}

TEST_F(MeshLoaderTest, TriangulatesQuadsAndMergesObjGroups) {
    // A unit cube as six quads in two groups: triangulation and welding across groups must give
    // a closed mesh of 8 vertices and 12 triangles.
    const std::string path = dir.file("quads.obj");
    meshtest::writeText(path,
                        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                        "g bottom_and_sides\nf 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\n"
                        "g top_and_rest\nf 3 4 8 7\nf 4 1 5 8\nf 5 6 7 8\n");
    const TriangleMesh loaded = MeshLoader::load(path);
    EXPECT_EQ(loaded.getNumVertices(), 8);
    EXPECT_EQ(loaded.getNumTriangles(), 12);
    const MeshCheck check = MeshCheck::calc(loaded);
    EXPECT_TRUE(check.isClosedOutwardSurface());
    EXPECT_NEAR(check.signedVolume_m3, 1.0, 1e-12);
}

TEST_F(MeshLoaderTest, ReadsAsciiStl) {
    const std::string path = dir.file("sphere_ascii.stl");
    meshtest::writeAsciiStl(path, sphere);
    // STL stores triangle soup: only welding makes it closed again.
    expectSameSurface(sphere, MeshLoader::load(path), 1.0, kFloatTolerance);
}

TEST_F(MeshLoaderTest, ReadsBinaryStlInMillimetres) {
    const std::string path = dir.file("cube_binary.STL");
    meshtest::writeBinaryStl(path, cube, 1000.0);
    expectSameSurface(cube, MeshLoader::load(path, MeshLoadOptions::inMillimetres()), 1.0,
                      kFloatTolerance);
}

TEST_F(MeshLoaderTest, WithoutWeldingStlIsOpen) {
    const std::string path = dir.file("cube_binary.stl");
    meshtest::writeBinaryStl(path, cube);
    MeshLoadOptions options;
    options.weldIdenticalVertices = false;
    const TriangleMesh loaded = MeshLoader::load(path, options);
    const MeshCheck check = MeshCheck::calc(loaded);
    // Whether assimp joins them itself or not, welding must never be needed to get the geometry
    // right, and a soup must be reported if it is still there.
    if (loaded.getNumVertices() > cube.getNumVertices()) {
        EXPECT_GT(check.numDuplicateVertices, 0);
        EXPECT_GT(check.numBoundaryEdges, 0);
    }
}

TEST_F(MeshLoaderTest, ReadsAsciiAndBinaryPly) {
    const std::string ascii = dir.file("sphere.ply"), binary = dir.file("cube_binary.ply");
    meshtest::writeAsciiPly(ascii, sphere);
    // The cube's first coordinate, -0.01f, starts with the byte 0x0a (a line feed): assimp 5.2
    // would shift all binary data by one byte here (assimp issue #5341).
    meshtest::writeBinaryPly(binary, cube);
    const TriangleMesh fromAscii = MeshLoader::load(ascii);
    expectSameSurface(sphere, fromAscii, 1.0, kDoubleTolerance);
    EXPECT_TRUE(fromAscii.vertices_m.isApprox(sphere.vertices_m, kDoubleTolerance));
    expectSameSurface(cube, MeshLoader::load(binary), 1.0, kFloatTolerance);
}

TEST_F(MeshLoaderTest, ReadsPlyVariants) {
    // CRLF line ends, comments, extra vertex properties, a skipped element, quads, big-endian.
    const std::string ascii = dir.file("quads.ply");
    meshtest::writeText(ascii,
                        "ply\r\nformat ascii 1.0\r\ncomment unit cube as quads\r\n"
                        "element vertex 8\r\nproperty float x\r\nproperty float y\r\n"
                        "property float z\r\nproperty float nx\r\n"
                        "element face 6\r\nproperty list uchar int vertex_index\r\n"
                        "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\n"
                        "end_header\r\n"
                        "0 0 0 9\r\n1 0 0 9\r\n1 1 0 9\r\n0 1 0 9\r\n"
                        "0 0 1 9\r\n1 0 1 9\r\n1 1 1 9\r\n0 1 1 9\r\n"
                        "4 0 3 2 1\r\n4 0 1 5 4\r\n4 1 2 6 5\r\n4 2 3 7 6\r\n4 3 0 4 7\r\n"
                        "4 4 5 6 7\r\n0 1\r\n");
    const TriangleMesh quads = MeshLoader::load(ascii);
    EXPECT_EQ(quads.getNumTriangles(), 12);
    EXPECT_NEAR(MeshCheck::calc(quads).signedVolume_m3, 1.0, 1e-14);

    const std::string big = dir.file("tetra_big_endian.ply");
    {
        std::ofstream out(big, std::ios::binary);
        out << "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty double x\n"
               "property double y\nproperty double z\nelement face 4\n"
               "property list uchar uint vertex_indices\nend_header\n";
        auto put = [&out](const void* data, int n) {
            const auto* bytes = static_cast<const unsigned char*>(data);
            for (int i = n - 1; i >= 0; --i)
                out.put(static_cast<char>(bytes[i]));
        };
        const double v[12] = {0, 0, 0, 0.3, 0, 0, 0, 0.3, 0, 0, 0, 0.3};
        for (double x : v)
            put(&x, 8);
        const std::uint32_t f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
        for (const auto& tri : f) {
            out.put(3);
            for (std::uint32_t id : tri)
                put(&id, 4);
        }
    }
    const TriangleMesh tetra = MeshLoader::load(big);
    EXPECT_NEAR(MeshCheck::calc(tetra).signedVolume_m3, 0.027 / 6.0, 1e-16);
    EXPECT_TRUE(MeshCheck::calc(tetra).isClosedOutwardSurface());
}

TEST_F(MeshLoaderTest, PlyWithBadIndexIsAnError) {
    const std::string path = dir.file("bad_index.ply");
    meshtest::writeText(path,
                        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                        "property float y\nproperty float z\nelement face 1\n"
                        "property list uchar int vertex_indices\nend_header\n"
                        "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
    expectErrorMentioning(path, {}, "out of range");
}

TEST_F(MeshLoaderTest, PlyClaimingMoreItemsThanItsBytesIsAnError) {
    // found by fuzz_ply: a count of 5.6e18 vertices ended in std::length_error from reserve
    const std::string path = dir.file("huge_count.ply");
    meshtest::writeText(path,
                        "ply\nformat binary_big_endian 1.0\nelement vertex 5555555555555555554\n"
                        "property double x\nproperty double y\nproperty double z\n"
                        "end_header\n0000");
    expectErrorMentioning(path, {}, "element 'vertex' claims 5555555555555555554 items");
}

TEST_F(MeshLoaderTest, PlyElementWithoutPropertiesHoldsNoData) {
    // found by fuzz_ply: an element with no properties and a count of 7.8e10 hung the reader in
    // an empty loop; such an element takes no bytes, so the mesh after it is read as usual
    const std::string path = dir.file("empty_element.ply");
    meshtest::writeText(path,
                        "ply\nformat ascii 1.0\nelement note 77777777777\nelement vertex 3\n"
                        "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                        "property list uchar int vertex_indices\nend_header\n"
                        "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    const TriangleMesh mesh = MeshLoader::load(path);
    EXPECT_EQ(mesh.vertices_m.cols(), 3);
    EXPECT_EQ(mesh.triangles.cols(), 1);
}

TEST_F(MeshLoaderTest, MassPropertiesOfLoadedMeshScale) {
    const std::string path = dir.file("cube_mm.ply");
    meshtest::writeAsciiPly(path, cube, 1000.0);
    const MassProperties props = MassProperties::calcFromDensity(
        MeshLoader::load(path, MeshLoadOptions::inMillimetres()), 1000.0);
    EXPECT_NEAR(props.getVolume_m3(), 0.02 * 0.04 * 0.06,
                0.02 * 0.04 * 0.06 * 10 * kFloatTolerance);
}

TEST_F(MeshLoaderTest, MissingFileIsAnError) {
    expectErrorMentioning(dir.file("no_such_bone.stl"), {}, "cannot open");
}

TEST_F(MeshLoaderTest, GarbageIsAnError) {
    const std::string path = dir.file("garbage.stl");
    meshtest::writeText(path, "this is not a mesh \x01\x02\x03 at all");
    expectErrorMentioning(path, {}, "cannot parse");
    const std::string ply = dir.file("garbage.ply");
    meshtest::writeText(ply, "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n");
    EXPECT_THROW(MeshLoader::load(ply), Error);
}

TEST_F(MeshLoaderTest, EmptyMeshIsAnError) {
    const std::string path = dir.file("points_only.obj");
    meshtest::writeText(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    try {
        MeshLoader::load(path);
        ADD_FAILURE() << "no error for a mesh without faces";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        const bool saysWhy = message.find("no triangles") != std::string::npos ||
                             message.find("cannot parse") != std::string::npos;
        EXPECT_TRUE(saysWhy) << message;
    }
    const std::string emptyFile = dir.file("empty.stl");
    meshtest::writeText(emptyFile, "");
    EXPECT_THROW(MeshLoader::load(emptyFile), Error);
}

TEST_F(MeshLoaderTest, BadScaleIsAnError) {
    const std::string path = dir.file("cube.obj");
    meshtest::writeObj(path, cube);
    MeshLoadOptions options;
    options.scale_m_per_unit = 0;
    expectErrorMentioning(path, options, "unit scale");
}

TEST_F(MeshLoaderTest, OpenMeshLoadsButFailsTheClosedCheck) {
    TriangleMesh open = cube;
    open.triangles.conservativeResize(3, open.getNumTriangles() - 1);
    const std::string path = dir.file("open.obj");
    meshtest::writeObj(path, open);
    const TriangleMesh loaded = MeshLoader::load(path);
    const MeshCheck check = MeshCheck::calc(loaded);
    EXPECT_EQ(check.numBoundaryEdges, 3);
    try {
        MassProperties::calcFromDensity(loaded, 1000);
        ADD_FAILURE() << "mass properties of an open mesh";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find("3 open boundary edges"), std::string::npos) << message;
    }
}

TEST_F(MeshLoaderTest, NonManifoldMeshLoadsButIsRefusedForDistance) {
    // Two tetrahedra sharing one edge (a "bow tie" of solids): four triangles on that edge.
    const std::string path = dir.file("bow_tie.obj");
    meshtest::writeText(path,
                        "v 0 0 0\nv 0 0 1\nv 1 0 0\nv 0.5 1 0.5\nv -1 0 0\nv -0.5 -1 0.5\n"
                        "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"
                        "f 1 2 5\nf 1 6 2\nf 2 6 5\nf 1 5 6\n");
    const TriangleMesh loaded = MeshLoader::load(path);
    EXPECT_EQ(MeshCheck::calc(loaded).numNonManifoldEdges, 1);
    try {
        MeshSignedDistance query(loaded);
        ADD_FAILURE() << "signed distance of a non-manifold mesh";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find("1 non-manifold edges"), std::string::npos) << message;
    }
}

TEST(MeshLoaderWeld, MergesIdenticalAndDropsUnused) {
    TriangleMesh mesh;
    mesh.vertices_m.resize(3, 5);
    mesh.vertices_m << 0, 1, 0, 1, 7,  //
        0, 0, 1, 0, 7,                 //
        0, 0, 0, 0, 7;
    mesh.triangles.resize(3, 1);
    mesh.triangles << 0, 3, 2;
    MeshLoader::weldIdenticalVertices(mesh);
    ASSERT_EQ(mesh.getNumVertices(), 3);  // vertex 3 == vertex 1, vertex 4 unused
    EXPECT_EQ(mesh.triangles.col(0), Eigen::Vector3i(0, 1, 2));
    EXPECT_EQ(mesh.vertices_m.col(1), Eigen::Vector3d(1, 0, 0));
}

}  // namespace
}  // namespace shellmuscle
