// arm_tracking: the inverse controller on a planar two-joint arm with line muscles tracking a
// circle of the hand (or a prescribed excitation table played forward). See README.md.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/forward/ForwardController.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include "support/PlanarArmModel.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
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
};

Arguments parse(int argc, char** argv) {
    Arguments a;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        if (i + 1 >= argc) {
            throw shellmuscle::Error("arm_tracking: " + flag + " needs a value");
        }
        const std::string value = argv[++i];
        if (flag == "--out") {
            a.out = value;
        } else if (flag == "--duration") {
            a.duration_s = std::stod(value);
        } else if (flag == "--period") {
            a.period_s = std::stod(value);
        } else if (flag == "--radius") {
            a.radius_m = std::stod(value);
        } else if (flag == "--muscles") {
            a.muscles = std::stoi(value);
        } else if (flag == "--rate") {
            a.rate_Hz = std::stod(value);
        } else if (flag == "--excitations") {
            a.excitations = value;
        } else {
            throw shellmuscle::Error("arm_tracking: unknown flag " + flag);
        }
    }
    return a;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace shellmuscle;
    try {
        const Arguments args = parse(argc, argv);
        std::filesystem::create_directories(args.out);
        PlanarArmModel::Options armOptions;
        armOptions.numMuscles = args.muscles;
        PlanarArmModel arm(armOptions);
        SimTK::State state = arm.makeState();
        const Eigen::Vector3d centre(0.30, 0.20, 0);
        const double w = 2 * M_PI / args.period_s, r = args.radius_m;
        auto circle = std::make_shared<FunctionTargetTrajectory>(
            [=](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
                p = centre + r * Eigen::Vector3d(std::cos(w * t), std::sin(w * t), 0);
                v = r * w * Eigen::Vector3d(-std::sin(w * t), std::cos(w * t), 0);
                a = -w * w * (p - centre);
            });
        Eigen::Vector3d p, v, a;
        circle->calcTarget(0, p, v, a);
        arm.setHandState(state, p, v);

        ControlRunResult result;
        if (!args.excitations.empty()) {
            ForwardController controller(arm.getSystem(), arm.getActuators(),
                                         ExcitationTable::readCsv(args.excitations),
                                         {arm.getHandLandmark()}, args.rate_Hz);
            result = controller.run(state, args.duration_s);
        } else {
            InverseController::Options options;
            options.rate_Hz = args.rate_Hz;
            InverseController controller(arm.getSystem(), arm.getActuators(),
                                         {LandmarkTarget{arm.getHandLandmark(), circle, 1.0}},
                                         options);
            controller.initializeActivations(state);
            result = controller.run(state, args.duration_s);
            std::cout << "hand RMSE " << 1e3 * result.log.calcRmsError_m(0) << " mm, ";
        }
        std::cout << result.steps << " steps, " << result.saturatedSteps << " saturated, "
                  << result.solverFailedSteps << " Ipopt failures, activations ["
                  << result.minActivation << ", " << result.maxActivation << "], wall "
                  << result.wallTime_s << " s (Ipopt " << result.solveWallTime_s << " s)\n";
        result.log.writeCsv(args.out + "/tracking.csv");
        result.log.writeSto(args.out + "/tracking.sto");
        std::cout << "wrote " << args.out << "/tracking.csv and tracking.sto\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "arm_tracking: " << e.what() << "\n";
        return 1;
    }
}
