// arm_tracking: the inverse controller on a planar two-joint arm with line muscles tracking a
// circle of the hand (or a prescribed excitation table played forward). See README.md.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/forward/ForwardController.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include "support/PlanarArmModel.h"

#include "ExampleCommandLine.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace {

struct Arguments {
    std::string out = "arm_tracking_output";
    double duration_s = 2.0;
    double period_s = 2.0;
    double radius_m = 0.08;
    int muscles = 6;
    double rate_Hz = 100;
    std::string excitations;
    double nanTargetAfter_s = -1;  // off
};

// The flags of README.md, with their defaults from Arguments.
void addFlags(CLI::App& app, Arguments& a) {
    using namespace shellmuscle;
    app.add_option("--out", a.out, "output folder");
    app.add_option("--duration", a.duration_s, "simulated time (s)")
        ->check(examples::above(0, 3600));
    app.add_option("--period", a.period_s, "circle period (s)")->check(examples::above(0, 3600));
    app.add_option("--radius", a.radius_m, "circle radius (m)")->check(examples::between(0, 1));
    app.add_option("--muscles", a.muscles,
                   "number of line muscles (the base set repeated with shifted attachments)")
        ->check(examples::integerBetween(1, 600));
    app.add_option("--rate", a.rate_Hz, "control rate (Hz)")->check(examples::between(1, 1e4));
    app.add_option("--excitations", a.excitations,
                   "instead of tracking, play this table (time,<muscle>,...) forward")
        ->type_name("TABLE.csv")
        ->check(CLI::ExistingFile);
    app.add_option("--nan-target-after", a.nanTargetAfter_s,
                   "test of the run's guards: the target is NaN after this time (s), so the run "
                   "stops there, writes tracking_partial.* and exits with 2")
        ->check(examples::between(0, 3600))
        ->default_str("off");
}

// The program once its flags are parsed.
int run(const Arguments& args) {
    using namespace shellmuscle;
    examples::prepareOutputFolder("--out", args.out);
    // the table is read and checked before the model is built
    std::optional<ExcitationTable> table;
    if (!args.excitations.empty())
        table = ExcitationTable::readCsv(args.excitations);
    PlanarArmModel::Options armOptions;
    armOptions.numMuscles = args.muscles;
    PlanarArmModel arm(armOptions);
    SimTK::State state = arm.makeState();
    const Eigen::Vector3d centre(0.30, 0.20, 0);
    const double w = 2 * M_PI / args.period_s, r = args.radius_m;
    auto circle = std::make_shared<FunctionTargetTrajectory>(
        [=, nanAfter_s = args.nanTargetAfter_s](double t, Eigen::Vector3d& p, Eigen::Vector3d& v,
                                                Eigen::Vector3d& a) {
            const double broken = nanAfter_s >= 0 && t > nanAfter_s ? std::nan("") : 0.0;
            p = centre + r * Eigen::Vector3d(std::cos(w * t) + broken, std::sin(w * t), 0);
            v = r * w * Eigen::Vector3d(-std::sin(w * t), std::cos(w * t), 0);
            a = -w * w * (p - centre);
        });
    Eigen::Vector3d p, v, a;
    circle->calcTarget(0, p, v, a);
    arm.setHandState(state, p, v);

    ControlRunResult result;
    if (table) {
        ForwardController controller(arm.getSystem(), arm.getActuators(), *table,
                                     {arm.getHandLandmark()}, args.rate_Hz);
        controller.setBodyNames(arm.getBodyNames());
        result = controller.run(state, args.duration_s);
    } else {
        InverseController::Options options;
        options.rate_Hz = args.rate_Hz;
        options.bodyNames = arm.getBodyNames();
        InverseController controller(arm.getSystem(), arm.getActuators(),
                                     {LandmarkTarget{arm.getHandLandmark(), circle, 1.0}}, options);
        controller.initializeActivations(state);
        result = controller.run(state, args.duration_s);
        std::cout << "hand RMSE " << 1e3 * result.log.calcRmsError_m(0) << " mm, ";
    }
    std::cout << result.steps << " steps, " << result.saturatedSteps << " saturated, "
              << result.solverFailedSteps << " Ipopt failures, activations ["
              << result.minActivation << ", " << result.maxActivation << "], wall "
              << result.wallTime_s << " s (Ipopt " << result.solveWallTime_s << " s)\n";
    // a run that stopped early writes tracking_partial.* and exits with 2, so that its log is
    // never taken for a complete one
    const std::string base = args.out + (result.completed ? "/tracking" : "/tracking_partial");
    result.log.writeCsv(base + ".csv");
    result.log.writeSto(base + ".sto");
    std::cout << "wrote " << base << ".csv and .sto"
              << (result.completed ? "" : " (INCOMPLETE run: " + result.stopReason + ")") << "\n";
    return result.completed ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
    return shellmuscle::examples::runProgram<Arguments>(
        argc, argv, "arm_tracking",
        "The inverse controller on a planar two-joint arm with line muscles: the hand "
        "follows a circle, or an excitation table is played forward (see README.md).",
        addFlags, run);
}
