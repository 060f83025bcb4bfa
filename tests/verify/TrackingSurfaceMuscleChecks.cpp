// Suite "tracking", surface muscles: a 1-DOF arm (pin about z, no gravity) moved by a flexor strip
// above the joint and an extensor strip below it that wraps over a cylinder about the joint axis
// (the rig of examples/surface_arm without its prescribed-excitation handler, lighter forearm).
// The InverseController drives the ShellMuscleSubsystem through ShellMuscleActuatorModel so that
// the forearm tip (0.2 m from the axis) follows a minimum-jerk swing 0 -> 60 deg in 1 s.
// Rows: tip RMSE <= 2 mm, activations within [0, 1], no Ipopt failure, and the subsystem's
// activation over one control step equals the controller's exact step (the adapter's excitation
// map); timing to stderr.

#include "VerifyRegistry.h"

#include <shellmuscle/contact/CylinderContactSurface.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/simbody/ShellMuscleSubsystem.h>

#include <Simbody.h>

#include <cmath>
#include <iostream>
#include <memory>

namespace shellmuscle::verify {
namespace {

constexpr double kLength_m = 0.2;    // muscle strips and forearm landmark distance
constexpr double kMaxRmse_m = 2e-3;  // the tracking requirement: within 2 mm
constexpr double kSwing_rad = M_PI / 3;
constexpr double kDuration_s = 1.0;

struct SurfaceMuscleArm {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    ShellMuscleSubsystem muscles{system};
    SimTK::MobilizedBodyIndex forearm;
    std::shared_ptr<const CylinderContactSurface> olecranon;

    SurfaceMuscleArm(int elementsU, int elementsV) {
        // 0.2 kg forearm, centre of mass 0.1 m out, inertia 0.004 kg m^2 about the axis
        SimTK::Body::Rigid body(SimTK::MassProperties(0.2, SimTK::Vec3(0.1, 0, 0),
                                                      SimTK::UnitInertia(0.01, 0.02, 0.02)));
        SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body,
                                      SimTK::Transform());
        forearm = pin.getMobilizedBodyIndex();
        SimTK::Force::MobilityLinearDamper(forces, pin, 0, 0.005);
        const double radius = 0.02, thickness = 2e-3;
        olecranon = std::make_shared<CylinderContactSurface>(radius);
        const double r = radius + 0.5 * thickness;
        addStrip("flexor", r, false, elementsU, elementsV, thickness);
        addStrip("extensor", -r, true, elementsU, elementsV, thickness);
    }

    void addStrip(const std::string& name, double y, bool wraps, int nu, int nv, double t) {
        const double width = 0.008;
        BSplineSurface strip = makeRectangle(kLength_m, width, 2, 2).refine(nu, nv);
        Eigen::Matrix3Xd P = strip.getControlPoints();
        for (int k = 0; k < P.cols(); ++k)
            P.col(k) = Eigen::Vector3d(P(0, k) - 0.5 * kLength_m, y, P(1, k) - 0.5 * width);
        strip.setControlPoints(P);
        MuscleFields fields;
        fields.setThickness_m(t);
        fields.setSigmaMax_Pa(3e5);
        ShellMuscle muscle(name, strip, std::make_shared<MuscleShellMaterial>(), fields);
        muscle.attachEdge(ShellEdge::UMin, 1, SimTK::GroundIndex, SimTK::Transform());
        muscle.attachEdge(ShellEdge::UMax, 1, forearm, SimTK::Transform());
        if (wraps) {
            muscle.addContactBody(SimTK::GroundIndex, olecranon, "olecranon");
            ShellContactOptions contact;
            contact.stiffness_Pa_per_m = 1e9;
            contact.smoothingWidth_m = 2e-5;
            muscle.setContactOptions(contact, 0.5 * t);
        }
        muscles.addMuscle(muscle);
    }
};

// minimum-jerk angle 0 -> kSwing_rad over kDuration_s, held afterwards
void swing(double t, double& th, double& w, double& al) {
    const double s = std::clamp(t / kDuration_s, 0.0, 1.0);
    const double T = kDuration_s;
    th = kSwing_rad * (10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s);
    w = t > T ? 0 : kSwing_rad / T * (30 * s * s - 60 * s * s * s + 30 * s * s * s * s);
    al = t > T ? 0 : kSwing_rad / (T * T) * (60 * s - 180 * s * s + 120 * s * s * s);
}

std::vector<Row> surfaceArmChecks(const Options& opt) {
    std::vector<Row> rows;
    SurfaceMuscleArm arm(opt.quick ? 8 : 16, opt.quick ? 1 : 2);
    ShellMuscleActuatorModel actuators(arm.muscles);
    auto target = std::make_shared<FunctionTargetTrajectory>(
        [](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
            double th, w, al;
            swing(t, th, w, al);
            const Eigen::Vector3d e(std::cos(th), std::sin(th), 0),
                n(-std::sin(th), std::cos(th), 0);
            p = kLength_m * e;
            v = kLength_m * w * n;
            a = kLength_m * (al * n - w * w * e);
        });
    const Landmark tip{"tip", arm.forearm, SimTK::Vec3(kLength_m, 0, 0)};
    InverseController::Options options;
    int warnings = 0;
    options.warn = [&warnings](const std::string& m) {
        if (++warnings <= 5)
            std::cerr << "[tracking] surface arm: " << m << "\n";
    };
    SimTK::State state = arm.system.realizeTopology();
    arm.system.realize(state, SimTK::Stage::Dynamics);
    const long long solves0 = arm.muscles.getNumSolves();
    const long long newton0 = arm.muscles.getNumNewtonIterations();
    InverseController controller(arm.system, actuators, {LandmarkTarget{tip, target, 1.0}},
                                 options);
    ControlRunResult r;
    std::string error;
    try {
        controller.initializeActivations(state);
        r = controller.run(state, kDuration_s);
    } catch (const std::exception& e) {
        error = e.what();
    }
    const double rmse = r.completed ? r.log.calcRmsError_m(0) : NAN;
    rows.push_back(
        bound("surface arm, 2 shell muscles: tip RMSE, 0->60 deg in 1 s (m)", kMaxRmse_m, rmse));
    rows.push_back(bound("surface arm: activations above 0 (-min)", 0.0,
                         r.completed ? std::max(0.0, -r.minActivation) : NAN));
    rows.push_back(bound("surface arm: activations below 1 (max - 1)", 0.0,
                         r.completed ? std::max(0.0, r.maxActivation - 1) : NAN));
    rows.push_back(bound("surface arm: steps with Ipopt failure", 0.0,
                         r.completed ? r.solverFailedSteps : NAN));
    if (!error.empty()) {
        for (Row& row : rows)
            row.status = "ERROR: " + error;
    }
    const double derivative = actuators.getDerivativeWallTime_s();
    const long long solves = arm.muscles.getNumSolves() - solves0;
    const long long newton = arm.muscles.getNumNewtonIterations() - newton0;
    std::cerr << "[tracking] surface arm: steps " << r.steps << ", saturated " << r.saturatedSteps
              << ", final angle "
              << arm.matter.getMobilizedBody(arm.forearm).getOneQ(state, 0) * 180 / M_PI
              << " deg, activations [" << r.minActivation << ", " << r.maxActivation << "], wall "
              << r.wallTime_s << " s: Ipopt " << r.solveWallTime_s
              << " s, muscle re-solves for dtau/da " << derivative << " s, rest (integrator "
              << "incl. its muscle solves) " << r.wallTime_s - r.solveWallTime_s - derivative
              << " s; muscle solves " << solves << " (Newton iterations " << newton
              << "), of which for dtau/da " << actuators.getNumDerivativeSolves() << " ("
              << actuators.getNumDerivativeNewtonIterations() << ")\n";

    // The controller's excitation inverse is exact only if the subsystem integrates the
    // controller's law: hold excitations for one control interval from the final state and
    // compare the subsystem's activations with ActivationDynamics' exact step. One
    // excitation is below aMin, where the subsystem's raw map and the controller's differ most.
    double lawError = NAN;
    try {
        SimTK::State s = state;
        const Eigen::Vector2d e(0.004, 0.7);
        Eigen::VectorXd a0, a1;
        actuators.getActivations(s, a0);
        actuators.setExcitations(s, e);
        SimTK::RungeKuttaMersonIntegrator integrator(arm.system);
        integrator.setAccuracy(1e-9);
        SimTK::TimeStepper stepper(arm.system, integrator);
        stepper.initialize(s);
        const double h = 1.0 / options.rate_Hz;
        stepper.stepTo(s.getTime() + h);
        actuators.getActivations(integrator.getState(), a1);
        lawError = 0;
        for (int i = 0; i < 2; ++i) {
            const double exact =
                actuators.getActivationDynamics(i).calcActivationAfter(a0[i], e[i], h);
            lawError = std::max(lawError, std::abs(a1[i] - exact));
        }
    } catch (const std::exception& ex) {
        std::cerr << "[tracking] surface arm, activation law check: " << ex.what() << "\n";
    }
    rows.push_back(
        bound("surface arm: subsystem activation after one control step vs the "
              "controller's exact step (max abs.)",
              1e-6, lawError));
    return rows;
}

}  // namespace

SHELLMUSCLE_VERIFY_CHECK("tracking", "surface arm", surfaceArmChecks);

}  // namespace shellmuscle::verify
