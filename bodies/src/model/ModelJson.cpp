#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/ModelJson.h>

#include "mesh/ObjFile.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace shellmuscle {

namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;
namespace fs = std::filesystem;

constexpr int kFormatVersion = 1;
constexpr const char* kFormatName = "shellmuscle-shoulder-model";

// ---- writing

OrderedJson toJson(const Eigen::Vector3d& v) {
    return OrderedJson::array({v.x(), v.y(), v.z()});
}

OrderedJson toJson(const Eigen::Matrix3d& m) {
    OrderedJson rows = OrderedJson::array();
    for (int r = 0; r < 3; ++r)
        rows.push_back(OrderedJson::array({m(r, 0), m(r, 1), m(r, 2)}));
    return rows;
}

OrderedJson toJson(const PointOnBone& p) {
    return OrderedJson{{"bone", p.bone}, {"p_B_m", toJson(p.p_B_m)}};
}

OrderedJson toJson(const BallJointDescription& j) {
    return OrderedJson{{"name", j.name},
                       {"parent", j.parent},
                       {"child", j.child},
                       {"p_ParentCentre_m", toJson(j.p_ParentCentre_m)},
                       {"p_ChildCentre_m", toJson(j.p_ChildCentre_m)}};
}

// ---- reading: every accessor names the file and the JSON path of what it reads

class Reader {
public:
    explicit Reader(std::string source) : m_source(std::move(source)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw Error(m_source + ": " + (path.empty() ? "/" : path) + ": " + what);
    }

    const Json& get(const Json& object, const std::string& path, const std::string& key) const {
        if (!object.is_object())
            fail(path, "expected an object");
        auto it = object.find(key);
        if (it == object.end())
            fail(path + "/" + key, "missing");
        return *it;
    }

    bool has(const Json& object, const std::string& key) const {
        return object.is_object() && object.contains(key);
    }

    double getNumber(const Json& j, const std::string& path) const {
        if (!j.is_number())
            fail(path, "expected a number");
        const double v = j.get<double>();
        if (!std::isfinite(v))
            fail(path, "number is not finite");
        return v;
    }

    double getNumber(const Json& object, const std::string& path, const std::string& key) const {
        return getNumber(get(object, path, key), path + "/" + key);
    }

    std::string getString(const Json& object, const std::string& path,
                          const std::string& key) const {
        const Json& j = get(object, path, key);
        if (!j.is_string())
            fail(path + "/" + key, "expected a string");
        return j.get<std::string>();
    }

    const Json& getArray(const Json& object, const std::string& path,
                         const std::string& key) const {
        const Json& j = get(object, path, key);
        if (!j.is_array())
            fail(path + "/" + key, "expected an array");
        return j;
    }

    Eigen::Vector3d getVector(const Json& j, const std::string& path) const {
        if (!j.is_array() || j.size() != 3)
            fail(path, "expected an array of 3 numbers");
        Eigen::Vector3d v;
        for (int k = 0; k < 3; ++k)
            v[k] = getNumber(j[k], path + "/" + std::to_string(k));
        return v;
    }

    Eigen::Vector3d getVector(const Json& object, const std::string& path,
                              const std::string& key) const {
        return getVector(get(object, path, key), path + "/" + key);
    }

    Eigen::Vector3d getUnitVector(const Json& object, const std::string& path,
                                  const std::string& key) const {
        const Eigen::Vector3d v = getVector(object, path, key);
        // written values are unit to round-off; a hand-edited file may carry a few digits
        if (std::abs(v.norm() - 1) > 1e-3)
            fail(path + "/" + key,
                 "expected a unit vector (norm " + std::to_string(v.norm()) + ")");
        return v.normalized();
    }

    Eigen::Matrix3d getMatrix(const Json& object, const std::string& path,
                              const std::string& key) const {
        const Json& j = get(object, path, key);
        const std::string p = path + "/" + key;
        if (!j.is_array() || j.size() != 3)
            fail(p, "expected an array of 3 rows");
        Eigen::Matrix3d m;
        for (int r = 0; r < 3; ++r)
            m.row(r) = getVector(j[r], p + "/" + std::to_string(r)).transpose();
        return m;
    }

    double getPositive(const Json& object, const std::string& path, const std::string& key,
                       bool allowZero) const {
        const double v = getNumber(object, path, key);
        if (v < 0 || (!allowZero && v == 0))
            fail(path + "/" + key, allowZero ? "must not be negative" : "must be positive");
        return v;
    }

    PointOnBone getPoint(const Json& object, const std::string& path,
                         const std::string& key) const {
        const Json& j = get(object, path, key);
        const std::string p = path + "/" + key;
        return {getString(j, p, "bone"), getVector(j, p, "p_B_m")};
    }

    BallJointDescription getJoint(const Json& object, const std::string& key) const {
        const Json& j = get(object, "", key);
        const std::string p = "/" + key;
        BallJointDescription joint;
        joint.name = getString(j, p, "name");
        joint.parent = getString(j, p, "parent");
        joint.child = getString(j, p, "child");
        joint.p_ParentCentre_m = getVector(j, p, "p_ParentCentre_m");
        joint.p_ChildCentre_m = getVector(j, p, "p_ChildCentre_m");
        return joint;
    }

private:
    std::string m_source;
};

}  // namespace

std::string ModelJson::format(const ShoulderModelDescription& model,
                              const std::map<std::string, std::string>& meshFiles) {
    OrderedJson root;
    root["format"] = kFormatName;
    root["formatVersion"] = kFormatVersion;
    root["name"] = model.name;
    root["meshScale_m_per_unit"] = 1.0;

    OrderedJson bones = OrderedJson::array();
    for (const BoneDescription& b : model.bones) {
        OrderedJson jb;
        jb["name"] = b.name;
        auto mesh = meshFiles.find(b.name);
        jb["mesh"] = mesh != meshFiles.end() ? OrderedJson(mesh->second) : OrderedJson();
        jb["mass_kg"] = b.mass_kg;
        jb["p_BCom_m"] = toJson(b.p_BCom_m);
        jb["I_BCom_kgm2"] = toJson(b.I_BCom_kgm2);
        OrderedJson landmarks = OrderedJson::object();
        for (const auto& [name, p] : b.landmarks_B_m)
            landmarks[name] = toJson(p);
        jb["landmarks_B_m"] = landmarks;
        jb["X_TB"] = OrderedJson{{"R_TB", toJson(Eigen::Matrix3d(b.X_TB.linear()))},
                                 {"p_TB_m", toJson(Eigen::Vector3d(b.X_TB.translation()))}};
        bones.push_back(jb);
    }
    root["bones"] = bones;
    root["sternoclavicular"] = toJson(model.sternoclavicular);
    root["acromioclavicular"] = toJson(model.acromioclavicular);

    OrderedJson ligaments = OrderedJson::array();
    for (const LigamentDescription& l : model.ligaments)
        ligaments.push_back(OrderedJson{{"name", l.name},
                                        {"origin", toJson(l.origin)},
                                        {"insertion", toJson(l.insertion)},
                                        {"restLength_m", l.restLength_m},
                                        {"stiffness_Npm", l.stiffness_Npm},
                                        {"damping_Nspm", l.damping_Nspm}});
    root["ligaments"] = ligaments;

    const GlenoidDescription& g = model.glenoid;
    root["glenoid"] = OrderedJson{{"p_ScCentre_m", toJson(g.p_ScCentre_m)},
                                  {"n_ScNormal", toJson(g.n_ScNormal)},
                                  {"e_ScSuperior", toJson(g.e_ScSuperior)},
                                  {"rimRadiusSuperiorInferior_m", g.rimRadiusSuperiorInferior_m},
                                  {"rimRadiusAnteriorPosterior_m", g.rimRadiusAnteriorPosterior_m}};
    root["humeralHead"] = OrderedJson{{"p_HCentre_m", toJson(model.humeralHead.p_HCentre_m)},
                                      {"radius_m", model.humeralHead.radius_m}};
    const ElbowDescription& e = model.elbow;
    root["elbow"] = OrderedJson{{"p_HCentre_m", toJson(e.p_HCentre_m)},
                                {"p_ForearmCentre_m", toJson(e.p_ForearmCentre_m)},
                                {"axis_H", toJson(e.axis_H)},
                                {"flexion_rad", e.flexion_rad},
                                {"p_ForearmHand_m", toJson(e.p_ForearmHand_m)}};
    OrderedJson contact = OrderedJson::array();
    for (const Eigen::Vector3d& p : model.scapulothoracic.p_ScPoints_m)
        contact.push_back(toJson(p));
    root["scapulothoracic"] = OrderedJson{{"p_ScPoints_m", contact}};

    OrderedJson muscles = OrderedJson::array();
    for (const MusclePathDescription& m : model.musclePaths) {
        OrderedJson points = OrderedJson::array();
        for (const PointOnBone& p : m.pathPoints)
            points.push_back(toJson(p));
        muscles.push_back(OrderedJson{{"name", m.name},
                                      {"pathPoints", points},
                                      {"maxIsometricForce_N", m.maxIsometricForce_N},
                                      {"optimalFiberLength_m", m.optimalFiberLength_m},
                                      {"tendonSlackLength_m", m.tendonSlackLength_m},
                                      {"pennationAngle_rad", m.pennationAngle_rad}});
    }
    root["musclePaths"] = muscles;
    root["warnings"] = model.warnings;
    return root.dump(2) + "\n";
}

ShoulderModelDescription ModelJson::parse(const std::string& text, const std::string& sourceName,
                                          const std::string& meshDirectory) {
    Json root;
    try {
        root = Json::parse(text);
    } catch (const Json::exception& e) {  // malformed, or a number beyond double's range
        throw Error(sourceName + ": malformed JSON: " + e.what());
    }
    const Reader r(sourceName);
    if (!root.is_object())
        r.fail("", "expected a JSON object");
    if (r.has(root, "format") && r.getString(root, "", "format") != kFormatName)
        r.fail("/format", std::string("expected \"") + kFormatName + "\"");
    const double version = r.getNumber(root, "", "formatVersion");
    if (version != kFormatVersion)
        r.fail("/formatVersion", "unsupported version " + std::to_string(version) +
                                     " (this reader knows " + std::to_string(kFormatVersion) + ")");
    const double meshScale = r.has(root, "meshScale_m_per_unit")
                                 ? r.getPositive(root, "", "meshScale_m_per_unit", false)
                                 : 1.0;

    ShoulderModelDescription model;
    model.name = r.getString(root, "", "name");
    model.source = sourceName;

    const Json& bones = r.getArray(root, "", "bones");
    std::set<std::string> names;
    for (size_t i = 0; i < bones.size(); ++i) {
        const Json& jb = bones[i];
        const std::string p = "/bones/" + std::to_string(i);
        BoneDescription b;
        b.name = r.getString(jb, p, "name");
        if (b.name.empty() || !names.insert(b.name).second)
            r.fail(p + "/name", "bone name '" + b.name + "' is empty or used twice");
        const Json& mesh = r.get(jb, p, "mesh");
        if (mesh.is_string()) {
            const fs::path file = fs::path(meshDirectory) / mesh.get<std::string>();
            try {
                b.mesh = ObjFile::read(file.string(), meshScale);
            } catch (const Error& e) {
                r.fail(p + "/mesh", e.what());
            }
        } else if (!mesh.is_null()) {
            r.fail(p + "/mesh", "expected a file name or null");
        }
        b.mass_kg = r.getPositive(jb, p, "mass_kg", true);
        b.p_BCom_m = r.getVector(jb, p, "p_BCom_m");
        b.I_BCom_kgm2 = r.getMatrix(jb, p, "I_BCom_kgm2");
        if ((b.I_BCom_kgm2 - b.I_BCom_kgm2.transpose()).norm() > 1e-9 * (1 + b.I_BCom_kgm2.norm()))
            r.fail(p + "/I_BCom_kgm2", "inertia is not symmetric");
        const Json& landmarks = r.get(jb, p, "landmarks_B_m");
        if (!landmarks.is_object())
            r.fail(p + "/landmarks_B_m", "expected an object of name: [x, y, z]");
        for (auto it = landmarks.begin(); it != landmarks.end(); ++it)
            b.landmarks_B_m[it.key()] = r.getVector(it.value(), p + "/landmarks_B_m/" + it.key());
        const Json& X = r.get(jb, p, "X_TB");
        const Eigen::Matrix3d R = r.getMatrix(X, p + "/X_TB", "R_TB");
        if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
            r.fail(p + "/X_TB/R_TB", "not a rotation matrix (orthonormal, determinant +1)");
        b.X_TB = Eigen::Isometry3d::Identity();
        b.X_TB.linear() = R;
        b.X_TB.translation() = r.getVector(X, p + "/X_TB", "p_TB_m");
        model.bones.push_back(std::move(b));
    }
    auto requireBone = [&](const std::string& name, const std::string& path) {
        if (!names.count(name))
            r.fail(path, "no bone named '" + name + "'");
    };

    for (const char* key : {"sternoclavicular", "acromioclavicular"}) {
        BallJointDescription j = r.getJoint(root, key);
        requireBone(j.parent, std::string("/") + key + "/parent");
        requireBone(j.child, std::string("/") + key + "/child");
        (std::string(key) == "sternoclavicular" ? model.sternoclavicular
                                                : model.acromioclavicular) = j;
    }

    const Json& ligaments = r.getArray(root, "", "ligaments");
    for (size_t i = 0; i < ligaments.size(); ++i) {
        const std::string p = "/ligaments/" + std::to_string(i);
        const Json& jl = ligaments[i];
        LigamentDescription l;
        l.name = r.getString(jl, p, "name");
        l.origin = r.getPoint(jl, p, "origin");
        l.insertion = r.getPoint(jl, p, "insertion");
        requireBone(l.origin.bone, p + "/origin/bone");
        requireBone(l.insertion.bone, p + "/insertion/bone");
        l.restLength_m = r.getPositive(jl, p, "restLength_m", true);
        l.stiffness_Npm = r.getPositive(jl, p, "stiffness_Npm", true);
        l.damping_Nspm = r.getPositive(jl, p, "damping_Nspm", true);
        model.ligaments.push_back(l);
    }

    const Json& g = r.get(root, "", "glenoid");
    model.glenoid.p_ScCentre_m = r.getVector(g, "/glenoid", "p_ScCentre_m");
    model.glenoid.n_ScNormal = r.getUnitVector(g, "/glenoid", "n_ScNormal");
    model.glenoid.e_ScSuperior = r.getUnitVector(g, "/glenoid", "e_ScSuperior");
    model.glenoid.rimRadiusSuperiorInferior_m =
        r.getPositive(g, "/glenoid", "rimRadiusSuperiorInferior_m", false);
    model.glenoid.rimRadiusAnteriorPosterior_m =
        r.getPositive(g, "/glenoid", "rimRadiusAnteriorPosterior_m", false);

    const Json& h = r.get(root, "", "humeralHead");
    model.humeralHead.p_HCentre_m = r.getVector(h, "/humeralHead", "p_HCentre_m");
    model.humeralHead.radius_m = r.getPositive(h, "/humeralHead", "radius_m", false);

    const Json& e = r.get(root, "", "elbow");
    model.elbow.p_HCentre_m = r.getVector(e, "/elbow", "p_HCentre_m");
    model.elbow.p_ForearmCentre_m = r.getVector(e, "/elbow", "p_ForearmCentre_m");
    model.elbow.axis_H = r.getUnitVector(e, "/elbow", "axis_H");
    model.elbow.flexion_rad = r.getNumber(e, "/elbow", "flexion_rad");
    model.elbow.p_ForearmHand_m = r.getVector(e, "/elbow", "p_ForearmHand_m");

    const Json& st = r.get(root, "", "scapulothoracic");
    const Json& points = r.getArray(st, "/scapulothoracic", "p_ScPoints_m");
    for (size_t i = 0; i < points.size(); ++i)
        model.scapulothoracic.p_ScPoints_m.push_back(
            r.getVector(points[i], "/scapulothoracic/p_ScPoints_m/" + std::to_string(i)));

    const Json& muscles = r.getArray(root, "", "musclePaths");
    for (size_t i = 0; i < muscles.size(); ++i) {
        const std::string p = "/musclePaths/" + std::to_string(i);
        const Json& jm = muscles[i];
        MusclePathDescription m;
        m.name = r.getString(jm, p, "name");
        const Json& path = r.getArray(jm, p, "pathPoints");
        for (size_t k = 0; k < path.size(); ++k) {
            const std::string pk = p + "/pathPoints/" + std::to_string(k);
            PointOnBone point{r.getString(path[k], pk, "bone"), r.getVector(path[k], pk, "p_B_m")};
            requireBone(point.bone, pk + "/bone");
            m.pathPoints.push_back(point);
        }
        m.maxIsometricForce_N = r.getPositive(jm, p, "maxIsometricForce_N", true);
        m.optimalFiberLength_m = r.getPositive(jm, p, "optimalFiberLength_m", true);
        m.tendonSlackLength_m = r.getPositive(jm, p, "tendonSlackLength_m", true);
        m.pennationAngle_rad = r.getNumber(jm, p, "pennationAngle_rad");
        model.musclePaths.push_back(m);
    }

    const Json& warnings = r.getArray(root, "", "warnings");
    for (size_t i = 0; i < warnings.size(); ++i) {
        if (!warnings[i].is_string())
            r.fail("/warnings/" + std::to_string(i), "expected a string");
        model.warnings.push_back(warnings[i].get<std::string>());
    }
    return model;
}

ShoulderModelDescription ModelJson::read(const std::string& jsonPath) {
    std::ifstream in(jsonPath);
    if (!in)
        throw Error("Cannot open model file '" + jsonPath + "'");
    std::stringstream text;
    text << in.rdbuf();
    const fs::path folder = fs::path(jsonPath).parent_path();
    return parse(text.str(), jsonPath, folder.empty() ? "." : folder.string());
}

void ModelJson::writeModelDirectory(const ShoulderModelDescription& model,
                                    const std::string& directory) {
    std::error_code ec;
    fs::create_directories(directory, ec);
    if (ec)
        throw Error("Cannot create model directory '" + directory + "': " + ec.message());
    std::map<std::string, std::string> meshFiles;
    for (const BoneDescription& b : model.bones) {
        if (b.mesh.getNumTriangles() == 0)
            continue;
        const std::string file = b.name + ".obj";
        ObjFile::write(b.mesh, (fs::path(directory) / file).string(),
                       model.name + ": " + b.name + " (right side)\nframe: the bone's frame (" +
                           "ISB, Wu et al. 2005), units: m\n" +
                           std::to_string(b.mesh.getNumVertices()) + " vertices, " +
                           std::to_string(b.mesh.getNumTriangles()) +
                           " triangles; source: " + b.mesh.source);
        meshFiles[b.name] = file;
    }
    const std::string path = (fs::path(directory) / "model.json").string();
    std::ofstream out(path);
    out << format(model, meshFiles);
    if (!out)
        throw Error("Cannot write model file '" + path + "'");
}

}  // namespace shellmuscle
