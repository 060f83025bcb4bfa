// surface_arm: a 1-DOF elbow-like arm moved by four surface muscles under prescribed excitation
// (see README.md). Writes a CSV of the motion and muscle outputs and a .vtp series (+ .pvd) of
// the muscle surfaces and bones.

#include "support/SurfaceArm.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>
#include <shellmuscle/bodies/skeleton/MuscleSceneVtpWriter.h>

#include <shellmuscle/controllers/loop/StateCheck.h>

#include "ExampleCommandLine.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

using namespace shellmuscle;
using namespace shellmuscle::surface_arm;

namespace {

struct Settings {
    std::string outDir = "surface_arm_output";
    double duration_s = 1.0;
    double frameInterval_s = 0.02;
    std::string integrator = "rk-merson";
    double accuracy = 1e-4;
    int elementsU = 16, elementsV = 2;
    bool writeVtp = true;
    bool quasiStatic = false;  // the reference scheme (any integrator) instead of the stepped one
    double step_s = 0.005;     // muscle step of the stepped scheme
};

// The flags of README.md, with their defaults from Settings.
void addFlags(CLI::App& app, Settings& s) {
    app.add_option("--out", s.outDir, "output folder")->type_name("DIR");
    app.add_option("--duration", s.duration_s, "simulated time (s)")
        ->check(examples::above(0, 3600));
    app.add_option("--frame-interval", s.frameInterval_s, "output interval (s)")
        ->check(examples::between(1e-4, 3600));
    app.add_option("--integrator", s.integrator, "integrator")
        ->check(CLI::IsMember({"rk-merson", "cpodes"}));
    app.add_option("--accuracy", s.accuracy, "integrator accuracy")
        ->check(examples::strictlyBetween(0, 1));
    app.add_option("--elements-u", s.elementsU, "elements along each muscle")
        ->check(examples::integerBetween(2, 256));
    app.add_option("--elements-v", s.elementsV, "elements across each muscle")
        ->check(examples::integerBetween(1, 64));
    app.add_flag("--quasi-static", s.quasiStatic,
                 "muscles in static equilibrium at every state (the reference scheme, solved "
                 "inside the integrator) instead of stepped with their tissue mass");
    app.add_option("--step", s.step_s, "muscle step of the stepped scheme (s)")
        ->check(examples::between(1e-6, 0.1));
    app.add_flag("--no-vtp", "write the CSV only")->each([&s](const std::string&) {
        s.writeVtp = false;
    });
}

// The program once its flags are parsed.
int run(const Settings& settings) {
    if (settings.frameInterval_s > settings.duration_s) {
        std::ostringstream msg;
        msg << "--frame-interval (" << settings.frameInterval_s
            << " s) must not exceed --duration (" << settings.duration_s << " s)";
        throw Error(msg.str());
    }
    // at most 1e5 frames and 1e7 muscle steps: beyond that a run is a mistyped flag, not a study
    const double frameCount = std::round(settings.duration_s / settings.frameInterval_s);
    const double stepCount = std::ceil(settings.duration_s / settings.step_s);
    if (frameCount > 1e5 || (!settings.quasiStatic && stepCount > 1e7)) {
        std::ostringstream msg;
        msg << "--duration " << settings.duration_s << " s would take " << frameCount
            << " frames of --frame-interval " << settings.frameInterval_s << " s (at most 1e5)";
        if (!settings.quasiStatic)
            msg << " and " << stepCount << " muscle steps of --step " << settings.step_s
                << " s (at most 1e7)";
        throw Error(msg.str());
    }
    examples::prepareOutputFolder("--out", settings.outDir);
    ArmSettings armSettings;
    armSettings.elementsU = settings.elementsU;
    armSettings.elementsV = settings.elementsV;
    armSettings.scheme = settings.quasiStatic ? ShellMuscleScheme::QuasiStatic
                                              : ShellMuscleScheme::LinearizedImplicit;
    SurfaceArm arm(armSettings);
    const ShellMuscleSubsystem& muscles = arm.getMuscles();

    SimTK::State state = arm.updSystem().realizeTopology();
    applyExcitations(arm, state);
    std::unique_ptr<SimTK::Integrator> integrator;
    if (settings.integrator == "cpodes")
        integrator = std::make_unique<SimTK::CPodesIntegrator>(arm.getSystem());
    else
        integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(arm.getSystem());
    integrator->setAccuracy(settings.accuracy);
    SimTK::TimeStepper stepper(arm.getSystem(), *integrator);
    stepper.initialize(state);

    MuscleSceneVtpWriter vtp(muscles, settings.outDir, "surface_arm", 33, 5);
    vtp.addBone("forearm", arm.getForearm(),
                MeshPrimitives::makeBox(Eigen::Vector3d(0.12, 0.008, 0.008)));
    TriangleMesh olecranon = MeshPrimitives::makeIcosphere(armSettings.olecranonRadius_m, 2);
    vtp.addBone("olecranon", SimTK::GroundIndex, olecranon);

    std::ofstream csv(settings.outDir + "/surface_arm.csv");
    if (!csv)
        throw Error("surface_arm: cannot write " + settings.outDir + "/surface_arm.csv");
    csv << "time_s,elbow_angle_rad,elbow_speed_rad_per_s";
    for (int m = 0; m < muscles.getNumMuscles(); ++m) {
        const std::string n = muscles.getMuscle(m).getName();
        csv << "," << n << "_excitation," << n << "_activation," << n << "_insertion_force_N," << n
            << "_moment_arm_m," << n << "_line_length_m," << n << "_contact_force_N," << n
            << "_newton_iterations," << n << "_continuation_steps";
    }
    csv << "\n";
    auto record = [&](const SimTK::State& s) {
        arm.getSystem().realize(s, SimTK::Stage::Dynamics);
        csv << s.getTime() << "," << arm.getElbowAngle(s) << ","
            << arm.getMatter().getMobilizedBody(arm.getForearm()).getOneU(s, 0);
        for (int m = 0; m < muscles.getNumMuscles(); ++m) {
            double contact = 0;
            for (const ShellMuscleBodyLoad& l : muscles.getSolution(s, m).contactLoads)
                contact += l.force_G_N.norm();
            csv << "," << muscles.getExcitation(s, m) << "," << muscles.getActivation(s, m) << ","
                << muscles.getInsertionLoad(s, m).force_G_N.norm() << ","
                << muscles.calcMomentArms(s, m)[0] << "," << muscles.calcLineLength(s, m) << ","
                << contact << "," << muscles.getSolution(s, m).iterations << ","
                << muscles.getSolution(s, m).continuationSteps;
        }
        csv << "\n";
        if (settings.writeVtp)
            vtp.writeFrame(s);
    };

    const auto start = std::chrono::steady_clock::now();
    const int frames = static_cast<int>(frameCount);
    // a failed step or a non-finite value stops the run at the last recorded frame; its CSV is
    // then renamed surface_arm_partial.csv and the exit status is 2
    std::string stopReason;
    const auto checkFinite = [&](const SimTK::State& s) {
        const std::string found =
            findNonFiniteStateValue(arm.getSystem(), s, {{arm.getForearm(), "forearm"}});
        if (!found.empty()) {
            std::ostringstream msg;
            msg << "surface_arm: a non-finite value at t = " << s.getTime() << " s: " << found;
            throw Error(msg.str());
        }
    };
    try {
        if (settings.quasiStatic) {
            // the muscles are solved inside the integrator; the excitation handler sets the
            // excitations every 5 ms
            record(integrator->getState());
            for (int i = 1; i <= frames; ++i) {
                stepper.stepTo(i * settings.frameInterval_s);
                checkFinite(integrator->getState());
                record(integrator->getState());
            }
        } else {
            // The stepped scheme around the integrator: at each muscle step the excitations are
            // set, the muscles prepare their step, the skeleton is integrated over it with the
            // muscles' linear elements, and the muscles finish the step at the bones' actual
            // poses.
            record(state);
            const auto integrate = [&](double tEnd) {
                integrator->initialize(state);
                while (integrator->getTime() < tEnd - 1e-12) {
                    integrator->stepTo(tEnd, tEnd);
                    if (integrator->isSimulationOver() &&
                        integrator->getTerminationReason() != SimTK::Integrator::ReachedFinalTime)
                        throw Error("surface_arm: the integrator stopped at t = " +
                                    std::to_string(integrator->getTime()) + " s: " +
                                    SimTK::Integrator::getTerminationReasonString(
                                        integrator->getTerminationReason()));
                }
                checkFinite(integrator->getState());
                state = integrator->getState();
            };
            for (int i = 1; i <= frames; ++i) {
                const double frameEnd = i * settings.frameInterval_s;
                while (state.getTime() < frameEnd - 1e-12) {
                    const double h = std::min(settings.step_s, frameEnd - state.getTime());
                    applyExcitations(arm, state);
                    muscles.prepareStep(state, h);
                    integrate(state.getTime() + h);
                    muscles.finishStep(state);
                    checkFinite(state);
                }
                record(state);
            }
        }
    } catch (const std::exception& e) {
        stopReason = e.what();
    }
    if (!stopReason.empty()) {
        csv.close();
        const std::string partial = settings.outDir + "/surface_arm_partial.csv";
        std::filesystem::rename(settings.outDir + "/surface_arm.csv", partial);
        std::cerr << stopReason << "\nsurface_arm: INCOMPLETE run, the frames before it are in "
                  << partial << "\n";
        return 2;
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const ShellMuscleStepStatistics steps = muscles.getStepStatistics();
    std::cout << "surface_arm: " << settings.duration_s << " s simulated ("
              << (settings.quasiStatic ? "quasi-static muscles, " : "stepped muscles, ")
              << settings.integrator << ") in " << wall_s << " s wall (" << muscles.getNumSolves()
              << " static muscle solves, " << muscles.getNumNewtonIterations()
              << " Newton iterations; " << steps.steps << " muscle steps, " << steps.factorizations
              << " factorisations); final elbow angle "
              << arm.getElbowAngle(settings.quasiStatic ? integrator->getState() : state)
              << " rad\n"
              << "wrote " << settings.outDir << "/surface_arm.csv"
              << (settings.writeVtp ? " and " + vtp.getIndexPath() : std::string()) << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return examples::runProgram<Settings>(
        argc, argv, "surface_arm",
        "A 1-DOF elbow-like arm moved by four surface muscles under prescribed "
        "excitation (see README.md).",
        addFlags, run);
}
