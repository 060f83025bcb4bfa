#pragma once
/// @file
/// The sheet of MuscleGenerator's mechanical steps: a thin shell with the attachment rows fixed,
/// contact with the bones and a follower pressure.

#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/generation/MuscleBoneSet.h>
#include <shellmuscle/generation/MuscleGeneratorOptions.h>
#include <shellmuscle/generation/MuscleInitialPath.h>
#include <shellmuscle/generation/MuscleSurfaceFit.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>
#include <shellmuscle/shell/ShellPressureLoad.h>

#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// The generation sheet of one muscle and its Newton solver (ShellNewtonSolver), started from
/// the fitted surface:
/// - a neo-Hookean shell (MuscleGeneratorOptions::sheetShearModulus_Pa, sheetThickness_m, with
///   bending) whose stress-free state is the same fit (MuscleSurfaceFit::
///   calcControlPointsThrough()) of a grid a fraction `tautness` of the way from the initial
///   path to the straight lines between the attachments (through the guide curve if there is
///   one), so that the released sheet is taut;
/// - the attachment rows of control points fixed;
/// - contact (ShellContactTerm) with every contact bone at MuscleGeneratorOptions::contactGap_m,
///   its stiffness set per continuation stage (setContactStage());
/// - a follower pressure of inflationPressureScale mu t / L (Pa; L the mean length of the two
///   side paths, m) that lifts the sheet off the bones at load factor 1.
///
/// A fit with a cusp or a curl tighter than half the sheet thickness is outside the shell model's
/// domain and no solve can start there; with MuscleGeneratorOptions::validStart the sheet then
/// starts from its stress-free state, and the tautness is doubled (at least 0.05, up to 1) until
/// that is a valid shell (getTautness()).
///
/// Holds pointers to the contact surfaces of `bones`, which must outlive it.
class MuscleGenerationSheet {
public:
    /// @throws shellmuscle::Error naming the muscle if a fit of the stress-free state is singular
    MuscleGenerationSheet(const MuscleBoneSet& bones, const MuscleGeneratorOptions& options,
                          const std::string& muscleName, const MuscleInitialPath& path,
                          const MuscleSurfaceFit& fit,
                          const std::vector<std::string>& contactBones);

    const ShellNewtonSolver& getSolver() const { return *m_solver; }
    ShellNewtonSolver& updSolver() { return *m_solver; }
    /// The options the solver was made with (also the base of the release solves).
    const ShellNewtonOptions& getNewtonOptions() const { return m_newton; }
    /// The contact term, shared with any other solver of this sheet (MuscleRelease).
    const std::shared_ptr<ShellContactTerm>& getContact() const { return m_contact; }
    /// Contact stiffness as `fraction` of MuscleGeneratorOptions::contactStiffness_Pa_per_m.
    void setContactStage(double fraction);
    const std::shared_ptr<ShellPressureLoad>& getPressureLoad() const { return m_pressureLoad; }
    /// Tautness of the stress-free state used (0..1], MuscleGeneratorOptions::tautness or more.
    double getTautness() const { return m_tautness; }

private:
    double m_contactStiffness_Pa_per_m = 0;
    ShellNewtonOptions m_newton;
    ShellContactOptions m_contactOptions;
    std::shared_ptr<ShellContactTerm> m_contact;
    std::shared_ptr<ShellPressureLoad> m_pressureLoad;
    std::unique_ptr<ShellNewtonSolver> m_solver;
    double m_tautness = 0;
};

}  // namespace shellmuscle
