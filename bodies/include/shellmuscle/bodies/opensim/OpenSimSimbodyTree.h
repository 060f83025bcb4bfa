#pragma once
/// @file
/// An OpenSim model's bodies and joints as a Simbody multibody tree, built with Simbody's own
/// mobilizers the way OpenSim builds them. Used to check OpenSimKinematics and the importer
/// against an independent implementation, and for anyone who wants the original tree.

#include <shellmuscle/bodies/opensim/OpenSimKinematics.h>
#include <shellmuscle/bodies/opensim/OpenSimModel.h>

#include <Simbody.h>

#include <Eigen/Geometry>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// The tree of an OpenSim model in Simbody, for kinematics (constraints are not added).
///
/// Mobilizers: CustomJoint -> MobilizedBody::FunctionBased with the six TransformAxis functions
/// and axes (an OpenSimFunction wrapped as a SimTK::Function); ScapulothoracicJoint -> an
/// Ellipsoid mobilizer on a massless body (its frame turned +90 deg about z, radii swapped x/y),
/// a Pin for winging on a second massless body, and a Weld to the scapula, as in OpenSim's
/// ScapulothoracicJoint::extendAddToSystem; Weld, Pin, Slider, Ball and Gimbal (X-Y-Z Euler
/// angles), Universal, Free, Planar and Ellipsoid joints -> the Simbody mobilizers of the same
/// names. Bodies keep their mass properties; a massless body gets 1e-6 kg at its origin so that
/// any tree is valid (this object is for kinematics).
class OpenSimSimbodyTree {
public:
    /// @throws shellmuscle::Error (file:line) for joint types it cannot build, a CustomJoint
    ///         whose rotation axes cannot be made independent, or a body with two parents.
    explicit OpenSimSimbodyTree(const OpenSimModel& model);
    ~OpenSimSimbodyTree();
    OpenSimSimbodyTree(const OpenSimSimbodyTree&) = delete;
    OpenSimSimbodyTree& operator=(const OpenSimSimbodyTree&) = delete;

    const SimTK::MultibodySystem& getSystem() const { return *m_system; }
    const SimTK::SimbodyMatterSubsystem& getMatter() const { return *m_matter; }

    /// A state (Euler-angle coordinates) with the given coordinate values (others at their
    /// defaults), realised to Position.
    SimTK::State calcState(const OpenSimCoordinateValues& q) const;

    /// Pose in ground of a body (by frame path, e.g. "/bodyset/scapula"; "/ground" too).
    /// @throws shellmuscle::Error if the body is not in the tree
    Eigen::Isometry3d findBodyPoseInGround(const SimTK::State& state,
                                           const std::string& bodyPath) const;

    /// Mobilized body of an OpenSim body (by frame path).
    SimTK::MobilizedBodyIndex getMobilizedBodyIndex(const std::string& bodyPath) const;

private:
    struct CoordinateSlot {
        SimTK::MobilizedBodyIndex mobilizedBody;
        int q = 0;
    };

    const OpenSimModel& m_model;
    std::unique_ptr<SimTK::MultibodySystem> m_system;
    std::unique_ptr<SimTK::SimbodyMatterSubsystem> m_matter;
    std::map<std::string, SimTK::MobilizedBodyIndex> m_bodies;
    std::map<std::string, CoordinateSlot> m_coordinates;
};

}  // namespace shellmuscle
