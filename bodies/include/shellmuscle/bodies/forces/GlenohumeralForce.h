#pragma once
/// @file
/// The glenohumeral joint force on the humerus, resolved in the glenoid frame.

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// Joint force acting on the humerus from the scapula at the humeral head centre, resolved along
/// the glenoid's axes: the face normal n (out of the face, lateral), superior s, and anterior
/// a = s x n (anterior for a right shoulder in ISB frames, posterior for a mirrored left one).
/// Compression is n . F: positive when the head presses into the glenoid (the glenoid pushes the
/// head back out along n), negative for distraction. The deviation angle is
/// theta = atan(|shear| / |compression|) (Bergmann et al. 2011 style), in [0, pi/2].
/// The rim test follows the force line: the force the humerus exerts on the glenoid (-F) is
/// followed from the head centre to the glenoid plane and the hit point is compared with the rim
/// ellipse; rimRatio = sqrt((s/R_si)^2 + (a/R_ap)^2) of that point (1 on the rim), +inf when the
/// force does not press into the glenoid at all (compression <= 0).
struct GlenohumeralForce {
    double compression_N = 0;
    double shearSuperior_N = 0;
    double shearAnterior_N = 0;
    double deviation_rad = 0;
    double rimRatio = 0;
    bool outsideRim = false;  ///< rimRatio > 1
    /// Head centre minus its socket location, in glenoid axes (n, s, a) (m).
    Eigen::Vector3d displacement_m = Eigen::Vector3d::Zero();
    /// The same force in ground (N), for balance checks.
    Eigen::Vector3d f_G_N = Eigen::Vector3d::Zero();

    double getShearMagnitude_N() const;
    double getMagnitude_N() const;

    /// Column names of getCsvValues(), with units: compression_N, shear_superior_N, ...
    static const std::vector<std::string>& getCsvColumnNames();
    /// compression_N, shear_superior_N, shear_anterior_N, magnitude_N, deviation_deg, rim_ratio,
    /// outside_rim (0/1), displacement_normal_mm, displacement_superior_mm,
    /// displacement_anterior_mm.
    std::vector<double> getCsvValues() const;
};

/// Resolves the force f_Sc_N (N, in the scapula frame Sc) that the scapula applies to the
/// humerus at the head centre p_ScHead_m (m, in Sc) along the glenoid's axes, as described above;
/// the displacement is that of the head centre from p_ScSocket_m. f_G_N is left zero.
GlenohumeralForce calcGlenohumeralForceInGlenoid(const Eigen::Vector3d& f_Sc_N,
                                                 const Eigen::Vector3d& p_ScHead_m,
                                                 const Eigen::Vector3d& p_ScSocket_m,
                                                 const GlenoidDescription& glenoid);

}  // namespace shellmuscle
