#pragma once
/// @file
/// Thickness and tendon textures that give a muscle sheet its maximum isometric force: a belly
/// whose cross-section (thickness times width) is the muscle's physiological cross-section area,
/// so that every section carries the same force at full activation, and a tendon at the
/// insertion that carries that force at a physiological tendon strain.

#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/geometry/BSplineSurface.h>
#include <shellmuscle/material/MuscleShellMaterial.h>

#include <vector>

namespace shellmuscle {

/// Settings of MuscleStrengthProfile::calc().
struct MuscleStrengthOptions {
    /// The muscle's maximum isometric force (N), > 0: its PCSA times sigmaMax_Pa.
    double maxIsometricForce_N = 0;
    /// Maximum isometric stress of the belly's fibres (Pa), > 0; the sheet's sigma_max.
    double sigmaMax_Pa = 0.35e6;
    /// Fraction of the sheet's length, measured along its middle fibre from the insertion edge
    /// (u = u1), that is tendon, in [0, 0.8]. The middle of the belly-tendon blend lies there.
    double tendonFraction = 0.2;
    /// Length of the C1 blend between belly and tendon, as a fraction of the sheet's length, in
    /// (0, 0.5]: a C1 basis cannot carry a jump of the tendon ratio (MuscleFields).
    double transitionFraction = 0.1;
    /// Tendon strain at the maximum isometric force (dimensionless), > 0. Default 0.033, the
    /// usual Hill-model value (3-5 % in ../shared/REFERENCES.md).
    double tendonStrainAtMaxForce = 0.033;
    /// Sections across the sheet (iso-u curves) sampled along u (>= 2).
    int numSamples = 65;
    /// Smallest section width used (m), > 0: a sheet that narrows to a point at a corner would
    /// otherwise ask for an unbounded thickness there.
    double minWidth_m = 1e-3;
};

/// The belly and tendon of a muscle sheet along its fibres: at each section u (an iso-u curve of
/// the reference surface, whose effective width w is |sum over its chords dx of f (f x dx) . n|,
/// f the unit fibre direction and n the unit normal: its length for fibres across it), the
/// tendon ratio r(u) (0 in the belly, 1 in the tendon, a C1 blend between) and the thickness
///   t(u) = F_max / (w(u) [(1 - r) sigma_max + r sigma_t]),
/// sigma_t the tendon's fibre stress at tendonStrainAtMaxForce. Every section then carries F_max
/// when the belly is fully active at its optimal stretch and the tendon is stretched by that
/// strain: in the belly t w = PCSA = F_max / sigma_max; in the tendon t w = F_max / sigma_t, a
/// few percent of the PCSA. A uniform sheet instead carries only sigma_max t w_min, its
/// narrowest section's force, while its wider parts shorten.
/// What it does to the sheet: its membrane stiffness and lumped mass scale with t, so the belly
/// is stiffer and heavier where it is narrow; the tendon region is about E_t / sigma_max times
/// stiffer along its fibres than the active belly of the same section.
/// The origin is the edge u = u0 and the insertion u = u1 (as MuscleGenerator makes them).
class MuscleStrengthProfile {
public:
    /// @param fibres  the muscle's fields, for their fibre direction (nullptr: fibres along u).
    ///                The width of a section is then the length of the section projected across
    ///                the fibres, and the fibres' directions are summed as vectors, so that the
    ///                resultant of uniaxial fibre stress over the section is F_max where the
    ///                fibres cross it obliquely or converge.
    /// @throws shellmuscle::Error on options out of range
    static MuscleStrengthProfile calc(const BSplineSurface& reference,
                                      const MuscleShellMaterial& material,
                                      const MuscleStrengthOptions& options,
                                      const MuscleFields* fibres = nullptr);

    /// Sets the thickness and tendon-ratio textures (functions of u only) and sigma_max.
    void applyTo(MuscleFields& fields) const;

    /// Samples along u (normalised: 0 at the origin edge, 1 at the insertion edge).
    const std::vector<double>& getS() const { return m_s; }
    const std::vector<double>& getWidth_m() const { return m_width_m; }
    const std::vector<double>& getTendonRatio() const { return m_tendonRatio; }
    const std::vector<double>& getThickness_m() const { return m_thickness_m; }
    /// Length of the middle fibre (v at mid-domain) from the origin edge (m).
    double getLength_m() const { return m_length_m; }
    /// Tendon fibre stress at the design strain (Pa).
    double getTendonStress_Pa() const { return m_tendonStress_Pa; }
    const MuscleStrengthOptions& getOptions() const { return m_options; }
    /// Thickness and tendon ratio at normalised s (linear between the samples).
    double calcThickness_m(double s) const;
    double calcTendonRatio(double s) const;

private:
    MuscleStrengthOptions m_options;
    std::vector<double> m_s, m_width_m, m_tendonRatio, m_thickness_m;
    double m_length_m = 0, m_tendonStress_Pa = 0;
};

}  // namespace shellmuscle
