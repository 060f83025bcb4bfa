#pragma once
// Moment arms, strength and bone penetration of generated surface muscles on a reduced shoulder
// (girdle welded at rest, humerus on a ball about the humeral-head centre), measured as a user
// would: the humerus rotated from its rest orientation about an axis through the GH centre in
// steps, every muscle re-solved (quasi-static, with its bone contact) at a fixed activation,
// warm-started from the previous pose. Each muscle gets a reduced shoulder of its own, so that a
// muscle whose solve fails does not stop the others.
//
// Axes (ground G = the thorax frame at rest; "lateral" is the side of the arm):
//   coronal   the thorax's x axis (frontal-plane normal), signed so that a positive rotation
//             lifts the elbow laterally (abduction);
//   scapular  the normal of the scapular plane (AA, TS, AI at rest), signed the same way
//             (makeScapularPlaneAbduction);
//   flexion   the thorax's z axis, signed so that a positive rotation moves the elbow forwards;
//   axial     the humerus' long axis (GH centre to the epicondyle midpoint, at the pose), signed
//             so that a positive rotation is external rotation.
// Moment arm about an axis k: the moment about the GH centre of everything the muscle applies to
// the arm (humerus and forearm: attachments and contact), dotted with k, over the muscle's
// tension (the magnitude of the force on its insertion bone). Positive = the muscle rotates the
// arm positively about k (an elevator, a flexor, an external rotator).

#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>
#include <shellmuscle/contact/ContactSurface.h>
#include <shellmuscle/generation/GeneratedMuscle.h>
#include <shellmuscle/generation/MuscleSegmentDefinition.h>

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle::test {

/// A bone the penetration is measured against: its exact surface in its own frame.
struct MuscleSweepBone {
    std::string name;
    std::shared_ptr<const ContactSurface> surface;
};

/// The planes of elevation the rig sweeps.
enum class ElevationPlane { Coronal, Scapular, Flexion };
const char* getElevationPlaneName(ElevationPlane plane);

/// One muscle at one pose.
struct MusclePoseResult {
    bool solved = false;
    std::string failure;  ///< the solver's message when not solved
    /// Moment about the GH centre on the arm (N m, G) and the tension (N).
    Eigen::Vector3d moment_G_Nm = Eigen::Vector3d::Zero();
    double tension_N = 0;
    /// Magnitude of the resultant contact force of the bones on the sheet (N, G).
    double contactForce_N = 0;
    /// Deepest point of the solved mid-surface inside any bone (m, > 0 inside; 0 if none) and
    /// that bone.
    double penetration_m = 0;
    std::string penetrationBone;
    /// Where the deepest point is, as fractions of the surface's parameter domain (u runs from
    /// the origin to the insertion).
    double penetrationU = 0, penetrationV = 0;
    /// Deepest humerus mesh vertex inside the scapula (m, > 0 inside; 0 if none): the bones' own
    /// overlap at this pose, which no sheet between them can avoid.
    double humerusInScapula_m = 0;
    int iterations = 0;
    /// Unit axes at this pose (G): the plane's elevation axis and the humerus' axial-rotation axis.
    Eigen::Vector3d elevationAxis_G = Eigen::Vector3d::Zero();
    Eigen::Vector3d axialAxis_G = Eigen::Vector3d::Zero();
    double calcMomentArm_m(const Eigen::Vector3d& axis_G) const {
        return solved && tension_N > 0 ? moment_G_Nm.dot(axis_G) / tension_N
                                       : std::numeric_limits<double>::quiet_NaN();
    }
};

/// One muscle swept through the elevation of one plane.
struct MuscleElevationSweep {
    ElevationPlane plane = ElevationPlane::Coronal;
    std::vector<double> angles_deg;
    std::vector<MusclePoseResult> poses;  ///< per angle
};

/// Settings of MuscleSweepRig.
struct MuscleSweepOptions {
    double activation = 0.5;
    std::vector<double> angles_deg = {0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120};
    std::vector<ElevationPlane> planes = {ElevationPlane::Coronal, ElevationPlane::Scapular,
                                          ElevationPlane::Flexion};
    /// Parameter samples per direction of the penetration measure (n x n).
    int penetrationSamples = 41;
    /// The reduced shoulder of every muscle (the scheme is set to QuasiStatic); physiological
    /// strength at 0.35 MPa, one sigma_max for all muscles.
    ReducedShoulderOptions model = makePhysiologicalOptions();
    static ReducedShoulderOptions makePhysiologicalOptions() {
        ReducedShoulderOptions o;
        o.sigmaMax_Pa = kPhysiologicalSigmaMax_Pa;
        o.physiologicalStrength = true;
        return o;
    }
};

/// The rig over a set of generated muscles on one model.
class MuscleSweepRig {
public:
    /// @param muscles, definitions  as ReducedShoulderModel takes them
    /// @param measureBones          the bones penetration is measured against (all of the model's)
    MuscleSweepRig(ShoulderModelDescription description, std::vector<GeneratedMuscle> muscles,
                   std::vector<MuscleSegmentDefinition> definitions,
                   std::vector<MuscleSweepBone> measureBones, const MuscleSweepOptions& options);

    const std::vector<GeneratedMuscle>& getMuscles() const { return m_muscles; }
    /// What the reduced shoulder left out or changed (ReducedShoulderModel::getNotes(), e.g. a
    /// contact bone a rest surface cuts into).
    const std::vector<std::string>& getNotes() const { return m_notes; }
    /// True when the muscle crosses the glenohumeral joint (one end on the girdle or thorax, the
    /// other on the humerus or the forearm).
    bool crossesGlenohumeral(int muscle) const;

    /// The muscle at the rest posture and activation `activation` (the tension is its pull).
    MusclePoseResult calcRestPose(int muscle, double activation) const;
    /// The muscle swept through every plane of the options, in their order.
    std::vector<MuscleElevationSweep> calcSweeps(int muscle) const;

    /// The unit elevation axis of a plane (G, at rest) and the GH centre (G).
    Eigen::Vector3d getElevationAxis(ElevationPlane plane) const;
    const Eigen::Vector3d& getCentre_G() const { return m_centre_G; }

private:
    std::unique_ptr<ReducedShoulderModel> makeModel(int muscle) const;
    MusclePoseResult solvePose(const ReducedShoulderModel& model, SimTK::State& state) const;

    ShoulderModelDescription m_description;
    std::vector<GeneratedMuscle> m_muscles;
    std::vector<MuscleSegmentDefinition> m_definitions;
    std::vector<MuscleSweepBone> m_bones;
    MuscleSweepOptions m_options;
    Eigen::Vector3d m_centre_G = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_coronal = Eigen::Vector3d::Zero(), m_scapular = Eigen::Vector3d::Zero(),
                    m_flexion = Eigen::Vector3d::Zero();
    std::vector<std::string> m_notes;
    Eigen::Vector3d m_distal_H = Eigen::Vector3d::Zero();  ///< humerus frame, unit
    double m_side = 1;                                     ///< +1 right arm, -1 left
};

}  // namespace shellmuscle::test
