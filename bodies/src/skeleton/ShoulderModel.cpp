#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/GlenohumeralJointForce.h>
#include <shellmuscle/bodies/forces/JointCapsuleSpring.h>
#include <shellmuscle/bodies/forces/PrescribedFunctionMotion.h>
#include <shellmuscle/bodies/forces/ScapulothoracicContactForce.h>
#include <shellmuscle/bodies/forces/TensionOnlyLigament.h>
#include <shellmuscle/bodies/skeleton/ShoulderModel.h>

#include <shellmuscle/simbody/SimbodyEigen.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <utility>

namespace shellmuscle {

namespace {

// Joint centres given on both bones may disagree by this much in the rest posture (m).
constexpr double kJointCentreTolerance_m = 1e-3;
// Inertia matrices may be this far from symmetric, relative to their largest entry.
constexpr double kInertiaSymmetryTolerance = 1e-9;

std::string describe(const ShoulderModelDescription& d) {
    return "Model '" + d.name + "' (" + d.source + ")";
}

std::string formatVector(const Eigen::Vector3d& v) {
    std::ostringstream out;
    out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
    return out.str();
}

// Mass properties about B's origin (Simbody's convention) from the description's COM inertia.
SimTK::MassProperties makeMassProperties(const ShoulderModelDescription& d,
                                         const BoneDescription& b, double pointMass_kg,
                                         const Eigen::Vector3d& p_BPointMass,
                                         double minPrincipalInertia_kgm2 = 0) {
    if (!(b.mass_kg > 0) || !std::isfinite(b.mass_kg))
        throw Error(describe(d) + ": bone '" + b.name + "' has mass " + std::to_string(b.mass_kg) +
                    " kg, must be > 0");
    const Eigen::Matrix3d& I = b.I_BCom_kgm2;
    const double scale = I.cwiseAbs().maxCoeff();
    if (!I.allFinite() ||
        !((I - I.transpose()).cwiseAbs().maxCoeff() <= kInertiaSymmetryTolerance * scale))
        throw Error(describe(d) + ": bone '" + b.name + "' has a non-symmetric inertia matrix");
    try {
        Eigen::Matrix3d I_sym = 0.5 * (I + I.transpose());
        const double least = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I_sym).eigenvalues()[0];
        if (least < minPrincipalInertia_kgm2)
            I_sym += (minPrincipalInertia_kgm2 - least) * Eigen::Matrix3d::Identity();
        const SimTK::Inertia I_BCom(toMat33(I_sym));
        const SimTK::Vec3 p_BCom = toVec3(b.p_BCom_m);
        SimTK::Inertia I_Bo = I_BCom.shiftFromMassCenter(p_BCom, b.mass_kg);
        double mass_kg = b.mass_kg;
        SimTK::Vec3 p_BComTotal = p_BCom;
        if (pointMass_kg > 0) {
            const SimTK::Vec3 p = toVec3(p_BPointMass);
            I_Bo += SimTK::Inertia(p, pointMass_kg);
            p_BComTotal = (b.mass_kg * p_BCom + pointMass_kg * p) / (b.mass_kg + pointMass_kg);
            mass_kg += pointMass_kg;
        }
        return SimTK::MassProperties(mass_kg, p_BComTotal, I_Bo);
    } catch (const std::exception& e) {
        throw Error(describe(d) + ": bone '" + b.name +
                    "' has invalid inertia (must be positive semi-definite and satisfy the "
                    "triangle inequality): " +
                    e.what());
    }
}

// Mobilizer frames of a joint whose zero configuration is the rest posture: F on the parent at
// the parent's centre with the child's rest orientation (times R_CF0, e.g. to put a Pin axis on
// Z), M on the child at the child's centre. Checks that the two centres coincide at rest.
struct JointFrames {
    SimTK::Transform X_PF, X_CM;
};

JointFrames makeJointFrames(const ShoulderModelDescription& d, const std::string& jointName,
                            const BoneDescription& parent, const BoneDescription& child,
                            const Eigen::Vector3d& p_PCentre, const Eigen::Vector3d& p_CCentre,
                            const Eigen::Matrix3d& R_PF) {
    const Eigen::Isometry3d X_PC = parent.X_TB.inverse() * child.X_TB;
    const Eigen::Vector3d p_PChildCentre = X_PC * p_CCentre;
    const double mismatch_m = (p_PChildCentre - p_PCentre).norm();
    if (!(mismatch_m <= kJointCentreTolerance_m))
        throw Error(describe(d) + ": joint '" + jointName + "': the centre on '" + parent.name +
                    "' " + formatVector(p_PCentre) + " and the centre on '" + child.name +
                    "' (at " + formatVector(p_PChildCentre) +
                    " in the parent in the rest posture) are " + std::to_string(1e3 * mismatch_m) +
                    " mm apart (tolerance 1 mm)");
    JointFrames f;
    f.X_PF = SimTK::Transform(toRotation(R_PF), toVec3(p_PCentre));
    f.X_CM = SimTK::Transform(toRotation(X_PC.linear().transpose() * R_PF), toVec3(p_CCentre));
    return f;
}

void checkJoint(const ShoulderModelDescription& d, const BallJointDescription& j,
                const std::string& role, const char* parent, const char* child) {
    if (j.parent != parent || j.child != child)
        throw Error(describe(d) + ": the " + role + " joint '" + j.name + "' must connect '" +
                    parent + "' (parent) to '" + child + "' (child), not '" + j.parent + "' to '" +
                    j.child + "'");
}

void checkOptions(const ShoulderModelDescription& d, const ShoulderModelOptions& o) {
    if (!d.gravity_T_mps2.allFinite())
        throw Error(describe(d) + ": gravity " + formatVector(d.gravity_T_mps2) +
                    " m/s^2 is not finite");
    if (!(o.handLoad_kg >= 0) || !std::isfinite(o.handLoad_kg))
        throw Error(describe(d) + ": hand load must be finite and >= 0 kg, got " +
                    std::to_string(o.handLoad_kg));
    if (!o.thoraxMotion.empty() && o.thoraxMotion.size() != 6)
        throw Error(describe(d) +
                    ": the thorax motion needs 6 functions (3 angles, 3 "
                    "translations), got " +
                    std::to_string(o.thoraxMotion.size()));
}

}  // namespace

ShoulderModel::ShoulderModel(ShoulderModelDescription description,
                             ContactSurfaceMap contactSurfaces, ShoulderModelOptions options)
    : m_description(std::move(description)),
      m_contactSurfaces(std::move(contactSurfaces)),
      m_options(std::move(options)),
      m_system(),
      m_matter(m_system),
      m_forces(m_system) {
    build();
}

ShoulderModel::~ShoulderModel() = default;

void ShoulderModel::build() {
    const ShoulderModelDescription& d = m_description;
    checkOptions(d, m_options);
    for (const char* name :
         {bone::kThorax, bone::kClavicle, bone::kScapula, bone::kHumerus, bone::kForearm})
        if (!d.hasBone(name))
            throw Error(describe(d) + ": has no bone named '" + name + "'");
    for (const auto& [name, surface] : m_contactSurfaces) {
        if (!d.hasBone(name))
            throw Error(describe(d) + ": a contact surface is given for unknown bone '" + name +
                        "'");
        if (!surface)
            throw Error(describe(d) + ": the contact surface of bone '" + name + "' is null");
    }
    checkJoint(d, d.sternoclavicular, "sternoclavicular", bone::kThorax, bone::kClavicle);
    checkJoint(d, d.acromioclavicular, "acromioclavicular", bone::kClavicle, bone::kScapula);

    const BoneDescription& thoraxD = d.getBone(bone::kThorax);
    const BoneDescription& clavicleD = d.getBone(bone::kClavicle);
    const BoneDescription& scapulaD = d.getBone(bone::kScapula);
    const BoneDescription& humerusD = d.getBone(bone::kHumerus);
    const BoneDescription& forearmD = d.getBone(bone::kForearm);

    // thorax welded to ground, or moved by six prescribed coordinates
    SimTK::Body::Rigid thoraxBody(makeMassProperties(d, thoraxD, 0, Eigen::Vector3d::Zero()));
    SimTK::MobilizedBody thorax;
    if (m_options.thoraxMotion.empty()) {
        thorax = SimTK::MobilizedBody::Weld(m_matter.Ground(), toTransform(thoraxD.X_TB),
                                            thoraxBody, SimTK::Transform());
    } else {
        SimTK::MobilizedBody::Bushing moving(m_matter.Ground(), toTransform(thoraxD.X_TB),
                                             thoraxBody, SimTK::Transform());
        SimTK::Motion::Custom(moving, new PrescribedFunctionMotion(m_options.thoraxMotion));
        thorax = moving;
    }

    // clavicle on the sternoclavicular ball
    const Eigen::Matrix3d R_TC = (thoraxD.X_TB.inverse() * clavicleD.X_TB).linear();
    const JointFrames sc = makeJointFrames(d, d.sternoclavicular.name, thoraxD, clavicleD,
                                           d.sternoclavicular.p_ParentCentre_m,
                                           d.sternoclavicular.p_ChildCentre_m, R_TC);
    if (!(m_options.clavicleMinInertia_kgm2 >= 0) ||
        !std::isfinite(m_options.clavicleMinInertia_kgm2))
        throw Error(describe(d) + ": the clavicle's least inertia must be finite and >= 0 kg m^2");
    SimTK::Body::Rigid clavicleBody(makeMassProperties(d, clavicleD, 0, Eigen::Vector3d::Zero(),
                                                       m_options.clavicleMinInertia_kgm2));
    SimTK::MobilizedBody::Ball clavicle(thorax, sc.X_PF, clavicleBody, sc.X_CM);

    // scapula on the acromioclavicular ball
    const Eigen::Matrix3d R_CSc = (clavicleD.X_TB.inverse() * scapulaD.X_TB).linear();
    const JointFrames ac = makeJointFrames(d, d.acromioclavicular.name, clavicleD, scapulaD,
                                           d.acromioclavicular.p_ParentCentre_m,
                                           d.acromioclavicular.p_ChildCentre_m, R_CSc);
    SimTK::Body::Rigid scapulaBody(makeMassProperties(d, scapulaD, 0, Eigen::Vector3d::Zero()));
    SimTK::MobilizedBody::Ball scapula(clavicle, ac.X_PF, scapulaBody, ac.X_CM);

    // humerus on a Free mobilizer whose origin is the socket: the head centre in the scapula in
    // the rest posture
    const Eigen::Isometry3d X_ScH = scapulaD.X_TB.inverse() * humerusD.X_TB;
    const Eigen::Vector3d p_ScSocket = X_ScH * d.humeralHead.p_HCentre_m;
    const JointFrames gh = makeJointFrames(d, "glenohumeral", scapulaD, humerusD, p_ScSocket,
                                           d.humeralHead.p_HCentre_m, X_ScH.linear());
    SimTK::Body::Rigid humerusBody(makeMassProperties(d, humerusD, 0, Eigen::Vector3d::Zero()));
    const bool ballJoint = m_options.glenohumeralJoint == GlenohumeralJointType::Ball;
    SimTK::MobilizedBody humerus = ballJoint ? SimTK::MobilizedBody(SimTK::MobilizedBody::Ball(
                                                   scapula, gh.X_PF, humerusBody, gh.X_CM))
                                             : SimTK::MobilizedBody(SimTK::MobilizedBody::Free(
                                                   scapula, gh.X_PF, humerusBody, gh.X_CM));

    // forearm + hand on the elbow pin (Simbody's Pin turns about Z of F and M)
    const Eigen::Vector3d axis_H = d.elbow.axis_H;
    if (!(std::abs(axis_H.norm() - 1) < 1e-6))
        throw Error(describe(d) + ": the elbow axis " + formatVector(axis_H) +
                    " is not a unit vector");
    const Eigen::Matrix3d R_HElbowF =
        toEigen(SimTK::Rotation(SimTK::UnitVec3(toVec3(axis_H)), SimTK::ZAxis));
    const JointFrames elbowFrames = makeJointFrames(
        d, "elbow", humerusD, forearmD, d.elbow.p_HCentre_m, d.elbow.p_ForearmCentre_m, R_HElbowF);
    SimTK::Body::Rigid forearmBody(
        makeMassProperties(d, forearmD, m_options.handLoad_kg, d.elbow.p_ForearmHand_m));
    SimTK::MobilizedBody::Pin forearm(humerus, elbowFrames.X_PF, forearmBody, elbowFrames.X_CM);
    std::shared_ptr<const SimTK::Function> flexion = m_options.elbowFlexion_rad;
    if (!flexion)
        flexion = std::make_shared<const SimTK::Function::Constant>(d.elbow.flexion_rad, 1);
    SimTK::Motion::Custom(forearm, new PrescribedFunctionMotion(flexion));

    m_bodyIndex = {{bone::kThorax, thorax.getMobilizedBodyIndex()},
                   {bone::kClavicle, clavicle.getMobilizedBodyIndex()},
                   {bone::kScapula, scapula.getMobilizedBodyIndex()},
                   {bone::kHumerus, humerus.getMobilizedBodyIndex()},
                   {bone::kForearm, forearm.getMobilizedBodyIndex()}};
    for (const auto& b : d.bones)
        if (!m_bodyIndex.count(b.name))
            throw Error(describe(d) + ": bone '" + b.name +
                        "' is not part of the shoulder skeleton (thorax, clavicle, scapula, "
                        "humerus, forearm)");

    // gravity given in the thorax frame, fixed in ground at the thorax's rest pose
    const SimTK::Vec3 g_G = toVec3(thoraxD.X_TB.linear() * d.gravity_T_mps2);
    if (g_G.norm() > 0)
        SimTK::Force::Gravity(m_forces, m_matter, SimTK::UnitVec3(g_G), g_G.norm());

    // joint capsules measure rotation between the mobilizer frames F and M, zero at rest
    const PassiveStabilizerParameters& passive = m_options.passive;
    auto addCapsule = [&](const std::string& name, const SimTK::MobilizedBody& parent,
                          const SimTK::MobilizedBody& child, const JointFrames& frames,
                          const JointCapsuleParameters& parameters) {
        auto* impl =
            new JointCapsuleSpring(m_matter, name, parent.getMobilizedBodyIndex(), frames.X_PF.R(),
                                   child.getMobilizedBodyIndex(), frames.X_CM.R(), parameters);
        SimTK::Force::Custom(m_forces, impl);
        m_capsules.push_back(impl);
    };
    try {
        addCapsule(d.sternoclavicular.name, thorax, clavicle, sc, passive.sternoclavicular);
        addCapsule(d.acromioclavicular.name, clavicle, scapula, ac, passive.acromioclavicular);
        addCapsule("glenohumeral", scapula, humerus, gh, passive.glenohumeral);

        for (const LigamentDescription& l : d.ligaments) {
            for (const PointOnBone* end : {&l.origin, &l.insertion})
                if (!m_bodyIndex.count(end->bone))
                    throw Error(describe(d) + ": ligament '" + l.name +
                                "' is attached to unknown bone '" + end->bone + "'");
            auto* impl = new TensionOnlyLigament(
                m_matter, l.name, m_bodyIndex.at(l.origin.bone), toVec3(l.origin.p_B_m),
                m_bodyIndex.at(l.insertion.bone), toVec3(l.insertion.p_B_m), l.restLength_m,
                l.stiffness_Npm, l.damping_Nspm);
            SimTK::Force::Custom(m_forces, impl);
            m_ligaments.push_back(impl);
        }

        m_p_ScSocket = p_ScSocket;
        if (!ballJoint) {
            auto* ghImpl = new GlenohumeralJointForce(
                m_matter, scapula.getMobilizedBodyIndex(), toVec3(p_ScSocket),
                humerus.getMobilizedBodyIndex(), toVec3(d.humeralHead.p_HCentre_m), d.glenoid,
                passive.glenohumeralTranslation);
            SimTK::Force::Custom(m_forces, ghImpl);
            m_glenohumeral = ghImpl;
        }

        if (!d.scapulothoracic.p_ScPoints_m.empty()) {
            std::shared_ptr<const ContactSurface> thoraxSurface = findContactSurface(bone::kThorax);
            if (!thoraxSurface)
                throw Error(
                    describe(d) +
                    ": has scapulothoracic contact points but no ContactSurface for bone '" +
                    bone::kThorax + "'");
            std::vector<SimTK::Vec3> points;
            for (const auto& p : d.scapulothoracic.p_ScPoints_m)
                points.push_back(toVec3(p));
            auto* contact = new ScapulothoracicContactForce(
                m_matter, thorax.getMobilizedBodyIndex(), thoraxSurface,
                scapula.getMobilizedBodyIndex(), std::move(points), passive.scapulothoracicContact);
            SimTK::Force::Custom(m_forces, contact);
            m_contact = contact;
        }
    } catch (const Error& e) {
        // Element constructors name the element; add the model.
        const std::string message = e.what();
        if (message.rfind("Model '", 0) == 0)
            throw;
        throw Error(describe(d) + ": " + message);
    }
}

SimTK::State ShoulderModel::initializeState() {
    SimTK::State state = m_system.realizeTopology();
    m_system.realizeModel(state);
    // prescribed q and u (the elbow) are written into the state by prescribe(), not by realize()
    m_system.realize(state, SimTK::Stage::Time);
    m_system.prescribe(state);
    m_system.realize(state, SimTK::Stage::Position);
    return state;
}

std::vector<std::string> ShoulderModel::getBoneNames() const {
    std::vector<std::pair<int, std::string>> ordered;
    for (const auto& [name, index] : m_bodyIndex)
        ordered.emplace_back(static_cast<int>(index), name);
    std::sort(ordered.begin(), ordered.end());
    std::vector<std::string> names;
    for (const auto& entry : ordered)
        names.push_back(entry.second);
    return names;
}

std::map<SimTK::MobilizedBodyIndex, std::string> ShoulderModel::getBodyNames() const {
    std::map<SimTK::MobilizedBodyIndex, std::string> names;
    for (const auto& [name, index] : m_bodyIndex)
        names[index] = name;
    return names;
}

SimTK::MobilizedBodyIndex ShoulderModel::getBodyIndex(const std::string& bone) const {
    const auto it = m_bodyIndex.find(bone);
    if (it == m_bodyIndex.end())
        throw Error(describe(m_description) + ": no bone named '" + bone + "' in the skeleton");
    return it->second;
}

const SimTK::MobilizedBody& ShoulderModel::getMobilizedBody(const std::string& bone) const {
    return m_matter.getMobilizedBody(getBodyIndex(bone));
}

std::shared_ptr<const ContactSurface> ShoulderModel::findContactSurface(
    const std::string& bone) const {
    const auto it = m_contactSurfaces.find(bone);
    return it == m_contactSurfaces.end() ? nullptr : it->second;
}

Eigen::Vector3d ShoulderModel::findLandmarkLocationInGround(const SimTK::State& state,
                                                            const std::string& bone,
                                                            const std::string& name) const {
    const BoneDescription& b = m_description.getBone(bone);
    const auto it = b.landmarks_B_m.find(name);
    if (it == b.landmarks_B_m.end())
        throw Error(describe(m_description) + ": bone '" + bone + "' has no landmark '" + name +
                    "'");
    return toEigen(getMobilizedBody(bone).findStationLocationInGround(state, toVec3(it->second)));
}

GlenohumeralForce ShoulderModel::calcGlenohumeralForce(const SimTK::State& state) const {
    if (m_glenohumeral)
        return m_glenohumeral->calcGlenohumeralForce(state);
    // the Ball's reaction on the humerus at its M frame, the head centre
    SimTK::Vector_<SimTK::SpatialVec> reactions_G;
    m_matter.calcMobilizerReactionForces(state, reactions_G);
    const SimTK::MobilizedBody& scapula = getMobilizedBody(bone::kScapula);
    const SimTK::MobilizedBody& humerus = getMobilizedBody(bone::kHumerus);
    const SimTK::Vec3 f_G = reactions_G[humerus.getMobilizedBodyIndex()][1];
    const SimTK::Transform& X_GSc = scapula.getBodyTransform(state);
    const SimTK::Vec3 p_GHead =
        humerus.findStationLocationInGround(state, toVec3(m_description.humeralHead.p_HCentre_m));
    GlenohumeralForce out = calcGlenohumeralForceInGlenoid(
        toEigen(~X_GSc.R() * f_G), toEigen(~X_GSc * p_GHead), m_p_ScSocket, m_description.glenoid);
    out.f_G_N = toEigen(f_G);
    return out;
}

const GlenohumeralJointForce& ShoulderModel::getGlenohumeralJoint() const {
    if (!m_glenohumeral)
        throw Error(describe(m_description) +
                    ": the glenohumeral joint is a Ball, it has no spring force element");
    return *m_glenohumeral;
}

double ShoulderModel::calcMaxScapulothoracicPenetration_m(const SimTK::State& state) const {
    return m_contact ? m_contact->calcMaxPenetration_m(state) : 0.0;
}

Eigen::Vector3d ShoulderModel::getGravity_G_mps2() const {
    return m_description.getBone(bone::kThorax).X_TB.linear() * m_description.gravity_T_mps2;
}

double ShoulderModel::getMassBelowGlenohumeral_kg() const {
    return m_description.getBone(bone::kHumerus).mass_kg +
           m_description.getBone(bone::kForearm).mass_kg + m_options.handLoad_kg;
}

}  // namespace shellmuscle
