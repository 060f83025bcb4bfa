// Suite "abduction" (end to end): the reduced default shoulder (girdle welded at rest, humerus +
// forearm on a ball about the GH centre) with the seven generated surface muscles of the default
// model (ReducedShoulderModel, muscles from the cache) tracks EM and EL through a scapular-plane
// abduction 0 -> 90 deg in 3 s (minimum jerk) with the InverseController. Gravity on; muscles at
// ReducedShoulderOptions' sigma_max of 1 MPa (at MuscleFields' 0.3 MPa they saturate early in the
// lift). Rows: RMSE of EM and EL <= 2 mm, activations and excitations within [0, 1] at every step,
// no Ipopt failure. The full 3 s run is the default; --quick runs the first 1 s of the same motion
// on the same muscles (the arm rises to 19 deg). Timing to stderr. Not a ctest: the hard muscle
// solves make the full run take tens of minutes (docs/results.md).

#include "VerifyRegistry.h"

#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>

#include <cmath>
#include <iostream>

namespace shellmuscle::verify {
namespace {

constexpr double kMaxRmse_m = 2e-3;  // the tracking requirement: EM and EL within 2 mm
constexpr double kDuration_s = 3.0;
constexpr double kIntegratorAccuracy = 1e-4;

std::vector<Row> abductionChecks(const Options& opt) {
    const double end_s = opt.quick ? 1.0 : kDuration_s;
    const std::string what = opt.quick ? "first 1 s of " : "";
    std::vector<Row> rows;
    std::string error;
    ControlRunResult r;
    double minExcitation = NAN, maxExcitation = NAN, maxError = NAN;
    try {
        auto model = ReducedShoulderModel::makeDefault();
        SimTK::State state = model->initializeState();
        ShellMuscleActuatorModel::Options actuatorOptions;
        actuatorOptions.activationStep = 2e-3;  // the muscles solve to 5e-4 relative
        ShellMuscleActuatorModel actuators(model->getMuscles(), actuatorOptions);
        const ScapularPlaneAbduction task =
            makeScapularPlaneAbduction(*model, M_PI / 2, kDuration_s);
        InverseController::Options options;
        // RK-Merson at 1e-4 instead of the controller's 1e-6: the same RMSE with several times
        // fewer muscle solves (bench_Abduction)
        options.integratorAccuracy = kIntegratorAccuracy;
        int warnings = 0;
        options.warn = [&warnings](const std::string& m) {
            if (++warnings <= 5)
                std::cerr << "[tracking] abduction: " << m << "\n";
        };
        InverseController controller(model->getSystem(), actuators, task.targets, options);
        controller.initializeActivations(state);
        r = controller.run(state, end_s);
        minExcitation = 1e300;
        maxExcitation = -1e300;
        maxError = 0;
        for (size_t k = 0; k < r.log.getSteps().size(); ++k) {
            const TrackingStep& s = r.log.getSteps()[k];
            minExcitation = std::min(minExcitation, s.excitations.minCoeff());
            maxExcitation = std::max(maxExcitation, s.excitations.maxCoeff());
            maxError = std::max({maxError, r.log.calcError_m(k, 0), r.log.calcError_m(k, 1)});
        }
        const double derivative = actuators.getDerivativeWallTime_s();
        std::cerr << "[tracking] abduction (" << what << "0->90 deg in 3 s): steps " << r.steps
                  << ", saturated " << r.saturatedSteps << ", max error " << 1e3 * maxError
                  << " mm, activations [" << r.minActivation << ", " << r.maxActivation
                  << "], wall " << r.wallTime_s << " s: Ipopt " << r.solveWallTime_s
                  << " s, dtau/da re-solves " << derivative << " s, integrator (incl. its "
                  << "muscle solves) " << r.wallTime_s - r.solveWallTime_s - derivative << " s\n";
    } catch (const std::exception& e) {
        error = e.what();
    }
    const bool ok = r.completed;
    const double rmse = ok ? std::max(r.log.calcRmsError_m(0), r.log.calcRmsError_m(1)) : NAN;
    rows.push_back(bound("end to end abduction (" + what +
                             "0->90 deg in 3 s, 7 generated surface muscles, gravity): EM/EL RMSE, "
                             "larger of the two (m)",
                         kMaxRmse_m, rmse));
    rows.push_back(bound("end to end abduction: activations above 0 at every step (-min)", 0.0,
                         ok ? std::max(0.0, -r.minActivation) : NAN));
    rows.push_back(bound("end to end abduction: activations below 1 at every step (max - 1)", 0.0,
                         ok ? std::max(0.0, r.maxActivation - 1) : NAN));
    rows.push_back(bound("end to end abduction: excitations above 0 at every step (-min)", 0.0,
                         ok ? std::max(0.0, -minExcitation) : NAN));
    rows.push_back(bound("end to end abduction: excitations below 1 at every step (max - 1)", 0.0,
                         ok ? std::max(0.0, maxExcitation - 1) : NAN));
    rows.push_back(bound("end to end abduction: steps with Ipopt failure", 0.0,
                         ok ? r.solverFailedSteps : NAN));
    if (!error.empty())
        for (Row& row : rows)
            row.status = "ERROR: " + error;
    return rows;
}

}  // namespace

SHELLMUSCLE_VERIFY_CHECK("abduction", "end to end abduction", abductionChecks);

}  // namespace shellmuscle::verify
