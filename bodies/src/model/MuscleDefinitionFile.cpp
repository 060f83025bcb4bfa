#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/distance/OutsideBoundedGridView.h>
#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace shellmuscle {

namespace {

using nlohmann::json;

// Physical ranges of the definitions: an attachment point given more than this far from its
// bone's surface (before it is projected onto it), or a sheet thicker than this, is a mistake
// (an offset in millimetres, a wrong landmark weight) rather than anatomy.
constexpr double kMaxDistanceFromBone_m = 0.1;
constexpr double kMaxThickness_m = 0.1;

struct Context {
    std::string source;
    const ShoulderModelDescription& model;
    std::map<std::string, std::shared_ptr<const MeshSignedDistance>> distances;

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw Error(source + ": " + path + ": " + what);
    }
    const MeshSignedDistance& getDistance(const std::string& bone, const std::string& path) {
        auto it = distances.find(bone);
        if (it != distances.end())
            return *it->second;
        if (!model.hasBone(bone))
            fail(path, "unknown bone '" + bone + "'");
        const BoneDescription& b = model.getBone(bone);
        if (b.mesh.getNumTriangles() == 0)
            fail(path, "bone '" + bone + "' has no mesh");
        auto d = std::make_shared<const MeshSignedDistance>(b.mesh);
        distances[bone] = d;
        return *d;
    }
};

Eigen::Vector3d readVector(const json& j, const std::string& path, const Context& ctx) {
    if (!j.is_array() || j.size() != 3)
        ctx.fail(path, "expected an array of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
        if (!j[i].is_number())
            ctx.fail(path, "expected an array of 3 numbers");
        v[i] = j[i].get<double>();
    }
    return v;
}

Eigen::Vector3d project(const MeshSignedDistance& d, Eigen::Vector3d p) {
    for (int it = 0; it < 3; ++it)
        p = d.findSignedDistance(p).p_BClosest;
    return p;
}

MuscleAttachmentCurve readCurve(const json& j, const std::string& path, Context& ctx) {
    if (!j.is_object() || !j.contains("bone") || !j["bone"].is_string())
        ctx.fail(path, "expected {\"bone\": name, \"points\": [...]}");
    MuscleAttachmentCurve curve;
    curve.bone = j["bone"].get<std::string>();
    const MeshSignedDistance& distance = ctx.getDistance(curve.bone, path + "/bone");
    const BoneDescription& bone = ctx.model.getBone(curve.bone);
    if (!j.contains("points") || !j["points"].is_array() || j["points"].empty())
        ctx.fail(path + "/points", "expected a non-empty array");
    std::vector<Eigen::Vector3d> points;
    for (size_t k = 0; k < j["points"].size(); ++k) {
        const json& q = j["points"][k];
        const std::string qp = path + "/points/" + std::to_string(k);
        if (!q.is_object() || !q.contains("landmarks") || !q["landmarks"].is_object())
            ctx.fail(qp, "expected an object with \"landmarks\"");
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        double sum = 0;
        for (auto it = q["landmarks"].begin(); it != q["landmarks"].end(); ++it) {
            const auto lm = bone.landmarks_B_m.find(it.key());
            if (lm == bone.landmarks_B_m.end())
                ctx.fail(qp + "/landmarks",
                         "bone '" + curve.bone + "' has no landmark '" + it.key() + "'");
            if (!it.value().is_number())
                ctx.fail(qp + "/landmarks/" + it.key(), "expected a number");
            p += it.value().get<double>() * lm->second;
            sum += it.value().get<double>();
        }
        if (std::abs(sum - 1.0) > 1e-9)
            ctx.fail(qp + "/landmarks", "weights must sum to 1");
        if (q.contains("offset_m"))
            p += readVector(q["offset_m"], qp + "/offset_m", ctx);
        if (q.contains("offset_headRadii"))
            p += ctx.model.humeralHead.radius_m *
                 readVector(q["offset_headRadii"], qp + "/offset_headRadii", ctx);
        if (q.contains("offset_humerusLengths")) {
            const BoneDescription& h = ctx.model.getBone(bone::kHumerus);
            const auto gh = h.landmarks_B_m.find("GH"), el = h.landmarks_B_m.find("EL"),
                       em = h.landmarks_B_m.find("EM");
            if (gh == h.landmarks_B_m.end() || el == h.landmarks_B_m.end() ||
                em == h.landmarks_B_m.end())
                ctx.fail(qp, "offset_humerusLengths needs the humerus landmarks GH, EL and EM");
            const double length = (gh->second - 0.5 * (el->second + em->second)).norm();
            p +=
                length * readVector(q["offset_humerusLengths"], qp + "/offset_humerusLengths", ctx);
        }
        if (!p.allFinite())
            ctx.fail(qp, "the point is not finite");
        const double fromBone_m = std::abs(distance.findSignedDistance(p).distance_m);
        if (fromBone_m > kMaxDistanceFromBone_m) {
            std::ostringstream msg;
            msg << "the point lies " << fromBone_m << " m from bone '" << curve.bone
                << "' (at most " << kMaxDistanceFromBone_m
                << " m before it is projected onto the bone; an offset in the wrong unit?)";
            ctx.fail(qp, msg.str());
        }
        points.push_back(project(distance, p));
    }
    // Catmull-Rom through the projected points, each sample projected again
    const int n = static_cast<int>(points.size());
    if (n == 1) {
        curve.p_B_m = points[0];
        return curve;
    }
    constexpr int kPerSpan = 16;
    curve.p_B_m.resize(3, (n - 1) * kPerSpan + 1);
    int c = 0;
    for (int i = 0; i + 1 < n; ++i) {
        const Eigen::Vector3d p0 = points[std::max(i - 1, 0)], p1 = points[i], p2 = points[i + 1],
                              p3 = points[std::min(i + 2, n - 1)];
        for (int s = 0; s < kPerSpan; ++s) {
            const double t = double(s) / kPerSpan, t2 = t * t, t3 = t2 * t;
            const Eigen::Vector3d x =
                0.5 * ((2 * p1) + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 +
                       (-p0 + 3 * p1 - 3 * p2 + p3) * t3);
            curve.p_B_m.col(c++) = project(distance, x);
        }
    }
    curve.p_B_m.col(c) = points.back();
    return curve;
}

}  // namespace

std::vector<MuscleSegmentDefinition> MuscleDefinitionFile::read(
    const std::string& path, const ShoulderModelDescription& model) {
    std::ifstream in(path);
    if (!in)
        throw Error("cannot read muscle definitions '" + path + "'");
    std::stringstream text;
    text << in.rdbuf();
    return parse(text.str(), path, model);
}

std::vector<MuscleSegmentDefinition> MuscleDefinitionFile::parse(
    const std::string& text, const std::string& sourceName, const ShoulderModelDescription& model) {
    Context ctx{sourceName, model, {}};
    json root;
    try {
        root = json::parse(text);
    } catch (const json::exception& e) {  // malformed, or a number beyond double's range
        throw Error(sourceName + ": invalid JSON: " + e.what());
    }
    if (!root.is_object() || root.value("format", "") != "shellmuscle-muscle-definitions")
        ctx.fail("/format", "expected \"shellmuscle-muscle-definitions\"");
    if (root.value("formatVersion", 0) != 1)
        ctx.fail("/formatVersion", "expected 1");
    if (!root.contains("muscles") || !root["muscles"].is_array())
        ctx.fail("/muscles", "expected an array");
    std::vector<MuscleSegmentDefinition> out;
    for (size_t m = 0; m < root["muscles"].size(); ++m) {
        const json& j = root["muscles"][m];
        const std::string path = "/muscles/" + std::to_string(m);
        if (!j.is_object() || !j.contains("name") || !j["name"].is_string())
            ctx.fail(path + "/name", "expected a string");
        MuscleSegmentDefinition def;
        def.name = j["name"].get<std::string>();
        // muscles are picked and cached by name
        for (size_t k = 0; k < out.size(); ++k)
            if (out[k].name == def.name)
                ctx.fail(path + "/name",
                         "'" + def.name + "' is already the name of /muscles/" + std::to_string(k));
        if (!j.contains("shape") || !j["shape"].is_string())
            ctx.fail(path + "/shape", "expected a string");
        try {
            def.shape = parseMuscleShape(j["shape"].get<std::string>());
        } catch (const Error& e) {
            ctx.fail(path + "/shape", e.what());
        }
        if (j.contains("thickness_m")) {
            if (!j["thickness_m"].is_number() || !(j["thickness_m"].get<double>() > 0) ||
                !(j["thickness_m"].get<double>() <= kMaxThickness_m))
                ctx.fail(path + "/thickness_m",
                         "expected a number in (0, " + json(kMaxThickness_m).dump() + "] (m)");
            def.thickness_m = j["thickness_m"].get<double>();
        }
        if (j.contains("pcsa_m2")) {
            if (!j["pcsa_m2"].is_number() || !(j["pcsa_m2"].get<double>() > 0))
                ctx.fail(path + "/pcsa_m2", "expected a positive number");
            def.pcsa_m2 = j["pcsa_m2"].get<double>();
        }
        if (j.contains("tendonFraction")) {
            if (!j["tendonFraction"].is_number() || !(j["tendonFraction"].get<double>() >= 0) ||
                !(j["tendonFraction"].get<double>() <= 0.8))
                ctx.fail(path + "/tendonFraction", "expected a number in [0, 0.8]");
            def.tendonFraction = j["tendonFraction"].get<double>();
        }
        if (j.contains("contactBones")) {
            if (!j["contactBones"].is_array())
                ctx.fail(path + "/contactBones", "expected an array");
            for (const auto& b : j["contactBones"]) {
                if (!b.is_string() || !model.hasBone(b.get<std::string>()))
                    ctx.fail(path + "/contactBones", "unknown bone " + b.dump());
                def.contactBones.push_back(b.get<std::string>());
            }
        }
        if (!j.contains("origin"))
            ctx.fail(path + "/origin", "missing");
        if (!j.contains("insertion"))
            ctx.fail(path + "/insertion", "missing");
        def.origin = readCurve(j["origin"], path + "/origin", ctx);
        def.insertion = readCurve(j["insertion"], path + "/insertion", ctx);
        if (j.contains("guide"))
            def.guide = readCurve(j["guide"], path + "/guide", ctx);
        out.push_back(std::move(def));
    }
    return out;
}

std::vector<MuscleGeneratorBone> makeMuscleGeneratorBones(const ShoulderModelDescription& model) {
    std::vector<MuscleGeneratorBone> bones;
    for (const auto& b : model.bones) {
        if (b.mesh.getNumTriangles() == 0)
            continue;
        // The generation solves use a C1 interpolated distance: the exact mesh distance has a
        // normal that jumps across the bisector planes of mesh edges, which stalls Newton. The
        // metrics are measured against the exact mesh (MuscleGeneratorBone::exactSurface).
        auto exact = std::make_shared<const MeshSignedDistance>(b.mesh);
        SignedDistanceGridOptions gridOptions;
        gridOptions.spacing_m = 1e-3;
        gridOptions.bandWidth_m = 3e-3;
        // every cell of the band interpolated: cells answered exactly would bring the jumps back
        gridOptions.cellTolerance_h = 0;
        gridOptions.numThreads = 1;  // deterministic and polite on shared machines
        auto grid = std::make_shared<const SignedDistanceGrid>(exact, gridOptions);
        // the contact solves skip the mesh search for points far outside (the inflated sheet):
        // those points exert no force, so the forces are the same at a fraction of the cost
        bones.push_back(
            {b.name, grid, b.X_TB, exact, std::make_shared<OutsideBoundedGridView>(grid)});
    }
    return bones;
}

}  // namespace shellmuscle
