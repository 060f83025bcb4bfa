#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace shellmuscle {

namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

bool isSpace(char c) {
    return c == ' ' || c == '\n' || c == '\r' || c == '\t';
}

std::string trim(const char* text) {
    if (!text)
        return {};
    const char* b = text;
    while (*b && isSpace(*b))
        ++b;
    const char* e = b + std::strlen(b);
    while (e > b && isSpace(e[-1]))
        --e;
    return std::string(b, e);
}

std::vector<std::string> splitWords(const std::string& text) {
    std::vector<std::string> words;
    std::istringstream is(text);
    std::string w;
    while (is >> w)
        words.push_back(w);
    return words;
}

// Splits a component path into its elements, applying "." and ".."; false if ".." climbs above
// the root.
bool normalizePath(const std::string& path, std::string& normalized) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream is(path);
    while (std::getline(is, part, '/')) {
        if (part.empty() || part == ".")
            continue;
        if (part == "..") {
            if (parts.empty())
                return false;
            parts.pop_back();
        } else {
            parts.push_back(part);
        }
    }
    normalized.clear();
    for (const auto& p : parts)
        normalized += "/" + p;
    if (normalized.empty())
        normalized = "/";
    return true;
}

std::string lastPathElement(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

class Reader {
public:
    Reader(const std::string& sourcePath, const OpenSimReadOptions& options) : m_options(options) {
        m_model.sourcePath = sourcePath;
        m_modelDir = fs::path(sourcePath).parent_path();
    }

    OpenSimModel read(const std::string& xml) {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
            fail(doc.ErrorLineNum(), std::string("not valid XML: ") +
                                         (doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
        const XMLElement* root = doc.RootElement();
        const XMLElement* modelElement = nullptr;
        if (root && std::strcmp(root->Name(), "OpenSimDocument") == 0) {
            root->QueryIntAttribute("Version", &m_model.fileVersion);
            modelElement = root->FirstChildElement("Model");
        } else if (root && std::strcmp(root->Name(), "Model") == 0) {
            modelElement = root;
        }
        if (!modelElement)
            fail(root ? root->GetLineNum() : 0,
                 "no <Model> element (expected <OpenSimDocument><Model ...>)");
        readModel(modelElement);
        for (auto& resolve : m_resolvers)
            resolve();
        validate();
        return std::move(m_model);
    }

private:
    [[noreturn]] void fail(int line, const std::string& message) const {
        throw Error(m_model.where(line) + ": " + message);
    }
    void warn(int line, const std::string& message) {
        m_model.warnings.push_back(m_model.where(line) + ": " + message);
    }

    // ---- values ------------------------------------------------------------------------------

    double parseDouble(const XMLElement* e) const {
        const std::string text = trim(e->GetText());
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
            fail(e->GetLineNum(), "<" + std::string(e->Name()) + "> must hold one number, not '" +
                                      text.substr(0, 60) + "'");
        return v;
    }

    std::vector<double> parseDoubles(const XMLElement* e) const {
        std::vector<double> values;
        for (const auto& w : splitWords(trim(e->GetText()))) {
            char* end = nullptr;
            errno = 0;
            const double v = std::strtod(w.c_str(), &end);
            if (*end != '\0' || errno == ERANGE || !std::isfinite(v))
                fail(e->GetLineNum(),
                     "<" + std::string(e->Name()) + ">: '" + w.substr(0, 40) + "' is not a number");
            values.push_back(v);
        }
        return values;
    }

    std::vector<double> parseDoubles(const XMLElement* e, std::size_t count) const {
        const std::vector<double> v = parseDoubles(e);
        if (v.size() != count)
            fail(e->GetLineNum(), "<" + std::string(e->Name()) + "> must hold " +
                                      std::to_string(count) + " numbers, has " +
                                      std::to_string(v.size()));
        return v;
    }

    Eigen::Vector3d parseVec3(const XMLElement* e) const {
        const auto v = parseDoubles(e, 3);
        return Eigen::Vector3d(v[0], v[1], v[2]);
    }

    bool parseBool(const XMLElement* e) const {
        const std::string t = trim(e->GetText());
        if (t == "true" || t == "1")
            return true;
        if (t == "false" || t == "0")
            return false;
        fail(e->GetLineNum(),
             "<" + std::string(e->Name()) + "> must be true or false, not '" + t + "'");
    }

    // A property of an object, falling back to the model's <defaults> for the object's type.
    const XMLElement* findProperty(const XMLElement* object, const char* name) const {
        if (const XMLElement* p = object->FirstChildElement(name))
            return p;
        const auto it = m_defaults.find(object->Name());
        return it == m_defaults.end() ? nullptr : it->second->FirstChildElement(name);
    }

    double readDouble(const XMLElement* object, const char* name, double fallback) const {
        const XMLElement* p = findProperty(object, name);
        return p ? parseDouble(p) : fallback;
    }

    Eigen::Vector3d readVec3(const XMLElement* object, const char* name,
                             const Eigen::Vector3d& fallback) const {
        const XMLElement* p = findProperty(object, name);
        return p ? parseVec3(p) : fallback;
    }

    std::string readText(const XMLElement* object, const char* name) const {
        const XMLElement* p = findProperty(object, name);
        return p ? trim(p->GetText()) : std::string();
    }

    std::string nameOf(const XMLElement* e) const {
        const char* n = e->Attribute("name");
        return n ? n : std::string();
    }

    // ---- frame references ----------------------------------------------------------------

    // Resolves a socket value against the component holding it; OpenSim 3 files name bodies.
    std::string resolveFrame(const std::string& raw, const std::string& ownerPath, int line,
                             const std::string& what) const {
        if (raw.empty())
            fail(line, what + " names no frame");
        std::string path;
        const std::string joined = raw[0] == '/' ? raw : ownerPath + "/" + raw;
        if (normalizePath(joined, path) && m_model.findFrame(path))
            return path;
        if (raw.find('/') == std::string::npos) {
            if (raw == "ground")
                return "/ground";
            if (m_model.findBody(raw))
                return "/bodyset/" + raw;
            const OpenSimFrame* unique = nullptr;
            int count = 0;
            for (const auto& f : m_model.frames)
                if (f.name == raw) {
                    unique = &f;
                    ++count;
                }
            if (count == 1)
                return unique->path;
        }
        fail(line, what + " refers to frame '" + raw + "', which is not in the model");
    }

    std::string resolveCoordinate(const std::string& raw, int line, const std::string& what) const {
        const std::string name = lastPathElement(raw);
        if (name.empty() || !m_model.findCoordinate(name))
            fail(line, what + " refers to coordinate '" + raw + "', which is not in the model");
        return name;
    }

    // ---- functions -----------------------------------------------------------------------

    bool isFunctionElement(const XMLElement* e) const {
        static const std::set<std::string> kFunctions = {"Constant",
                                                         "LinearFunction",
                                                         "PolynomialFunction",
                                                         "MultiplierFunction",
                                                         "Sine",
                                                         "PiecewiseLinearFunction",
                                                         "PiecewiseConstantFunction",
                                                         "SimmSpline",
                                                         "NaturalCubicSpline",
                                                         "GCVSpline",
                                                         "StepFunction",
                                                         "MultivariatePolynomialFunction",
                                                         "FunctionSet",
                                                         "PiecewiseLinearFunctionSet",
                                                         "ExpressionBasedFunction"};
        return kFunctions.count(e->Name()) > 0 || std::strstr(e->Name(), "Function") != nullptr;
    }

    // The function element inside a property: either directly (4.0) or in <function> (3.x).
    const XMLElement* findFunctionIn(const XMLElement* holder) const {
        if (!holder)
            return nullptr;
        for (const XMLElement* c = holder->FirstChildElement(); c; c = c->NextSiblingElement()) {
            if (std::strcmp(c->Name(), "function") == 0) {
                if (const XMLElement* inner = c->FirstChildElement())
                    return inner;
                continue;
            }
            if (isFunctionElement(c))
                return c;
        }
        return nullptr;
    }

    OpenSimFunction parseFunction(const XMLElement* e) const {
        const std::string type = e->Name();
        const std::string where = m_model.where(e->GetLineNum());
        if (type == "Constant")
            return OpenSimFunction::makeConstant(readDouble(e, "value", 0.0));
        if (type == "LinearFunction") {
            const XMLElement* c = e->FirstChildElement("coefficients");
            const auto v = c ? parseDoubles(c, 2) : std::vector<double>{1.0, 0.0};
            return OpenSimFunction::makeLinear(v[0], v[1]);
        }
        if (type == "PolynomialFunction") {
            const XMLElement* c = e->FirstChildElement("coefficients");
            return OpenSimFunction::makePolynomial(c ? parseDoubles(c) : std::vector<double>{0.0});
        }
        if (type == "MultiplierFunction") {
            const XMLElement* inner = findFunctionIn(e);
            if (!inner)
                fail(e->GetLineNum(), "MultiplierFunction without an inner function");
            return OpenSimFunction::makeMultiplier(readDouble(e, "scale", 1.0),
                                                   parseFunction(inner));
        }
        if (type == "Sine")
            return OpenSimFunction::makeSine(
                readDouble(e, "amplitude", 1.0), readDouble(e, "omega", 1.0),
                readDouble(e, "phase", 0.0), readDouble(e, "offset", 0.0));
        static const std::map<std::string, OpenSimFunction::Type> kKnotted = {
            {"SimmSpline", OpenSimFunction::Type::SimmSpline},
            {"NaturalCubicSpline", OpenSimFunction::Type::NaturalCubicSpline},
            {"PiecewiseLinearFunction", OpenSimFunction::Type::PiecewiseLinear},
            {"PiecewiseConstantFunction", OpenSimFunction::Type::PiecewiseConstant}};
        const auto knotted = kKnotted.find(type);
        if (knotted != kKnotted.end()) {
            const XMLElement* x = e->FirstChildElement("x");
            const XMLElement* y = e->FirstChildElement("y");
            if (!x || !y)
                fail(e->GetLineNum(), type + " needs <x> and <y>");
            return OpenSimFunction::makeKnotted(knotted->second, parseDoubles(x), parseDoubles(y),
                                                where);
        }
        return OpenSimFunction::makeUnsupported(type, where);
    }

    // ---- frames, bodies, geometry ----------------------------------------------------------

    std::size_t addFrame(OpenSimFrame frame) {
        if (m_model.findFrame(frame.path))
            fail(frame.line, "two frames share the path '" + frame.path + "'");
        m_model.frames.push_back(std::move(frame));
        return m_model.frames.size() - 1;
    }

    // A PhysicalOffsetFrame owned by the component at ownerPath.
    void readOffsetFrame(const XMLElement* e, const std::string& ownerPath) {
        OpenSimFrame f;
        f.kind = OpenSimFrame::Kind::Offset;
        f.name = nameOf(e);
        f.path = ownerPath + "/" + f.name;
        f.line = e->GetLineNum();
        f.translation_m = readVec3(e, "translation", Eigen::Vector3d::Zero());
        f.orientation_rad = readVec3(e, "orientation", Eigen::Vector3d::Zero());
        std::string raw = readText(e, "socket_parent");
        if (raw.empty())
            raw = "..";
        const std::size_t index = addFrame(f);
        const std::string path = f.path;
        const int line = f.line;
        m_resolvers.push_back([this, index, raw, path, line] {
            m_model.frames[index].parent =
                resolveFrame(raw, path, line, "PhysicalOffsetFrame '" + path + "' socket_parent");
        });
        readFrameContents(e, f.path);
    }

    // What any frame may own: subcomponent frames, attached geometry, wrap objects.
    void readFrameContents(const XMLElement* e, const std::string& framePath) {
        if (const XMLElement* components = e->FirstChildElement("components"))
            for (const XMLElement* c = components->FirstChildElement(); c;
                 c = c->NextSiblingElement()) {
                if (std::strcmp(c->Name(), "PhysicalOffsetFrame") == 0)
                    readOffsetFrame(c, framePath);
                else
                    m_model.otherComponents.push_back(
                        {framePath + "/components", c->Name(), nameOf(c), c->GetLineNum()});
            }
        if (const XMLElement* geometry = e->FirstChildElement("attached_geometry"))
            for (const XMLElement* g = geometry->FirstChildElement(); g;
                 g = g->NextSiblingElement())
                readGeometry(g, framePath);
        if (const XMLElement* wraps = e->FirstChildElement("WrapObjectSet"))
            if (const XMLElement* objects = wraps->FirstChildElement("objects"))
                for (const XMLElement* w = objects->FirstChildElement(); w;
                     w = w->NextSiblingElement())
                    readWrapObject(w, framePath);
    }

    void readWrapObject(const XMLElement* w, const std::string& framePath) {
        OpenSimWrapObject wrap;
        wrap.type = w->Name();
        wrap.name = nameOf(w);
        wrap.frame = framePath;
        wrap.line = w->GetLineNum();
        wrap.translation_m = readVec3(w, "translation", Eigen::Vector3d::Zero());
        wrap.orientation_rad = readVec3(w, "xyz_body_rotation", Eigen::Vector3d::Zero());
        wrap.radius_m = readDouble(w, wrap.type == "WrapTorus" ? "inner_radius" : "radius", 0.0);
        wrap.length_m = readDouble(w, wrap.type == "WrapTorus" ? "outer_radius" : "length", 0.0);
        if (wrap.type == "WrapEllipsoid")
            wrap.dimensions_m = readVec3(w, "dimensions", Eigen::Vector3d::Zero());
        m_model.wrapObjects.push_back(wrap);
    }

    void readGeometry(const XMLElement* g, const std::string& ownerFramePath) {
        if (std::strcmp(g->Name(), "Mesh") != 0) {
            if (std::strcmp(g->Name(), "FrameGeometry") != 0)
                warn(g->GetLineNum(), std::string("geometry '") + nameOf(g) + "' of type " +
                                          g->Name() + " is only visual: not used");
            return;
        }
        OpenSimMeshGeometry mesh;
        mesh.name = nameOf(g);
        mesh.line = g->GetLineNum();
        mesh.meshFile = readText(g, "mesh_file");
        mesh.scaleFactors = readVec3(g, "scale_factors", Eigen::Vector3d::Ones());
        std::string raw = readText(g, "socket_frame");
        if (raw.empty())
            raw = "..";
        addMesh(mesh, raw, ownerFramePath + "/" + mesh.name);
    }

    void addMesh(OpenSimMeshGeometry mesh, const std::string& rawFrame,
                 const std::string& meshPath) {
        if (mesh.meshFile.empty()) {
            warn(mesh.line, "mesh '" + mesh.name + "' names no mesh_file");
            return;
        }
        mesh.resolvedPath = findMeshFile(mesh.meshFile);
        if (mesh.resolvedPath.empty())
            warn(mesh.line, "mesh file '" + mesh.meshFile + "' of geometry '" + mesh.name +
                                "' not found next to the model, in its Geometry folder or in " +
                                std::to_string(m_options.geometrySearchPaths.size()) +
                                " search path(s)");
        m_model.meshes.push_back(mesh);
        const std::size_t index = m_model.meshes.size() - 1;
        const int line = mesh.line;
        m_resolvers.push_back([this, index, rawFrame, meshPath, line] {
            m_model.meshes[index].frame =
                resolveFrame(rawFrame, meshPath, line, "mesh '" + meshPath + "' socket_frame");
        });
    }

    std::string findMeshFile(const std::string& file) const {
        std::vector<fs::path> candidates;
        const fs::path p(file);
        if (p.is_absolute())
            candidates.push_back(p);
        candidates.push_back(m_modelDir / p);
        candidates.push_back(m_modelDir / "Geometry" / p);
        for (const auto& dir : m_options.geometrySearchPaths) {
            candidates.push_back(fs::path(dir) / p);
            candidates.push_back(fs::path(dir) / "Geometry" / p);
        }
        for (const auto& c : candidates) {
            std::error_code ec;
            if (fs::is_regular_file(c, ec))
                return c.string();
        }
        return {};
    }

    void readGround(const XMLElement* e) {
        OpenSimFrame f;
        f.kind = OpenSimFrame::Kind::Ground;
        f.name = nameOf(e).empty() ? "ground" : nameOf(e);
        f.path = "/ground";
        f.line = e->GetLineNum();
        addFrame(f);
        readFrameContents(e, f.path);
    }

    void readBody(const XMLElement* e) {
        const std::string name = nameOf(e);
        // OpenSim 3 files keep ground as a body of the body set.
        if (name == "ground" && m_model.findFrame("/ground") == nullptr) {
            readGround(e);
            readVisibleObject(e, "/ground");
            return;
        }
        if (name.empty())
            fail(e->GetLineNum(), "a Body without a name");
        if (m_model.findBody(name))
            fail(e->GetLineNum(), "two bodies are named '" + name + "'");
        OpenSimBody body;
        body.name = name;
        body.path = "/bodyset/" + name;
        body.line = e->GetLineNum();
        body.mass_kg = readDouble(e, "mass", 0.0);
        if (body.mass_kg < 0)
            fail(findProperty(e, "mass")->GetLineNum(),
                 "body '" + name + "' has a negative mass " + std::to_string(body.mass_kg));
        body.massCenter_m = readVec3(e, "mass_center", Eigen::Vector3d::Zero());
        if (const XMLElement* inertia = findProperty(e, "inertia")) {
            const auto v = parseDoubles(inertia, 6);
            for (int i = 0; i < 6; ++i)
                body.inertia_kgm2[i] = v[i];
        } else {
            // OpenSim 3 stores the six terms separately.
            const char* names[6] = {"inertia_xx", "inertia_yy", "inertia_zz",
                                    "inertia_xy", "inertia_xz", "inertia_yz"};
            for (int i = 0; i < 6; ++i)
                body.inertia_kgm2[i] = readDouble(e, names[i], 0.0);
        }
        m_model.bodies.push_back(body);
        OpenSimFrame f;
        f.kind = OpenSimFrame::Kind::Body;
        f.name = name;
        f.path = body.path;
        f.line = body.line;
        addFrame(f);
        readFrameContents(e, f.path);
        readVisibleObject(e, f.path);
        // OpenSim 3: the joint to the parent lives inside the child body.
        if (const XMLElement* jointHolder = e->FirstChildElement("Joint"))
            for (const XMLElement* j = jointHolder->FirstChildElement(); j;
                 j = j->NextSiblingElement())
                m_legacyJoints.push_back({j, name});
    }

    // OpenSim 3 visible geometry: <VisibleObject> with <geometry_files> or a <GeometrySet>.
    void readVisibleObject(const XMLElement* body, const std::string& framePath) {
        const XMLElement* vo = body->FirstChildElement("VisibleObject");
        if (!vo)
            return;
        const Eigen::Vector3d scale = readVec3(vo, "scale_factors", Eigen::Vector3d::Ones());
        if (const XMLElement* files = vo->FirstChildElement("geometry_files"))
            for (const auto& file : splitWords(trim(files->GetText()))) {
                OpenSimMeshGeometry mesh;
                mesh.name = file;
                mesh.meshFile = file;
                mesh.scaleFactors = scale;
                mesh.line = files->GetLineNum();
                addMesh(mesh, framePath, framePath);
            }
        if (const XMLElement* set = vo->FirstChildElement("GeometrySet"))
            if (const XMLElement* objects = set->FirstChildElement("objects"))
                for (const XMLElement* g = objects->FirstChildElement("DisplayGeometry"); g;
                     g = g->NextSiblingElement("DisplayGeometry")) {
                    OpenSimMeshGeometry mesh;
                    mesh.meshFile = readText(g, "geometry_file");
                    mesh.name = nameOf(g).empty() ? mesh.meshFile : nameOf(g);
                    mesh.scaleFactors =
                        readVec3(g, "scale_factors", Eigen::Vector3d::Ones()).cwiseProduct(scale);
                    mesh.line = g->GetLineNum();
                    std::string frame = framePath;
                    if (const XMLElement* transform = g->FirstChildElement("transform")) {
                        // rotations (body-fixed XYZ) then translation
                        const auto v = parseDoubles(transform, 6);
                        OpenSimFrame f;
                        f.kind = OpenSimFrame::Kind::Offset;
                        f.name = mesh.name + "_frame";
                        f.path = framePath + "/" + f.name;
                        f.parent = framePath;
                        f.orientation_rad = Eigen::Vector3d(v[0], v[1], v[2]);
                        f.translation_m = Eigen::Vector3d(v[3], v[4], v[5]);
                        f.line = mesh.line;
                        if (!m_model.findFrame(f.path))
                            addFrame(f);
                        frame = f.path;
                    }
                    addMesh(mesh, frame, frame);
                }
    }

    // ---- joints ----------------------------------------------------------------------------

    void readCoordinates(const XMLElement* holder, OpenSimJoint& joint) {
        for (const XMLElement* c = holder->FirstChildElement("Coordinate"); c;
             c = c->NextSiblingElement("Coordinate")) {
            OpenSimCoordinate coordinate;
            coordinate.name = nameOf(c);
            coordinate.joint = joint.name;
            coordinate.line = c->GetLineNum();
            if (coordinate.name.empty())
                fail(coordinate.line, "a Coordinate of joint '" + joint.name + "' has no name");
            if (m_model.findCoordinate(coordinate.name))
                fail(coordinate.line, "two coordinates are named '" + coordinate.name + "'");
            coordinate.defaultValue = readDouble(c, "default_value", 0.0);
            if (const XMLElement* range = c->FirstChildElement("range")) {
                const auto r = parseDoubles(range, 2);
                coordinate.rangeMin = r[0];
                coordinate.rangeMax = r[1];
            }
            if (const XMLElement* locked = c->FirstChildElement("locked"))
                coordinate.locked = parseBool(locked);
            if (const XMLElement* clamped = c->FirstChildElement("clamped"))
                coordinate.clamped = parseBool(clamped);
            joint.coordinates.push_back(coordinate.name);
            m_model.coordinates.push_back(coordinate);
        }
    }

    void readSpatialTransform(const XMLElement* st, OpenSimJoint& joint) {
        static const char* kAxisNames[6] = {"rotation1",    "rotation2",    "rotation3",
                                            "translation1", "translation2", "translation3"};
        static const Eigen::Vector3d kDefaultAxes[6] = {
            Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
            Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
        joint.spatialTransform.resize(6);
        for (int i = 0; i < 6; ++i) {
            joint.spatialTransform[i].name = kAxisNames[i];
            joint.spatialTransform[i].isRotation = i < 3;
            joint.spatialTransform[i].axis = kDefaultAxes[i];
        }
        for (const XMLElement* a = st->FirstChildElement("TransformAxis"); a;
             a = a->NextSiblingElement("TransformAxis")) {
            const std::string name = nameOf(a);
            int index = -1;
            for (int i = 0; i < 6; ++i)
                if (name == kAxisNames[i])
                    index = i;
            if (index < 0)
                fail(a->GetLineNum(), "TransformAxis '" + name + "' of joint '" + joint.name +
                                          "': expected rotation1..3 or translation1..3");
            OpenSimTransformAxis& axis = joint.spatialTransform[index];
            if (const XMLElement* direction = a->FirstChildElement("axis")) {
                axis.axis = parseVec3(direction);
                if (axis.axis.norm() < 1e-12)
                    fail(direction->GetLineNum(), "TransformAxis '" + name + "' of joint '" +
                                                      joint.name + "' has a zero axis");
                axis.axis.normalize();
            }
            if (const XMLElement* coordinates = a->FirstChildElement("coordinates"))
                axis.coordinates = splitWords(trim(coordinates->GetText()));
            for (const auto& c : axis.coordinates)
                if (std::find(joint.coordinates.begin(), joint.coordinates.end(), c) ==
                    joint.coordinates.end())
                    fail(a->GetLineNum(), "TransformAxis '" + name + "' of joint '" + joint.name +
                                              "' uses coordinate '" + c +
                                              "', which is not one of the joint's coordinates");
            if (const XMLElement* f = findFunctionIn(a))
                axis.function = parseFunction(f);
            else if (!axis.coordinates.empty())
                // OpenSim's default for an axis with a coordinate and no function: identity.
                axis.function = OpenSimFunction::makeLinear(1.0, 0.0);
        }
    }

    void readJointCommon(const XMLElement* e, OpenSimJoint& joint) {
        if (const XMLElement* coords = e->FirstChildElement("coordinates"))
            readCoordinates(coords, joint);
        if (const XMLElement* set = e->FirstChildElement("CoordinateSet"))
            if (const XMLElement* objects = set->FirstChildElement("objects"))
                readCoordinates(objects, joint);
        if (const XMLElement* st = e->FirstChildElement("SpatialTransform"))
            readSpatialTransform(st, joint);
        else if (joint.type == "CustomJoint")
            fail(e->GetLineNum(), "CustomJoint '" + joint.name + "' has no SpatialTransform");
        if (joint.type == "ScapulothoracicJoint") {
            joint.ellipsoidRadii_m =
                readVec3(e, "thoracic_ellipsoid_radii_x_y_z", Eigen::Vector3d::Zero());
            if (const XMLElement* o = findProperty(e, "scapula_winging_axis_origin")) {
                const auto v = parseDoubles(o, 2);
                joint.wingingAxisOrigin_m = Eigen::Vector2d(v[0], v[1]);
            }
            joint.wingingAxisDirection_rad = readDouble(e, "scapula_winging_axis_direction", 0.0);
        } else if (joint.type == "EllipsoidJoint") {
            joint.ellipsoidRadii_m = readVec3(e, "radii_x_y_z", Eigen::Vector3d::Zero());
        }
        if (const XMLElement* reverse = e->FirstChildElement("reverse"))
            if (parseBool(reverse))
                fail(reverse->GetLineNum(),
                     "joint '" + joint.name + "' is reversed; reversed joints are not supported");
    }

    void readJoint(const XMLElement* e) {
        OpenSimJoint joint;
        joint.type = e->Name();
        joint.name = nameOf(e);
        joint.path = "/jointset/" + joint.name;
        joint.line = e->GetLineNum();
        if (joint.name.empty())
            fail(joint.line, "a " + joint.type + " without a name");
        if (const XMLElement* frames = e->FirstChildElement("frames"))
            for (const XMLElement* f = frames->FirstChildElement("PhysicalOffsetFrame"); f;
                 f = f->NextSiblingElement("PhysicalOffsetFrame"))
                readOffsetFrame(f, joint.path);
        readJointCommon(e, joint);
        const std::string rawParent = readText(e, "socket_parent_frame");
        const std::string rawChild = readText(e, "socket_child_frame");
        addJoint(joint, rawParent, rawChild);
    }

    // OpenSim 3: <Body><Joint><CustomJoint> with parent_body and the two offsets.
    void readLegacyJoint(const XMLElement* e, const std::string& childBody) {
        OpenSimJoint joint;
        joint.type = e->Name();
        joint.name = nameOf(e).empty() ? childBody + "_joint" : nameOf(e);
        joint.path = "/jointset/" + joint.name;
        joint.line = e->GetLineNum();
        const std::string parentBody = readText(e, "parent_body");
        if (parentBody.empty())
            fail(joint.line, "joint '" + joint.name + "' names no parent_body");
        OpenSimFrame pf;
        pf.kind = OpenSimFrame::Kind::Offset;
        pf.name = parentBody + "_offset";
        pf.path = joint.path + "/" + pf.name;
        pf.line = joint.line;
        pf.translation_m = readVec3(e, "location_in_parent", Eigen::Vector3d::Zero());
        pf.orientation_rad = readVec3(e, "orientation_in_parent", Eigen::Vector3d::Zero());
        OpenSimFrame cf = pf;
        cf.name = childBody + "_offset";
        if (cf.name == pf.name)
            cf.name += "_child";
        cf.path = joint.path + "/" + cf.name;
        cf.translation_m = readVec3(e, "location", Eigen::Vector3d::Zero());
        cf.orientation_rad = readVec3(e, "orientation", Eigen::Vector3d::Zero());
        const std::size_t pi = addFrame(pf), ci = addFrame(cf);
        const int line = joint.line;
        m_resolvers.push_back([this, pi, ci, parentBody, childBody, line] {
            m_model.frames[pi].parent = resolveFrame(parentBody, "/", line, "parent_body");
            m_model.frames[ci].parent = resolveFrame(childBody, "/", line, "child body");
        });
        readJointCommon(e, joint);
        addJoint(joint, pf.name, cf.name);
    }

    void addJoint(OpenSimJoint joint, const std::string& rawParent, const std::string& rawChild) {
        m_model.joints.push_back(joint);
        const std::size_t index = m_model.joints.size() - 1;
        const std::string path = joint.path;
        const int line = joint.line;
        m_resolvers.push_back([this, index, rawParent, rawChild, path, line] {
            m_model.joints[index].parentFrame =
                resolveFrame(rawParent, path, line, "joint '" + path + "' socket_parent_frame");
            m_model.joints[index].childFrame =
                resolveFrame(rawChild, path, line, "joint '" + path + "' socket_child_frame");
        });
    }

    // ---- markers, forces, constraints ------------------------------------------------------

    void readMarker(const XMLElement* e) {
        OpenSimMarker marker;
        marker.name = nameOf(e);
        marker.line = e->GetLineNum();
        marker.location_m = readVec3(e, "location", Eigen::Vector3d::Zero());
        std::string raw = readText(e, "socket_parent_frame");
        if (raw.empty())
            raw = readText(e, "body");  // OpenSim 3
        m_model.markers.push_back(marker);
        const std::size_t index = m_model.markers.size() - 1;
        const std::string path = "/markerset/" + marker.name;
        m_resolvers.push_back([this, index, raw, path] {
            auto& m = m_model.markers[index];
            m.frame = resolveFrame(raw, path, m.line, "marker '" + m.name + "'");
        });
    }

    void readPathPoint(const XMLElement* e, const std::string& ownerPath,
                       OpenSimPathActuator& actuator, std::size_t actuatorIndex) {
        OpenSimPathPoint point;
        point.type = e->Name();
        point.name = nameOf(e);
        point.line = e->GetLineNum();
        if (point.type == "ConditionalPathPoint")
            point.kind = OpenSimPathPoint::Kind::Conditional;
        else if (point.type == "MovingPathPoint")
            point.kind = OpenSimPathPoint::Kind::Moving;
        else if (point.type != "PathPoint")
            warn(point.line, "path point '" + point.name + "' of '" + actuator.name +
                                 "' has type " + point.type + ": read as a fixed PathPoint");
        point.location_m = readVec3(e, "location", Eigen::Vector3d::Zero());
        std::string rawFrame = readText(e, "socket_parent_frame");
        if (rawFrame.empty())
            rawFrame = readText(e, "body");  // OpenSim 3
        std::string rawCondition;
        std::array<std::string, 3> rawMoving;
        if (point.kind == OpenSimPathPoint::Kind::Conditional) {
            rawCondition = readText(e, "socket_coordinate");
            if (rawCondition.empty())
                rawCondition = readText(e, "coordinate");
            const XMLElement* range = e->FirstChildElement("range");
            if (!range)
                fail(point.line, "ConditionalPathPoint '" + point.name + "' without a range");
            const auto r = parseDoubles(range, 2);
            point.rangeMin = r[0];
            point.rangeMax = r[1];
        } else if (point.kind == OpenSimPathPoint::Kind::Moving) {
            const char* sockets[3] = {"socket_x_coordinate", "socket_y_coordinate",
                                      "socket_z_coordinate"};
            const char* legacy[3] = {"x_coordinate", "y_coordinate", "z_coordinate"};
            const char* functions[3] = {"x_location", "y_location", "z_location"};
            for (int k = 0; k < 3; ++k) {
                rawMoving[k] = readText(e, sockets[k]);
                if (rawMoving[k].empty())
                    rawMoving[k] = readText(e, legacy[k]);
                const XMLElement* holder = e->FirstChildElement(functions[k]);
                const XMLElement* f = findFunctionIn(holder);
                if (f)
                    point.locationFunctions[k] = parseFunction(f);
                else
                    point.locationFunctions[k] = OpenSimFunction::makeConstant(point.location_m[k]);
            }
        }
        actuator.pathPoints.push_back(point);
        const std::size_t pointIndex = actuator.pathPoints.size() - 1;
        const std::string path = ownerPath + "/" + point.name;
        m_resolvers.push_back([this, actuatorIndex, pointIndex, rawFrame, rawCondition, rawMoving,
                               path] {
            auto& p = m_model.pathActuators[actuatorIndex].pathPoints[pointIndex];
            p.frame = resolveFrame(rawFrame, path, p.line, "path point '" + path + "'");
            if (p.kind == OpenSimPathPoint::Kind::Conditional)
                p.conditionCoordinate =
                    resolveCoordinate(rawCondition, p.line, "path point '" + path + "'");
            if (p.kind == OpenSimPathPoint::Kind::Moving)
                for (int k = 0; k < 3; ++k) {
                    if (rawMoving[k].empty()) {
                        if (!p.locationFunctions[k].isConstant())
                            fail(p.line,
                                 "MovingPathPoint '" + path +
                                     "' has a varying location function without its coordinate");
                        continue;
                    }
                    p.locationCoordinates[k] =
                        resolveCoordinate(rawMoving[k], p.line, "path point '" + path + "'");
                }
        });
    }

    void readForce(const XMLElement* e) {
        const XMLElement* path = e->FirstChildElement("GeometryPath");
        if (!path) {
            m_model.otherComponents.push_back({"ForceSet", e->Name(), nameOf(e), e->GetLineNum()});
            return;
        }
        OpenSimPathActuator actuator;
        actuator.type = e->Name();
        actuator.name = nameOf(e);
        actuator.line = e->GetLineNum();
        actuator.maxIsometricForce_N =
            readDouble(e, "max_isometric_force", readDouble(e, "optimal_force", 0.0));
        actuator.optimalFiberLength_m = readDouble(e, "optimal_fiber_length", 0.0);
        actuator.tendonSlackLength_m = readDouble(e, "tendon_slack_length", 0.0);
        actuator.pennationAngleAtOptimal_rad = readDouble(e, "pennation_angle_at_optimal", 0.0);
        m_model.pathActuators.push_back(actuator);
        const std::size_t index = m_model.pathActuators.size() - 1;
        const std::string pathName = nameOf(path).empty() ? "geometrypath" : nameOf(path);
        const std::string ownerPath = "/forceset/" + actuator.name + "/" + pathName;
        if (const XMLElement* set = path->FirstChildElement("PathPointSet"))
            if (const XMLElement* objects = set->FirstChildElement("objects"))
                for (const XMLElement* p = objects->FirstChildElement(); p;
                     p = p->NextSiblingElement())
                    readPathPoint(p, ownerPath, m_model.pathActuators[index], index);
        if (const XMLElement* set = path->FirstChildElement("PathWrapSet"))
            if (const XMLElement* objects = set->FirstChildElement("objects"))
                for (const XMLElement* w = objects->FirstChildElement("PathWrap"); w;
                     w = w->NextSiblingElement("PathWrap"))
                    m_model.pathActuators[index].wrapObjects.push_back(readText(w, "wrap_object"));
    }

    void readConstraint(const XMLElement* e) {
        OpenSimConstraint c;
        c.type = e->Name();
        c.name = nameOf(e);
        c.line = e->GetLineNum();
        if (const XMLElement* enforced = e->FirstChildElement("isEnforced"))
            c.isEnforced = parseBool(enforced);
        else if (const XMLElement* disabled = e->FirstChildElement("isDisabled"))
            c.isEnforced = !parseBool(disabled);  // OpenSim 3
        std::string raw1, raw2;
        if (c.type == "PointConstraint") {
            raw1 = readText(e, "socket_body_1");
            raw2 = readText(e, "socket_body_2");
            if (raw1.empty())
                raw1 = readText(e, "body_1");
            if (raw2.empty())
                raw2 = readText(e, "body_2");
            c.location1_m = readVec3(e, "location_body_1", Eigen::Vector3d::Zero());
            c.location2_m = readVec3(e, "location_body_2", Eigen::Vector3d::Zero());
        } else if (c.type == "CoordinateCouplerConstraint") {
            const XMLElement* f =
                findFunctionIn(e->FirstChildElement("coupled_coordinates_function"));
            if (!f)
                fail(c.line, "CoordinateCouplerConstraint '" + c.name + "' without a function");
            c.couplerFunction = parseFunction(f);
            c.independentCoordinates = splitWords(readText(e, "independent_coordinate_names"));
            c.dependentCoordinate = readText(e, "dependent_coordinate_name");
        }
        m_model.constraints.push_back(c);
        const std::size_t index = m_model.constraints.size() - 1;
        const std::string path = "/constraintset/" + c.name;
        m_resolvers.push_back([this, index, raw1, raw2, path] {
            auto& k = m_model.constraints[index];
            if (k.type == "PointConstraint") {
                k.frame1 = resolveFrame(raw1, path, k.line, "constraint '" + k.name + "' body 1");
                k.frame2 = resolveFrame(raw2, path, k.line, "constraint '" + k.name + "' body 2");
            } else if (k.type == "CoordinateCouplerConstraint") {
                for (const auto& c : k.independentCoordinates)
                    resolveCoordinate(c, k.line, "constraint '" + k.name + "'");
                resolveCoordinate(k.dependentCoordinate, k.line, "constraint '" + k.name + "'");
            }
        });
    }

    // ---- the model -------------------------------------------------------------------------

    template <class F>
    void forEachObject(const XMLElement* model, const char* setName, F&& f) {
        const XMLElement* set = model->FirstChildElement(setName);
        if (!set)
            return;
        if (const XMLElement* objects = set->FirstChildElement("objects"))
            for (const XMLElement* o = objects->FirstChildElement(); o; o = o->NextSiblingElement())
                f(o);
    }

    void readModel(const XMLElement* e) {
        m_model.name = nameOf(e);
        if (const XMLElement* defaults = e->FirstChildElement("defaults"))
            for (const XMLElement* d = defaults->FirstChildElement(); d;
                 d = d->NextSiblingElement())
                m_defaults[d->Name()] = d;
        if (const XMLElement* g = e->FirstChildElement("gravity"))
            m_model.gravity_G = parseVec3(g);
        if (const XMLElement* u = e->FirstChildElement("length_units"))
            m_model.lengthUnits = trim(u->GetText());
        if (const XMLElement* u = e->FirstChildElement("force_units"))
            m_model.forceUnits = trim(u->GetText());
        if (m_model.lengthUnits != "meters" && m_model.lengthUnits != "m")
            warn(e->GetLineNum(),
                 "length_units '" + m_model.lengthUnits +
                     "': values are used as they are (OpenSim computes in metres)");

        if (const XMLElement* ground = e->FirstChildElement("Ground"))
            readGround(ground);
        forEachObject(e, "BodySet", [&](const XMLElement* b) {
            if (std::strcmp(b->Name(), "Body") == 0)
                readBody(b);
            else
                fail(b->GetLineNum(), std::string("unsupported body type ") + b->Name());
        });
        if (!m_model.findFrame("/ground")) {
            OpenSimFrame ground;
            ground.kind = OpenSimFrame::Kind::Ground;
            ground.name = "ground";
            ground.path = "/ground";
            addFrame(ground);
        }
        forEachObject(e, "JointSet", [&](const XMLElement* j) { readJoint(j); });
        for (const auto& legacy : m_legacyJoints)
            readLegacyJoint(legacy.first, legacy.second);
        forEachObject(e, "ConstraintSet", [&](const XMLElement* c) { readConstraint(c); });
        forEachObject(e, "ForceSet", [&](const XMLElement* f) { readForce(f); });
        forEachObject(e, "MarkerSet", [&](const XMLElement* m) {
            if (std::strcmp(m->Name(), "Marker") == 0)
                readMarker(m);
            else
                m_model.otherComponents.push_back(
                    {"MarkerSet", m->Name(), nameOf(m), m->GetLineNum()});
        });
        for (const char* set : {"ContactGeometrySet", "ProbeSet", "ControllerSet"})
            forEachObject(e, set, [&](const XMLElement* o) {
                m_model.otherComponents.push_back({set, o->Name(), nameOf(o), o->GetLineNum()});
            });
        forEachObject(e, "ComponentSet", [&](const XMLElement* o) {
            m_model.otherComponents.push_back(
                {"ComponentSet", o->Name(), nameOf(o), o->GetLineNum()});
        });
        // Model-level components: offset frames are kept, the rest listed.
        if (const XMLElement* components = e->FirstChildElement("components"))
            for (const XMLElement* c = components->FirstChildElement(); c;
                 c = c->NextSiblingElement()) {
                if (std::strcmp(c->Name(), "PhysicalOffsetFrame") == 0)
                    readOffsetFrame(c, "");
                else
                    m_model.otherComponents.push_back(
                        {"components", c->Name(), nameOf(c), c->GetLineNum()});
            }
    }

    void validate() {
        // Every offset frame must end on a body or ground (no cycles).
        for (const auto& f : m_model.frames) {
            const OpenSimFrame* current = &f;
            for (std::size_t steps = 0; current->kind == OpenSimFrame::Kind::Offset; ++steps) {
                if (steps > m_model.frames.size())
                    fail(f.line, "the offset frames starting at '" + f.path + "' form a cycle");
                current = &m_model.getFrame(current->parent);
            }
        }
        for (const auto& j : m_model.joints)
            if (j.parentFrame == j.childFrame)
                fail(j.line, "joint '" + j.name + "' connects a frame to itself");
        for (const auto& c : m_model.constraints)
            if (c.type == "CoordinateCouplerConstraint" && c.independentCoordinates.size() != 1)
                warn(c.line,
                     "CoordinateCouplerConstraint '" + c.name + "' has " +
                         std::to_string(c.independentCoordinates.size()) +
                         " independent coordinates; only single-coordinate couplers are evaluated");
    }

    OpenSimModel m_model;
    OpenSimReadOptions m_options;
    fs::path m_modelDir;
    std::map<std::string, const XMLElement*> m_defaults;
    std::vector<std::pair<const XMLElement*, std::string>> m_legacyJoints;
    std::vector<std::function<void()>> m_resolvers;
};

}  // namespace

OpenSimModel parseOpenSimModel(const std::string& xml, const std::string& sourcePath,
                               const OpenSimReadOptions& options) {
    return Reader(sourcePath, options).read(xml);
}

OpenSimModel readOpenSimModel(const std::string& path, const OpenSimReadOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path + ": cannot open the OpenSim model file");
    std::ostringstream contents;
    contents << in.rdbuf();
    if (in.bad())
        throw Error(path + ": read error");
    return parseOpenSimModel(contents.str(), path, options);
}

}  // namespace shellmuscle
