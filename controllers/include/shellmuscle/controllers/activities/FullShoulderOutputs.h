#pragma once
/// @file
/// The per-step outputs of a full-shoulder run: the glenohumeral force in the glenoid frame, the
/// ISB angles of humerus, scapula and clavicle, and each surface muscle's force, as extra
/// columns of a TrackingLog (InverseController::Options::extraColumnNames and observeStep).

#include <shellmuscle/bodies/forces/GlenohumeralForce.h>
#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/activities/IsbJointAngles.h>

#include <Simbody.h>
#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// The 13 columns every shoulder run's per-step table starts its extra columns with: the seven
/// `gh_*` of the glenohumeral force, then the humerothoracic and the scapulothoracic ISB angles
/// (names as FullShoulderOutputs lists them).
std::vector<std::string> getShoulderJointColumnNames();
/// Appends their values (N, deg; gh_outside_rim as 0 or 1) to `values`.
void appendShoulderJointValues(const GlenohumeralForce& gh, const HumerothoracicAngles& humerus,
                               const ScapulothoracicAngles& scapula, std::vector<double>& values);

/// The values of the columns getColumnNames() lists, at one state of a FullShoulderModel:
/// - `gh_force_N`, `gh_compression_N`, `gh_shear_superior_N`, `gh_shear_anterior_N`,
///   `gh_angle_deg`, `gh_rim_ratio`, `gh_outside_rim` (0 or 1): the glenohumeral force on the
///   humerus in the glenoid frame (GlenohumeralForce);
/// - `humerus_plane_of_elevation_deg`, `humerus_elevation_deg`, `humerus_axial_rotation_deg`:
///   humerothoracic, ISB Y-X-Y;
/// - `scapula_protraction_deg`, `scapula_lateral_rotation_deg`, `scapula_tilt_deg`:
///   scapulothoracic, ISB Y-X-Z;
/// - `clavicle_protraction_deg`, `clavicle_elevation_deg`, `clavicle_axial_rotation_deg`: the
///   clavicle in the thorax, ISB Y-X-Z, signed so that protraction moves the lateral end forward,
///   elevation lifts it and axial rotation turns the clavicle's front upwards about its lateral
///   axis;
/// - `force_<muscle>_N`: each surface muscle's tension at its insertion (N).
/// The bones' frames are the model's ISB frames (the description's rest poses); a left shoulder
/// is mirrored first. Ground is the thorax frame.
class FullShoulderOutputs {
public:
    explicit FullShoulderOutputs(const FullShoulderModel& model);

    const std::vector<std::string>& getColumnNames() const { return m_names; }

    /// The values at `state`, realized to Dynamics (the soft joint's force); for a Ball
    /// glenohumeral joint, whose force is the mobilizer's reaction, to Acceleration.
    Eigen::VectorXd calc(const SimTK::State& state) const;

private:
    const FullShoulderModel& m_model;
    std::vector<std::string> m_names;
    bool m_left = false;
};

}  // namespace shellmuscle
