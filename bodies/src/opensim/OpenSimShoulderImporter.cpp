#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/VtpReader.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace shellmuscle {

namespace {

std::string toLower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool sameName(const std::string& a, const std::string& b) {
    return toLower(a) == toLower(b);
}

std::string formatVector(const Eigen::Vector3d& v) {
    std::ostringstream os;
    os.precision(4);
    os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
    return os.str();
}

TriangleMesh loadMeshByExtension(const std::string& path) {
    const std::string lower = toLower(path);
    if (lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".vtp") == 0)
        return readVtpPolyData(path);
    throw Error(path +
                ": only .vtp meshes are read by the default loader; pass "
                "OpenSimShoulderImportOptions::loadMesh for other formats");
}

// A frame from an origin and two (not necessarily orthogonal) axis directions: the first is
// kept, the second orthogonalised, the third completes a right-handed set. Order of axes given
// by the indices (e.g. y first then z).
bool makeFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& first, int firstAxis,
               const Eigen::Vector3d& second, int secondAxis, Eigen::Isometry3d& X) {
    if (first.norm() < 1e-9 || second.norm() < 1e-9)
        return false;
    const Eigen::Vector3d a = first.normalized();
    Eigen::Vector3d b = second - second.dot(a) * a;
    if (b.norm() < 1e-9 * second.norm())
        return false;
    b.normalize();
    Eigen::Matrix3d R;
    R.col(firstAxis) = a;
    R.col(secondAxis) = b;
    const int third = 3 - firstAxis - secondAxis;
    // Right-handed: e_third = e_(third+1) x e_(third+2) cyclically.
    R.col(third) = R.col((third + 1) % 3).cross(R.col((third + 2) % 3));
    X.setIdentity();
    X.linear() = R;
    X.translation() = origin;
    return true;
}

// Working data of one bone, in its reference frame S (an OpenSim body frame) until the end.
struct BoneWork {
    std::string name;
    std::vector<std::string> bodies;  // OpenSim body paths, reference first
    Eigen::Isometry3d X_GS = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d X_SB = Eigen::Isometry3d::Identity();    // final frame B in S
    Eigen::Isometry3d X_SIsb = Eigen::Isometry3d::Identity();  // ISB frame in S (if any)
    bool hasIsb = false;
    std::map<std::string, Eigen::Vector3d> landmarks_S;
    std::vector<Eigen::Vector3d> vertices_S;
    std::vector<Eigen::Vector3i> triangles;
    std::vector<std::string> meshSources;
};

class Import {
public:
    Import(const OpenSimModel& model, const OpenSimShoulderImportOptions& options)
        : m_model(model), m_options(options), m_kinematics(model) {}

    ShoulderModelDescription run() {
        m_out.name = m_model.name;
        m_out.source = m_model.sourcePath;
        calcRestPose();
        identifyBones();
        collectLandmarks();
        calcJointCentres();
        calcFrames();
        fillBones();
        loadMeshes();
        fillJoints();
        fillGlenoidAndHead();
        fillScapulothoracicContact();
        fillLigaments();
        fillMusclePaths();
        listUnusedElements();
        return std::move(m_out);
    }

private:
    [[noreturn]] void fail(const std::string& message) const {
        throw Error(m_model.sourcePath + ": " + message);
    }
    void warn(const std::string& message) {
        m_out.warnings.push_back(m_model.sourcePath + ": " + message);
    }
    void warnAt(int line, const std::string& message) {
        m_out.warnings.push_back(m_model.where(line) + ": " + message);
    }

    // ---- 1. rest pose ------------------------------------------------------------------

    void calcRestPose() {
        std::vector<std::string> notes;
        m_q = m_kinematics.calcDefaultCoordinateValues(&notes);
        for (const auto& [name, value] : m_options.coordinateOverrides) {
            if (!m_model.findCoordinate(name))
                fail("coordinate override '" + name + "' names no coordinate of the model");
            m_q[name] = value;
        }
        bool hasPointConstraints = false;
        for (const auto& c : m_model.constraints)
            hasPointConstraints |= c.type == "PointConstraint" && c.isEnforced;
        if (hasPointConstraints) {
            if (m_options.assembleConstraints)
                m_q = m_kinematics.calcAssembledCoordinateValues(m_q, 1e-12, &notes);
            else
                notes.push_back(m_model.sourcePath +
                                ": PointConstraints not assembled: violation " +
                                std::to_string(m_kinematics.calcPointConstraintViolation(m_q)) +
                                " m at the rest pose");
        }
        for (const auto& c : m_model.coordinates) {
            const double v = m_q.at(c.name);
            if (v < c.rangeMin - 1e-12 || v > c.rangeMax + 1e-12)
                notes.push_back(m_model.where(c.line) + ": rest value " + std::to_string(v) +
                                " of coordinate '" + c.name + "' is outside its range [" +
                                std::to_string(c.rangeMin) + ", " + std::to_string(c.rangeMax) +
                                "]");
        }
        m_poses = m_kinematics.calcBodyPosesInGround(m_q, &notes);
        m_out.warnings.insert(m_out.warnings.end(), notes.begin(), notes.end());
    }

    // ---- 2. bones ----------------------------------------------------------------------

    const OpenSimBody* findBodyNamed(const std::vector<std::string>& names) const {
        for (const auto& n : names)
            for (const auto& b : m_model.bodies)
                if (sameName(b.name, n))
                    return &b;
        return nullptr;
    }

    static std::string joinNames(const std::vector<std::string>& names) {
        std::string s;
        for (const auto& n : names)
            s += (s.empty() ? "" : ", ") + n;
        return s;
    }

    void addBone(const std::string& bone, std::vector<std::string> bodies) {
        BoneWork w;
        w.name = bone;
        w.bodies = std::move(bodies);
        for (const auto& b : w.bodies) {
            if (!m_poses.count(b))
                fail("body '" + b + "' of bone '" + bone +
                     "' has no rest pose (see the warnings about its joints)");
            m_boneOfBody[b] = bone;
        }
        w.X_GS = m_poses.at(w.bodies.front());
        m_bones[bone] = w;
        m_boneOrder.push_back(bone);
    }

    void identifyBones() {
        const std::pair<const char*, const std::vector<std::string>*> required[] = {
            {bone::kThorax, &m_options.thoraxBodies},
            {bone::kClavicle, &m_options.clavicleBodies},
            {bone::kScapula, &m_options.scapulaBodies},
            {bone::kHumerus, &m_options.humerusBodies}};
        for (const auto& [bone, names] : required) {
            const OpenSimBody* body = findBodyNamed(*names);
            if (!body)
                fail("model '" + m_model.name + "' has no body for the " + bone + " (tried " +
                     joinNames(*names) + "; set OpenSimShoulderImportOptions to map it)");
            if (m_boneOfBody.count(body->path))
                fail("body '" + body->name + "' is mapped to two bones");
            addBone(bone, {body->path});
        }
        std::vector<std::string> forearm;
        for (const auto& n : m_options.forearmBodies)
            for (const auto& b : m_model.bodies)
                if (sameName(b.name, n) && !m_boneOfBody.count(b.path) &&
                    std::find(forearm.begin(), forearm.end(), b.path) == forearm.end())
                    forearm.push_back(b.path);
        if (forearm.empty()) {
            warn("no forearm body (tried " + joinNames(m_options.forearmBodies) +
                 "): the description has no forearm");
            return;
        }
        if (m_options.forearmIncludesDescendants) {
            for (const auto& b : m_model.bodies) {
                if (m_boneOfBody.count(b.path) ||
                    std::find(forearm.begin(), forearm.end(), b.path) != forearm.end())
                    continue;
                for (const auto& root : forearm)
                    if (!m_kinematics.findJointChain(root, b.path).empty()) {
                        forearm.push_back(b.path);
                        break;
                    }
            }
        }
        addBone(bone::kForearm, forearm);
    }

    bool hasBone(const std::string& bone) const { return m_bones.count(bone) > 0; }

    // The bone and pose in its reference frame S of an OpenSim frame; false if not on a bone.
    bool locateFrame(const std::string& framePath, std::string& bone, Eigen::Isometry3d& X_SF,
                     std::string* body = nullptr) const {
        Eigen::Isometry3d X_BodyF;
        const OpenSimFrame& base = m_kinematics.findBaseFrame(framePath, X_BodyF);
        if (body)
            *body = base.path;
        const auto it = m_boneOfBody.find(base.path);
        if (it == m_boneOfBody.end())
            return false;
        bone = it->second;
        X_SF = m_bones.at(bone).X_GS.inverse() * m_poses.at(base.path) * X_BodyF;
        return true;
    }

    // A point given in one bone's S frame, at rest, in another bone's S frame.
    Eigen::Vector3d transferPoint(const std::string& from, const std::string& to,
                                  const Eigen::Vector3d& p_SFrom) const {
        return m_bones.at(to).X_GS.inverse() * (m_bones.at(from).X_GS * p_SFrom);
    }

    // ---- 3. landmarks ------------------------------------------------------------------

    void collectLandmarks() {
        std::map<std::string, std::vector<std::string>> markersOfBone;
        for (const auto& marker : m_model.markers) {
            std::string bone, body;
            Eigen::Isometry3d X_SF;
            if (!locateFrame(marker.frame, bone, X_SF, &body)) {
                warnAt(marker.line, "marker '" + marker.name + "' is on '" + body +
                                        "', which is not part of a bone: not used");
                continue;
            }
            m_bones[bone].landmarks_S[marker.name] = X_SF * marker.location_m;
            markersOfBone[bone].push_back(marker.name);
        }
        // ISB names: for each, the first listed marker present on the bone.
        for (auto& [bone, names] : markersOfBone) {
            auto& landmarks = m_bones[bone].landmarks_S;
            std::set<std::string> assigned;
            for (const auto& [markerName, isbName] : m_options.markerLandmarks) {
                if (assigned.count(isbName))
                    continue;
                for (const auto& n : names)
                    if (sameName(n, markerName)) {
                        landmarks[isbName] = landmarks.at(n);
                        assigned.insert(isbName);
                        break;
                    }
            }
        }
    }

    bool getLandmark(const std::string& bone, const std::string& name, Eigen::Vector3d& p_S) const {
        const auto b = m_bones.find(bone);
        if (b == m_bones.end())
            return false;
        const auto it = b->second.landmarks_S.find(name);
        if (it == b->second.landmarks_S.end())
            return false;
        p_S = it->second;
        return true;
    }

    // ---- 5. joint centres (in S frames) --------------------------------------------------

    struct JointCentre {
        bool found = false;
        std::string name;
        Eigen::Vector3d p_ChildS = Eigen::Vector3d::Zero();
        const OpenSimJoint* lastJoint = nullptr;
        const OpenSimJoint* firstJoint = nullptr;
    };

    JointCentre findChainCentre(const std::string& parentBone, const std::string& childBone) const {
        JointCentre centre;
        if (!hasBone(parentBone) || !hasBone(childBone))
            return centre;
        const auto chain = m_kinematics.findJointChain(m_bones.at(parentBone).bodies.front(),
                                                       m_bones.at(childBone).bodies.front());
        if (chain.empty())
            return centre;
        std::string bone;
        Eigen::Isometry3d X_SC;
        if (!locateFrame(chain.back()->childFrame, bone, X_SC) || bone != childBone)
            return centre;
        centre.found = true;
        centre.p_ChildS = X_SC.translation();
        centre.lastJoint = chain.back();
        centre.firstJoint = chain.front();
        for (const auto* j : chain)
            centre.name += (centre.name.empty() ? "" : "+") + j->name;
        return centre;
    }

    void calcJointCentres() {
        m_sc = findChainCentre(bone::kThorax, bone::kClavicle);
        if (!m_sc.found) {
            m_sc.name = "sternoclavicular";
            Eigen::Vector3d p;
            if (getLandmark(bone::kClavicle, "SC", p)) {
                m_sc.p_ChildS = p;
                warn("no joint chain from thorax to clavicle: the SC centre is the SC landmark");
            } else {
                warn(
                    "no joint chain from thorax to clavicle and no SC landmark: the SC centre is "
                    "the clavicle's origin");
            }
            m_sc.found = true;
        }
        m_ac = findChainCentre(bone::kClavicle, bone::kScapula);
        if (!m_ac.found) {
            m_ac.name = "acromioclavicular";
            // The thoracoscapular model closes the shoulder girdle with a PointConstraint.
            for (const auto& c : m_model.constraints) {
                if (c.type != "PointConstraint" || !c.isEnforced)
                    continue;
                std::string bone1, bone2;
                Eigen::Isometry3d X1, X2;
                if (!locateFrame(c.frame1, bone1, X1) || !locateFrame(c.frame2, bone2, X2))
                    continue;
                if (bone1 == bone::kClavicle && bone2 == bone::kScapula)
                    m_ac.p_ChildS = X2 * c.location2_m;
                else if (bone2 == bone::kClavicle && bone1 == bone::kScapula)
                    m_ac.p_ChildS = X1 * c.location1_m;
                else
                    continue;
                m_ac.found = true;
                m_ac.name = c.name;
                m_usedConstraints.insert(&c);
                warnAt(c.line, "PointConstraint '" + c.name +
                                   "' between clavicle and scapula gives the AC joint centre");
                break;
            }
            Eigen::Vector3d p;
            if (!m_ac.found && getLandmark(bone::kScapula, "AC", p)) {
                m_ac.p_ChildS = p;
                m_ac.found = true;
                warn(
                    "no joint or PointConstraint between clavicle and scapula: the AC centre is "
                    "the scapula's AC landmark");
            }
            if (!m_ac.found)
                fail(
                    "cannot place the acromioclavicular joint: no joint chain or PointConstraint "
                    "between clavicle and scapula and no AC landmark on the scapula");
        }
        m_gh = findChainCentre(bone::kScapula, bone::kHumerus);
        if (!m_gh.found) {
            m_gh.name = "glenohumeral";
            Eigen::Vector3d p;
            if (getLandmark(bone::kHumerus, "GH", p))
                m_gh.p_ChildS = p;
            else
                warn(
                    "no joint chain from scapula to humerus and no GH landmark: GH is the humerus "
                    "origin");
            m_gh.found = true;
        }
        m_elbow = findChainCentre(bone::kHumerus, bone::kForearm);
        if (hasBone(bone::kForearm) && !m_elbow.found)
            warn(
                "no joint chain from humerus to forearm: the elbow centre is the forearm's origin");

        // Joint centres stand in for missing landmarks; AC is shared by clavicle and scapula.
        auto& clavicle = m_bones.at(bone::kClavicle).landmarks_S;
        auto& scapula = m_bones.at(bone::kScapula).landmarks_S;
        auto& humerus = m_bones.at(bone::kHumerus).landmarks_S;
        if (!clavicle.count("SC")) {
            clavicle["SC"] = m_sc.p_ChildS;
            warn("landmark SC on the clavicle is the sternoclavicular joint centre");
        }
        if (!humerus.count("GH")) {
            humerus["GH"] = m_gh.p_ChildS;
            warn("landmark GH on the humerus is the glenohumeral joint centre");
        }
        if (!clavicle.count("AC") && scapula.count("AC")) {
            clavicle["AC"] = transferPoint(bone::kScapula, bone::kClavicle, scapula.at("AC"));
            warn("landmark AC on the clavicle is the scapula's AC at the rest pose");
        } else if (clavicle.count("AC") && !scapula.count("AC")) {
            scapula["AC"] = transferPoint(bone::kClavicle, bone::kScapula, clavicle.at("AC"));
            warn("landmark AC on the scapula is the clavicle's AC at the rest pose");
        }
    }

    // ---- 4. frames ---------------------------------------------------------------------

    bool needLandmarks(const std::string& bone, const std::vector<std::string>& names,
                       std::vector<Eigen::Vector3d>& points) {
        points.clear();
        std::string missing;
        for (const auto& n : names) {
            Eigen::Vector3d p;
            if (getLandmark(bone, n, p))
                points.push_back(p);
            else
                missing += (missing.empty() ? "" : ", ") + n;
        }
        if (!missing.empty()) {
            warn("the " + bone + " keeps its OpenSim frame: landmark(s) " + missing +
                 " missing for its ISB frame");
            return false;
        }
        return true;
    }

    void setIsb(const std::string& bone, bool ok, const Eigen::Isometry3d& X_SIsb) {
        BoneWork& w = m_bones.at(bone);
        if (!ok) {
            warn("the " + bone +
                 "'s ISB frame is degenerate (collinear landmarks): it keeps its "
                 "OpenSim frame");
            return;
        }
        w.hasIsb = true;
        w.X_SIsb = X_SIsb;
    }

    void calcFrames() {
        std::vector<Eigen::Vector3d> p;
        Eigen::Isometry3d X;
        // Thorax: y from mid(PX,T8) to mid(IJ,C7); z normal to (IJ, C7, mid(PX,T8)) to the
        // right; origin IJ.
        if (needLandmarks(bone::kThorax, {"IJ", "PX", "C7", "T8"}, p)) {
            const Eigen::Vector3d upper = 0.5 * (p[0] + p[2]), lower = 0.5 * (p[1] + p[3]);
            const Eigen::Vector3d z = (p[2] - p[0]).cross(lower - p[0]);
            setIsb(bone::kThorax, makeFrame(p[0], upper - lower, 1, z, 2, X), X);
        }
        // Clavicle: z from SC to AC; x normal to z and the thorax's y, forward; origin SC.
        if (needLandmarks(bone::kClavicle, {"SC", "AC"}, p)) {
            const BoneWork& thorax = m_bones.at(bone::kThorax);
            const Eigen::Vector3d yThorax_G =
                thorax.X_GS.linear() *
                (thorax.hasIsb ? thorax.X_SIsb.linear().col(1) : Eigen::Vector3d::UnitY().eval());
            const Eigen::Vector3d yThorax_S =
                m_bones.at(bone::kClavicle).X_GS.linear().transpose() * yThorax_G;
            const Eigen::Vector3d z = p[1] - p[0];
            setIsb(bone::kClavicle, makeFrame(p[0], z, 2, yThorax_S.cross(z), 0, X), X);
        }
        // Scapula: z from TS to AA; x normal to (AI, AA, TS), forward; origin AA.
        if (needLandmarks(bone::kScapula, {"AA", "TS", "AI"}, p)) {
            const Eigen::Vector3d z = p[0] - p[1];
            const Eigen::Vector3d x = (p[1] - p[2]).cross(p[0] - p[2]);
            setIsb(bone::kScapula, makeFrame(p[0], z, 2, x, 0, X), X);
        }
        // Humerus: y from mid(EL,EM) to GH; x normal to (EL, EM, GH), forward; origin GH.
        if (needLandmarks(bone::kHumerus, {"GH", "EL", "EM"}, p)) {
            const Eigen::Vector3d mid = 0.5 * (p[1] + p[2]);
            const Eigen::Vector3d x = (p[0] - p[2]).cross(p[1] - p[2]);
            setIsb(bone::kHumerus, makeFrame(p[0], p[0] - mid, 1, x, 0, X), X);
        }
        // Forearm: y from US to mid(EL,EM); x normal to (US, RS, mid), forward; origin US.
        if (hasBone(bone::kForearm)) {
            Eigen::Vector3d us, rs, el, em;
            if (getLandmark(bone::kForearm, "US", us) && getLandmark(bone::kForearm, "RS", rs) &&
                getLandmark(bone::kHumerus, "EL", el) && getLandmark(bone::kHumerus, "EM", em)) {
                const Eigen::Vector3d mid =
                    transferPoint(bone::kHumerus, bone::kForearm, 0.5 * (el + em));
                const Eigen::Vector3d x = (mid - us).cross(rs - us);
                setIsb(bone::kForearm, makeFrame(us, mid - us, 1, x, 0, X), X);
            } else {
                warn("the forearm keeps the frame of OpenSim body '" +
                     m_bones.at(bone::kForearm).bodies.front() +
                     "': landmarks US and RS (forearm) with EL and EM (humerus) are needed for "
                     "its ISB frame");
            }
        }
        for (auto& [name, w] : m_bones)
            w.X_SB = m_options.useIsbFrames && w.hasIsb ? w.X_SIsb : Eigen::Isometry3d::Identity();
        m_X_GT = m_bones.at(bone::kThorax).X_GS * m_bones.at(bone::kThorax).X_SB;
    }

    // ---- bones: mass, landmarks, pose ------------------------------------------------------

    Eigen::Vector3d toB(const std::string& bone, const Eigen::Vector3d& p_S) const {
        return m_bones.at(bone).X_SB.inverse() * p_S;
    }

    void fillBones() {
        for (const auto& name : m_boneOrder) {
            const BoneWork& w = m_bones.at(name);
            BoneDescription b;
            b.name = name;
            const Eigen::Isometry3d X_BS = w.X_SB.inverse();
            // Mass properties of the bone's bodies at rest, about the common centre of mass.
            double mass = 0;
            Eigen::Vector3d moment = Eigen::Vector3d::Zero();
            std::vector<std::pair<double, Eigen::Vector3d>> parts;
            std::vector<Eigen::Matrix3d> inertias;
            std::string invalid;
            for (const auto& bodyPath : w.bodies) {
                const OpenSimBody* body = nullptr;
                for (const auto& ob : m_model.bodies)
                    if (ob.path == bodyPath)
                        body = &ob;
                const Eigen::Vector3d principal =
                    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(body->getInertiaMatrix())
                        .eigenvalues();
                if (body->mass_kg > 0 &&
                    (principal(0) < 0 || principal(0) + principal(1) < principal(2) * (1 - 1e-9)))
                    invalid +=
                        (invalid.empty() ? "" : ", ") + body->name + " " + formatVector(principal);
                const Eigen::Isometry3d X_SBody = w.X_GS.inverse() * m_poses.at(bodyPath);
                const Eigen::Vector3d com_S = X_SBody * body->massCenter_m;
                const Eigen::Matrix3d R = X_SBody.linear();
                parts.emplace_back(body->mass_kg, com_S);
                inertias.push_back(R * body->getInertiaMatrix() * R.transpose());
                mass += body->mass_kg;
                moment += body->mass_kg * com_S;
            }
            const Eigen::Vector3d com_S =
                mass > 0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();
            Eigen::Matrix3d I_S = Eigen::Matrix3d::Zero();
            for (std::size_t i = 0; i < parts.size(); ++i) {
                const Eigen::Vector3d d = parts[i].second - com_S;
                I_S += inertias[i] +
                       parts[i].first *
                           (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
            }
            b.mass_kg = mass;
            if (!invalid.empty())
                warn("inertias of the " + name + "'s bodies that violate the triangle inequality " +
                     "(principal moments, kg m^2): " + invalid);
            I_S = repairInertia(name, I_S);
            b.p_BCom_m = X_BS * com_S;
            b.I_BCom_kgm2 = X_BS.linear() * I_S * X_BS.linear().transpose();
            for (const auto& [lname, p_S] : w.landmarks_S)
                b.landmarks_B_m[lname] = X_BS * p_S;
            b.X_TB = m_X_GT.inverse() * w.X_GS * w.X_SB;
            if (w.bodies.size() > 1) {
                std::string names;
                for (const auto& p : w.bodies)
                    names += (names.empty() ? "" : ", ") + p;
                warn("the " + name + " merges " + std::to_string(w.bodies.size()) + " bodies (" +
                     names + ") rigidly at the rest pose: " + std::to_string(mass) + " kg");
            }
            m_out.bones.push_back(b);
        }
    }

    // Simbody accepts only inertias whose principal moments obey the triangle inequality; some
    // published models violate it. The smallest principal moment is raised just enough.
    Eigen::Matrix3d repairInertia(const std::string& bone, const Eigen::Matrix3d& I) {
        if (!m_options.repairInertias)
            return I;
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(I);
        Eigen::Vector3d moments = eigen.eigenvalues();  // ascending
        const Eigen::Vector3d before = moments;
        moments(1) = std::max(moments(1), 0.0);
        moments(2) = std::max(moments(2), 0.0);
        moments(0) = std::max({moments(0), moments(2) - moments(1), 0.0});
        if (moments == before)
            return I;
        warn("the " + bone + "'s inertia had principal moments " + formatVector(before) +
             " kg m^2, which Simbody rejects; the smallest raised to " + formatVector(moments) +
             " (repairInertias)");
        return eigen.eigenvectors() * moments.asDiagonal() * eigen.eigenvectors().transpose();
    }

    BoneDescription& updBone(const std::string& name) { return m_out.updBone(name); }

    // ---- meshes --------------------------------------------------------------------------

    void loadMeshes() {
        if (!m_options.loadMeshes)
            return;
        const auto load = m_options.loadMesh ? m_options.loadMesh : loadMeshByExtension;
        std::map<std::string, std::vector<Eigen::Vector3d>> vertices;
        std::map<std::string, std::vector<Eigen::Vector3i>> triangles;
        std::map<std::string, std::string> sources;
        for (const auto& geometry : m_model.meshes) {
            std::string bone, body;
            Eigen::Isometry3d X_SF;
            if (!locateFrame(geometry.frame, bone, X_SF, &body)) {
                warnAt(geometry.line, "mesh '" + geometry.meshFile + "' is on '" + body +
                                          "', which is not part of a bone: not used");
                continue;
            }
            if (geometry.resolvedPath.empty())
                continue;  // the reader has warned
            TriangleMesh mesh;
            try {
                mesh = load(geometry.resolvedPath);
            } catch (const Error& e) {
                warnAt(geometry.line, std::string("mesh not loaded: ") + e.what());
                continue;
            }
            const Eigen::Isometry3d X_BF = m_bones.at(bone).X_SB.inverse() * X_SF;
            auto& v = vertices[bone];
            auto& t = triangles[bone];
            const int base = static_cast<int>(v.size());
            for (int i = 0; i < mesh.getNumVertices(); ++i)
                v.push_back(X_BF * mesh.vertices_m.col(i).cwiseProduct(geometry.scaleFactors));
            // A mirroring scale (negative determinant) turns the triangles inside out.
            const bool mirrored = geometry.scaleFactors.prod() < 0;
            for (int k = 0; k < mesh.getNumTriangles(); ++k) {
                Eigen::Vector3i tri = mesh.triangles.col(k).array() + base;
                if (mirrored)
                    std::swap(tri[1], tri[2]);
                t.push_back(tri);
            }
            sources[bone] += (sources[bone].empty() ? "" : " + ") + geometry.resolvedPath;
        }
        for (auto& [bone, v] : vertices) {
            TriangleMesh& mesh = updBone(bone).mesh;
            mesh.source = sources[bone];
            mesh.vertices_m.resize(3, static_cast<Eigen::Index>(v.size()));
            for (std::size_t i = 0; i < v.size(); ++i)
                mesh.vertices_m.col(static_cast<Eigen::Index>(i)) = v[i];
            const auto& t = triangles[bone];
            mesh.triangles.resize(3, static_cast<Eigen::Index>(t.size()));
            for (std::size_t i = 0; i < t.size(); ++i)
                mesh.triangles.col(static_cast<Eigen::Index>(i)) = t[i];
        }
        for (const auto& name : m_boneOrder)
            if (m_out.getBone(name).mesh.getNumVertices() == 0)
                warn("the " + name + " has no mesh");
    }

    // ---- joints --------------------------------------------------------------------------

    BallJointDescription makeBall(const JointCentre& c, const std::string& parent,
                                  const std::string& child) const {
        BallJointDescription j;
        j.name = c.name;
        j.parent = parent;
        j.child = child;
        j.p_ChildCentre_m = toB(child, c.p_ChildS);
        j.p_ParentCentre_m = toB(parent, transferPoint(child, parent, c.p_ChildS));
        return j;
    }

    void fillJoints() {
        m_out.sternoclavicular = makeBall(m_sc, bone::kThorax, bone::kClavicle);
        m_out.acromioclavicular = makeBall(m_ac, bone::kClavicle, bone::kScapula);
        if (!hasBone(bone::kForearm))
            return;
        ElbowDescription& elbow = m_out.elbow;
        const Eigen::Vector3d p_ForearmS =
            m_elbow.found ? m_elbow.p_ChildS : Eigen::Vector3d::Zero();
        elbow.p_ForearmCentre_m = toB(bone::kForearm, p_ForearmS);
        elbow.p_HCentre_m =
            toB(bone::kHumerus, transferPoint(bone::kForearm, bone::kHumerus, p_ForearmS));
        bool axisFound = false;
        if (m_elbow.found) {
            for (const OpenSimJoint* j :
                 m_kinematics.findJointChain(m_bones.at(bone::kHumerus).bodies.front(),
                                             m_bones.at(bone::kForearm).bodies.front())) {
                if (j->coordinates.empty())
                    continue;
                Eigen::Vector3d axis_P;
                if (!m_kinematics.findRotationAxisInParent(*j, j->coordinates[0], m_q, axis_P))
                    continue;
                std::string bone;
                Eigen::Isometry3d X_SP;
                if (!locateFrame(j->parentFrame, bone, X_SP) || bone != bone::kHumerus)
                    continue;
                elbow.axis_H =
                    (m_bones.at(bone::kHumerus).X_SB.linear().transpose() * X_SP.linear() * axis_P)
                        .normalized();
                elbow.flexion_rad = m_q.at(j->coordinates[0]);
                axisFound = true;
                warnAt(j->line, "the elbow is a hinge about the axis of coordinate '" +
                                    j->coordinates[0] + "' of joint '" + j->name +
                                    "' (rest value " + std::to_string(elbow.flexion_rad) +
                                    " rad as the flexion)");
                break;
            }
        }
        Eigen::Vector3d el, em;
        if (!axisFound && getLandmark(bone::kHumerus, "EL", el) &&
            getLandmark(bone::kHumerus, "EM", em)) {
            elbow.axis_H =
                m_bones.at(bone::kHumerus).X_SB.linear().transpose() * (el - em).normalized();
            warn("no elbow rotation axis found in the joints: the elbow axis is the line EM-EL");
        } else if (!axisFound) {
            warn(
                "no elbow rotation axis found in the joints or landmarks: the default z axis is "
                "kept");
        }
        // Where a load in the hand acts.
        const OpenSimBody* hand = findBodyNamed(m_options.handBodies);
        if (hand && m_boneOfBody.count(hand->path) &&
            m_boneOfBody.at(hand->path) == bone::kForearm) {
            const Eigen::Vector3d p_S = m_bones.at(bone::kForearm).X_GS.inverse() *
                                        (m_poses.at(hand->path) * hand->massCenter_m);
            elbow.p_ForearmHand_m = toB(bone::kForearm, p_S);
        } else {
            elbow.p_ForearmHand_m = m_out.getBone(bone::kForearm).p_BCom_m;
            warn("no hand body (tried " + joinNames(m_options.handBodies) +
                 "): the hand load point is the forearm's centre of mass");
        }
    }

    // ---- glenoid and humeral head --------------------------------------------------------

    static std::vector<Eigen::Vector3d> getVertices(const BoneDescription& b) {
        std::vector<Eigen::Vector3d> v;
        for (int i = 0; i < b.mesh.getNumVertices(); ++i)
            v.push_back(b.mesh.vertices_m.col(i));
        return v;
    }

    void fillGlenoidAndHead() {
        const BoneDescription& scapula = m_out.getBone(bone::kScapula);
        const BoneDescription& humerus = m_out.getBone(bone::kHumerus);
        const Eigen::Isometry3d X_ScH = scapula.X_TB.inverse() * humerus.X_TB;
        const Eigen::Vector3d gh_H = humerus.landmarks_B_m.at("GH");
        const Eigen::Vector3d gh_Sc = X_ScH * gh_H;
        m_out.humeralHead.p_HCentre_m = gh_H;

        GlenoidDescription& glenoid = m_out.glenoid;
        bool centreFound = false;
        for (const auto& name : m_options.glenoidCentreMarkers) {
            for (const auto& [lname, lp] : scapula.landmarks_B_m)
                if (sameName(lname, name)) {
                    glenoid.p_ScCentre_m = lp;
                    centreFound = true;
                    warn("glenoid centre from marker '" + lname + "'");
                    break;
                }
            if (centreFound)
                break;
        }
        // Face vertices: scapula vertices inside a 45 degree cone from GH around the direction
        // to the glenoid (to the marked centre, else medial: the ISB scapula's -z) and within
        // 6 mm of the smallest distance from GH in that cone. The cone leaves out the acromion
        // and the coracoid, which can come as close to the head.
        const BoneWork& sw = m_bones.at(bone::kScapula);
        const std::vector<Eigen::Vector3d> vertices = getVertices(scapula);
        std::vector<Eigen::Vector3d> face;
        if (!vertices.empty()) {
            Eigen::Vector3d towards = Eigen::Vector3d::UnitX();
            if (centreFound) {
                towards = (glenoid.p_ScCentre_m - gh_Sc).normalized();
            } else if (sw.hasIsb) {
                towards = -(sw.X_SB.linear().transpose() * sw.X_SIsb.linear().col(2));
            } else {
                double closest = std::numeric_limits<double>::infinity();
                for (const auto& v : vertices)
                    if ((v - gh_Sc).norm() < closest) {
                        closest = (v - gh_Sc).norm();
                        towards = (v - gh_Sc).normalized();
                    }
                warn(
                    "no glenoid marker and no ISB scapula frame: the glenoid face is searched "
                    "around the scapula vertex nearest to GH");
            }
            const auto inCone = [&](const Eigen::Vector3d& v) {
                const Eigen::Vector3d d = v - gh_Sc;
                return d.norm() > 0 && d.normalized().dot(towards) >= std::cos(M_PI / 4);
            };
            double closest = std::numeric_limits<double>::infinity();
            for (const auto& v : vertices)
                if (inCone(v))
                    closest = std::min(closest, (v - gh_Sc).norm());
            for (const auto& v : vertices)
                if (inCone(v) && (v - gh_Sc).norm() <= closest + 0.006)
                    face.push_back(v);
        }
        if (!centreFound) {
            if (face.empty()) {
                warn(
                    "no glenoid centre marker and no scapula mesh: the glenoid centre is set 2.5 "
                    "cm "
                    "from GH towards the scapula's origin");
                const Eigen::Vector3d d = -gh_Sc;
                glenoid.p_ScCentre_m =
                    gh_Sc + 0.025 * (d.norm() > 0 ? d.normalized() : Eigen::Vector3d::UnitX());
            } else {
                Eigen::Vector3d c = Eigen::Vector3d::Zero();
                for (const auto& v : face)
                    c += v;
                glenoid.p_ScCentre_m = c / static_cast<double>(face.size());
                warn("glenoid centre = centroid of the " + std::to_string(face.size()) +
                     " scapula mesh vertices facing the humeral head");
            }
        }
        glenoid.n_ScNormal = (gh_Sc - glenoid.p_ScCentre_m).normalized();
        // The scapula's ISB y axis in the description's scapula frame.
        const Eigen::Vector3d yIsb_B = sw.X_SB.linear().transpose() * sw.X_SIsb.linear().col(1);
        Eigen::Vector3d sup = yIsb_B - yIsb_B.dot(glenoid.n_ScNormal) * glenoid.n_ScNormal;
        if (sup.norm() < 1e-6)
            sup = Eigen::Vector3d::UnitY() - glenoid.n_ScNormal.y() * glenoid.n_ScNormal;
        glenoid.e_ScSuperior = sup.normalized();
        double si = 0, ap = 0;
        const Eigen::Vector3d anterior = glenoid.n_ScNormal.cross(glenoid.e_ScSuperior);
        for (const auto& v : face) {
            si = std::max(si, std::abs((v - glenoid.p_ScCentre_m).dot(glenoid.e_ScSuperior)));
            ap = std::max(ap, std::abs((v - glenoid.p_ScCentre_m).dot(anterior)));
        }
        // Coarse meshes can leave one direction with hardly any vertices: keep only extents of
        // a plausible glenoid (8 to 30 mm half-axes).
        const auto plausible = [](double r) { return r >= 0.008 && r <= 0.030; };
        if (face.size() >= 6 && plausible(si) && plausible(ap)) {
            glenoid.rimRadiusSuperiorInferior_m = si;
            glenoid.rimRadiusAnteriorPosterior_m = ap;
            warn("glenoid rim half-axes " + std::to_string(si) + " m (superior-inferior), " +
                 std::to_string(ap) + " m (anterior-posterior) from the extents of " +
                 std::to_string(face.size()) + " face vertices");
        } else {
            warn("glenoid rim half-axes: defaults kept (" + std::to_string(face.size()) +
                 " face vertices spanning " + std::to_string(si) + " m by " + std::to_string(ap) +
                 " m, fewer than 6 or outside 8-30 mm)");
        }

        // Humeral head radius: a humeral-head wrap sphere, else the mesh.
        for (const auto& wrap : m_model.wrapObjects) {
            std::string bone;
            Eigen::Isometry3d X;
            if (wrap.type != "WrapSphere" || !locateFrame(wrap.frame, bone, X) ||
                bone != bone::kHumerus)
                continue;
            for (const auto& n : m_options.humeralHeadWrapNames)
                if (toLower(wrap.name).find(toLower(n)) != std::string::npos && wrap.radius_m > 0) {
                    m_out.humeralHead.radius_m = wrap.radius_m;
                    m_usedWraps.insert(&wrap);
                    warnAt(wrap.line, "humeral head radius " + std::to_string(wrap.radius_m) +
                                          " m from WrapSphere '" + wrap.name + "'");
                    return;
                }
        }
        const std::vector<Eigen::Vector3d> head = getVertices(humerus);
        const Eigen::Vector3d towardsGlenoid_H = X_ScH.linear().transpose() * (-glenoid.n_ScNormal);
        std::vector<double> distances;
        for (const auto& v : head) {
            const Eigen::Vector3d d = v - gh_H;
            if (d.norm() > 0 && d.normalized().dot(towardsGlenoid_H) > std::cos(M_PI / 3))
                distances.push_back(d.norm());
        }
        if (distances.size() >= 5) {
            std::nth_element(distances.begin(), distances.begin() + distances.size() / 2,
                             distances.end());
            m_out.humeralHead.radius_m = distances[distances.size() / 2];
            warn("humeral head radius " + std::to_string(m_out.humeralHead.radius_m) +
                 " m: median distance from GH of " + std::to_string(distances.size()) +
                 " humerus mesh vertices towards the glenoid");
        } else {
            warn(
                "humeral head radius: default kept (no humeral-head wrap sphere and no humerus "
                "mesh)");
        }
    }

    // ---- scapulothoracic contact points --------------------------------------------------

    void fillScapulothoracicContact() {
        const BoneDescription& scapula = m_out.getBone(bone::kScapula);
        const BoneDescription& thorax = m_out.getBone(bone::kThorax);
        const std::vector<Eigen::Vector3d> vertices = getVertices(scapula);
        auto& points = m_out.scapulothoracic.p_ScPoints_m;
        const auto addPoint = [&](const Eigen::Vector3d& p) {
            for (const auto& q : points)
                if ((q - p).norm() < 1e-3)
                    return;
            points.push_back(p);
        };
        const auto snap = [&](const Eigen::Vector3d& p) {
            Eigen::Vector3d best = p;
            double d = std::numeric_limits<double>::infinity();
            for (const auto& v : vertices)
                if ((v - p).norm() < d) {
                    d = (v - p).norm();
                    best = v;
                }
            return best;
        };
        const auto ts = scapula.landmarks_B_m.find("TS"), ai = scapula.landmarks_B_m.find("AI");
        if (ts != scapula.landmarks_B_m.end() && ai != scapula.landmarks_B_m.end()) {
            for (int k = 0; k <= 6; ++k)
                addPoint(snap(ts->second + (k / 6.0) * (ai->second - ts->second)));
        } else {
            warn("no TS/AI landmarks on the scapula: no medial-border contact points");
        }
        const std::vector<Eigen::Vector3d> ribs = getVertices(thorax);
        if (vertices.empty() || ribs.empty()) {
            warn("scapulothoracic contact points: " + std::to_string(points.size()) +
                 " on the medial border only (scapula or thorax mesh missing)");
            return;
        }
        std::vector<std::pair<double, Eigen::Vector3d>> near;
        for (const auto& v : vertices) {
            const Eigen::Vector3d v_T = scapula.X_TB * v;
            double d = std::numeric_limits<double>::infinity();
            for (const auto& r : ribs)
                d = std::min(d, (r - v_T).squaredNorm());
            near.emplace_back(std::sqrt(d), v);
        }
        std::sort(near.begin(), near.end(),
                  [](const auto& a, const auto& b) { return a.first < b.first; });
        const double limit = near.front().first + 0.010;
        std::vector<Eigen::Vector3d> chosen;
        for (const auto& [d, v] : near) {
            if (d > limit || chosen.size() >= 16)
                break;
            bool farEnough = true;
            for (const auto& c : chosen)
                farEnough &= (c - v).norm() >= 0.010;
            if (farEnough)
                chosen.push_back(v);
        }
        for (const auto& c : chosen)
            addPoint(c);
        warn("scapulothoracic contact points: " + std::to_string(points.size()) +
             " (medial border and scapula vertices nearest the thorax mesh; smallest distance " +
             std::to_string(near.front().first) + " m at rest)");
    }

    // ---- coracoclavicular ligaments ------------------------------------------------------

    void fillLigaments() {
        if (!m_options.addCoracoclavicularLigaments) {
            warn("conoid and trapezoid ligaments not added (option off)");
            return;
        }
        BoneDescription& scapula = updBone(bone::kScapula);
        const BoneDescription& clavicle = m_out.getBone(bone::kClavicle);
        const std::vector<Eigen::Vector3d> sv = getVertices(scapula), cv = getVertices(clavicle);
        const auto sc = clavicle.landmarks_B_m.find("SC"), ac = clavicle.landmarks_B_m.find("AC");
        if (sv.empty() || cv.empty() || sc == clavicle.landmarks_B_m.end() ||
            ac == clavicle.landmarks_B_m.end()) {
            warn(
                "conoid and trapezoid ligaments not added: they need the clavicle and scapula "
                "meshes "
                "and the SC and AC landmarks");
            return;
        }
        // Coracoid: a PC marker, else the most ventral scapula vertex (largest ISB x).
        Eigen::Vector3d pc;
        const auto pcIt = scapula.landmarks_B_m.find("PC");
        if (pcIt != scapula.landmarks_B_m.end()) {
            pc = pcIt->second;
        } else {
            const BoneWork& w = m_bones.at(bone::kScapula);
            if (!w.hasIsb) {
                warn(
                    "conoid and trapezoid ligaments not added: no PC landmark and no ISB scapula "
                    "frame to "
                    "find the coracoid");
                return;
            }
            const Eigen::Vector3d ventral_B =
                w.X_SB.linear().transpose() * w.X_SIsb.linear().col(0);
            double best = -std::numeric_limits<double>::infinity();
            for (const auto& v : sv)
                if (v.dot(ventral_B) > best) {
                    best = v.dot(ventral_B);
                    pc = v;
                }
            scapula.landmarks_B_m["PC"] = pc;
            warn("landmark PC (coracoid) estimated as the most ventral scapula mesh vertex " +
                 formatVector(pc) + " m");
        }
        const Eigen::Isometry3d X_TC = clavicle.X_TB, X_TSc = scapula.X_TB;
        const Eigen::Isometry3d X_CSc = X_TC.inverse() * X_TSc;
        // Clavicle ends: along the clavicle's own extent on the SC-AC direction, at the
        // fraction of its length from the lateral end given by Rios et al. (2007), the most
        // inferior vertex within a 4 mm slab.
        const Eigen::Vector3d axis = (ac->second - sc->second).normalized();
        double sMin = std::numeric_limits<double>::infinity(), sMax = -sMin;
        for (const auto& v : cv) {
            sMin = std::min(sMin, (v - sc->second).dot(axis));
            sMax = std::max(sMax, (v - sc->second).dot(axis));
        }
        const struct {
            const char* name;
            double fromLateralEnd;
        } kLigaments[] = {{"conoid", 42.0 / 149.0}, {"trapezoid", 25.4 / 149.0}};
        for (const auto& spec : kLigaments) {
            const double target = sMax - spec.fromLateralEnd * (sMax - sMin);
            Eigen::Vector3d origin = cv.front();
            double lowest = std::numeric_limits<double>::infinity();
            double nearest = lowest;
            bool inSlab = false;
            for (const auto& v : cv) {
                const double offset = std::abs((v - sc->second).dot(axis) - target);
                const double height = (X_TC * v).y();
                if (offset <= 0.004 && height < lowest) {
                    lowest = height;
                    origin = v;
                    inSlab = true;
                } else if (!inSlab && offset < nearest) {
                    nearest = offset;
                    origin = v;
                }
            }
            // Scapula end: the scapula vertex nearest to it on the coracoid (within 50 mm of PC).
            const Eigen::Vector3d origin_Sc = X_CSc.inverse() * origin;
            Eigen::Vector3d insertion = pc;
            double closest = std::numeric_limits<double>::infinity();
            for (const auto& v : sv)
                if ((v - pc).norm() <= 0.050 && (v - origin_Sc).norm() < closest) {
                    closest = (v - origin_Sc).norm();
                    insertion = v;
                }
            LigamentDescription ligament;
            ligament.name = spec.name;
            ligament.origin = {bone::kClavicle, origin};
            ligament.insertion = {bone::kScapula, insertion};
            ligament.restLength_m = (X_TC * origin - X_TSc * insertion).norm();
            ligament.stiffness_Npm = m_options.coracoclavicularStiffness_Npm;
            ligament.damping_Nspm = m_options.coracoclavicularDamping_Nspm;
            m_out.ligaments.push_back(ligament);
            warn(std::string(spec.name) + " ligament added by rule (not in the model): clavicle " +
                 formatVector(origin) + " to scapula " + formatVector(insertion) +
                 " m, slack length " + std::to_string(ligament.restLength_m) + " m, stiffness " +
                 std::to_string(ligament.stiffness_Npm) + " N/m");
        }
    }

    // ---- muscle paths --------------------------------------------------------------------

    void fillMusclePaths() {
        int moving = 0, conditionalIn = 0, conditionalOut = 0;
        for (const auto& actuator : m_model.pathActuators) {
            MusclePathDescription path;
            path.name = actuator.name;
            path.maxIsometricForce_N = actuator.maxIsometricForce_N;
            path.optimalFiberLength_m = actuator.optimalFiberLength_m;
            path.tendonSlackLength_m = actuator.tendonSlackLength_m;
            path.pennationAngle_rad = actuator.pennationAngleAtOptimal_rad;
            std::vector<std::string> dropped;
            for (const auto& point : actuator.pathPoints) {
                Eigen::Vector3d location = point.location_m;
                if (point.kind == OpenSimPathPoint::Kind::Conditional) {
                    const double v = m_q.at(point.conditionCoordinate);
                    if (v < point.rangeMin || v > point.rangeMax) {
                        ++conditionalOut;
                        continue;
                    }
                    ++conditionalIn;
                } else if (point.kind == OpenSimPathPoint::Kind::Moving) {
                    try {
                        for (int k = 0; k < 3; ++k)
                            location[k] = point.locationFunctions[k].calcValue(
                                point.locationCoordinates[k].empty()
                                    ? 0.0
                                    : m_q.at(point.locationCoordinates[k]));
                    } catch (const Error& e) {
                        warnAt(point.line, std::string("moving path point dropped: ") + e.what());
                        continue;
                    }
                    ++moving;
                }
                std::string bone, body;
                Eigen::Isometry3d X_SF;
                if (!locateFrame(point.frame, bone, X_SF, &body)) {
                    dropped.push_back(point.name + " (on " + body + ")");
                    continue;
                }
                path.pathPoints.push_back({bone, toB(bone, X_SF * location)});
            }
            if (!dropped.empty()) {
                std::string list;
                for (const auto& d : dropped)
                    list += (list.empty() ? "" : ", ") + d;
                warnAt(actuator.line,
                       "path of '" + actuator.name + "': points not on a bone dropped: " + list);
            }
            if (path.pathPoints.size() < 2) {
                warnAt(actuator.line, actuator.type + " '" + actuator.name +
                                          "' skipped: " + std::to_string(path.pathPoints.size()) +
                                          " path point(s) on bones at the rest pose");
                continue;
            }
            m_out.musclePaths.push_back(path);
        }
        if (moving > 0)
            warn(std::to_string(moving) +
                 " MovingPathPoint(s) fixed at their location for the rest coordinates");
        if (conditionalIn + conditionalOut > 0)
            warn(std::to_string(conditionalIn) + " ConditionalPathPoint(s) active and " +
                 std::to_string(conditionalOut) +
                 " inactive at the rest pose (kept or dropped accordingly)");
    }

    // ---- what was not used ---------------------------------------------------------------

    void listUnusedElements() {
        for (const auto& joint : m_model.joints) {
            if (joint.type == "ScapulothoracicJoint")
                warnAt(
                    joint.line,
                    "ScapulothoracicJoint '" + joint.name + "' (ellipsoid radii " +
                        formatVector(joint.ellipsoidRadii_m) +
                        " m) not used: the scapula hangs at AC and touches the thorax by contact");
            else if (joint.type == "EllipsoidJoint")
                warnAt(joint.line, "EllipsoidJoint '" + joint.name + "' not used");
        }
        const OpenSimJoint* thoraxJoint =
            m_kinematics.findParentJoint(m_bones.at(bone::kThorax).bodies.front());
        const Eigen::Vector3d g_T = m_X_GT.linear().transpose() * m_model.gravity_G;
        m_out.gravity_T_mps2 = g_T;
        if (thoraxJoint) {
            warnAt(thoraxJoint->line, "joint '" + thoraxJoint->name +
                                          "' (ground to thorax) not used: the thorax is the fixed "
                                          "base at its rest pose; gravity " +
                                          formatVector(m_model.gravity_G) + " m/s^2 in ground is " +
                                          formatVector(g_T) + " in the thorax frame at rest");
        }
        for (const auto& wrap : m_model.wrapObjects)
            if (!m_usedWraps.count(&wrap))
                warnAt(wrap.line, wrap.type + " '" + wrap.name + "' on '" + wrap.frame +
                                      "' not used (muscles wrap by contact)");
        int pathWraps = 0;
        for (const auto& a : m_model.pathActuators)
            pathWraps += static_cast<int>(a.wrapObjects.size());
        if (pathWraps > 0)
            warn(std::to_string(pathWraps) + " PathWrap(s) of the muscle paths not used");
        for (const auto& c : m_model.constraints)
            if (!m_usedConstraints.count(&c)) {
                std::string what = c.type + " '" + c.name + "' not used";
                if (c.type == "CoordinateCouplerConstraint")
                    what += " as a constraint (its coupling only set the rest coordinates)";
                else if (c.type == "PointConstraint")
                    what += " as a joint (it was assembled for the rest pose)";
                warnAt(c.line, what);
            }
        for (const auto& c : m_model.otherComponents)
            warnAt(c.line, c.set + " " + c.type + " '" + c.name + "' not used");
        std::string massless;
        for (const auto& b : m_model.bodies) {
            if (m_boneOfBody.count(b.path))
                continue;
            if (b.mass_kg > 0)
                warnAt(b.line, "body '" + b.name + "' (" + std::to_string(b.mass_kg) +
                                   " kg) is not part of any bone: not used");
            else
                massless += (massless.empty() ? "" : ", ") + b.name;
        }
        if (!massless.empty())
            warn("massless bodies between the bones not used (their joints are replaced): " +
                 massless);
    }

    const OpenSimModel& m_model;
    const OpenSimShoulderImportOptions& m_options;
    OpenSimKinematics m_kinematics;
    ShoulderModelDescription m_out;
    OpenSimCoordinateValues m_q;
    std::map<std::string, Eigen::Isometry3d> m_poses;
    std::map<std::string, BoneWork> m_bones;
    std::vector<std::string> m_boneOrder;
    std::map<std::string, std::string> m_boneOfBody;
    Eigen::Isometry3d m_X_GT = Eigen::Isometry3d::Identity();
    JointCentre m_sc, m_ac, m_gh, m_elbow;
    std::set<const OpenSimConstraint*> m_usedConstraints;
    std::set<const OpenSimWrapObject*> m_usedWraps;
};

}  // namespace

OpenSimShoulderImporter::OpenSimShoulderImporter(OpenSimShoulderImportOptions options)
    : m_options(std::move(options)) {}

ShoulderModelDescription OpenSimShoulderImporter::importModel(const OpenSimModel& model) const {
    return Import(model, m_options).run();
}

ShoulderModelDescription OpenSimShoulderImporter::importFile(const std::string& path) const {
    const OpenSimModel model = readOpenSimModel(path, m_options.readOptions);
    ShoulderModelDescription description = importModel(model);
    description.warnings.insert(description.warnings.begin(), model.warnings.begin(),
                                model.warnings.end());
    return description;
}

}  // namespace shellmuscle
