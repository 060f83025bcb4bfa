#pragma once
/// @file
/// Turns an OpenSim shoulder model into shellmuscle's ShoulderModelDescription.

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/bodies/opensim/OpenSimKinematics.h>
#include <shellmuscle/bodies/opensim/OpenSimModel.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

/// How OpenSim bodies and markers map onto shellmuscle's bones and ISB landmarks. The defaults
/// cover the thoracoscapular model (Seth et al. 2019) and DAS3 (Chadwick et al. 2014); names
/// are compared without regard to case.
struct OpenSimShoulderImportOptions {
    /// OpenSim body names tried for each bone; the first present one is the bone.
    std::vector<std::string> thoraxBodies{"thorax", "thorax_r", "torso", "trunk"};
    std::vector<std::string> clavicleBodies{"clavicle", "clavicle_r", "clavicula", "clavicula_r"};
    std::vector<std::string> scapulaBodies{"scapula", "scapula_r", "scapula_R"};
    std::vector<std::string> humerusBodies{"humerus", "humerus_r", "humerus_R"};
    /// Bodies merged into the one forearm segment (every present one; the first present is the
    /// segment's reference body). With `forearmIncludesDescendants` every body carried by them
    /// (hand, carpals, fingers) joins too.
    std::vector<std::string> forearmBodies{"ulna", "ulna_r", "radius", "radius_r",
                                           "hand", "hand_r", "palm"};
    bool forearmIncludesDescendants = true;
    /// Bodies whose centre of mass is where a load in the hand acts (first present one).
    std::vector<std::string> handBodies{"hand", "hand_r", "palm", "palm_r"};

    /// Marker name -> ISB landmark name (Wu et al. 2005). Every marker is also kept under its
    /// own name on the bone it is fixed to.
    std::vector<std::pair<std::string, std::string>> markerLandmarks{
        {"IJ", "IJ"},   {"PX", "PX"}, {"C7", "C7"},  {"T8", "T8"}, {"SC", "SC"},
        {"SJ", "SC"},   {"AC", "AC"}, {"acc", "AC"}, {"AJ", "AC"}, {"AA", "AA"},
        {"TS", "TS"},   {"AI", "AI"}, {"PC", "PC"},  {"GH", "GH"}, {"HumHead_Center", "GH"},
        {"GHJC", "GH"}, {"EM", "EM"}, {"EpM", "EM"}, {"EL", "EL"}, {"EpL", "EL"},
        {"US", "US"},   {"RS", "RS"}};
    /// Markers taken as the glenoid centre on the scapula (first present one).
    std::vector<std::string> glenoidCentreMarkers{"Glenoid_Center", "GlenoidCenter", "GC"};
    /// Wrap objects on the humerus whose sphere radius is the humeral head's (name contains).
    std::vector<std::string> humeralHeadWrapNames{"hhead", "humhead", "humeral_head"};

    /// Express every bone in its ISB frame (built from its landmarks, see
    /// OpenSimShoulderImporter); false keeps the OpenSim body frames.
    bool useIsbFrames = true;
    /// Move the default coordinates to satisfy the model's PointConstraints (as OpenSim does
    /// when it initialises a model) before taking the rest pose.
    bool assembleConstraints = true;
    /// Coordinate values (rad or m) that replace the model's defaults for the rest pose.
    OpenSimCoordinateValues coordinateOverrides;

    /// Make each bone's inertia acceptable to Simbody: if its principal moments violate the
    /// triangle inequality (as the thoracoscapular clavicle and scapula do), raise the smallest
    /// one to the difference of the other two, keeping the principal axes (with a warning).
    bool repairInertias = true;

    bool loadMeshes = true;
    /// Reads a mesh file into its frame's coordinates (before the geometry's scale factors).
    /// Default: readVtpPolyData() for .vtp; other extensions are skipped with a warning.
    std::function<TriangleMesh(const std::string& path)> loadMesh;

    /// Conoid and trapezoid ligaments from the documented rule (OpenSimShoulderImporter) when
    /// the clavicle and scapula meshes allow it; otherwise none and a warning.
    bool addCoracoclavicularLigaments = true;
    /// Linear stiffness beyond the slack length (N/m) and damping (N s/m) of both ligaments. An
    /// order of magnitude for the coracoclavicular ligaments (tens of N/mm in tensile tests), not
    /// a fitted value: set it from your own source.
    double coracoclavicularStiffness_Npm = 5e4;
    double coracoclavicularDamping_Nspm = 50;

    /// Options of the .osim reader (mesh search paths) for importFile().
    OpenSimReadOptions readOptions;
};

/// Maps an OpenSim model onto a ShoulderModelDescription.
///
/// What it does, in order:
/// 1. Rest pose: the default coordinates (with coupler constraints applied, overrides, and
///    PointConstraints assembled) give every body's pose through OpenSimKinematics.
/// 2. Bones: thorax, clavicle, scapula, humerus from the name lists; forearm = the listed
///    forearm bodies and (by default) everything they carry, merged rigidly at the rest pose:
///    masses add, the centre of mass is the mass-weighted mean, inertias add after the
///    parallel-axis shift to the common centre of mass; see `repairInertias`.
/// 3. Landmarks: markers on a bone's bodies, under their own names and, through
///    `markerLandmarks`, under ISB names. Joint centres stand in where a landmark is missing:
///    SC (sternoclavicular centre, on the clavicle), GH (glenohumeral centre, on the humerus);
///    AC is shared: a clavicle without AC takes the scapula's at the rest pose and vice versa.
/// 4. ISB frames (Wu et al. 2005) when `useIsbFrames`: thorax (IJ, PX, C7, T8), clavicle (SC,
///    AC and the thorax y axis at rest), scapula (AA, TS, AI), humerus (GH, EL, EM), forearm
///    (US, RS with EL, EM at rest); a bone whose landmarks are incomplete keeps its OpenSim
///    frame (forearm: of its reference body) with a warning. Meshes, mass properties,
///    landmarks, joint centres and path points are all re-expressed in these frames; X_TB is
///    the pose in the thorax's frame.
/// 5. Joints: SC, AC, GH and elbow centres are the child-frame origins of the joint (chain)
///    between the two bones; a scapula that hangs from the thorax (thoracoscapular model) takes
///    its AC centre from a PointConstraint between clavicle and scapula, else from the AC
///    landmark. Elbow axis: the rotation axis of the elbow's first coordinate (else EL-EM);
///    flexion: that coordinate's rest value; hand load point: centre of mass of `handBodies`.
/// 6. Glenoid: centre = a `glenoidCentreMarkers` marker, else the centroid of the face
///    vertices: scapula mesh vertices in a 45 degree cone from GH around the direction to the
///    glenoid (to the marker, else the ISB scapula's -z, i.e. medially) and within 6 mm of the
///    smallest distance from GH in that cone (the cone leaves out acromion and coracoid);
///    normal = unit vector from the centre to GH; superior = the ISB scapula's y axis projected
///    into the face; rim half-axes = the largest extents of the face vertices along superior and
///    anterior, kept only if there are 6 or more vertices and both lie in 8-30 mm.
///    Humeral head: centre GH; radius = a humeral-head WrapSphere, else the median distance from
///    GH of the humerus mesh vertices within 60 degrees of the direction to the glenoid.
/// 7. Scapulothoracic contact points: the medial border TS-AI sampled at 7 points, each snapped
///    to the nearest scapula vertex, plus up to 16 scapula vertices (10 mm apart) among those
///    within 10 mm of the scapula's smallest distance to the thorax mesh at rest.
/// 8. Conoid and trapezoid ligaments (absent from these models): the coracoid landmark PC is a
///    PC marker or else the most ventral (largest ISB x) scapula mesh vertex. Clavicle ends: the
///    most inferior clavicle vertex within a 4 mm slab across the clavicle's extent along SC-AC,
///    42/149 (conoid) and 25.4/149 (trapezoid) of that extent from its lateral end (Rios et al.
///    2007, Am J Sports Med 35:811: clavicle 149 mm, conoid tuberosity 43-47 mm to its medial
///    edge, trapezoid centre 25.4 mm from the lateral end). Scapula ends: the scapula vertex
///    nearest to each within 50 mm of PC. Slack length = rest length. Without the meshes:
///    none, with a warning.
/// 9. Muscle paths: every path actuator's points active at the rest pose (conditional points
///    in range, moving points evaluated at the rest coordinates) on mapped bones; points on
///    other bodies are dropped, paths left with fewer than 2 points skipped (warnings).
/// 10. Gravity: the model's gravity expressed in the thorax frame at rest (gravity_T_mps2).
/// 11. Warnings: every element not used, e.g. the ScapulothoracicJoint's ellipsoid, wrap
///    objects and path wraps, coupler and other constraints, coordinate actuators and other
///    forces, probes, unmapped bodies with mass, missing meshes, moving/conditional points.
class OpenSimShoulderImporter {
public:
    explicit OpenSimShoulderImporter(OpenSimShoulderImportOptions options = {});

    const OpenSimShoulderImportOptions& getOptions() const { return m_options; }

    /// @throws shellmuscle::Error naming the model file if a bone's body is missing, a bone has
    ///         no pose (unsupported joint on its path) or the constraints cannot be assembled.
    ShoulderModelDescription importModel(const OpenSimModel& model) const;

    /// Reads the file with readOpenSimModel(path, options.readOptions) and imports it; the
    /// reader's warnings come first in the result's warnings.
    ShoulderModelDescription importFile(const std::string& path) const;

private:
    OpenSimShoulderImportOptions m_options;
};

}  // namespace shellmuscle
