#pragma once
/// @file
/// The mass of a shell's tissue, lumped onto its control points.

#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Core>

namespace shellmuscle {

/// Lumped mass of every control point (kg): the row sums of the consistent mass matrix,
/// m_k = sum_q rho t_q A_q R_k(u_q, v_q), with A_q the reference area of quadrature point q and
/// t_q its thickness (ShellMaterialParameters::thickness_m). B-spline basis functions are
/// non-negative, so every mass is >= 0 and the masses sum to the shell's mass rho * sum_q t_q A_q.
/// @param density_kg_per_m3  tissue density (kg/m^3), > 0 (skeletal muscle: 1060)
/// @throws shellmuscle::Error on a non-positive or non-finite density
Eigen::VectorXd calcLumpedMasses(const ShellModel& model, double density_kg_per_m3);

}  // namespace shellmuscle
