#pragma once
/// @file
/// Poses of an OpenSim model's bodies for given coordinate values, computed from its joints.

#include <shellmuscle/bodies/opensim/OpenSimModel.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

namespace shellmuscle {

/// Coordinate values by coordinate name (rad or m).
using OpenSimCoordinateValues = std::map<std::string, double>;

/// Forward kinematics of an OpenSim model's tree, in plain Eigen (no Simbody system).
///
/// Joint transforms X_PC (child joint frame C in parent joint frame P), as OpenSim builds them
/// on Simbody's mobilizers:
/// - CustomJoint: R = R(s1, a1) R(s2, a2) R(s3, a3), a body-fixed sequence about the three
///   rotation axes; p = s4 a4 + s5 a5 + s6 a6 in P; s_i = f_i(q) of the TransformAxis functions
///   (see OpenSimFunction for the supported types; an axis without coordinate uses f(0));
/// - WeldJoint: identity; PinJoint: about P's z; SliderJoint: along P's x; BallJoint and
///   GimbalJoint: body-fixed X-Y-Z angles; UniversalJoint: X then Y; FreeJoint: X-Y-Z angles then
///   translation (tx, ty, tz) in P; PlanarJoint: about z, then (tx, ty, 0);
/// - EllipsoidJoint: Simbody's Ellipsoid mobilizer (X-Y-Z angles; origin on the ellipsoid at
///   (a n_x, b n_y, c n_z), n the child z axis);
/// - ScapulothoracicJoint (Seth et al. 2016): the ellipsoid frame is P turned by +90 deg about
///   z with radii (r_y, r_x, r_z) swapped accordingly; abduction, elevation and upward rotation
///   drive that Ellipsoid mobilizer; winging turns about the axis of direction
///   (-sin w, cos w, 0) through (o_x, o_y, 0) of the frame turned back by -90 deg.
/// The caller keeps the model alive while this object is used.
class OpenSimKinematics {
public:
    /// @throws shellmuscle::Error (file:line) if a body has two parent joints, a joint's child
    ///         frame is fixed to ground, or the joints form a loop.
    explicit OpenSimKinematics(const OpenSimModel& model);

    const OpenSimModel& getModel() const { return m_model; }

    /// The default value of every coordinate; each single-coordinate CoordinateCouplerConstraint
    /// then sets its dependent coordinate from its independent one (repeated until settled),
    /// as assembling the model in OpenSim would. Each coupler applied adds a line to `notes`.
    OpenSimCoordinateValues calcDefaultCoordinateValues(
        std::vector<std::string>* notes = nullptr) const;

    /// Coordinates closest to `q0` (least squares, unweighted, as OpenSim's assembler does with
    /// the default values as goals) at which every enforced PointConstraint holds: the two points
    /// coincide within `tolerance_m`. Locked coordinates and coupler-dependent ones do not move
    /// (dependents follow their couplers). Gauss-Newton projection with central-difference
    /// Jacobians; a line is added to `notes` with the violation before and after.
    /// @throws shellmuscle::ConvergenceError if the constraints cannot be met within 50
    ///         iterations.
    OpenSimCoordinateValues calcAssembledCoordinateValues(
        const OpenSimCoordinateValues& q0, double tolerance_m = 1e-10,
        std::vector<std::string>* notes = nullptr) const;

    /// Largest distance (m) between the two points of an enforced PointConstraint at q.
    double calcPointConstraintViolation(const OpenSimCoordinateValues& q) const;

    /// X_PC of a joint; coordinates absent from `q` take their default values.
    /// @throws shellmuscle::Error for unsupported joint or function types (file:line).
    Eigen::Isometry3d calcJointTransform(const OpenSimJoint& joint,
                                         const OpenSimCoordinateValues& q) const;

    /// Pose in ground of ground and of every body (keyed by frame path). A body under a joint
    /// that cannot be evaluated is left out and the reason appended to `warnings`; a body without
    /// any joint is placed at the ground origin (as OpenSim does with a free joint at zero).
    std::map<std::string, Eigen::Isometry3d> calcBodyPosesInGround(
        const OpenSimCoordinateValues& q, std::vector<std::string>* warnings = nullptr) const;

    /// The body (or ground) a frame is fixed to, and the frame's pose in it.
    const OpenSimFrame& findBaseFrame(const std::string& framePath,
                                      Eigen::Isometry3d& X_BaseFrame) const;

    /// The joint whose child frame is fixed to this body, or null (ground, unjointed body).
    const OpenSimJoint* findParentJoint(const std::string& bodyPath) const;
    /// Path of the body (or "/ground") that a joint's parent frame is fixed to.
    std::string findParentBody(const OpenSimJoint& joint) const;
    /// Path of the body that a joint's child frame is fixed to.
    std::string findChildBody(const OpenSimJoint& joint) const;

    /// Joints from `ancestorBody` down to `bodyPath` (outermost first), or empty if `ancestorBody`
    /// is not an ancestor of `bodyPath` in the tree.
    std::vector<const OpenSimJoint*> findJointChain(const std::string& ancestorBody,
                                                    const std::string& bodyPath) const;

    /// Direction of a CustomJoint's rotation axis driven by `coordinate` in the joint's parent
    /// frame P at the values q (the axes of a body-fixed sequence turn with the earlier
    /// rotations); PinJoint: P's z. Returns false if the coordinate drives no rotation axis.
    bool findRotationAxisInParent(const OpenSimJoint& joint, const std::string& coordinate,
                                  const OpenSimCoordinateValues& q, Eigen::Vector3d& axis_P) const;

private:
    void applyCouplers(OpenSimCoordinateValues& q) const;
    void calcCoupledValues(OpenSimCoordinateValues& q, std::vector<std::string>* notes) const;
    Eigen::VectorXd calcPointConstraintErrors(const OpenSimCoordinateValues& q) const;
    double getValue(const std::string& coordinate, const OpenSimCoordinateValues& q) const;

    const OpenSimModel& m_model;
    std::map<std::string, const OpenSimJoint*> m_parentJointOfBody;
};

}  // namespace shellmuscle
