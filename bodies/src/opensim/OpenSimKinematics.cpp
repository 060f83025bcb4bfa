#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimKinematics.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

namespace shellmuscle {

namespace {

Eigen::Matrix3d rotationXyz(double a, double b, double c) {
    return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(c, Eigen::Vector3d::UnitZ()))
        .toRotationMatrix();
}

// Simbody's Ellipsoid mobilizer: orientation from body-fixed X-Y-Z angles, origin at
// (a n_x, b n_y, c n_z) with n the z axis of the moving frame.
Eigen::Isometry3d calcEllipsoidTransform(const Eigen::Vector3d& radii, double q0, double q1,
                                         double q2) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = rotationXyz(q0, q1, q2);
    X.translation() = radii.cwiseProduct(X.linear().col(2));
    return X;
}

Eigen::Isometry3d rotationAboutZ(double angle) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return X;
}

}  // namespace

OpenSimKinematics::OpenSimKinematics(const OpenSimModel& model) : m_model(model) {
    for (const auto& joint : m_model.joints) {
        const std::string child = findChildBody(joint);
        if (child == "/ground")
            throw Error(m_model.where(joint.line) + ": joint '" + joint.name +
                        "' has its child frame on ground");
        const auto [it, inserted] = m_parentJointOfBody.emplace(child, &joint);
        if (!inserted)
            throw Error(m_model.where(joint.line) + ": body '" + child +
                        "' is the child of joint '" + joint.name + "' and of joint '" +
                        it->second->name + "' (line " + std::to_string(it->second->line) +
                        "); closed loops need constraints, not two joints");
    }
    // Walking up from every body must reach ground.
    for (const auto& [body, joint] : m_parentJointOfBody) {
        std::set<std::string> seen{body};
        std::string current = findParentBody(*joint);
        while (current != "/ground") {
            if (!seen.insert(current).second)
                throw Error(m_model.where(joint->line) + ": the joints above body '" + body +
                            "' form a loop");
            const auto up = m_parentJointOfBody.find(current);
            if (up == m_parentJointOfBody.end())
                break;  // an unjointed body: placed at the ground origin
            current = findParentBody(*up->second);
        }
    }
}

double OpenSimKinematics::getValue(const std::string& coordinate,
                                   const OpenSimCoordinateValues& q) const {
    const auto it = q.find(coordinate);
    if (it != q.end())
        return it->second;
    const OpenSimCoordinate* c = m_model.findCoordinate(coordinate);
    if (!c)
        throw Error(m_model.sourcePath + ": no coordinate named '" + coordinate + "'");
    return c->defaultValue;
}

void OpenSimKinematics::applyCouplers(OpenSimCoordinateValues& q) const {
    calcCoupledValues(q, nullptr);
}

OpenSimCoordinateValues OpenSimKinematics::calcDefaultCoordinateValues(
    std::vector<std::string>* notes) const {
    OpenSimCoordinateValues q;
    for (const auto& c : m_model.coordinates)
        q[c.name] = c.defaultValue;
    calcCoupledValues(q, notes);
    return q;
}

void OpenSimKinematics::calcCoupledValues(OpenSimCoordinateValues& q,
                                          std::vector<std::string>* notes) const {
    std::vector<const OpenSimConstraint*> couplers;
    for (const auto& c : m_model.constraints)
        if (c.type == "CoordinateCouplerConstraint" && c.isEnforced &&
            c.independentCoordinates.size() == 1 && c.couplerFunction.isSupported())
            couplers.push_back(&c);
    // Couplers may chain; a few passes settle any acyclic chain.
    for (std::size_t pass = 0; pass <= couplers.size(); ++pass) {
        bool changed = false;
        for (const auto* c : couplers) {
            const double value = c->couplerFunction.calcValue(q.at(c->independentCoordinates[0]));
            double& dependent = q.at(c->dependentCoordinate);
            if (dependent != value) {
                changed = true;
                if (notes && pass == 0)
                    notes->push_back(m_model.where(c->line) + ": CoordinateCouplerConstraint '" +
                                     c->name + "' sets the default of '" + c->dependentCoordinate +
                                     "' from " + std::to_string(dependent) + " to " +
                                     std::to_string(value));
                dependent = value;
            }
        }
        if (!changed)
            break;
    }
}

Eigen::VectorXd OpenSimKinematics::calcPointConstraintErrors(
    const OpenSimCoordinateValues& q) const {
    std::vector<const OpenSimConstraint*> points;
    for (const auto& c : m_model.constraints)
        if (c.type == "PointConstraint" && c.isEnforced)
            points.push_back(&c);
    Eigen::VectorXd errors(3 * static_cast<Eigen::Index>(points.size()));
    if (points.empty())
        return errors;
    const auto poses = calcBodyPosesInGround(q);
    for (std::size_t i = 0; i < points.size(); ++i) {
        Eigen::Isometry3d X1, X2;
        const std::string& b1 = findBaseFrame(points[i]->frame1, X1).path;
        const std::string& b2 = findBaseFrame(points[i]->frame2, X2).path;
        const auto p1 = poses.find(b1), p2 = poses.find(b2);
        if (p1 == poses.end() || p2 == poses.end())
            throw Error(m_model.where(points[i]->line) + ": PointConstraint '" + points[i]->name +
                        "' connects a body without a pose");
        errors.segment<3>(3 * static_cast<Eigen::Index>(i)) =
            p1->second * (X1 * points[i]->location1_m) - p2->second * (X2 * points[i]->location2_m);
    }
    return errors;
}

double OpenSimKinematics::calcPointConstraintViolation(const OpenSimCoordinateValues& q) const {
    const Eigen::VectorXd e = calcPointConstraintErrors(q);
    double worst = 0;
    for (Eigen::Index i = 0; i < e.size(); i += 3)
        worst = std::max(worst, e.segment<3>(i).norm());
    return worst;
}

OpenSimCoordinateValues OpenSimKinematics::calcAssembledCoordinateValues(
    const OpenSimCoordinateValues& q0In, double tolerance_m,
    std::vector<std::string>* notes) const {
    OpenSimCoordinateValues q0 = q0In;
    for (const auto& c : m_model.coordinates)
        q0.emplace(c.name, c.defaultValue);
    applyCouplers(q0);
    Eigen::VectorXd e = calcPointConstraintErrors(q0);
    if (e.size() == 0)
        return q0;
    const double before = calcPointConstraintViolation(q0);
    if (before <= tolerance_m)
        return q0;

    // The free coordinates: neither locked nor driven by a coupler.
    std::set<std::string> dependents;
    for (const auto& c : m_model.constraints)
        if (c.type == "CoordinateCouplerConstraint" && c.isEnforced)
            dependents.insert(c.dependentCoordinate);
    std::vector<std::string> free;
    for (const auto& c : m_model.coordinates)
        if (!c.locked && !dependents.count(c.name))
            free.push_back(c.name);
    const auto n = static_cast<Eigen::Index>(free.size());
    Eigen::VectorXd x0(n);
    for (Eigen::Index i = 0; i < n; ++i)
        x0(i) = q0.at(free[i]);
    const auto evaluate = [&](const Eigen::VectorXd& x) {
        OpenSimCoordinateValues q = q0;
        for (Eigen::Index i = 0; i < n; ++i)
            q[free[i]] = x(i);
        applyCouplers(q);
        return q;
    };

    // Nearest point of the constraint manifold to x0: x = x0 + J^T lambda with the constraints
    // linearised at the current iterate (Gauss-Newton projection).
    Eigen::VectorXd x = x0;
    constexpr double kStep = 1e-7;
    for (int iteration = 0; iteration < 50; ++iteration) {
        OpenSimCoordinateValues q = evaluate(x);
        e = calcPointConstraintErrors(q);
        if (calcPointConstraintViolation(q) <= tolerance_m) {
            if (notes) {
                double moved = 0;
                std::string most;
                for (Eigen::Index i = 0; i < n; ++i)
                    if (std::abs(x(i) - x0(i)) > moved) {
                        moved = std::abs(x(i) - x0(i));
                        most = free[i];
                    }
                notes->push_back(
                    m_model.sourcePath + ": assembled the PointConstraints (violation " +
                    std::to_string(before) + " m at the given coordinates, " +
                    std::to_string(calcPointConstraintViolation(q)) + " m after; largest change " +
                    std::to_string(moved) + " in '" + most + "')");
            }
            return q;
        }
        Eigen::MatrixXd J(e.size(), n);
        for (Eigen::Index i = 0; i < n; ++i) {
            Eigen::VectorXd xp = x, xm = x;
            xp(i) += kStep;
            xm(i) -= kStep;
            J.col(i) = (calcPointConstraintErrors(evaluate(xp)) -
                        calcPointConstraintErrors(evaluate(xm))) /
                       (2 * kStep);
        }
        // Solve J (x0 + J^T lambda - x) = -e for lambda (minimum-norm, rank-revealing).
        const Eigen::VectorXd rhs = -e - J * (x0 - x);
        const Eigen::MatrixXd JJt = J * J.transpose();
        const Eigen::VectorXd lambda = JJt.completeOrthogonalDecomposition().solve(rhs);
        x = x0 + J.transpose() * lambda;
    }
    throw ConvergenceError(
        m_model.sourcePath + ": the PointConstraints could not be assembled (violation " +
            std::to_string(calcPointConstraintViolation(evaluate(x))) + " m after 50 iterations)",
        50, calcPointConstraintViolation(evaluate(x)));
}

Eigen::Isometry3d OpenSimKinematics::calcJointTransform(const OpenSimJoint& joint,
                                                        const OpenSimCoordinateValues& q) const {
    const auto coordinate = [&](std::size_t i) {
        if (i >= joint.coordinates.size())
            throw Error(m_model.where(joint.line) + ": " + joint.type + " '" + joint.name +
                        "' needs at least " + std::to_string(i + 1) + " coordinates, has " +
                        std::to_string(joint.coordinates.size()));
        return getValue(joint.coordinates[i], q);
    };
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const std::string& type = joint.type;
    if (type == "WeldJoint")
        return X;
    if (type == "CustomJoint") {
        if (joint.spatialTransform.size() != 6)
            throw Error(m_model.where(joint.line) + ": CustomJoint '" + joint.name +
                        "' needs six transform axes");
        Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (int i = 0; i < 6; ++i) {
            const auto& axis = joint.spatialTransform[i];
            if (axis.coordinates.size() > 1)
                throw Error(m_model.where(joint.line) + ": CustomJoint '" + joint.name + "' " +
                            axis.name + " is a function of " +
                            std::to_string(axis.coordinates.size()) +
                            " coordinates; only one is supported");
            const double argument =
                axis.coordinates.empty() ? 0.0 : getValue(axis.coordinates[0], q);
            double s;
            try {
                s = axis.function.calcValue(argument);
            } catch (const Error& e) {
                throw Error(std::string(e.what()) + " (CustomJoint '" + joint.name + "' " +
                            axis.name + ")");
            }
            if (axis.isRotation)
                R = R * Eigen::AngleAxisd(s, axis.axis).toRotationMatrix();
            else
                p += s * axis.axis;
        }
        X.linear() = R;
        X.translation() = p;
        return X;
    }
    if (type == "PinJoint")
        return rotationAboutZ(coordinate(0));
    if (type == "SliderJoint") {
        X.translation() = Eigen::Vector3d(coordinate(0), 0, 0);
        return X;
    }
    if (type == "BallJoint" || type == "GimbalJoint") {
        X.linear() = rotationXyz(coordinate(0), coordinate(1), coordinate(2));
        return X;
    }
    if (type == "UniversalJoint") {
        X.linear() = rotationXyz(coordinate(0), coordinate(1), 0.0);
        return X;
    }
    if (type == "FreeJoint") {
        X.linear() = rotationXyz(coordinate(0), coordinate(1), coordinate(2));
        X.translation() = Eigen::Vector3d(coordinate(3), coordinate(4), coordinate(5));
        return X;
    }
    if (type == "PlanarJoint") {
        X = rotationAboutZ(coordinate(0));
        X.translation() = Eigen::Vector3d(coordinate(1), coordinate(2), 0);
        return X;
    }
    if (type == "EllipsoidJoint")
        return calcEllipsoidTransform(joint.ellipsoidRadii_m, coordinate(0), coordinate(1),
                                      coordinate(2));
    if (type == "ScapulothoracicJoint") {
        const Eigen::Vector3d& r = joint.ellipsoidRadii_m;
        const Eigen::Vector3d radii(r.y(), r.x(), r.z());
        const Eigen::Isometry3d X_PE = rotationAboutZ(M_PI / 2);
        const Eigen::Isometry3d X_EM =
            calcEllipsoidTransform(radii, coordinate(0), coordinate(1), coordinate(2));
        const Eigen::Isometry3d X_MI = rotationAboutZ(-M_PI / 2);
        const double w = joint.wingingAxisDirection_rad;
        const Eigen::Vector3d direction(-std::sin(w), std::cos(w), 0.0);
        const Eigen::Vector3d origin(joint.wingingAxisOrigin_m.x(), joint.wingingAxisOrigin_m.y(),
                                     0);
        Eigen::Isometry3d X_IC = Eigen::Isometry3d::Identity();
        X_IC.linear() = Eigen::AngleAxisd(coordinate(3), direction).toRotationMatrix();
        X_IC.translation() = origin - X_IC.linear() * origin;
        return X_PE * X_EM * X_MI * X_IC;
    }
    throw Error(m_model.where(joint.line) + ": joint type " + type + " ('" + joint.name +
                "') is not supported");
}

const OpenSimFrame& OpenSimKinematics::findBaseFrame(const std::string& framePath,
                                                     Eigen::Isometry3d& X_BaseFrame) const {
    X_BaseFrame.setIdentity();
    const OpenSimFrame* f = &m_model.getFrame(framePath);
    while (f->kind == OpenSimFrame::Kind::Offset) {
        X_BaseFrame = f->calcTransformInParent() * X_BaseFrame;
        f = &m_model.getFrame(f->parent);
    }
    return *f;
}

const OpenSimJoint* OpenSimKinematics::findParentJoint(const std::string& bodyPath) const {
    const auto it = m_parentJointOfBody.find(bodyPath);
    return it == m_parentJointOfBody.end() ? nullptr : it->second;
}

std::string OpenSimKinematics::findParentBody(const OpenSimJoint& joint) const {
    Eigen::Isometry3d X;
    return findBaseFrame(joint.parentFrame, X).path;
}

std::string OpenSimKinematics::findChildBody(const OpenSimJoint& joint) const {
    Eigen::Isometry3d X;
    return findBaseFrame(joint.childFrame, X).path;
}

std::vector<const OpenSimJoint*> OpenSimKinematics::findJointChain(
    const std::string& ancestorBody, const std::string& bodyPath) const {
    std::vector<const OpenSimJoint*> chain;
    std::string current = bodyPath;
    while (current != ancestorBody) {
        const OpenSimJoint* joint = findParentJoint(current);
        if (!joint)
            return {};
        chain.insert(chain.begin(), joint);
        current = findParentBody(*joint);
    }
    return chain;
}

bool OpenSimKinematics::findRotationAxisInParent(const OpenSimJoint& joint,
                                                 const std::string& coordinate,
                                                 const OpenSimCoordinateValues& q,
                                                 Eigen::Vector3d& axis_P) const {
    if (joint.type == "PinJoint") {
        if (joint.coordinates.empty() || joint.coordinates[0] != coordinate)
            return false;
        axis_P = Eigen::Vector3d::UnitZ();
        return true;
    }
    if (joint.type != "CustomJoint" || joint.spatialTransform.size() != 6)
        return false;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i) {
        const auto& axis = joint.spatialTransform[i];
        if (axis.coordinates.size() == 1 && axis.coordinates[0] == coordinate &&
            !axis.function.isConstant()) {
            axis_P = R * axis.axis;
            return true;
        }
        const double argument = axis.coordinates.empty() ? 0.0 : getValue(axis.coordinates[0], q);
        R = R * Eigen::AngleAxisd(axis.function.calcValue(argument), axis.axis).toRotationMatrix();
    }
    return false;
}

std::map<std::string, Eigen::Isometry3d> OpenSimKinematics::calcBodyPosesInGround(
    const OpenSimCoordinateValues& q, std::vector<std::string>* warnings) const {
    std::map<std::string, Eigen::Isometry3d> poses;
    poses["/ground"] = Eigen::Isometry3d::Identity();
    std::set<std::string> failed;
    // Depth-first from each body up to a posed ancestor.
    const std::function<bool(const std::string&)> pose = [&](const std::string& body) -> bool {
        if (poses.count(body))
            return true;
        if (failed.count(body))
            return false;
        const OpenSimJoint* joint = findParentJoint(body);
        if (!joint) {
            if (warnings)
                warnings->push_back(m_model.sourcePath + ": body '" + body +
                                    "' has no joint: placed at the ground origin");
            poses[body] = Eigen::Isometry3d::Identity();
            return true;
        }
        const std::string parent = findParentBody(*joint);
        if (!pose(parent)) {
            failed.insert(body);
            return false;
        }
        Eigen::Isometry3d X_ParentBodyP, X_ChildBodyC;
        findBaseFrame(joint->parentFrame, X_ParentBodyP);
        findBaseFrame(joint->childFrame, X_ChildBodyC);
        try {
            poses[body] = poses.at(parent) * X_ParentBodyP * calcJointTransform(*joint, q) *
                          X_ChildBodyC.inverse();
        } catch (const Error& e) {
            if (warnings)
                warnings->push_back(std::string(e.what()) + ": body '" + body +
                                    "' and the bodies it carries have no pose");
            failed.insert(body);
            return false;
        }
        return true;
    };
    for (const auto& b : m_model.bodies)
        pose(b.path);
    return poses;
}

}  // namespace shellmuscle
