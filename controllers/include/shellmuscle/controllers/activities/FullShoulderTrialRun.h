#pragma once
/// @file
/// A motion-capture trial tracked by the full shoulder (FullShoulderModel: free clavicle and
/// scapula) under inverse control, in one call: the default model with its surface muscles and
/// the girdle's line stand-ins, a passive settling, the trial's targets (makeFullShoulderTrial)
/// and the controlled run with the per-step outputs of FullShoulderOutputs.

#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/FullShoulderTrial.h>
#include <shellmuscle/muscle/MuscleShellStepper.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// Settings of runFullShoulderTrial().
struct FullShoulderTrialRunOptions {
    /// The trial (.trc with the marker names of targets; FullShoulderTrialOptions).
    std::string trcPath;
    /// Window, placement and weights of the targets; their model start is set by the run (after
    /// the settling and the hold).
    FullShoulderTrialOptions targets;
    double handLoad_kg = 0;  ///< mass held in the hand (kg, >= 0)
    /// Maximum fibre stress of the surface muscles (Pa, each muscle's strength its PCSA times
    /// it) and, relative to kPhysiologicalSigmaMax_Pa, the factor on the line stand-ins'
    /// forces. 1 MPa, the top of the physiological range: at 0.35 MPa the default muscles
    /// saturate from about 25 deg of the trials' abductions and lose them (docs/results.md,
    /// "Trials on the full shoulder").
    double sigmaMax_Pa = 1e6;
    /// Factor on every damping of the passive stabilisers (the girdle's fast modes).
    double dampingScale = 10;
    /// Neutral zone of the SC and AC capsules (deg, JointCapsuleParameters::neutralZone_rad):
    /// they resist only beyond it. 0 (default): the capsules resist from the rest posture. 20
    /// deg tracks ABD01 to its 145 deg within 5 mm but loses the shrugs and the flexions and
    /// lets the clavicle run away in five of the six trials (docs/results.md, "Trials on the
    /// full shoulder").
    double girdleNeutralZone_deg = 0;
    /// Factor on the SC and AC capsules' stiffnesses (> 0; PassiveStabilizerParameters: 100 and
    /// 50 N m/rad). 0.3 tracks ABD01 to 148 deg and ABD21 to 107 deg (instead of 122 and 47)
    /// but FLX01 only to 78 deg (instead of 121), and SHRUG21 no longer passes
    /// (docs/results.md, "Trials on the full shoulder"); 1 (default) keeps the model's.
    double girdleCapsuleScale = 1;
    /// Further factor on the SC capsule's stiffness alone (> 0). Default 0.5 (50 N m/rad): the
    /// model's capsule, resisting from the rest posture, holds the clavicle back as it elevates
    /// and protracts with the arm, more than the clavicle's elevators can pull at high
    /// elevations; at half of it the abductions and FLX01 are tracked higher and the shrugs
    /// still pass (docs/results.md, "The SC capsule of the trials").
    double sternoclavicularCapsuleScale = 0.5;
    /// Passive settling at zero excitation before the motion (s, >= 0), then the targets hold
    /// the trial's first frame for hold_s.
    double settle_s = 1, hold_s = 0.3;
    /// Girdle stand-ins replaced by their surface sheets (getDefaultGirdleSheetsReplacing()).
    std::vector<std::string> standInsAsSheets;
    /// Girdle stand-ins left out (paralysed: a line muscle has no passive force), e.g.
    /// serratus_anterior_upper and _lower for a paralysed serratus anterior.
    std::vector<std::string> omittedStandIns;
    double integratorAccuracy = 1e-4;
    /// Time stepping of the surface muscles (MuscleStepOptions, its defaults). Where the
    /// controller saturates and co-contracts, the step's tolerance can send a run onto another
    /// sharing of the load between the muscles, with another joint force (docs/results.md, "The
    /// linearisation point of the muscle step"): compare with converged steps (maxIterations 40,
    /// residualTolerance 1e-3) before reading a joint force.
    MuscleStepOptions muscleStep;
    /// The integrator of the settling and of the controlled run. CPodes BDF (default): the free
    /// girdle's strongly damped fast modes (the clavicle's spin about its long axis, the humeral
    /// head on its spring against the light scapula) bound RK-Merson's step to a small fraction
    /// of the control interval, and the implicit method steps over them (IntegratorMethod).
    IntegratorMethod integrator = IntegratorMethod::CPodesBdf;
    /// Output folder (empty: nothing is written): run.csv and run.sto (run_partial.* for a run
    /// that stopped early) and, with vtpFrames > 0, that many .vtp frames of the muscles and
    /// bones evenly over the controlled run plus one at its start (run.pvd).
    std::string outDirectory;
    int vtpFrames = 0;
    /// Builds the model from the FullShoulderOptions made of the settings above (strength, hand
    /// load, damping; muscleNames with standInsAsSheets); empty: FullShoulderModel::makeDefault.
    /// E.g. an imported OpenSim model with its generated muscles.
    std::function<std::unique_ptr<FullShoulderModel>(const FullShoulderOptions&)> makeModel;
    /// Adds the girdle's line muscles with their forces times the given factor (sigmaMax_Pa over
    /// kPhysiologicalSigmaMax_Pa); empty: the default model's stand-ins
    /// (addDefaultGirdleStandIns, less standInsAsSheets).
    std::function<void(const FullShoulderModel&, LineMuscleActuatorModel&, double)> addGirdleLines;
    /// Receives the controller's warnings (none if empty).
    std::function<void(const std::string&)> warn;
};

/// What runFullShoulderTrial() did.
struct FullShoulderTrialRun {
    FullShoulderTrial trial;  ///< the targets and their registration
    ControlRunResult result;  ///< the controlled run (log with FullShoulderOutputs' columns)
    double buildWall_s = 0, settleWall_s = 0;
    std::vector<std::string> notes;  ///< the model's notes
    std::vector<std::string> files;  ///< written, relative to outDirectory
};

/// Builds the full shoulder (by default FullShoulderModel::makeDefault with physiological
/// strength at options.sigmaMax_Pa, the cuff and deltoid plus the sheets of standInsAsSheets, the
/// other girdle stand-ins as lines), settles it passively, places the trial's targets on its
/// settled pose and tracks them to the end of the window.
/// @throws shellmuscle::Error for a missing or malformed trial, options out of range, or a
///         settling run that stops (the controlled run's own stop is in result.stopReason)
FullShoulderTrialRun runFullShoulderTrial(const FullShoulderTrialRunOptions& options);

}  // namespace shellmuscle
