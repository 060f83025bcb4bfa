#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimSimbodyTree.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

namespace shellmuscle {

namespace {

// An OpenSim function of 0 or 1 arguments as a SimTK::Function for FunctionBased mobilizers.
class FunctionAdapter : public SimTK::Function {
public:
    FunctionAdapter(OpenSimFunction f, int arguments) : m_f(std::move(f)), m_arguments(arguments) {}
    double calcValue(const SimTK::Vector& x) const override {
        return m_f.calcValue(m_arguments ? x[0] : 0.0);
    }
    double calcDerivative(const SimTK::Array_<int>& components,
                          const SimTK::Vector& x) const override {
        if (m_arguments == 0 || components.empty() || components.size() > 2)
            return 0.0;
        return m_f.calcDerivative(x[0], static_cast<int>(components.size()));
    }
    int getArgumentSize() const override { return m_arguments; }
    int getMaxDerivativeOrder() const override { return 2; }

private:
    OpenSimFunction m_f;
    int m_arguments;
};

}  // namespace

OpenSimSimbodyTree::OpenSimSimbodyTree(const OpenSimModel& model) : m_model(model) {
    m_system = std::make_unique<SimTK::MultibodySystem>();
    m_matter = std::make_unique<SimTK::SimbodyMatterSubsystem>(*m_system);
    const OpenSimKinematics kinematics(model);
    m_bodies["/ground"] = SimTK::GroundIndex;

    // The inertia about the body origin of a point mass at the centre of mass.
    const auto pointMass = [](const OpenSimBody& body) {
        const SimTK::Vec3 com = toVec3(body.massCenter_m);
        return SimTK::Body::Rigid(SimTK::MassProperties(
            body.mass_kg, com,
            SimTK::Inertia::pointMassAt(com, body.mass_kg) + SimTK::Inertia(1e-12)));
    };
    const auto bodyInfo = [&](const std::string& path) {
        const OpenSimBody* body = nullptr;
        for (const auto& b : m_model.bodies)
            if (b.path == path)
                body = &b;
        if (!body || body->mass_kg <= 0)
            return SimTK::Body::Rigid(
                SimTK::MassProperties(1e-6, SimTK::Vec3(0), SimTK::Inertia(1e-12)));
        const Eigen::Matrix3d I = body->getInertiaMatrix();
        const Eigen::Vector3d principal =
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
        const double slop = 1e-9 * std::max(1e-30, principal.cwiseAbs().maxCoeff());
        if (principal.minCoeff() < -slop || principal(0) + principal(1) + slop < principal(2))
            // Simbody rejects such an inertia; kinematics do not need it.
            return pointMass(*body);
        try {
            const SimTK::Inertia Icom(SimTK::Vec3(I(0, 0), I(1, 1), I(2, 2)),
                                      SimTK::Vec3(I(0, 1), I(0, 2), I(1, 2)));
            const SimTK::Vec3 com = toVec3(body->massCenter_m);
            return SimTK::Body::Rigid(SimTK::MassProperties(
                body->mass_kg, com, Icom.shiftFromMassCenter(com, body->mass_kg)));
        } catch (const std::exception&) {
            return pointMass(*body);
        }
    };

    // Parents before children.
    std::set<std::string> built{"/ground"};
    const std::function<void(const std::string&)> build = [&](const std::string& bodyPath) {
        if (built.count(bodyPath))
            return;
        const OpenSimJoint* joint = kinematics.findParentJoint(bodyPath);
        SimTK::MobilizedBody* parent = &m_matter->updGround();
        SimTK::Transform X_PF, X_BM;
        if (joint) {
            const std::string parentBody = kinematics.findParentBody(*joint);
            build(parentBody);
            parent = &m_matter->updMobilizedBody(m_bodies.at(parentBody));
            Eigen::Isometry3d X;
            kinematics.findBaseFrame(joint->parentFrame, X);
            // OpenSim frames are rotations built from angles: orthonormal to machine precision
            X_PF = toTransform(X, /*isOrthonormal=*/true);
            kinematics.findBaseFrame(joint->childFrame, X);
            X_BM = toTransform(X, /*isOrthonormal=*/true);
        }
        const SimTK::Body::Rigid body = bodyInfo(bodyPath);
        const std::string where = joint ? m_model.where(joint->line) : m_model.sourcePath;
        const auto slot = [&](const SimTK::MobilizedBody& mobod, int q, const std::string& name) {
            m_coordinates[name] = {mobod.getMobilizedBodyIndex(), q};
        };
        const auto coords = [&](std::size_t n) {
            if (joint->coordinates.size() < n)
                throw Error(where + ": " + joint->type + " '" + joint->name + "' needs " +
                            std::to_string(n) + " coordinates");
        };
        SimTK::MobilizedBodyIndex index;
        // The joint's mobilizer: its first n mobilities are the joint's first n coordinates.
        const auto adopt = [&](const SimTK::MobilizedBody& mobod, int n) {
            index = mobod.getMobilizedBodyIndex();
            for (int i = 0; i < n; ++i)
                slot(mobod, i, joint->coordinates[i]);
        };
        const std::string type = joint ? joint->type : "FreeJoint(implicit)";
        if (!joint) {
            index =
                SimTK::MobilizedBody::Weld(*parent, SimTK::Transform(), body, SimTK::Transform())
                    .getMobilizedBodyIndex();
        } else if (type == "WeldJoint" || (type == "CustomJoint" && joint->coordinates.empty())) {
            const Eigen::Isometry3d X_FM = kinematics.calcJointTransform(*joint, {});
            index = SimTK::MobilizedBody::Weld(
                        *parent, X_PF * toTransform(X_FM, /*isOrthonormal=*/true), body, X_BM)
                        .getMobilizedBodyIndex();
        } else if (type == "CustomJoint") {
            std::vector<const SimTK::Function*> functions;
            std::vector<std::vector<int>> arguments;
            std::vector<SimTK::Vec3> axes;
            for (int i = 0; i < 6; ++i) {
                const auto& axis = joint->spatialTransform.at(i);
                std::vector<int> args;
                for (const auto& c : axis.coordinates) {
                    const auto it =
                        std::find(joint->coordinates.begin(), joint->coordinates.end(), c);
                    args.push_back(static_cast<int>(it - joint->coordinates.begin()));
                }
                if (args.size() > 1)
                    throw Error(where + ": CustomJoint '" + joint->name + "': functions of " +
                                std::to_string(args.size()) + " coordinates are not supported");
                functions.push_back(
                    new FunctionAdapter(axis.function, static_cast<int>(args.size())));
                arguments.push_back(args);
                axes.push_back(toVec3(axis.axis));
            }
            // Simbody requires independent axes; an axis whose function is identically zero
            // does not move anything and may be replaced (as OpenSim does).
            for (int group = 0; group < 6; group += 3)
                for (int i = group; i < group + 3; ++i) {
                    const auto& f = joint->spatialTransform[i].function;
                    if (!(f.isConstant() && f.calcValue(0.0) == 0.0))
                        continue;
                    const SimTK::Vec3& a = axes[group + (i - group + 1) % 3];
                    const SimTK::Vec3& b = axes[group + (i - group + 2) % 3];
                    if ((axes[i] % a).norm() > 1e-5 && (axes[i] % b).norm() > 1e-5)
                        continue;
                    SimTK::Vec3 n = a % b;
                    if (n.norm() <= 1e-5)  // the other two are parallel: any perpendicular
                        n = SimTK::Vec3(SimTK::UnitVec3(a).perp());
                    axes[i] = n / n.norm();
                }
            for (int group = 0; group < 6; group += 3)
                for (int i = group; i < group + 3; ++i)
                    for (int k = i + 1; k < group + 3; ++k)
                        if ((axes[i] % axes[k]).norm() <= 1e-5) {
                            for (const auto* f : functions)
                                delete f;
                            throw Error(where + ": CustomJoint '" + joint->name +
                                        "' has parallel " + joint->spatialTransform[i].name +
                                        " and " + joint->spatialTransform[k].name + " axes");
                        }
            const int n = static_cast<int>(joint->coordinates.size());
            adopt(SimTK::MobilizedBody::FunctionBased(*parent, X_PF, body, X_BM, n, functions,
                                                      arguments, axes),
                  n);
        } else if (type == "PinJoint" || type == "SliderJoint") {
            coords(1);
            SimTK::MobilizedBody mobod =
                type == "PinJoint"
                    ? SimTK::MobilizedBody(SimTK::MobilizedBody::Pin(*parent, X_PF, body, X_BM))
                    : SimTK::MobilizedBody(SimTK::MobilizedBody::Slider(*parent, X_PF, body, X_BM));
            adopt(mobod, 1);
        } else if (type == "BallJoint" || type == "GimbalJoint" || type == "EllipsoidJoint") {
            coords(3);
            SimTK::MobilizedBody mobod;
            if (type == "BallJoint")
                mobod = SimTK::MobilizedBody::Ball(*parent, X_PF, body, X_BM);
            else if (type == "GimbalJoint")
                mobod = SimTK::MobilizedBody::Gimbal(*parent, X_PF, body, X_BM);
            else
                mobod = SimTK::MobilizedBody::Ellipsoid(*parent, X_PF, body, X_BM,
                                                        toVec3(joint->ellipsoidRadii_m));
            adopt(mobod, 3);
        } else if (type == "UniversalJoint") {
            coords(2);
            adopt(SimTK::MobilizedBody::Universal(*parent, X_PF, body, X_BM), 2);
        } else if (type == "FreeJoint") {
            coords(6);
            adopt(SimTK::MobilizedBody::Free(*parent, X_PF, body, X_BM), 6);
        } else if (type == "PlanarJoint") {
            coords(3);
            adopt(SimTK::MobilizedBody::Planar(*parent, X_PF, body, X_BM), 3);
        } else if (type == "ScapulothoracicJoint") {
            coords(4);
            const SimTK::Rotation quarterTurn(SimTK::Pi / 2, SimTK::ZAxis);
            const SimTK::Transform X_PE(X_PF.R() * quarterTurn, X_PF.p());
            const SimTK::Vec3 radii(joint->ellipsoidRadii_m.y(), joint->ellipsoidRadii_m.x(),
                                    joint->ellipsoidRadii_m.z());
            const SimTK::Body::Rigid massless(
                SimTK::MassProperties(0, SimTK::Vec3(0), SimTK::Inertia(0)));
            const SimTK::MobilizedBody::Ellipsoid ellipsoid(*parent, X_PE, massless,
                                                            SimTK::Transform(quarterTurn), radii);
            const double w = joint->wingingAxisDirection_rad;
            const SimTK::UnitVec3 direction(-std::sin(w), std::cos(w), 0);
            const SimTK::Transform X_W(
                SimTK::Rotation(direction, SimTK::ZAxis),
                SimTK::Vec3(joint->wingingAxisOrigin_m.x(), joint->wingingAxisOrigin_m.y(), 0));
            SimTK::MobilizedBody& ellipsoidBody =
                m_matter->updMobilizedBody(ellipsoid.getMobilizedBodyIndex());
            const SimTK::MobilizedBody::Pin winging(ellipsoidBody, X_W, massless, X_W);
            SimTK::MobilizedBody& wingingBody =
                m_matter->updMobilizedBody(winging.getMobilizedBodyIndex());
            index = SimTK::MobilizedBody::Weld(wingingBody, SimTK::Transform(), body, X_BM)
                        .getMobilizedBodyIndex();
            for (int i = 0; i < 3; ++i)
                slot(ellipsoid, i, joint->coordinates[i]);
            slot(winging, 0, joint->coordinates[3]);
        } else {
            throw Error(where + ": joint type " + type + " ('" + joint->name +
                        "') is not supported by OpenSimSimbodyTree");
        }
        m_bodies[bodyPath] = index;
        built.insert(bodyPath);
    };
    for (const auto& b : m_model.bodies)
        build(b.path);
    m_system->realizeTopology();
}

OpenSimSimbodyTree::~OpenSimSimbodyTree() = default;

SimTK::State OpenSimSimbodyTree::calcState(const OpenSimCoordinateValues& q) const {
    SimTK::State state = m_system->getDefaultState();
    m_matter->setUseEulerAngles(state, true);
    m_system->realizeModel(state);
    for (const auto& c : m_model.coordinates) {
        const auto it = q.find(c.name);
        const double value = it != q.end() ? it->second : c.defaultValue;
        const auto slot = m_coordinates.find(c.name);
        if (slot == m_coordinates.end())
            continue;  // a coordinate of a welded CustomJoint without mobility
        m_matter->getMobilizedBody(slot->second.mobilizedBody)
            .setOneQ(state, slot->second.q, value);
    }
    m_system->realize(state, SimTK::Stage::Position);
    return state;
}

SimTK::MobilizedBodyIndex OpenSimSimbodyTree::getMobilizedBodyIndex(
    const std::string& bodyPath) const {
    const auto it = m_bodies.find(bodyPath);
    if (it == m_bodies.end())
        throw Error(m_model.sourcePath + ": OpenSimSimbodyTree has no body '" + bodyPath + "'");
    return it->second;
}

Eigen::Isometry3d OpenSimSimbodyTree::findBodyPoseInGround(const SimTK::State& state,
                                                           const std::string& bodyPath) const {
    return toEigen(
        m_matter->getMobilizedBody(getMobilizedBodyIndex(bodyPath)).getBodyTransform(state));
}

}  // namespace shellmuscle
