// Tests of the VTK XML PolyData reader: every encoding VTK writes, written here by a small
// writer, read back; malformed files give errors naming the file and the problem; the meshes of
// the shared data folders load.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/VtpReader.h>

#include "support/SharedData.h"

#include <gtest/gtest.h>
#include <zlib.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace shellmuscle {
namespace {

namespace fs = std::filesystem;

// ---- a small VTP writer covering the encodings of VTK's vtkXMLPolyDataWriter --------------

struct Encoding {
    std::string format = "ascii";  // ascii, binary, appended
    bool zlib = false;
    bool uint64Header = false;
    bool appendedBase64 = false;
    bool splitHeader = true;  // base64 header encoded separately from the data (VTK style)
    bool bigEndian = false;
    std::size_t blockSize = 1 << 15;
    std::string pointType = "Float32";
    std::string indexType = "Int32";
    bool leadingZeroOffsets = false;
};

std::string base64(const std::string& bytes) {
    static const char* kAlphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t bits = 0;
        for (std::size_t k = 0; k < 3; ++k)
            bits = (bits << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k)
            out += k <= n ? kAlphabet[(bits >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

template <class T>
void appendValue(std::string& bytes, T v, bool bigEndian) {
    std::string b(sizeof(T), '\0');
    std::memcpy(&b[0], &v, sizeof(T));
    if (bigEndian)
        std::reverse(b.begin(), b.end());
    bytes += b;
}

std::string packValues(const std::vector<double>& values, const std::string& type, bool big) {
    std::string bytes;
    for (double v : values) {
        if (type == "Float32")
            appendValue(bytes, static_cast<float>(v), big);
        else if (type == "Float64")
            appendValue(bytes, v, big);
        else if (type == "Int32")
            appendValue(bytes, static_cast<std::int32_t>(v), big);
        else if (type == "UInt32")
            appendValue(bytes, static_cast<std::uint32_t>(v), big);
        else if (type == "Int64")
            appendValue(bytes, static_cast<std::int64_t>(v), big);
        else if (type == "UInt8")
            appendValue(bytes, static_cast<std::uint8_t>(v), big);
        else
            ADD_FAILURE() << "writer: unknown type " << type;
    }
    return bytes;
}

std::string packHeader(const std::vector<std::uint64_t>& fields, const Encoding& e) {
    std::string bytes;
    for (auto f : fields) {
        if (e.uint64Header)
            appendValue(bytes, f, e.bigEndian);
        else
            appendValue(bytes, static_cast<std::uint32_t>(f), e.bigEndian);
    }
    return bytes;
}

// The header and the payload of one binary array, as they go to the file before encoding.
struct BinaryParts {
    std::string header, payload;
};

BinaryParts makeBinary(const std::string& data, const Encoding& e) {
    if (!e.zlib)
        return {packHeader({data.size()}, e), data};
    std::vector<std::uint64_t> header;
    std::string payload;
    const std::size_t nb = data.empty() ? 0 : (data.size() + e.blockSize - 1) / e.blockSize;
    header.push_back(nb);
    header.push_back(e.blockSize);
    header.push_back(nb == 0 ? 0 : data.size() - (nb - 1) * e.blockSize);
    for (std::size_t b = 0; b < nb; ++b) {
        const std::size_t n = std::min(e.blockSize, data.size() - b * e.blockSize);
        uLongf size = compressBound(static_cast<uLong>(n));
        std::string out(size, '\0');
        EXPECT_EQ(compress(reinterpret_cast<Bytef*>(&out[0]), &size,
                           reinterpret_cast<const Bytef*>(data.data() + b * e.blockSize),
                           static_cast<uLong>(n)),
                  Z_OK);
        out.resize(size);
        header.push_back(out.size());
        payload += out;
    }
    return {packHeader(header, e), payload};
}

struct Cells {
    std::vector<double> connectivity, offsets;
};

class VtpWriter {
public:
    explicit VtpWriter(Encoding e) : m_e(std::move(e)) {}

    std::string write(const std::vector<std::vector<double>>& piecesPoints,
                      const std::vector<Cells>& piecesPolys,
                      const std::vector<Cells>& piecesStrips = {}) {
        std::ostringstream os;
        os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\""
           << (m_e.bigEndian ? "BigEndian" : "LittleEndian") << "\" header_type=\""
           << (m_e.uint64Header ? "UInt64" : "UInt32") << "\"";
        if (m_e.zlib)
            os << " compressor=\"vtkZLibDataCompressor\"";
        os << ">\n  <PolyData>\n";
        for (std::size_t p = 0; p < piecesPoints.size(); ++p) {
            const Cells polys = p < piecesPolys.size() ? piecesPolys[p] : Cells{};
            const Cells strips = p < piecesStrips.size() ? piecesStrips[p] : Cells{};
            os << "    <Piece NumberOfPoints=\"" << piecesPoints[p].size() / 3
               << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\""
               << strips.offsets.size() << "\" NumberOfPolys=\"" << polys.offsets.size() << "\">\n";
            os << "      <PointData Normals=\"Normals\"></PointData>\n";
            os << "      <Points>\n"
               << array(piecesPoints[p], m_e.pointType, "Points", 3) << "      </Points>\n";
            writeCells(os, "Polys", polys);
            writeCells(os, "Strips", strips);
            os << "    </Piece>\n";
        }
        os << "  </PolyData>\n";
        if (m_e.format == "appended")
            os << "  <AppendedData encoding=\"" << (m_e.appendedBase64 ? "base64" : "raw")
               << "\">\n   _" << m_appended << "\n  </AppendedData>\n";
        os << "</VTKFile>\n";
        return os.str();
    }

private:
    void writeCells(std::ostringstream& os, const char* tag, const Cells& cells) {
        if (cells.offsets.empty())
            return;
        std::vector<double> offsets = cells.offsets;
        if (m_e.leadingZeroOffsets)
            offsets.insert(offsets.begin(), 0.0);
        os << "      <" << tag << ">\n"
           << array(cells.connectivity, m_e.indexType, "connectivity", 1)
           << array(offsets, m_e.indexType, "offsets", 1) << "      </" << tag << ">\n";
    }

    std::string array(const std::vector<double>& values, const std::string& type,
                      const std::string& name, int components) {
        std::ostringstream os;
        os << "        <DataArray type=\"" << type << "\" Name=\"" << name
           << "\" NumberOfComponents=\"" << components << "\" NumberOfTuples=\""
           << values.size() / components << "\" format=\"" << m_e.format << "\"";
        if (m_e.format == "ascii") {
            os << ">\n";
            os.precision(17);
            for (double v : values)
                os << " " << v;
            os << "\n        </DataArray>\n";
            return os.str();
        }
        const BinaryParts parts = makeBinary(packValues(values, type, m_e.bigEndian), m_e);
        std::string encoded;
        if (m_e.format == "binary" || m_e.appendedBase64)
            encoded = m_e.splitHeader || m_e.zlib ? base64(parts.header) + base64(parts.payload)
                                                  : base64(parts.header + parts.payload);
        else
            encoded = parts.header + parts.payload;
        if (m_e.format == "binary") {
            os << ">\n          " << encoded << "\n        </DataArray>\n";
        } else {
            os << " offset=\"" << m_appended.size() << "\"/>\n";
            m_appended += encoded;
        }
        return os.str();
    }

    Encoding m_e;
    std::string m_appended;
};

// A unit cube with outward quads (fan-triangulated by the reader into 12 triangles).
std::vector<double> cubePoints() {
    return {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
}
Cells cubeQuads() {
    Cells c;
    c.connectivity = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3};
    c.offsets = {4, 8, 12, 16, 20, 24};
    return c;
}

// Volume by the divergence theorem: +1 for the outward-oriented unit cube.
double calcSignedVolume(const TriangleMesh& mesh) {
    double v = 0;
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        const Eigen::Vector3d a = mesh.vertices_m.col(mesh.triangles(0, t));
        const Eigen::Vector3d b = mesh.vertices_m.col(mesh.triangles(1, t));
        const Eigen::Vector3d c = mesh.vertices_m.col(mesh.triangles(2, t));
        v += a.dot(b.cross(c)) / 6.0;
    }
    return v;
}

class VtpFiles : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("shellmuscle_vtp_" +
                 std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(m_dir, ec);
    }
    std::string save(const std::string& name, const std::string& contents) {
        const fs::path p = m_dir / name;
        std::ofstream(p, std::ios::binary) << contents;
        return p.string();
    }
    // Writes the cube with the given encoding, reads it back and checks it.
    void roundTripCube(const Encoding& e, const std::string& name) {
        SCOPED_TRACE(name);
        const std::string path =
            save(name + ".vtp", VtpWriter(e).write({cubePoints()}, {cubeQuads()}));
        const TriangleMesh mesh = readVtpPolyData(path);
        ASSERT_EQ(mesh.getNumVertices(), 8);
        ASSERT_EQ(mesh.getNumTriangles(), 12);
        EXPECT_EQ(mesh.source, path);
        const auto pts = cubePoints();
        for (int i = 0; i < 8; ++i)
            for (int k = 0; k < 3; ++k)
                EXPECT_EQ(mesh.vertices_m(k, i), pts[3 * i + k]);
        EXPECT_NEAR(calcSignedVolume(mesh), 1.0, 1e-12);
    }
    fs::path m_dir;
};

TEST_F(VtpFiles, AsciiCubeIsFanTriangulatedWithOrientationKept) {
    roundTripCube(Encoding{}, "ascii");
}

TEST_F(VtpFiles, BinaryUncompressedAllHeaderTypesAndTypes) {
    Encoding e;
    e.format = "binary";
    roundTripCube(e, "binary_u32_split");
    e.splitHeader = false;
    roundTripCube(e, "binary_u32_onestream");
    e.uint64Header = true;
    e.pointType = "Float64";
    e.indexType = "Int64";
    roundTripCube(e, "binary_u64_onestream_f64_i64");
    e.splitHeader = true;
    e.indexType = "UInt32";
    roundTripCube(e, "binary_u64_split_uint32");
}

TEST_F(VtpFiles, BinaryZlibSingleAndManyBlocks) {
    Encoding e;
    e.format = "binary";
    e.zlib = true;
    roundTripCube(e, "zlib_u32_one_block");
    e.blockSize = 20;  // 96 bytes of Float32 points: 5 blocks, the last one partial
    roundTripCube(e, "zlib_u32_many_blocks");
    e.uint64Header = true;
    e.pointType = "Float64";
    e.indexType = "Int64";
    roundTripCube(e, "zlib_u64_many_blocks");
    e.blockSize = 16;  // 192 bytes: 12 full blocks, last block size field 16
    roundTripCube(e, "zlib_u64_exact_blocks");
}

TEST_F(VtpFiles, AppendedRawAndBase64WithAndWithoutCompression) {
    Encoding e;
    e.format = "appended";
    roundTripCube(e, "appended_raw");
    e.zlib = true;
    e.blockSize = 24;
    roundTripCube(e, "appended_raw_zlib");
    e.appendedBase64 = true;
    roundTripCube(e, "appended_base64_zlib");
    e.zlib = false;
    e.uint64Header = true;
    e.pointType = "Float64";
    roundTripCube(e, "appended_base64_u64");
    e.splitHeader = false;
    roundTripCube(e, "appended_base64_onestream");
}

TEST_F(VtpFiles, BigEndianAndLeadingZeroOffsets) {
    Encoding e;
    e.format = "binary";
    e.bigEndian = true;
    e.pointType = "Float64";
    roundTripCube(e, "big_endian");
    e.zlib = true;
    e.blockSize = 32;
    roundTripCube(e, "big_endian_zlib");
    Encoding z;
    z.leadingZeroOffsets = true;
    roundTripCube(z, "ascii_leading_zero");
    z.format = "binary";
    roundTripCube(z, "binary_leading_zero");
}

TEST_F(VtpFiles, StripsKeepOneOrientationAndPiecesAreConcatenated) {
    // A strip zig-zagging over a 3 x 2 grid in the z = 0 plane: 4 triangles, all with normal -z.
    const std::vector<double> grid = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0, 2, 1, 0};
    Cells strip;
    strip.connectivity = {0, 1, 2, 3, 4, 5};
    strip.offsets = {6};
    // Second piece: the cube, whose indices must be shifted past the first piece's points.
    const std::string path = save(
        "strips.vtp", VtpWriter(Encoding{})
                          .write({grid, cubePoints()}, {Cells{}, cubeQuads()}, {strip, Cells{}}));
    const TriangleMesh mesh = readVtpPolyData(path);
    ASSERT_EQ(mesh.getNumVertices(), 6 + 8);
    ASSERT_EQ(mesh.getNumTriangles(), 4 + 12);
    int stripTriangles = 0;
    double cubeVolume = 0;
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        const Eigen::Vector3d a = mesh.vertices_m.col(mesh.triangles(0, t));
        const Eigen::Vector3d b = mesh.vertices_m.col(mesh.triangles(1, t));
        const Eigen::Vector3d c = mesh.vertices_m.col(mesh.triangles(2, t));
        if (mesh.triangles.col(t).maxCoeff() < 6) {
            ++stripTriangles;
            EXPECT_LT((b - a).cross(c - a).z(), 0.0) << "strip triangle " << t;
        } else {
            EXPECT_GE(mesh.triangles.col(t).minCoeff(), 6);
            cubeVolume += a.dot(b.cross(c)) / 6.0;
        }
    }
    EXPECT_EQ(stripTriangles, 4);
    EXPECT_NEAR(cubeVolume, 1.0, 1e-12);
}

TEST_F(VtpFiles, ScaleMultipliesEveryPoint) {
    const std::string path =
        save("scaled.vtp", VtpWriter(Encoding{}).write({cubePoints()}, {cubeQuads()}));
    const TriangleMesh mesh = readVtpPolyData(path, 0.001);
    EXPECT_DOUBLE_EQ(mesh.vertices_m.maxCoeff(), 0.001);
    EXPECT_NEAR(calcSignedVolume(mesh), 1e-9, 1e-21);
    EXPECT_THROW(readVtpPolyData(path, 0.0), Error);
    EXPECT_THROW(readVtpPolyData(path, -1.0), Error);
}

// ---- malformed input ------------------------------------------------------------------------

// Expects an Error whose message contains every fragment.
template <class F>
void expectError(F&& f, const std::vector<std::string>& fragments) {
    try {
        f();
        ADD_FAILURE() << "no error thrown; expected one mentioning '" << fragments.front() << "'";
    } catch (const Error& e) {
        const std::string message = e.what();
        for (const auto& fragment : fragments)
            EXPECT_NE(message.find(fragment), std::string::npos)
                << "message '" << message << "' lacks '" << fragment << "'";
    }
}

std::string replaceFirst(std::string s, const std::string& from, const std::string& to) {
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not found";
    if (at != std::string::npos)
        s.replace(at, from.size(), to);
    return s;
}

TEST_F(VtpFiles, MissingFileAndEmptyFile) {
    expectError([&] { readVtpPolyData((m_dir / "absent.vtp").string()); },
                {"absent.vtp", "cannot open"});
    const std::string empty = save("empty.vtp", "");
    expectError([&] { readVtpPolyData(empty); }, {"empty.vtp", "empty"});
}

TEST_F(VtpFiles, BadXmlNamesTheLine) {
    std::string text = VtpWriter(Encoding{}).write({cubePoints()}, {cubeQuads()});
    text = replaceFirst(text, "</Points>", "</Pointz>");
    const std::string path = save("badxml.vtp", text);
    expectError([&] { readVtpPolyData(path); }, {"badxml.vtp:", "not valid XML"});
    expectError([&] { parseVtpPolyData("<VTKFile type=\"UnstructuredGrid\"/>", "ug"); },
                {"ug:1", "expected 'PolyData'"});
}

TEST_F(VtpFiles, BadBase64) {
    Encoding e;
    e.format = "binary";
    std::string text = VtpWriter(e).write({cubePoints()}, {cubeQuads()});
    // Break the first character after the Points DataArray's opening tag.
    const std::size_t at = text.find("format=\"binary\">");
    const std::size_t firstChar = text.find_first_not_of(" \n", text.find('>', at) + 1);
    text[firstChar] = '*';
    expectError([&] { parseVtpPolyData(text, "bad64.vtp"); },
                {"bad64.vtp:", "Points", "invalid base64 character '*'"});
}

TEST_F(VtpFiles, TruncatedAndCorruptCompressedBlocks) {
    Encoding e;
    e.format = "appended";
    e.zlib = true;
    const std::string text = VtpWriter(e).write({cubePoints()}, {cubeQuads()});
    // Cut the appended data in the middle of the first block.
    const std::size_t underscore = text.find('_', text.find("<AppendedData"));
    const std::string truncated =
        text.substr(0, underscore + 30) + "\n</AppendedData>\n</VTKFile>\n";
    expectError([&] { parseVtpPolyData(truncated, "trunc.vtp"); }, {"trunc.vtp:", "Points"});
    // Flip bytes inside the first compressed block (after the 16-byte header): zlib rejects it.
    std::string corrupt = text;
    for (std::size_t k = 0; k < 6; ++k)
        corrupt[underscore + 1 + 16 + 2 + k] ^= 0x5a;
    expectError([&] { parseVtpPolyData(corrupt, "corrupt.vtp"); },
                {"corrupt.vtp:", "compressed block 0 is corrupt or truncated"});

    Encoding b;
    b.format = "binary";
    b.zlib = true;
    std::string inlineText = VtpWriter(b).write({cubePoints()}, {cubeQuads()});
    // Drop the last 8 base64 characters of the Points array.
    const std::size_t close = inlineText.find("</DataArray>");
    const std::size_t lastChar = inlineText.find_last_not_of(" \n", close - 1);
    inlineText.erase(lastChar - 7, 8);
    expectError([&] { parseVtpPolyData(inlineText, "trunc64.vtp"); }, {"trunc64.vtp:", "Points"});
}

TEST_F(VtpFiles, WrongCounts) {
    const std::string good = VtpWriter(Encoding{}).write({cubePoints()}, {cubeQuads()});
    expectError(
        [&] {
            parseVtpPolyData(replaceFirst(good, "NumberOfPoints=\"8\"", "NumberOfPoints=\"9\""),
                             "n9");
        },
        {"n9:", "Points", "24 values, expected 27"});
    expectError(
        [&] {
            parseVtpPolyData(replaceFirst(good, "NumberOfPolys=\"6\"", "NumberOfPolys=\"7\""),
                             "p7");
        },
        {"p7:", "offsets", "6 values, expected 7"});
    // An index beyond the points.
    expectError([&] { parseVtpPolyData(replaceFirst(good, " 0 3 2 1", " 0 3 2 8"), "idx"); },
                {"idx:", "refers to point 8", "has 8 points"});
    // Offsets that go backwards.
    expectError([&] { parseVtpPolyData(replaceFirst(good, " 4 8 12", " 4 2 12"), "back"); },
                {"back:", "smaller than the previous"});
    // A two-vertex polygon.
    expectError([&] { parseVtpPolyData(replaceFirst(good, " 4 8 12", " 2 8 12"), "two"); },
                {"two:", "Polys cell 0 has 2 vertices"});
    // Binary header that disagrees with the array size.
    Encoding e;
    e.format = "appended";
    const std::string appended = VtpWriter(e).write({cubePoints()}, {cubeQuads()});
    expectError(
        [&] {
            parseVtpPolyData(replaceFirst(appended, "NumberOfPoints=\"8\"", "NumberOfPoints=\"7\""),
                             "hdr");
        },
        {"hdr:", "binary header says 96 bytes, expected 84"});
    expectError(
        [&] {
            parseVtpPolyData(
                replaceFirst(good, "NumberOfComponents=\"3\"", "NumberOfComponents=\"2\""), "nc");
        },
        {"nc:", "NumberOfComponents"});
    expectError(
        [&] { parseVtpPolyData(replaceFirst(good, " 0 0 0 1 0 0", " nan 0 0 1 0 0"), "nan"); },
        {"nan:", "point 0 is not finite"});
    expectError(
        [&] { parseVtpPolyData(replaceFirst(good, " 0 0 0 1 0 0", " 0 zero 0 1 0 0"), "tok"); },
        {"tok:", "'zero' is not a valid Float32"});
    expectError(
        [&] { parseVtpPolyData(replaceFirst(good, "type=\"Int32\"", "type=\"Float32\""), "ft"); },
        {"ft:", "must have an integer type"});
    expectError(
        [&] {
            parseVtpPolyData(replaceFirst(good, "type=\"PolyData\"",
                                          "type=\"PolyData\" compressor=\"vtkLZ4DataCompressor\""),
                             "lz4");
        },
        {"lz4:", "unsupported compressor"});
}

// ---- every mesh of the shared data --------------------------------------------------------

TEST(VtpSharedData, EveryVtpFileLoads) {
    const fs::path root = shellmuscle::test::getSharedDataDir();
    SHELLMUSCLE_REQUIRE_SHARED_DATA(root);
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (entry.path().extension() != ".vtp")
            continue;
        SCOPED_TRACE(entry.path().string());
        const TriangleMesh mesh = readVtpPolyData(entry.path().string());
        ++files;
        EXPECT_GT(mesh.getNumVertices(), 100);
        EXPECT_GT(mesh.getNumTriangles(), 100);
        // Each vertex is used by some triangle; extents are those of bones in metres.
        std::vector<bool> used(mesh.getNumVertices(), false);
        for (int t = 0; t < mesh.getNumTriangles(); ++t)
            for (int k = 0; k < 3; ++k) {
                ASSERT_GE(mesh.triangles(k, t), 0);
                ASSERT_LT(mesh.triangles(k, t), mesh.getNumVertices());
                used[mesh.triangles(k, t)] = true;
            }
        EXPECT_GT(std::count(used.begin(), used.end(), true), mesh.getNumVertices() * 9 / 10);
        const Eigen::Vector3d extent =
            mesh.vertices_m.rowwise().maxCoeff() - mesh.vertices_m.rowwise().minCoeff();
        EXPECT_GT(extent.maxCoeff(), 0.02);
        EXPECT_LT(extent.maxCoeff(), 1.0);
        // At least one triangle per announced polygon (some files hold quads and larger polygons).
        std::ifstream in(entry.path());
        std::stringstream ss;
        ss << in.rdbuf();
        const std::string text = ss.str();
        const std::size_t at = text.find("NumberOfPolys=\"");
        ASSERT_NE(at, std::string::npos);
        EXPECT_GE(mesh.getNumTriangles(), std::stoi(text.substr(at + 15)));
    }
    EXPECT_GE(files, 13);
}

}  // namespace
}  // namespace shellmuscle
