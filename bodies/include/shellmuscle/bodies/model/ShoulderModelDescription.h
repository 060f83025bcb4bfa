#pragma once
/// @file
/// Everything needed to build the shoulder skeleton, independent of where it came from: the
/// embedded default model (assets/) and imported OpenSim models both produce one, and the
/// Simbody model builder consumes it. Plain data; SI units; frames follow ISB (Wu et al. 2005).

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

namespace shellmuscle {

/// Canonical bone names used throughout shellmuscle.
namespace bone {
constexpr const char* kThorax = "thorax";
constexpr const char* kClavicle = "clavicle";
constexpr const char* kScapula = "scapula";
constexpr const char* kHumerus = "humerus";
constexpr const char* kForearm = "forearm";  ///< forearm and hand as one rigid segment
}  // namespace bone

/// A point fixed on a named bone, in that bone's frame (m).
struct PointOnBone {
    std::string bone;
    Eigen::Vector3d p_B_m = Eigen::Vector3d::Zero();
};

/// One rigid bone. Its frame B is the ISB frame of that bone.
struct BoneDescription {
    std::string name;
    /// Surface mesh in frame B (m); may be empty for a bone without geometry.
    TriangleMesh mesh;
    /// Mass (kg), centre of mass from B's origin (m, in B), inertia about the COM (kg m^2, in B).
    double mass_kg = 0;
    Eigen::Vector3d p_BCom_m = Eigen::Vector3d::Zero();
    Eigen::Matrix3d I_BCom_kgm2 = Eigen::Matrix3d::Zero();
    /// Named landmarks (ISB names: IJ, PX, C7, T8, SC, AC, AA, TS, AI, PC, GH, EM, EL, ...) in B
    /// (m).
    std::map<std::string, Eigen::Vector3d> landmarks_B_m;
    /// Pose of B in the thorax frame T in the model's rest posture (arm hanging).
    Eigen::Isometry3d X_TB = Eigen::Isometry3d::Identity();
};

/// A ball joint: the centre given on both bones (the two coincide in the rest posture).
struct BallJointDescription {
    std::string name, parent, child;
    Eigen::Vector3d p_ParentCentre_m = Eigen::Vector3d::Zero();  ///< in the parent's frame
    Eigen::Vector3d p_ChildCentre_m = Eigen::Vector3d::Zero();   ///< in the child's frame
};

/// A tension-only ligament between two bone points (e.g. conoid, trapezoid).
struct LigamentDescription {
    std::string name;
    PointOnBone origin, insertion;
    double restLength_m = 0;   ///< slack length; no force below it
    double stiffness_Npm = 0;  ///< N/m beyond the slack length
    double damping_Nspm = 0;   ///< N s/m, only while taut
};

/// The glenoid fossa on the scapula (frame Sc).
struct GlenoidDescription {
    Eigen::Vector3d p_ScCentre_m = Eigen::Vector3d::Zero();   ///< centre of the glenoid face
    Eigen::Vector3d n_ScNormal = Eigen::Vector3d::UnitX();    ///< unit, out of the face, lateral
    Eigen::Vector3d e_ScSuperior = Eigen::Vector3d::UnitY();  ///< unit, in the face, superior
    double rimRadiusSuperiorInferior_m = 0.019;               ///< half height of the rim (ellipse)
    double rimRadiusAnteriorPosterior_m = 0.013;              ///< half width of the rim
};

/// The humeral head on the humerus (frame H).
struct HumeralHeadDescription {
    Eigen::Vector3d p_HCentre_m = Eigen::Vector3d::Zero();  ///< centre of the head sphere (GH)
    double radius_m = 0.024;
};

/// The elbow as a hinge with a prescribed angle; the forearm segment includes the hand.
struct ElbowDescription {
    Eigen::Vector3d p_HCentre_m = Eigen::Vector3d::Zero();        ///< in the humerus frame
    Eigen::Vector3d p_ForearmCentre_m = Eigen::Vector3d::Zero();  ///< in the forearm frame
    Eigen::Vector3d axis_H = Eigen::Vector3d::UnitZ();            ///< flexion axis, unit, in H
    double flexion_rad = 0;  ///< default prescribed flexion (0 = extended)
    /// Where a load in the hand acts, in the forearm frame (m).
    Eigen::Vector3d p_ForearmHand_m = Eigen::Vector3d::Zero();
};

/// Where the scapula may touch the thorax: sample points on its anterior surface / medial border.
struct ScapulothoracicContactDescription {
    std::vector<Eigen::Vector3d> p_ScPoints_m;  ///< in the scapula frame
};

/// A line-muscle path from an imported model, kept to generate surface muscles later.
struct MusclePathDescription {
    std::string name;
    std::vector<PointOnBone> pathPoints;  ///< origin first, insertion last
    double maxIsometricForce_N = 0;
    double optimalFiberLength_m = 0;
    double tendonSlackLength_m = 0;
    double pennationAngle_rad = 0;
};

/// The whole skeleton.
struct ShoulderModelDescription {
    std::string name;
    std::string source;  ///< file or generator it came from, for messages
    std::vector<BoneDescription> bones;
    BallJointDescription sternoclavicular, acromioclavicular;
    std::vector<LigamentDescription> ligaments;
    GlenoidDescription glenoid;
    HumeralHeadDescription humeralHead;
    ElbowDescription elbow;
    ScapulothoracicContactDescription scapulothoracic;
    std::vector<MusclePathDescription> musclePaths;
    /// Gravity in the thorax frame (m/s^2). An imported model whose thorax is tilted in its
    /// ground frame at rest gives a vector off the thorax's -y axis.
    Eigen::Vector3d gravity_T_mps2 = Eigen::Vector3d(0, -9.80665, 0);
    /// Elements of the source that were not used (e.g. unsupported OpenSim components).
    std::vector<std::string> warnings;

    /// @throws shellmuscle::Error naming the bone and the model if absent
    const BoneDescription& getBone(const std::string& name) const;
    BoneDescription& updBone(const std::string& name);
    bool hasBone(const std::string& name) const;
};

}  // namespace shellmuscle
