// The embedded default shoulder model: the committed assets are what the generator makes, the
// meshes are valid solids, and the anatomy and the rest posture are plausible.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MeshContactSurfaces.h>
#include <shellmuscle/bodies/model/ModelJson.h>
#include <shellmuscle/bodies/skeleton/ShoulderModel.h>
#include <shellmuscle/bodies/skeleton/StaticEquilibriumSolver.h>
#include "support/DefaultModelGenerator.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

using namespace shellmuscle;
namespace fs = std::filesystem;
using Vec3 = Eigen::Vector3d;

namespace {

constexpr double kFileTolerance = 1e-9;  // numbers in regenerated vs committed files
constexpr double kFrameTolerance = 1e-9;
constexpr double kPi = 3.14159265358979323846;

const fs::path kAssets = fs::path(SHELLMUSCLE_SOURCE_DIR) / "assets" / "default_model";

// A fresh temporary directory, removed at the end of the test.
struct TempDir {
    fs::path path;
    explicit TempDir(const std::string& name) {
        path = fs::temp_directory_path() /
               (name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                "_" + std::to_string(reinterpret_cast<std::uintptr_t>(this)));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

Vec3 vertex(const TriangleMesh& m, int t, int k) {
    return m.vertices_m.col(m.triangles(k, t));
}

// ---- geometry helpers written for the test (independent of the library's mesh code)

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    // Ericson, Real-Time Collision Detection, 5.1.5
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return a + d1 / (d1 - d3) * ab;
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

double distanceToMesh(const Vec3& p, const TriangleMesh& m) {
    double best = 1e9;
    for (int t = 0; t < m.getNumTriangles(); ++t)
        best = std::min(
            best, (p - closestPointOnTriangle(p, vertex(m, t, 0), vertex(m, t, 1), vertex(m, t, 2)))
                      .norm());
    return best;
}

// Generalised winding number: 1 inside a closed outward mesh, 0 outside (Van Oosterom-Strackee
// solid angles).
double windingNumber(const Vec3& p, const TriangleMesh& m) {
    double total = 0;
    for (int t = 0; t < m.getNumTriangles(); ++t) {
        const Vec3 a = vertex(m, t, 0) - p, b = vertex(m, t, 1) - p, c = vertex(m, t, 2) - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double num = a.dot(b.cross(c));
        const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        total += 2 * std::atan2(num, den);
    }
    return total / (4 * kPi);
}

bool isInside(const Vec3& p, const TriangleMesh& m) {
    return windingNumber(p, m) > 0.5;
}

bool segmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                            const Vec3& c) {
    // Moller-Trumbore with the segment parameter in (0, 1)
    const Vec3 d = q - p, e1 = b - a, e2 = c - a;
    const Vec3 h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-18)
        return false;
    const Vec3 s = p - a;
    const double u = s.dot(h) / det;
    if (u <= 0 || u >= 1)
        return false;
    const Vec3 qv = s.cross(e1);
    const double v = d.dot(qv) / det;
    if (v <= 0 || u + v >= 1)
        return false;
    const double t = e2.dot(qv) / det;
    return t > 0 && t < 1;
}

struct MeshReport {
    bool closedAndOriented = true;  // each directed edge once, its reverse once
    bool vertexManifold = true;
    int components = 0;
    int degenerateTriangles = 0;
    int selfIntersections = 0;  // pairs of triangles not sharing an edge that cross
    double volume_m3 = 0;
    double maxDihedral_rad = 0;  // largest angle between the normals of two adjacent faces
};

MeshReport inspectMesh(const TriangleMesh& m) {
    MeshReport r;
    const int nv = m.getNumVertices(), nf = m.getNumTriangles();
    std::map<std::pair<int, int>, int> directed;
    for (int t = 0; t < nf; ++t)
        for (int k = 0; k < 3; ++k)
            if (++directed[{m.triangles(k, t), m.triangles((k + 1) % 3, t)}] != 1)
                r.closedAndOriented = false;
    for (const auto& e : directed)
        if (!directed.count({e.first.second, e.first.first}))
            r.closedAndOriented = false;
    // vertex links are single cycles
    std::vector<std::map<int, int>> link(nv);
    for (int t = 0; t < nf; ++t)
        for (int k = 0; k < 3; ++k)
            link[m.triangles(k, t)][m.triangles((k + 1) % 3, t)] = m.triangles((k + 2) % 3, t);
    for (int v = 0; v < nv; ++v) {
        if (link[v].empty()) {
            r.vertexManifold = false;
            continue;
        }
        int cur = link[v].begin()->first, steps = 0;
        do {
            auto it = link[v].find(cur);
            if (it == link[v].end())
                break;
            cur = it->second;
            ++steps;
        } while (cur != link[v].begin()->first && steps <= static_cast<int>(link[v].size()));
        if (steps != static_cast<int>(link[v].size()))
            r.vertexManifold = false;
    }
    // components
    std::vector<int> parent(nv);
    for (int v = 0; v < nv; ++v)
        parent[v] = v;
    std::function<int(int)> find = [&](int v) {
        return parent[v] == v ? v : parent[v] = find(parent[v]);
    };
    for (int t = 0; t < nf; ++t)
        for (int k = 1; k < 3; ++k)
            parent[find(m.triangles(k, t))] = find(m.triangles(0, t));
    std::set<int> roots;
    for (int v = 0; v < nv; ++v)
        roots.insert(find(v));
    r.components = static_cast<int>(roots.size());
    // volume, degenerate faces, dihedral angles
    std::vector<Vec3> normal(nf);
    for (int t = 0; t < nf; ++t) {
        const Vec3 a = vertex(m, t, 0), b = vertex(m, t, 1), c = vertex(m, t, 2);
        r.volume_m3 += a.dot(b.cross(c)) / 6;
        const Vec3 n = (b - a).cross(c - a);
        if (n.norm() < 1e-12)  // 0.5e-6 mm^2
            ++r.degenerateTriangles;
        normal[t] = n.normalized();
    }
    std::map<std::pair<int, int>, int> edgeFace;
    for (int t = 0; t < nf; ++t)
        for (int k = 0; k < 3; ++k)
            edgeFace[{m.triangles(k, t), m.triangles((k + 1) % 3, t)}] = t;
    for (const auto& e : edgeFace) {
        auto o = edgeFace.find({e.first.second, e.first.first});
        if (o != edgeFace.end())
            r.maxDihedral_rad =
                std::max(r.maxDihedral_rad,
                         std::acos(std::clamp(normal[e.second].dot(normal[o->second]), -1.0, 1.0)));
    }
    // self-intersections: uniform grid over triangle bounding boxes
    Eigen::AlignedBox3d box;
    for (int v = 0; v < nv; ++v)
        box.extend(Vec3(m.vertices_m.col(v)));
    double meanEdge = 0;
    for (int t = 0; t < nf; ++t)
        meanEdge += (vertex(m, t, 1) - vertex(m, t, 0)).norm();
    meanEdge /= nf;
    const double cell = 2 * meanEdge;
    auto cellOf = [&](const Vec3& p) {
        return ((p - box.min()) / cell).array().floor().cast<int>().matrix().eval();
    };
    std::unordered_map<long long, std::vector<int>> grid;
    auto key = [](int i, int j, int k) {
        return (static_cast<long long>(i) * 4096 + j) * 4096 + k;
    };
    for (int t = 0; t < nf; ++t) {
        Eigen::AlignedBox3d tb;
        for (int k = 0; k < 3; ++k)
            tb.extend(vertex(m, t, k));
        const Eigen::Vector3i lo = cellOf(tb.min()), hi = cellOf(tb.max());
        for (int i = lo.x(); i <= hi.x(); ++i)
            for (int j = lo.y(); j <= hi.y(); ++j)
                for (int k = lo.z(); k <= hi.z(); ++k)
                    grid[key(i, j, k)].push_back(t);
    }
    std::set<std::pair<int, int>> tested;
    for (const auto& entry : grid) {
        const std::vector<int>& list = entry.second;
        for (size_t i = 0; i < list.size(); ++i)
            for (size_t j = i + 1; j < list.size(); ++j) {
                const int t1 = std::min(list[i], list[j]), t2 = std::max(list[i], list[j]);
                if (!tested.insert({t1, t2}).second)
                    continue;
                std::array<int, 3> v1, v2;
                for (int k = 0; k < 3; ++k) {
                    v1[k] = m.triangles(k, t1);
                    v2[k] = m.triangles(k, t2);
                }
                int shared = 0;
                for (int a : v1)
                    for (int b : v2)
                        shared += a == b;
                if (shared >= 2)
                    continue;  // neighbours across an edge: covered by the dihedral check
                bool crosses = false;
                for (int pass = 0; pass < 2 && !crosses; ++pass) {
                    const auto& ta = pass == 0 ? v1 : v2;
                    const auto& tb = pass == 0 ? v2 : v1;
                    const int tt = pass == 0 ? t2 : t1;
                    for (int k = 0; k < 3 && !crosses; ++k) {
                        const int p = ta[k], q = ta[(k + 1) % 3];
                        // an edge through the shared vertex touches the other triangle there
                        if (std::find(tb.begin(), tb.end(), p) != tb.end() ||
                            std::find(tb.begin(), tb.end(), q) != tb.end())
                            continue;
                        crosses = segmentCrossesTriangle(m.vertices_m.col(p), m.vertices_m.col(q),
                                                         vertex(m, tt, 0), vertex(m, tt, 1),
                                                         vertex(m, tt, 2));
                    }
                }
                r.selfIntersections += crosses;
            }
    }
    return r;
}

// ---- ISB frames (Wu et al. 2005), written independently of the generator

Eigen::Isometry3d frame(const Vec3& o, const Vec3& x, const Vec3& y, const Vec3& z) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() << x, y, z;
    X.translation() = o;
    return X;
}

void expectSamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const char* what) {
    EXPECT_LT((a.linear() - b.linear()).norm(), kFrameTolerance) << what;
    EXPECT_LT((a.translation() - b.translation()).norm(), kFrameTolerance) << what;
}

class DefaultModel : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_model = new ShoulderModelDescription(loadDefaultShoulderModel());
    }
    static void TearDownTestSuite() {
        delete s_model;
        s_model = nullptr;
    }
    static const ShoulderModelDescription& model() { return *s_model; }
    static const BoneDescription& bone(const char* name) { return s_model->getBone(name); }
    // a landmark of a bone in the thorax frame, rest posture
    static Vec3 inThorax(const char* boneName, const char* landmark) {
        const BoneDescription& b = bone(boneName);
        auto it = b.landmarks_B_m.find(landmark);
        if (it == b.landmarks_B_m.end())
            throw Error(std::string("test: no landmark ") + landmark + " on " + boneName);
        return b.X_TB * it->second;
    }
    static ShoulderModelDescription* s_model;
};
ShoulderModelDescription* DefaultModel::s_model = nullptr;

void compareDescriptions(const ShoulderModelDescription& a, const ShoulderModelDescription& b) {
    auto near = [](double x, double y) { return std::abs(x - y) <= kFileTolerance; };
    auto nearV = [](const Vec3& x, const Vec3& y) {
        return (x - y).cwiseAbs().maxCoeff() <= kFileTolerance;
    };
    EXPECT_EQ(a.name, b.name);
    ASSERT_EQ(a.bones.size(), b.bones.size());
    for (size_t i = 0; i < a.bones.size(); ++i) {
        const BoneDescription &x = a.bones[i], &y = b.bones[i];
        SCOPED_TRACE(x.name);
        EXPECT_EQ(x.name, y.name);
        EXPECT_TRUE(near(x.mass_kg, y.mass_kg));
        EXPECT_TRUE(nearV(x.p_BCom_m, y.p_BCom_m));
        EXPECT_LE((x.I_BCom_kgm2 - y.I_BCom_kgm2).cwiseAbs().maxCoeff(), kFileTolerance);
        EXPECT_LE((x.X_TB.matrix() - y.X_TB.matrix()).cwiseAbs().maxCoeff(), kFileTolerance);
        ASSERT_EQ(x.landmarks_B_m.size(), y.landmarks_B_m.size());
        for (const auto& [name, p] : x.landmarks_B_m) {
            ASSERT_TRUE(y.landmarks_B_m.count(name)) << name;
            EXPECT_TRUE(nearV(p, y.landmarks_B_m.at(name))) << name;
        }
        ASSERT_EQ(x.mesh.getNumVertices(), y.mesh.getNumVertices());
        ASSERT_EQ(x.mesh.getNumTriangles(), y.mesh.getNumTriangles());
        EXPECT_EQ(x.mesh.triangles, y.mesh.triangles);
        EXPECT_LE((x.mesh.vertices_m - y.mesh.vertices_m).cwiseAbs().maxCoeff(), kFileTolerance);
    }
    for (const auto* j : {&a.sternoclavicular, &a.acromioclavicular}) {
        const auto& k = j == &a.sternoclavicular ? b.sternoclavicular : b.acromioclavicular;
        EXPECT_EQ(j->parent, k.parent);
        EXPECT_EQ(j->child, k.child);
        EXPECT_TRUE(nearV(j->p_ParentCentre_m, k.p_ParentCentre_m));
        EXPECT_TRUE(nearV(j->p_ChildCentre_m, k.p_ChildCentre_m));
    }
    ASSERT_EQ(a.ligaments.size(), b.ligaments.size());
    for (size_t i = 0; i < a.ligaments.size(); ++i) {
        const auto &x = a.ligaments[i], &y = b.ligaments[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_TRUE(nearV(x.origin.p_B_m, y.origin.p_B_m));
        EXPECT_TRUE(nearV(x.insertion.p_B_m, y.insertion.p_B_m));
        EXPECT_TRUE(near(x.restLength_m, y.restLength_m));
        EXPECT_TRUE(near(x.stiffness_Npm, y.stiffness_Npm));
        EXPECT_TRUE(near(x.damping_Nspm, y.damping_Nspm));
    }
    EXPECT_TRUE(nearV(a.glenoid.p_ScCentre_m, b.glenoid.p_ScCentre_m));
    EXPECT_TRUE(nearV(a.glenoid.n_ScNormal, b.glenoid.n_ScNormal));
    EXPECT_TRUE(nearV(a.glenoid.e_ScSuperior, b.glenoid.e_ScSuperior));
    EXPECT_TRUE(near(a.glenoid.rimRadiusSuperiorInferior_m, b.glenoid.rimRadiusSuperiorInferior_m));
    EXPECT_TRUE(
        near(a.glenoid.rimRadiusAnteriorPosterior_m, b.glenoid.rimRadiusAnteriorPosterior_m));
    EXPECT_TRUE(nearV(a.humeralHead.p_HCentre_m, b.humeralHead.p_HCentre_m));
    EXPECT_TRUE(near(a.humeralHead.radius_m, b.humeralHead.radius_m));
    EXPECT_TRUE(nearV(a.elbow.p_HCentre_m, b.elbow.p_HCentre_m));
    EXPECT_TRUE(nearV(a.elbow.p_ForearmCentre_m, b.elbow.p_ForearmCentre_m));
    EXPECT_TRUE(nearV(a.elbow.axis_H, b.elbow.axis_H));
    EXPECT_TRUE(near(a.elbow.flexion_rad, b.elbow.flexion_rad));
    EXPECT_TRUE(nearV(a.elbow.p_ForearmHand_m, b.elbow.p_ForearmHand_m));
    ASSERT_EQ(a.scapulothoracic.p_ScPoints_m.size(), b.scapulothoracic.p_ScPoints_m.size());
    for (size_t i = 0; i < a.scapulothoracic.p_ScPoints_m.size(); ++i)
        EXPECT_TRUE(nearV(a.scapulothoracic.p_ScPoints_m[i], b.scapulothoracic.p_ScPoints_m[i]));
    EXPECT_EQ(a.musclePaths.size(), b.musclePaths.size());
    EXPECT_EQ(a.warnings, b.warnings);
}

// The generated files of a model directory; muscles.json (the hand-written muscle attachment
// definitions, read by MuscleDefinitionFile) sits beside them but is not the generator's output.
std::set<std::string> modelFiles(const fs::path& dir) {
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string ext = e.path().extension().string();
        const std::string name = e.path().filename().string();
        if ((ext == ".obj" || ext == ".json") && name != "muscles.json")
            files.insert(name);
    }
    return files;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

TEST(DefaultModelAssets, RegeneratedAssetsMatchTheCommittedOnes) {
    ASSERT_TRUE(fs::exists(kAssets / "model.json")) << kAssets;
    TempDir tmp("shellmuscle_default_model");
    // what DefaultModelGenerator::writeAssets does, keeping the description to compare with
    const ShoulderModelDescription generated = DefaultModelGenerator().calcDescription();
    ModelJson::writeModelDirectory(generated, tmp.path.string());
    EXPECT_EQ(modelFiles(tmp.path), modelFiles(kAssets));
    const ShoulderModelDescription fresh = ModelJson::read((tmp.path / "model.json").string());
    const ShoulderModelDescription committed = ModelJson::read((kAssets / "model.json").string());
    compareDescriptions(fresh, committed);
    // and the in-memory description agrees with the files up to their 0.1 nm rounding
    for (const BoneDescription& b : generated.bones)
        EXPECT_LE(
            (b.mesh.vertices_m - committed.getBone(b.name).mesh.vertices_m).cwiseAbs().maxCoeff(),
            1e-10)
            << b.name;
}

TEST_F(DefaultModel, HasTheFiveBonesWithSmallValidMeshes) {
    const char* names[] = {bone::kThorax, bone::kClavicle, bone::kScapula, bone::kHumerus,
                           bone::kForearm};
    ASSERT_EQ(model().bones.size(), 5u);
    for (const char* name : names) {
        SCOPED_TRACE(name);
        const TriangleMesh& mesh = bone(name).mesh;
        EXPECT_GT(mesh.getNumTriangles(), 1000);
        EXPECT_LE(mesh.getNumTriangles(), 6000);  // "a few thousand at most"
        EXPECT_LT(fs::file_size(kAssets / (std::string(name) + ".obj")), 1u << 20);
        const MeshReport r = inspectMesh(mesh);
        EXPECT_TRUE(r.closedAndOriented);
        EXPECT_TRUE(r.vertexManifold);
        EXPECT_EQ(r.components, 1);
        EXPECT_EQ(r.degenerateTriangles, 0);
        EXPECT_EQ(r.selfIntersections, 0);
        EXPECT_GT(r.volume_m3, 0);          // outward orientation
        EXPECT_LT(r.maxDihedral_rad, 2.4);  // no folded-over faces
    }
}

TEST_F(DefaultModel, FramesAreTheIsbFramesOfTheLandmarks) {
    // thorax: origin IJ, Y from mid(PX, T8) to mid(IJ, C7), Z normal to IJ-C7-mid(PX,T8), right
    const Vec3 IJ = inThorax(bone::kThorax, "IJ"), C7 = inThorax(bone::kThorax, "C7"),
               PX = inThorax(bone::kThorax, "PX"), T8 = inThorax(bone::kThorax, "T8");
    {
        const Vec3 y = (0.5 * (IJ + C7) - 0.5 * (PX + T8)).normalized();
        const Vec3 z = (C7 - IJ).cross(0.5 * (PX + T8) - IJ).normalized();
        expectSamePose(frame(IJ, y.cross(z), y, z), Eigen::Isometry3d::Identity(), "thorax");
    }
    // clavicle: origin SC, Z to AC, X perpendicular to Z and the thorax's Y, forward
    {
        const Vec3 SC = inThorax(bone::kClavicle, "SC"), AC = inThorax(bone::kClavicle, "AC");
        const Vec3 z = (AC - SC).normalized();
        const Vec3 x = Vec3::UnitY().cross(z).normalized();
        expectSamePose(frame(SC, x, z.cross(x), z), bone(bone::kClavicle).X_TB, "clavicle");
    }
    // scapula: origin AA, Z from TS to AA, X normal to AI-AA-TS, forward
    {
        const Vec3 AA = inThorax(bone::kScapula, "AA"), TS = inThorax(bone::kScapula, "TS"),
                   AI = inThorax(bone::kScapula, "AI");
        const Vec3 z = (AA - TS).normalized();
        Vec3 x = (AA - AI).cross(TS - AI).normalized();
        if (x.x() < 0)
            x = -x;
        expectSamePose(frame(AA, x, z.cross(x), z), bone(bone::kScapula).X_TB, "scapula");
    }
    // humerus: origin GH, Y from mid(EL, EM) to GH, X normal to EL-EM-GH, forward
    const Vec3 GH = inThorax(bone::kHumerus, "GH"), EM = inThorax(bone::kHumerus, "EM"),
               EL = inThorax(bone::kHumerus, "EL");
    {
        const Vec3 y = (GH - 0.5 * (EM + EL)).normalized();
        Vec3 x = (EL - GH).cross(EM - GH).normalized();
        if (x.x() < 0)
            x = -x;
        expectSamePose(frame(GH, x, y, x.cross(y)), bone(bone::kHumerus).X_TB, "humerus");
    }
    // forearm: ISB axes (Y from US to mid(EL, EM), X normal to US-RS-mid, forward), origin at
    // the elbow centre
    {
        const Vec3 US = inThorax(bone::kForearm, "US"), RS = inThorax(bone::kForearm, "RS");
        const Vec3 mid = 0.5 * (EM + EL);
        const Vec3 y = (mid - US).normalized();
        Vec3 x = (RS - US).cross(mid - US).normalized();
        if (x.x() < 0)
            x = -x;
        const Vec3 origin = bone(bone::kHumerus).X_TB * model().elbow.p_HCentre_m;
        expectSamePose(frame(origin, x, y, x.cross(y)), bone(bone::kForearm).X_TB, "forearm");
    }
}

TEST_F(DefaultModel, JointCentresCoincideInTheRestPosture) {
    auto pose = [&](const std::string& name) { return model().getBone(name).X_TB; };
    for (const BallJointDescription* j : {&model().sternoclavicular, &model().acromioclavicular}) {
        const Vec3 a = pose(j->parent) * j->p_ParentCentre_m;
        const Vec3 b = pose(j->child) * j->p_ChildCentre_m;
        EXPECT_LT((a - b).norm(), 1e-9) << j->name;
    }
    EXPECT_EQ(model().sternoclavicular.parent, bone::kThorax);
    EXPECT_EQ(model().sternoclavicular.child, bone::kClavicle);
    EXPECT_EQ(model().acromioclavicular.parent, bone::kClavicle);
    EXPECT_EQ(model().acromioclavicular.child, bone::kScapula);
    // the joint centres are the landmarks SC (clavicle) and AC (clavicle and scapula)
    EXPECT_LT((inThorax(bone::kClavicle, "SC") -
               pose(bone::kThorax) * model().sternoclavicular.p_ParentCentre_m)
                  .norm(),
              1e-9);
    EXPECT_LT((inThorax(bone::kClavicle, "AC") - inThorax(bone::kScapula, "AC")).norm(), 1e-9);
    // GH: head centre on the humerus, the scapula's GH landmark, and H's origin
    const Vec3 headCentre = pose(bone::kHumerus) * model().humeralHead.p_HCentre_m;
    EXPECT_LT((headCentre - inThorax(bone::kScapula, "GH")).norm(), 1e-9);
    EXPECT_LT((headCentre - inThorax(bone::kHumerus, "GH")).norm(), 1e-9);
    // elbow
    EXPECT_LT((pose(bone::kHumerus) * model().elbow.p_HCentre_m -
               pose(bone::kForearm) * model().elbow.p_ForearmCentre_m)
                  .norm(),
              1e-9);
}

TEST_F(DefaultModel, DimensionsAreWithinAdultMaleRanges) {
    // clavicle SC-AC 140-160 mm (about 150 mm in adult males)
    const double clavicle =
        (inThorax(bone::kClavicle, "SC") - inThorax(bone::kClavicle, "AC")).norm();
    EXPECT_NEAR(clavicle, 0.150, 0.010);
    // scapula: TS-AA about 100-125 mm, TS-AI 105-130 mm, height AS-AI 150-180 mm
    const Vec3 AA = inThorax(bone::kScapula, "AA"), TS = inThorax(bone::kScapula, "TS"),
               AI = inThorax(bone::kScapula, "AI"), AS = inThorax(bone::kScapula, "AS");
    EXPECT_GT((AA - TS).norm(), 0.100);
    EXPECT_LT((AA - TS).norm(), 0.125);
    EXPECT_GT((AI - TS).norm(), 0.105);
    EXPECT_LT((AI - TS).norm(), 0.130);
    EXPECT_GT((AS - AI).norm(), 0.150);
    EXPECT_LT((AS - AI).norm(), 0.180);
    // glenoid about 38 x 28 mm; humeral head radius 22-26 mm
    EXPECT_NEAR(2 * model().glenoid.rimRadiusSuperiorInferior_m, 0.038, 0.004);
    EXPECT_NEAR(2 * model().glenoid.rimRadiusAnteriorPosterior_m, 0.028, 0.004);
    EXPECT_GT(model().humeralHead.radius_m, 0.022);
    EXPECT_LT(model().humeralHead.radius_m, 0.026);
    // humerus: GH to the epicondyles 270-310 mm, epicondylar width 55-70 mm, bone length
    // (extent of the mesh along its long axis) 310-345 mm
    const Vec3 GH = inThorax(bone::kHumerus, "GH"), EM = inThorax(bone::kHumerus, "EM"),
               EL = inThorax(bone::kHumerus, "EL");
    EXPECT_GT((GH - 0.5 * (EM + EL)).norm(), 0.270);
    EXPECT_LT((GH - 0.5 * (EM + EL)).norm(), 0.310);
    EXPECT_GT((EM - EL).norm(), 0.055);
    EXPECT_LT((EM - EL).norm(), 0.070);
    const Eigen::RowVectorXd hy = bone(bone::kHumerus).mesh.vertices_m.row(1);
    EXPECT_GT(hy.maxCoeff() - hy.minCoeff(), 0.310);
    EXPECT_LT(hy.maxCoeff() - hy.minCoeff(), 0.345);
    // forearm and hand: elbow centre to fingertip 430-480 mm; wrist (bistyloid) 50-65 mm
    const Eigen::RowVectorXd fy = bone(bone::kForearm).mesh.vertices_m.row(1);
    EXPECT_GT(-fy.minCoeff(), 0.430);
    EXPECT_LT(-fy.minCoeff(), 0.480);
    const double wrist = (inThorax(bone::kForearm, "US") - inThorax(bone::kForearm, "RS")).norm();
    EXPECT_GT(wrist, 0.050);
    EXPECT_LT(wrist, 0.065);
    // biacromial breadth (2 x AA's distance from the midline) 360-420 mm
    EXPECT_GT(2 * AA.z(), 0.360);
    EXPECT_LT(2 * AA.z(), 0.420);
    // thorax: jugular notch to xiphoid 160-210 mm; TS 60-100 mm from the spine's midline
    EXPECT_GT((inThorax(bone::kThorax, "IJ") - inThorax(bone::kThorax, "PX")).norm(), 0.160);
    EXPECT_LT((inThorax(bone::kThorax, "IJ") - inThorax(bone::kThorax, "PX")).norm(), 0.210);
    EXPECT_GT(TS.z(), 0.060);
    EXPECT_LT(TS.z(), 0.100);
}

TEST_F(DefaultModel, RestPostureMatchesTheLiteratureAngles) {
    // scapula relative to the thorax, ISB YXZ: about 35 deg internal rotation, small upward
    // rotation, about 10 deg anterior tilt (Struyf et al. 2011)
    const Eigen::Matrix3d R = bone(bone::kScapula).X_TB.linear();
    const Eigen::Vector3d angles = R.eulerAngles(1, 0, 2);  // about Y, X', Z''
    EXPECT_NEAR(angles[0] * 180 / kPi, 35, 2);
    EXPECT_NEAR(-angles[1] * 180 / kPi, 5, 2);
    EXPECT_NEAR(-angles[2] * 180 / kPi, 10, 2);
    // humerus hangs along the thorax's vertical axis
    EXPECT_GT(bone(bone::kHumerus).X_TB.linear().col(1).y(), std::cos(5 * kPi / 180));
    // AC lies lateral and posterior of SC, a little higher
    const Vec3 d = inThorax(bone::kClavicle, "AC") - inThorax(bone::kClavicle, "SC");
    EXPECT_GT(d.z(), 0.12);
    EXPECT_LT(d.x(), 0);
    EXPECT_GT(d.y(), 0);
}

TEST_F(DefaultModel, SurfaceLandmarksLieOnTheirBones) {
    const std::map<std::string, std::vector<std::string>> surface = {
        {bone::kThorax, {"IJ", "PX", "C7", "T8"}},
        {bone::kClavicle, {"SC", "AC", "ConoidTubercle"}},
        {bone::kScapula, {"AA", "TS", "AI", "PC", "AS", "GC"}},
        {bone::kHumerus, {"EM", "EL"}},
        {bone::kForearm, {"US", "RS"}}};
    for (const auto& [boneName, names] : surface) {
        const BoneDescription& b = model().getBone(boneName);
        for (const std::string& n : names) {
            ASSERT_TRUE(b.landmarks_B_m.count(n)) << boneName << " " << n;
            EXPECT_LT(distanceToMesh(b.landmarks_B_m.at(n), b.mesh), 0.004) << boneName << " " << n;
        }
    }
    // AC is on both bones of its joint
    EXPECT_LT(
        distanceToMesh(bone(bone::kScapula).landmarks_B_m.at("AC"), bone(bone::kScapula).mesh),
        0.004);
}

TEST_F(DefaultModel, ScapulothoracicContactPointsTouchTheThorax) {
    const BoneDescription& scapula = bone(bone::kScapula);
    const BoneDescription& thorax = bone(bone::kThorax);
    ASSERT_GE(model().scapulothoracic.p_ScPoints_m.size(), 6u);
    for (const Vec3& p_Sc : model().scapulothoracic.p_ScPoints_m) {
        const Vec3 p_T = scapula.X_TB * p_Sc;
        const double d = distanceToMesh(p_T, thorax.mesh);
        EXPECT_FALSE(isInside(p_T, thorax.mesh));
        EXPECT_LT(d, 0.004) << p_Sc.transpose();
        // on the scapula's anterior surface
        EXPECT_LT(distanceToMesh(p_Sc, scapula.mesh), 0.0015) << p_Sc.transpose();
    }
}

TEST_F(DefaultModel, GlenoidFacesLateralAnteriorAndFitsTheHead) {
    const BoneDescription& scapula = bone(bone::kScapula);
    const GlenoidDescription& g = model().glenoid;
    const Vec3 n_T = scapula.X_TB.linear() * g.n_ScNormal;
    EXPECT_GT(n_T.z(), 0.7);  // lateral
    EXPECT_GT(n_T.x(), 0.2);  // anterior
    EXPECT_LT(n_T.x(), 0.7);
    EXPECT_GT((scapula.X_TB.linear() * g.e_ScSuperior).y(), 0.9);
    EXPECT_NEAR(g.n_ScNormal.dot(g.e_ScSuperior), 0, 1e-12);
    // the head sits on the glenoid centre along its normal, just clear of the bony face
    const Vec3 GH_Sc = scapula.landmarks_B_m.at("GH");
    const Vec3 d = GH_Sc - g.p_ScCentre_m;
    const double R = model().humeralHead.radius_m;
    EXPECT_GT(d.norm() - R, 0.0);
    EXPECT_LT(d.norm() - R, 0.003);
    EXPECT_GT(d.normalized().dot(g.n_ScNormal), std::cos(kPi / 180));
    EXPECT_GT(R, g.rimRadiusSuperiorInferior_m);
    // no part of the scapula inside the head sphere; the glenoid face within a few mm of it
    double closest = 1e9;
    int nearFace = 0;
    for (int i = 0; i < scapula.mesh.getNumVertices(); ++i) {
        const Vec3 p = scapula.mesh.vertices_m.col(i);
        const double gap = (p - GH_Sc).norm() - R;
        closest = std::min(closest, gap);
        const Vec3 q = p - g.p_ScCentre_m;
        const double h = q.dot(g.n_ScNormal);
        const Vec3 inPlane = q - h * g.n_ScNormal;
        const double u = inPlane.dot(g.e_ScSuperior) / g.rimRadiusSuperiorInferior_m;
        const double v =
            inPlane.dot(g.n_ScNormal.cross(g.e_ScSuperior)) / g.rimRadiusAnteriorPosterior_m;
        if (u * u + v * v < 0.5 && h > -0.002 && gap < 0.01) {
            ++nearFace;
            EXPECT_LT(gap, 0.004);
        }
    }
    EXPECT_GT(closest, 0.0005);
    EXPECT_GT(nearFace, 10);
}

TEST_F(DefaultModel, BonesDoNotInterpenetrateAwayFromTheirJoints) {
    struct Pair {
        const char* a;
        const char* b;
        Vec3 joint_T;
        double exclusionRadius_m;
    };
    const Vec3 none(1e3, 1e3, 1e3);
    const Vec3 SC = inThorax(bone::kClavicle, "SC"), AC = inThorax(bone::kClavicle, "AC");
    const Vec3 elbow = bone(bone::kHumerus).X_TB * model().elbow.p_HCentre_m;
    const Pair pairs[] = {{bone::kScapula, bone::kThorax, none, 0},
                          {bone::kHumerus, bone::kThorax, none, 0},
                          {bone::kForearm, bone::kThorax, none, 0},
                          {bone::kClavicle, bone::kThorax, SC, 0.03},
                          {bone::kClavicle, bone::kScapula, AC, 0.02},
                          {bone::kHumerus, bone::kScapula, none, 0},
                          {bone::kHumerus, bone::kClavicle, none, 0},
                          {bone::kForearm, bone::kHumerus, elbow, 0.035}};
    for (const Pair& pr : pairs) {
        const BoneDescription& A = bone(pr.a);
        const BoneDescription& B = bone(pr.b);
        const Eigen::Isometry3d X_BA = B.X_TB.inverse() * A.X_TB;
        Eigen::AlignedBox3d boxB;
        for (int i = 0; i < B.mesh.getNumVertices(); ++i)
            boxB.extend(Vec3(B.mesh.vertices_m.col(i)));
        int inside = 0;
        std::string where;
        for (int i = 0; i < A.mesh.getNumVertices(); ++i) {
            const Vec3 p_A = A.mesh.vertices_m.col(i);
            if ((A.X_TB * p_A - pr.joint_T).norm() < pr.exclusionRadius_m)
                continue;
            const Vec3 p_B = X_BA * p_A;
            if (boxB.contains(p_B) && isInside(p_B, B.mesh)) {
                if (++inside <= 3)
                    where += " (" + std::to_string(p_A.x()) + ", " + std::to_string(p_A.y()) +
                             ", " + std::to_string(p_A.z()) + ") depth " +
                             std::to_string(distanceToMesh(p_B, B.mesh)) + ";";
            }
        }
        EXPECT_EQ(inside, 0) << pr.a << " vertices inside " << pr.b << ", e.g. at (in " << pr.a
                             << ", m)" << where;
    }
}

TEST_F(DefaultModel, SegmentInertiasFollowDeLeva) {
    const double M = DefaultModelGenerator::kBodyMass_kg;
    const BoneDescription& h = bone(bone::kHumerus);
    EXPECT_NEAR(h.mass_kg, 0.0271 * M, 1e-12);
    const Vec3 elbow = model().elbow.p_HCentre_m;
    EXPECT_LT((h.p_BCom_m - 0.5772 * elbow).norm(), 1e-12);
    const BoneDescription& f = bone(bone::kForearm);
    EXPECT_NEAR(f.mass_kg, (0.0162 + 0.0061) * M, 1e-12);
    EXPECT_NEAR(bone(bone::kClavicle).mass_kg, 0.16, 1e-12);
    EXPECT_NEAR(bone(bone::kScapula).mass_kg, 0.70, 1e-12);
    for (const BoneDescription& b : model().bones) {
        SCOPED_TRACE(b.name);
        EXPECT_GT(b.mass_kg, 0);
        EXPECT_LT((b.I_BCom_kgm2 - b.I_BCom_kgm2.transpose()).norm(), 1e-15);
        const Eigen::Vector3d e =
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(b.I_BCom_kgm2).eigenvalues();
        EXPECT_GT(e.minCoeff(), 0);
        EXPECT_LE(e[2], e[0] + e[1] + 1e-15);  // triangle inequality of principal moments
    }
    // the humerus about its long axis: m (0.158 L)^2
    const double L = elbow.norm();
    EXPECT_NEAR(elbow.normalized().dot(h.I_BCom_kgm2 * elbow.normalized()),
                h.mass_kg * std::pow(0.158 * L, 2), 1e-12);
    // the COM of the forearm-and-hand segment lies between the elbow and the hand
    EXPECT_LT(f.p_BCom_m.y(), 0);
    EXPECT_GT(f.p_BCom_m.y(), model().elbow.p_ForearmHand_m.y());
    // the scapula's COM lies within the bone's bounding box
    Eigen::AlignedBox3d box;
    for (int i = 0; i < bone(bone::kScapula).mesh.getNumVertices(); ++i)
        box.extend(Vec3(bone(bone::kScapula).mesh.vertices_m.col(i)));
    EXPECT_TRUE(box.contains(bone(bone::kScapula).p_BCom_m));
}

TEST_F(DefaultModel, CoracoclavicularLigamentsAreJustTautAtRest) {
    ASSERT_EQ(model().ligaments.size(), 2u);
    for (const LigamentDescription& l : model().ligaments) {
        SCOPED_TRACE(l.name);
        const Vec3 a = model().getBone(l.origin.bone).X_TB * l.origin.p_B_m;
        const Vec3 b = model().getBone(l.insertion.bone).X_TB * l.insertion.p_B_m;
        EXPECT_NEAR((a - b).norm(), l.restLength_m, 1e-9);
        EXPECT_GT(l.restLength_m, 0.008);  // coracoclavicular interval about 1-2 cm
        EXPECT_LT(l.restLength_m, 0.030);
        EXPECT_GT(l.stiffness_Npm, 0);
        // attachments on the surfaces of the coracoid and the clavicle
        EXPECT_LT(distanceToMesh(l.origin.p_B_m, model().getBone(l.origin.bone).mesh), 0.0015);
        EXPECT_LT(distanceToMesh(l.insertion.p_B_m, model().getBone(l.insertion.bone).mesh),
                  0.0015);
    }
    // the conoid is medial of the trapezoid on the clavicle
    EXPECT_LT(model().ligaments[0].insertion.p_B_m.z(), model().ligaments[1].insertion.p_B_m.z());
}

TEST_F(DefaultModel, ElbowAndHand) {
    const ElbowDescription& e = model().elbow;
    EXPECT_NEAR(e.axis_H.norm(), 1, 1e-12);
    EXPECT_GT(e.axis_H.z(), 0.99);  // flexion axis medio-lateral; positive flexion brings the
                                    // hand forward
    const Vec3 hand_T = bone(bone::kForearm).X_TB * e.p_ForearmHand_m;
    const Vec3 elbow_T = bone(bone::kHumerus).X_TB * e.p_HCentre_m;
    EXPECT_GT((hand_T - elbow_T).norm(), 0.30);
    EXPECT_LT((hand_T - elbow_T).norm(), 0.38);
    const Eigen::Vector3d flexed =
        Eigen::AngleAxisd(0.5 * kPi, bone(bone::kHumerus).X_TB.linear() * e.axis_H) *
        (hand_T - elbow_T);
    EXPECT_GT(flexed.x(), 0.3);
}

TEST_F(DefaultModel, BuildsASimbodyShoulderModelThatHangsStatically) {
    const ShoulderModel::ContactSurfaceMap surfaces = makeMeshContactSurfaces(model());
    EXPECT_EQ(surfaces.size(), 5u);  // every bone has a closed mesh
    ShoulderModelOptions options;
    options.handLoad_kg = 2.0;
    ShoulderModel shoulder(model(), surfaces, options);
    SimTK::State state = shoulder.initializeState();
    EXPECT_EQ(shoulder.getMatterSubsystem().getNumBodies(), 6);  // ground + 5 bones
    // the rest posture: every landmark where the description puts it
    for (const BoneDescription& b : model().bones)
        for (const auto& [name, p_B] : b.landmarks_B_m)
            EXPECT_LT(
                (shoulder.findLandmarkLocationInGround(state, b.name, name) - b.X_TB * p_B).norm(),
                1e-12)
                << b.name << " " << name;
    EXPECT_EQ(shoulder.calcMaxScapulothoracicPenetration_m(state), 0.0);
    StaticEquilibriumSolver::Options solverOptions;
    solverOptions.settleTime_s = 0.3;
    StaticEquilibriumSolver(shoulder.getSystem(), solverOptions).solve(state);
    shoulder.getSystem().realize(state, SimTK::Stage::Velocity);
    const Vec3 weight = shoulder.getMassBelowGlenohumeral_kg() * shoulder.getGravity_G_mps2();
    EXPECT_LT((shoulder.calcGlenohumeralForce(state).f_G_N + weight).norm(), 1e-8 * weight.norm());
    // the scapula rests on the thorax without sinking into it
    EXPECT_GT(shoulder.findScapulothoracicContact()->calcNumPointsInContact(state), 0);
    EXPECT_LT(shoulder.calcMaxScapulothoracicPenetration_m(state), 1e-3);
}

TEST(MeshContactSurfaces, NamesTheBoneOfAnOpenMesh) {
    ShoulderModelDescription d = loadDefaultShoulderModel();
    TriangleMesh& mesh = d.updBone(bone::kScapula).mesh;
    mesh.triangles.conservativeResize(3, mesh.triangles.cols() - 1);  // a hole
    try {
        makeMeshContactSurfaces(d);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("scapula"), std::string::npos) << e.what();
    }
}

// ---- the model file reader

TEST(ModelJsonReader, ReportsMissingAndMalformedFieldsWithTheirPath) {
    const std::string text = ModelJson::format(loadDefaultShoulderModel(), {});
    const std::string file = "test-model.json";
    auto expectError = [&](const std::string& modified, const std::string& fragment) {
        try {
            ModelJson::parse(modified, file, ".");
            ADD_FAILURE() << "no error for " << fragment;
        } catch (const Error& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find(file), std::string::npos) << message;
            EXPECT_NE(message.find(fragment), std::string::npos) << message;
        }
    };
    auto replaceFirst = [&](std::string s, const std::string& a, const std::string& b) {
        const size_t at = s.find(a);
        EXPECT_NE(at, std::string::npos) << a;
        return s.replace(at, a.size(), b);
    };
    EXPECT_NO_THROW(ModelJson::parse(text, file, "."));
    expectError(replaceFirst(text, "\"mass_kg\"", "\"mass\""), "/bones/0/mass_kg: missing");
    expectError(replaceFirst(text, "\"name\": \"clavicle\"", "\"name\": 7"),
                "/bones/1/name: expected a string");
    expectError(replaceFirst(text, "\"parent\": \"thorax\"", "\"parent\": \"sternum\""),
                "/sternoclavicular/parent: no bone named 'sternum'");
    expectError(replaceFirst(text, "\"radius_m\": 0.024", "\"radius_m\": -1"),
                "/humeralHead/radius_m: must be positive");
    expectError(replaceFirst(text, "\"formatVersion\": 1", "\"formatVersion\": 2"),
                "/formatVersion");
    expectError(text.substr(0, text.size() / 2), "malformed JSON");
    // a number beyond double's range (the JSON library throws out_of_range, not parse_error)
    expectError(replaceFirst(text, "\"radius_m\": 0.024", "\"radius_m\": 1e400"), "malformed JSON");
    // a rotation that is not one
    const size_t r = text.find("\"R_TB\"");
    ASSERT_NE(r, std::string::npos);
    std::string notRotation = text;
    notRotation.replace(notRotation.find('1', r), 1, "2");
    expectError(notRotation, "/bones/0/X_TB/R_TB: not a rotation");
}

TEST(ModelJsonReader, ReportsTheFileAndLineOfABadMesh) {
    TempDir tmp("shellmuscle_bad_mesh");
    const ShoulderModelDescription model = loadDefaultShoulderModel();
    ModelJson::writeModelDirectory(model, tmp.path.string());
    {
        std::ofstream out(tmp.path / "clavicle.obj");
        out << "# broken\nv 0 0 0\nv 1 0 0\nv 0 1\nf 1 2 3\n";
    }
    try {
        ModelJson::read((tmp.path / "model.json").string());
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("/bones/1/mesh"), std::string::npos) << message;
        EXPECT_NE(message.find("clavicle.obj:4"), std::string::npos) << message;
    }
    // a written and re-read model is the same model
    ModelJson::writeModelDirectory(model, tmp.path.string());
    compareDescriptions(ModelJson::read((tmp.path / "model.json").string()),
                        ModelJson::read((kAssets / "model.json").string()));
}

TEST(DefaultShoulderModelLookup, HonoursTheEnvironmentVariable) {
    const char* previous = std::getenv("SHELLMUSCLE_ASSETS_DIR");
    const std::string saved = previous ? previous : "";
    TempDir tmp("shellmuscle_assets");
    ::setenv("SHELLMUSCLE_ASSETS_DIR", tmp.path.string().c_str(), 1);
    EXPECT_THROW(findDefaultShoulderModelDirectory(), Error);  // set but empty
    fs::copy(kAssets, tmp.path / "default_model", fs::copy_options::recursive);
    EXPECT_EQ(fs::path(findDefaultShoulderModelDirectory()), tmp.path / "default_model");
    EXPECT_EQ(loadDefaultShoulderModel().bones.size(), 5u);
    ::unsetenv("SHELLMUSCLE_ASSETS_DIR");
    // without it the source tree's assets are found
    EXPECT_EQ(fs::canonical(findDefaultShoulderModelDirectory()), fs::canonical(kAssets));
    if (previous)
        ::setenv("SHELLMUSCLE_ASSETS_DIR", saved.c_str(), 1);
}
