// shoulder: prototype of the full shoulder under inverse control.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultGirdleMusclePaths.h>
#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/actuators/CompositeActuatorModel.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/forward/ForwardController.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include "ExampleCommandLine.h"

#include <chrono>
#include <cmath>
#include <iostream>

namespace {
using namespace shellmuscle;

struct Arguments {
    double end_s = 0.5;
    double angle_deg = 60;
    double duration_s = 3;
    bool instantaneous = false;
    bool settle = true;
    double accuracy = 1e-4;
    double scapulaWeight = 0;
    bool passive = false;
    double excitation = 0;
    double rhythm = 1.0 / 3;
    double hold_s = 0;
    bool explicitCoupling = false;
    double rate_Hz = 100;
    double dampingScale = 10;
    bool physiological = false;
    double lineStrengthScale = 1;
    bool girdleLines = true;
    bool muscles = true;
};

void addFlags(CLI::App& app, Arguments& a) {
    app.add_option("--end", a.end_s, "simulated time (s)")->check(examples::above(0, 3600));
    app.add_option("--angle", a.angle_deg, "elevation of the motion (deg)")
        ->check(examples::between(-180, 180));
    app.add_option("--duration", a.duration_s, "duration of the motion (s)")
        ->check(examples::above(0, 3600));
    app.add_flag("--instantaneous", a.instantaneous);
    app.add_option("--accuracy", a.accuracy, "integrator accuracy")
        ->check(examples::strictlyBetween(0, 1));
    app.add_option("--scapula-weight", a.scapulaWeight, "weight of the scapula landmarks' targets")
        ->check(examples::between(0, 1e6));
    app.add_flag("--passive", a.passive);
    app.add_option("--excitation", a.excitation,
                   "the constant excitation of the forward run's table")
        ->check(examples::between(0, 1));
    app.add_option("--rhythm", a.rhythm, "share of the elevation taken by the scapula")
        ->check(examples::between(0, 1));
    app.add_flag("--explicit-coupling", a.explicitCoupling);
    app.add_option("--rate", a.rate_Hz, "control rate (Hz)")->check(examples::between(1, 1e4));
    app.add_flag("--physiological", a.physiological,
                 "each surface muscle's strength from its PCSA (sigma_max 0.35 MPa)");
    app.add_option("--line-strength-scale", a.lineStrengthScale,
                   "factor on the line stand-ins' maximum forces")
        ->check(examples::between(0, 1e3));
    app.add_option("--damping-scale", a.dampingScale,
                   "factor on every passive stabiliser's damping (capsules, GH translation, "
                   "scapulothoracic contact)")
        ->check(examples::between(0, 1e3));
    app.add_option("--hold", a.hold_s, "time the targets stay at rest before the motion (s)")
        ->check(examples::between(0, 3600));
    app.add_flag("--no-girdle-lines", "")->each([&a](const std::string&) {
        a.girdleLines = false;
    });
    app.add_flag("--no-muscles", "")->each([&a](const std::string&) { a.muscles = false; });
    app.add_flag("--no-settle", "")->each([&a](const std::string&) { a.settle = false; });
}

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(const Arguments& args) {
    auto t0 = std::chrono::steady_clock::now();
    FullShoulderOptions options;
    options.surfaceMuscles = args.muscles;
    options.condensedCoupling = !args.explicitCoupling;
    if (args.physiological) {
        options.physiologicalStrength = true;
        options.sigmaMax_Pa = kPhysiologicalSigmaMax_Pa;
    }
    PassiveStabilizerParameters& passive = options.skeleton.passive;
    passive.sternoclavicular.damping_Nmsprad *= args.dampingScale;
    passive.acromioclavicular.damping_Nmsprad *= args.dampingScale;
    passive.glenohumeral.damping_Nmsprad *= args.dampingScale;
    passive.glenohumeralTranslation.damping_Nspm *= args.dampingScale;
    passive.scapulothoracicContact.dissipation_spm *= args.dampingScale;
    auto model = FullShoulderModel::makeDefault(options);
    // line-muscle stand-ins of the scapulothoracic muscles
    std::unique_ptr<LineMuscleActuatorModel> lines;
    if (args.girdleLines) {
        lines = std::make_unique<LineMuscleActuatorModel>(model->getMatterSubsystem(),
                                                          model->updSkeleton().updForceSubsystem());
        for (const MusclePathDescription& path :
             makeDefaultGirdleMusclePaths(model->getDescription())) {
            LineMuscle m;
            m.name = path.name;
            m.originBody = model->getBodyIndex(path.pathPoints.front().bone);
            m.p_AO_m = toVec3(path.pathPoints.front().p_B_m);
            m.insertionBody = model->getBodyIndex(path.pathPoints.back().bone);
            m.p_BI_m = toVec3(path.pathPoints.back().p_B_m);
            m.maxForce_N = args.lineStrengthScale * path.maxIsometricForce_N;
            lines->addMuscle(m);
        }
    }
    SimTK::State state = model->initializeState();
    std::cout << "built in " << seconds(t0) << " s, " << model->getMuscles().getNumMuscles()
              << " muscles, nq " << state.getNQ() << " nu " << state.getNU() << "\n";
    for (const std::string& n : model->getNotes())
        std::cout << "  note: " << n << "\n";
    model->getSystem().realize(state, SimTK::Stage::Dynamics);
    auto report = [&](const char* what) {
        model->getSystem().realize(state, SimTK::Stage::Acceleration);
        const GlenohumeralForce gh = model->calcGlenohumeralForce(state);
        std::cout << what << ": GH compression " << gh.compression_N << " N, shear s "
                  << gh.shearSuperior_N << " a " << gh.shearAnterior_N << ", displacement "
                  << 1e3 * gh.displacement_m.transpose() << " mm; ST penetration "
                  << 1e3 * model->getSkeleton().calcMaxScapulothoracicPenetration_m(state)
                  << " mm; |udot| " << state.getUDot().normRMS() << "\n";
    };
    report("rest");
    if (args.settle) {
        t0 = std::chrono::steady_clock::now();
        const StaticEquilibriumSolver::Result r = model->settle(state);
        std::cout << "settled in " << seconds(t0) << " s, " << r.iterations
                  << " iterations, residual " << r.initialResidualNorm << " -> " << r.residualNorm
                  << "\n";
        report("settled");
    }
    // targets: EM, EL rotated about the scapular-plane normal through the GH centre (ground, at
    // the settled state); scapula landmarks held where they are (weight scapulaWeight)
    const SimTK::SimbodyMatterSubsystem& matter = model->getMatterSubsystem();
    const SimTK::MobilizedBody& humerus = matter.getMobilizedBody(model->getBodyIndex("humerus"));
    const SimTK::MobilizedBody& scapula = matter.getMobilizedBody(model->getBodyIndex("scapula"));
    const Eigen::Vector3d c = toEigen(humerus.findStationLocationInGround(
        state, toVec3(model->getDescription().humeralHead.p_HCentre_m)));
    const Eigen::Vector3d AA = model->findLandmarkLocationInGround(state, "scapula", "AA");
    const Eigen::Vector3d TS = model->findLandmarkLocationInGround(state, "scapula", "TS");
    const Eigen::Vector3d AI = model->findLandmarkLocationInGround(state, "scapula", "AI");
    Eigen::Vector3d axis = (TS - AA).cross(AI - AA).normalized();
    const Eigen::Vector3d EM = model->findLandmarkLocationInGround(state, "humerus", "EM");
    const Eigen::Vector3d EL = model->findLandmarkLocationInGround(state, "humerus", "EL");
    const Eigen::Vector3d mid = 0.5 * (EM + EL);
    // lift the elbow laterally: the rotation's velocity at mid points away from the midline
    const Eigen::Vector3d lateral = c - Eigen::Vector3d(0, c.y(), 0) - Eigen::Vector3d(c.x(), 0, 0);
    if (axis.cross(mid - c).dot(Eigen::Vector3d(0, 0, c.z() > 0 ? 1 : -1)) < 0)
        axis = -axis;
    (void)lateral;
    MinimumJerkAngle angle;
    angle.amplitude_rad = args.angle_deg * M_PI / 180;
    angle.duration_s = args.duration_s;
    angle.start_s = args.hold_s;
    // the scapula turns by `rhythm` of the elevation about the plane's normal through AC, the
    // humerus by the rest about its centre carried with the scapula
    const Eigen::Vector3d ac = model->findLandmarkLocationInGround(state, "scapula", "AC");
    struct Term {
        Eigen::Vector3d r;
        double share;
    };
    auto makeTarget = [&](Eigen::Vector3d base, std::vector<Term> terms) {
        return std::make_shared<FunctionTargetTrajectory>(
            [=](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
                double th, thd, thdd;
                angle.calc(t, th, thd, thdd);
                p = base;
                v.setZero();
                a.setZero();
                for (const Term& term : terms) {
                    const Eigen::Vector3d q = Eigen::AngleAxisd(term.share * th, axis) * term.r;
                    const Eigen::Vector3d w = axis.cross(q);
                    p += q;
                    v += term.share * thd * w;
                    a += term.share * thdd * w + std::pow(term.share * thd, 2) * axis.cross(w);
                }
            });
    };
    const double rs = args.rhythm;
    std::vector<LandmarkTarget> targets;
    for (const char* name : {"EM", "EL"}) {
        const Eigen::Vector3d p = model->findLandmarkLocationInGround(state, "humerus", name);
        targets.push_back({Landmark{name, humerus.getMobilizedBodyIndex(),
                                    model->getLandmarkStation("humerus", name)},
                           makeTarget(ac, {{c - ac, rs}, {p - c, 1.0}}), 1.0});
    }
    if (args.scapulaWeight > 0)
        for (const char* name : {"AA", "TS", "AI"}) {
            const Eigen::Vector3d p = model->findLandmarkLocationInGround(state, "scapula", name);
            targets.push_back({Landmark{name, scapula.getMobilizedBodyIndex(),
                                        model->getLandmarkStation("scapula", name)},
                               makeTarget(ac, {{p - ac, rs}}), args.scapulaWeight});
        }
    if (args.passive) {
        std::vector<Landmark> recorded;
        for (const auto& t : targets)
            recorded.push_back(t.landmark);
        for (const char* name : {"AA", "TS", "AI"})
            recorded.push_back({name, scapula.getMobilizedBodyIndex(),
                                model->getLandmarkStation("scapula", name)});
        const int nl = static_cast<int>(recorded.size());
        std::vector<Eigen::Vector3d> start;
        for (const auto& l : recorded)
            start.push_back(toEigen(
                matter.getMobilizedBody(l.body).findStationLocationInGround(state, l.p_BL_m)));
        auto print = [&](double t) {
            std::cout << "t " << t;
            for (int l = 0; l < nl; ++l)
                std::cout << " " << recorded[l].name << " "
                          << 1e3 * (toEigen(matter.getMobilizedBody(recorded[l].body)
                                                .findStationLocationInGround(state,
                                                                             recorded[l].p_BL_m)) -
                                    start[l])
                                       .norm();
            std::cout << " mm\n";
        };
        if (!args.muscles) {
            SimTK::RungeKuttaMersonIntegrator integ(model->getSystem());
            integ.setAccuracy(args.accuracy);
            SimTK::TimeStepper ts(model->getSystem(), integ);
            ts.initialize(state);
            for (int k = 1; k <= static_cast<int>(args.end_s / 0.01 + 0.5); ++k) {
                ts.stepTo(0.01 * k);
                state = integ.getState();
                model->getSystem().realize(state, SimTK::Stage::Velocity);
                if (k % 5 == 0) {
                    print(state.getTime());
                    report("  ");
                }
            }
            return 0;
        }
        ShellMuscleActuatorModel::Options pao;
        ShellMuscleActuatorModel passiveShells(model->getMuscles(), pao);
        std::vector<const ActuatorModel*> passiveParts{&passiveShells};
        if (lines)
            passiveParts.push_back(lines.get());
        CompositeActuatorModel passiveActuators(passiveParts);
        std::vector<std::string> names;
        for (int i = 0; i < passiveActuators.getNumActuators(); ++i)
            names.push_back(passiveActuators.getActuatorName(i));
        ExcitationTable table(
            names, Eigen::VectorXd::Zero(1),
            Eigen::MatrixXd::Constant(static_cast<int>(names.size()), 1, args.excitation));
        ForwardController forward(model->getSystem(), passiveActuators, table, recorded,
                                  args.rate_Hz, args.accuracy);
        t0 = std::chrono::steady_clock::now();
        const ControlRunResult r = forward.run(state, args.end_s);
        std::cout << "passive: completed " << r.completed << " " << r.stopReason << " wall "
                  << seconds(t0) << " s\n";
        model->getSystem().realize(state, SimTK::Stage::Velocity);
        for (size_t k = 0; k < r.log.getSteps().size(); k += 5) {
            std::cout << "t " << r.log.getSteps()[k].time_s;
            for (int l = 0; l < nl; ++l)
                std::cout << " " << recorded[l].name << " "
                          << 1e3 * (r.log.getSteps()[k].landmarks_G_m.segment<3>(3 * l) - start[l])
                                       .norm();
            std::cout << " mm\n";
        }
        print(state.getTime());
        report("end");
        return 0;
    }
    ShellMuscleActuatorModel::Options ao;
    ao.activationStep = 2e-3;
    ShellMuscleActuatorModel shells(model->getMuscles(), ao);
    std::vector<const ActuatorModel*> parts{&shells};
    if (lines)
        parts.push_back(lines.get());
    CompositeActuatorModel actuators(parts);
    InverseController::Options co;
    co.integratorAccuracy = args.accuracy;
    co.rate_Hz = args.rate_Hz;
    co.prediction = args.instantaneous ? InverseController::Prediction::Instantaneous
                                       : InverseController::Prediction::ImplicitStep;
    co.warn = [](const std::string& m) { std::cerr << "  " << m << "\n"; };
    co.maxWarnings = 5;
    co.bodyNames = model->getBodyNames();
    const auto runStart = std::chrono::steady_clock::now();
    co.observeStep = [&](const SimTK::State& st, TrackingStep& step) {
        const GlenohumeralForce gh = model->calcGlenohumeralForce(st);
        std::cout << "step t " << step.time_s << " wall " << seconds(runStart) << " status "
                  << static_cast<int>(step.status) << " it " << step.ipoptIterations << " res "
                  << step.accelerationResidual_mps2 << " GH " << gh.compression_N << " amax "
                  << step.activations.maxCoeff() << " err";
        for (size_t l = 0; l < targets.size(); ++l)
            std::cout << " "
                      << 1e3 * (step.landmarks_G_m.segment<3>(3 * l) -
                                step.targets_G_m.segment<3>(3 * l))
                                   .norm();
        std::cout << " a";
        for (int i = 0; i < step.activations.size(); ++i)
            std::cout << " " << std::round(100 * step.activations[i]);
        std::cout << std::endl;
    };
    InverseController controller(model->getSystem(), actuators, targets, co);
    t0 = std::chrono::steady_clock::now();
    controller.initializeActivations(state);
    std::cout << "initial activations in " << seconds(t0) << " s\n";
    const ControlRunResult r = controller.run(state, args.end_s);
    std::cout << "run: completed " << r.completed << " " << r.stopReason << "; steps " << r.steps
              << ", saturated " << r.saturatedSteps << ", wall " << r.wallTime_s << " s (Ipopt "
              << r.solveWallTime_s << ", integrator " << r.integratorWallTime_s << ", interval "
              << r.intervalWallTime_s << ")\n";
    for (size_t l = 0; l < targets.size(); ++l)
        std::cout << "  " << targets[l].landmark.name << " RMSE " << 1e3 * r.log.calcRmsError_m(l)
                  << " mm\n";
    report("end");
    return r.completed ? 0 : 2;
}
}  // namespace

int main(int argc, char** argv) {
    return examples::runProgram<Arguments>(argc, argv, "shoulder", "full shoulder prototype",
                                           addFlags, run);
}
