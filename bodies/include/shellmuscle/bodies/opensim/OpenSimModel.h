#pragma once
/// @file
/// The content of an OpenSim model file (.osim) as plain data, as readOpenSimModel() leaves it:
/// names, frames, joints, coordinates, markers and path actuators, in the units of the file
/// (OpenSim 4: metres, kg, N, radians). Nothing is mapped to shellmuscle's bones yet; that is
/// OpenSimShoulderImporter's job.

#include <shellmuscle/bodies/opensim/OpenSimFunction.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace shellmuscle {

/// A frame of the model. Frames are named by absolute component paths as OpenSim 4 writes
/// them: "/ground", "/bodyset/scapula", "/jointset/GlenoHumeral/scapula_offset",
/// "/bodyset/clavicle/cp_in_clavicle".
struct OpenSimFrame {
    enum class Kind { Ground, Body, Offset };
    Kind kind = Kind::Offset;
    std::string name;
    std::string path;
    /// For an offset frame: the absolute path of the frame it is fixed to, and its pose there
    /// (translation in m; orientation a body-fixed X-Y-Z Euler sequence in rad, as in OpenSim).
    std::string parent;
    Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d orientation_rad = Eigen::Vector3d::Zero();
    int line = 0;  ///< line of the element in the file

    /// Pose of this frame in its parent frame (identity for bodies and ground).
    Eigen::Isometry3d calcTransformInParent() const;
};

/// A rigid body's inertial properties (OpenSim's Body).
struct OpenSimBody {
    std::string name;
    std::string path;  ///< "/bodyset/<name>"
    double mass_kg = 0;
    /// Centre of mass in the body frame (m).
    Eigen::Vector3d massCenter_m = Eigen::Vector3d::Zero();
    /// Inertia about the centre of mass in body axes, [Ixx Iyy Izz Ixy Ixz Iyz] (kg m^2).
    std::array<double, 6> inertia_kgm2{{0, 0, 0, 0, 0, 0}};
    int line = 0;

    /// The 3x3 inertia matrix about the centre of mass (kg m^2).
    Eigen::Matrix3d getInertiaMatrix() const;
};

/// A Mesh attached to a frame (other geometry types are only visual and not kept).
struct OpenSimMeshGeometry {
    std::string name;
    std::string frame;     ///< absolute path of the frame it is attached to
    std::string meshFile;  ///< as written in the file
    /// The file found next to the model, in its Geometry/ folder or in a search path; empty if
    /// none was found (a warning then says so).
    std::string resolvedPath;
    Eigen::Vector3d scaleFactors = Eigen::Vector3d::Ones();
    int line = 0;
};

/// A generalized coordinate of a joint.
struct OpenSimCoordinate {
    std::string name;
    std::string joint;        ///< name of the owning joint
    double defaultValue = 0;  ///< rad or m
    double rangeMin = -1e300, rangeMax = 1e300;
    bool locked = false;
    bool clamped = false;
    int line = 0;
};

/// One of the six axes of a CustomJoint's SpatialTransform.
struct OpenSimTransformAxis {
    std::string name;  ///< rotation1..3, translation1..3
    bool isRotation = true;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< in the joint's parent frame F
    std::vector<std::string> coordinates;  ///< names of the function's arguments (0 or 1)
    OpenSimFunction function;              ///< rad or m as a function of the coordinate
};

/// A joint between a parent frame F and a child frame M (each fixed to a body).
struct OpenSimJoint {
    std::string type;  ///< element name, e.g. "CustomJoint", "ScapulothoracicJoint"
    std::string name;
    std::string path;
    std::string parentFrame, childFrame;   ///< absolute frame paths
    std::vector<std::string> coordinates;  ///< coordinate names in the joint's order
    /// CustomJoint: rotation1..3 then translation1..3 (missing ones are zero Constants).
    std::vector<OpenSimTransformAxis> spatialTransform;
    /// ScapulothoracicJoint and EllipsoidJoint: ellipsoid radii (m), in the parent frame axes.
    Eigen::Vector3d ellipsoidRadii_m = Eigen::Vector3d::Zero();
    /// ScapulothoracicJoint: winging axis origin (m) and direction (rad) in the ellipsoid frame.
    Eigen::Vector2d wingingAxisOrigin_m = Eigen::Vector2d::Zero();
    double wingingAxisDirection_rad = 0;
    int line = 0;
};

/// A marker fixed to a frame.
struct OpenSimMarker {
    std::string name;
    std::string frame;                                     ///< absolute frame path
    Eigen::Vector3d location_m = Eigen::Vector3d::Zero();  ///< in that frame
    int line = 0;
};

/// A point of a GeometryPath.
struct OpenSimPathPoint {
    enum class Kind {
        Fixed,        ///< PathPoint
        Conditional,  ///< ConditionalPathPoint: active while a coordinate is in a range
        Moving        ///< MovingPathPoint: location a function of coordinates
    };
    Kind kind = Kind::Fixed;
    std::string type;  ///< element name
    std::string name;
    std::string frame;  ///< absolute frame path
    /// Fixed and Conditional: the location in the frame (m).
    Eigen::Vector3d location_m = Eigen::Vector3d::Zero();
    /// Conditional: the coordinate and its range (inclusive) in which the point is active.
    std::string conditionCoordinate;
    double rangeMin = 0, rangeMax = 0;
    /// Moving: x, y, z of the location as functions of these coordinates.
    std::array<std::string, 3> locationCoordinates;
    std::array<OpenSimFunction, 3> locationFunctions;
    int line = 0;
};

/// A muscle or another force along a GeometryPath (PathActuator, PathSpring, Ligament, ...).
struct OpenSimPathActuator {
    std::string type;  ///< e.g. "Millard2012EquilibriumMuscle"
    std::string name;
    /// Muscle parameters (0 where the type has none): N, m, m, rad. For a PathActuator the
    /// optimal_force goes to maxIsometricForce_N.
    double maxIsometricForce_N = 0;
    double optimalFiberLength_m = 0;
    double tendonSlackLength_m = 0;
    double pennationAngleAtOptimal_rad = 0;
    std::vector<OpenSimPathPoint> pathPoints;
    std::vector<std::string> wrapObjects;  ///< names of the PathWraps, in order
    int line = 0;
};

/// A wrap object (sphere, cylinder, ellipsoid, torus) fixed to a frame. Not used by shellmuscle
/// (muscles wrap by contact on the bones) but listed.
struct OpenSimWrapObject {
    std::string type, name, frame;
    /// Pose in the frame: translation (m) and body-fixed X-Y-Z rotation (rad).
    Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d orientation_rad = Eigen::Vector3d::Zero();
    double radius_m = 0;  ///< WrapSphere, WrapCylinder; WrapTorus: inner radius
    double length_m = 0;  ///< WrapCylinder; WrapTorus: outer radius
    Eigen::Vector3d dimensions_m = Eigen::Vector3d::Zero();  ///< WrapEllipsoid radii
    int line = 0;
};

/// A constraint. PointConstraint and CoordinateCouplerConstraint keep their data because the
/// importer uses them (an AC point, coupled default coordinate values); others only type/name.
struct OpenSimConstraint {
    std::string type, name;
    bool isEnforced = true;
    /// PointConstraint: the two frames and the point in each (m).
    std::string frame1, frame2;
    Eigen::Vector3d location1_m = Eigen::Vector3d::Zero(), location2_m = Eigen::Vector3d::Zero();
    /// CoordinateCouplerConstraint: dependent = function(independent).
    std::vector<std::string> independentCoordinates;
    std::string dependentCoordinate;
    OpenSimFunction couplerFunction;
    int line = 0;
};

/// Any other component (non-path forces, probes, controllers, contact geometry, ...): listed so
/// that an importer can say what it did not use.
struct OpenSimComponentInfo {
    std::string set;  ///< e.g. "ForceSet"
    std::string type, name;
    int line = 0;
};

/// A whole model.
struct OpenSimModel {
    std::string name;
    std::string sourcePath;  ///< the file read
    int fileVersion = 0;     ///< OpenSimDocument Version, e.g. 40000
    Eigen::Vector3d gravity_G = Eigen::Vector3d(0, -9.80665, 0);  ///< m/s^2 in ground
    std::string lengthUnits = "meters", forceUnits = "N";

    std::vector<OpenSimFrame> frames;  ///< ground, bodies and every offset frame
    std::vector<OpenSimBody> bodies;
    std::vector<OpenSimMeshGeometry> meshes;
    std::vector<OpenSimJoint> joints;
    std::vector<OpenSimCoordinate> coordinates;
    std::vector<OpenSimMarker> markers;
    std::vector<OpenSimPathActuator> pathActuators;
    std::vector<OpenSimWrapObject> wrapObjects;
    std::vector<OpenSimConstraint> constraints;
    std::vector<OpenSimComponentInfo> otherComponents;
    /// What the reader could not take as it is (missing mesh files, geometry types, ...).
    std::vector<std::string> warnings;

    const OpenSimFrame* findFrame(const std::string& path) const;
    const OpenSimBody* findBody(const std::string& name) const;  ///< by name, not path
    const OpenSimJoint* findJoint(const std::string& name) const;
    const OpenSimCoordinate* findCoordinate(const std::string& name) const;
    const OpenSimMarker* findMarker(const std::string& name) const;
    /// @throws shellmuscle::Error naming the model file if absent
    const OpenSimFrame& getFrame(const std::string& path) const;
    const OpenSimBody& getBody(const std::string& name) const;
    /// "<file>:<line>" for messages.
    std::string where(int line) const;
};

}  // namespace shellmuscle
