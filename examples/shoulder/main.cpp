// shoulder: prototype of the full shoulder under inverse control.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/activities/FullShoulderOutputs.h>
#include <shellmuscle/controllers/actuators/CompositeActuatorModel.h>
#include <shellmuscle/controllers/actuators/GirdleStandIns.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/forward/ForwardController.h>
#include <shellmuscle/controllers/inverse/InverseController.h>
#include <shellmuscle/controllers/motion/FullShoulderElevation.h>
#include <shellmuscle/controllers/motion/FullShoulderTrial.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include "ExampleCommandLine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace {
using namespace shellmuscle;

struct Arguments {
    double end_s = 0.5;
    double angle_deg = 60;
    double duration_s = 3;
    bool instantaneous = false;
    bool settle = true;
    double settleTime_s = 0;
    double settlePassive_s = 0;
    double settleTolerance = 1e-6;
    double accuracy = 1e-4;
    std::string integrator = "rk-merson";
    double scapulaWeight = 0;
    bool passive = false;
    double excitation = 0;
    double rhythm = 1.0 / 3;
    bool clavicleRhythm = false;
    bool scapulaGlide = false;
    bool diagnose = false;
    double diagnoseAfter_s = 0;
    double smoothness = 0;
    double pdFrequency_radps = 30;
    double regularization = 1e-4;
    double girdleCapsuleScale = 1, girdleNeutralZone_deg = 0, ghStiffnessScale = 1;
    double scCapsuleScale = 1;
    bool ghBall = false, lockGirdle = false;
    double ghCapsuleScale = 1, ghCapsuleDampingScale = -1, ghNeutralZone_deg = 0;
    double lookAhead_s = 0;
    double hold_s = 0;
    bool explicitCoupling = false;
    int stepIterations = 0;
    double stepTolerance = 0;
    std::string stepLinearization = "prediction";
    double rate_Hz = 100;
    double dampingScale = 10;
    std::string csv;
    bool physiological = false;
    double lineStrengthScale = 1;
    double sigmaMax_Pa = 0;
    double handLoad_kg = 0;
    double clavicleMinInertia_kgm2 = 0;
    bool girdleLines = true;
    int girdleLinesPerMuscle = 1;
    std::vector<std::string> surfaceGirdle;
    bool muscles = true;
    bool lineMuscles = false;
    std::string trial;
    double trialStart_s = 0, trialEnd_s = 1e300;
    bool trialMarkers = false;
    double trialCutoff_Hz = 6;
    std::vector<std::string> extraMuscles;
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
    app.add_option("--integrator", a.integrator,
                   "integrator of the controlled and settling runs: rk-merson (explicit) or "
                   "cpodes (implicit BDF, steps over the girdle's stiff damped modes; the "
                   "default of runFullShoulderTrial)")
        ->check(CLI::IsMember({"rk-merson", "cpodes"}));
    app.add_option("--scapula-weight", a.scapulaWeight, "weight of the scapula landmarks' targets")
        ->check(examples::between(0, 1e6));
    app.add_flag("--passive", a.passive);
    app.add_option("--excitation", a.excitation,
                   "the constant excitation of the forward run's table")
        ->check(examples::between(0, 1));
    app.add_option("--rhythm", a.rhythm, "share of the elevation taken by the scapula")
        ->check(examples::between(0, 1));
    app.add_flag("--scapula-glide", a.scapulaGlide,
                 "the scapula's targets turn it by --rhythm of the elevation about the scapular "
                 "plane's normal and tilt it so that its contact points keep their distances from "
                 "the thorax");
    app.add_flag("--clavicle-rhythm", a.clavicleRhythm,
                 "the girdle's targets turn the clavicle about SC (Ludewig et al. 2009's "
                 "scapular-plane means) with the scapula riding on it, instead of the scapula "
                 "about AC by --rhythm of the elevation");
    app.add_flag("--diagnose", a.diagnose,
                 "print how far the muscles can produce the motion's wanted landmark "
                 "accelerations at its start (non-negative least squares on the controller's "
                 "acceleration model) and stop");
    app.add_option("--diagnose-after", a.diagnoseAfter_s,
                   "with --diagnose: track this long into the motion first, then diagnose the "
                   "targets' accelerations there (s)")
        ->check(examples::between(0, 3600));
    app.add_option("--smoothness", a.smoothness,
                   "weight of the activation change between steps in the controller's cost "
                   "((m/s^2)^2)")
        ->check(examples::between(0, 1e6));
    app.add_option("--gh-stiffness-scale", a.ghStiffnessScale,
                   "factor on the glenohumeral translation spring's stiffness (its damping by the "
                   "square root, keeping the damping ratio)")
        ->check(examples::between(1e-3, 1e3));
    app.add_flag("--lock-girdle", a.lockGirdle,
                 "lock the clavicle and scapula where the settling leaves them (the controller "
                 "moves only the humerus)");
    app.add_option("--csv", a.csv,
                   "write the run's per-step table here (landmarks, targets, excitations, "
                   "activations, the glenohumeral force, ISB angles of humerus, scapula and "
                   "clavicle, muscle forces; FullShoulderOutputs)");
    app.add_flag("--gh-ball", a.ghBall,
                 "the humerus on a rigid ball at the socket instead of the soft glenohumeral "
                 "joint (no head translation)");
    app.add_option("--gh-capsule-damping-scale", a.ghCapsuleDampingScale,
                   "factor on the glenohumeral capsule's damping (default: --damping-scale)")
        ->check(examples::between(0, 1e3));
    app.add_option("--gh-capsule-scale", a.ghCapsuleScale,
                   "factor on the glenohumeral capsule's rotational stiffness")
        ->check(examples::between(0, 1e3));
    app.add_option("--gh-neutral-zone", a.ghNeutralZone_deg,
                   "neutral zone of the glenohumeral capsule (deg): no capsule moment inside it")
        ->check(examples::between(0, 179));
    app.add_option("--sc-capsule-scale", a.scCapsuleScale,
                   "further factor on the SC capsule's stiffness alone (runFullShoulderTrial: 0.5)")
        ->check(examples::between(0.001, 100));
    app.add_option("--girdle-capsule-scale", a.girdleCapsuleScale,
                   "factor on the SC and AC capsules' stiffness")
        ->check(examples::between(0, 100));
    app.add_option("--girdle-neutral-zone", a.girdleNeutralZone_deg,
                   "neutral zone of the SC and AC capsules (deg): no capsule moment inside it")
        ->check(examples::between(0, 90));
    app.add_option("--regularization", a.regularization,
                   "weight of the activations' squares in the controller's objective ((m/s^2)^2)")
        ->check(examples::between(0, 1e6));
    app.add_option("--look-ahead", a.lookAhead_s, "the targets are taken this far ahead (s)")
        ->check(examples::between(0, 1));
    app.add_option("--pd-frequency", a.pdFrequency_radps,
                   "natural frequency of the controller's critically damped chase (rad/s)")
        ->check(examples::between(0.1, 1e4));
    app.add_flag("--explicit-coupling", a.explicitCoupling);
    app.add_option("--step-iterations", a.stepIterations,
                   "linear solves per muscle step at most (MuscleStepOptions::maxIterations; 0: "
                   "its default)")
        ->check(examples::between(0, 1000));
    app.add_option("--step-tolerance", a.stepTolerance,
                   "relative residual below which a muscle step needs no Newton correction "
                   "(MuscleStepOptions::residualTolerance; 0: its default)")
        ->check(examples::between(0, 1));
    app.add_option("--step-linearization", a.stepLinearization,
                   "where a muscle step is linearised: at the inertial prediction or at the "
                   "start shape (MuscleStepOptions::linearizeAtInertialPrediction)")
        ->check(CLI::IsMember({"prediction", "start"}));
    app.add_option("--rate", a.rate_Hz, "control rate (Hz)")->check(examples::between(1, 1e4));
    app.add_flag("--physiological", a.physiological,
                 "each surface muscle's strength from its PCSA (sigma_max 0.35 MPa)");
    app.add_option("--clavicle-min-inertia", a.clavicleMinInertia_kgm2,
                   "lower bound of the clavicle's principal inertias (kg m^2)")
        ->check(examples::between(0, 1));
    app.add_option("--hand-load", a.handLoad_kg, "mass held in the hand (kg)")
        ->check(examples::between(0, 50));
    app.add_option("--sigma-max", a.sigmaMax_Pa,
                   "with --physiological: the maximum fibre stress of the surface muscles (Pa); "
                   "the line stand-ins scale with it from 0.35 MPa")
        ->check(examples::between(1e4, 1e7));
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
    app.add_option("--girdle-lines-per-muscle", a.girdleLinesPerMuscle,
                   "lines per scapulothoracic stand-in, spread over its attachment areas")
        ->check(examples::between(1, 16));
    app.add_option("--surface-girdle", a.surfaceGirdle,
                   "these girdle stand-ins (serratus_anterior_upper, serratus_anterior_lower, "
                   "rhomboids, pectoralis_minor, trapezius_ascending; 'all' for the five) "
                   "replaced by their surface sheets (the other trapezius parts and the levator "
                   "stay lines)")
        ->delimiter(',')
        ->type_name("STAND_INS");
    app.add_flag("--line-muscles", a.lineMuscles,
                 "the seven muscles as straight lines between the centres of their attachment "
                 "curves (maximum force PCSA x 0.35 MPa) instead of surface muscles");
    app.add_flag("--no-muscles", "")->each([&a](const std::string&) { a.muscles = false; });
    app.add_option("--settle-time", a.settleTime_s,
                   "damped passive integration before the equilibrium Newton (s)")
        ->check(examples::between(0, 100));
    app.add_option("--settle-tolerance", a.settleTolerance,
                   "equilibrium tolerance on the generalized forces (N or N m)")
        ->check(examples::strictlyBetween(0, 1e3));
    app.add_option("--settle-passive", a.settlePassive_s,
                   "instead of the equilibrium Newton: a passive stepped run of this length at "
                   "minimum excitation (s); the motion then starts from where it left the girdle")
        ->check(examples::between(0, 100));
    app.add_flag("--no-settle", "")->each([&a](const std::string&) { a.settle = false; });
    app.add_option("--trial", a.trial,
                   "track a motion-capture trial instead of the synthetic elevation: a name of "
                   "the Seth et al. 2019 trials (ABD01, FLX01, ...) or a .trc file with their "
                   "marker names; the thorax registered frame by frame, the subject's scapula "
                   "and humerus motion applied to the model's landmarks (FullShoulderTrial)");
    app.add_option("--trial-start", a.trialStart_s, "start of the trial's window (s)");
    app.add_option("--trial-end", a.trialEnd_s, "end of the trial's window (s)")
        ->default_str("the trial's end");
    app.add_option("--add-muscles", a.extraMuscles,
                   "default surface muscles added to the cuff and deltoid (e.g. "
                   "pectoralis_major_clavicular,coracobrachialis)")
        ->delimiter(',');
    app.add_option("--trial-cutoff", a.trialCutoff_Hz,
                   "low-pass cut-off of the trial's markers (Hz; 0: none)")
        ->check(examples::between(0, 50));
    app.add_flag("--trial-markers", a.trialMarkers,
                 "the registered markers themselves as targets (for the subject's own model)");
}

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Non-negative least squares min |A x - d| over x >= 0 (Lawson and Hanson's active set).
Eigen::VectorXd solveNonNegativeLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& d) {
    const int n = static_cast<int>(A.cols());
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<bool> passive(n, false);
    for (int outer = 0; outer < 3 * n; ++outer) {
        const Eigen::VectorXd w = A.transpose() * (d - A * x);
        int best = -1;
        for (int j = 0; j < n; ++j)
            if (!passive[j] && w[j] > 1e-12 && (best < 0 || w[j] > w[best]))
                best = j;
        if (best < 0)
            break;
        passive[best] = true;
        for (int inner = 0; inner < 3 * n; ++inner) {
            std::vector<int> P;
            for (int j = 0; j < n; ++j)
                if (passive[j])
                    P.push_back(j);
            Eigen::MatrixXd Ap(A.rows(), P.size());
            for (size_t k = 0; k < P.size(); ++k)
                Ap.col(k) = A.col(P[k]);
            const Eigen::VectorXd z = Ap.colPivHouseholderQr().solve(d);
            if (z.minCoeff() > 0) {
                x.setZero();
                for (size_t k = 0; k < P.size(); ++k)
                    x[P[k]] = z[k];
                break;
            }
            double alpha = 1;
            for (size_t k = 0; k < P.size(); ++k)
                if (z[k] <= 0)
                    alpha = std::min(alpha, x[P[k]] / (x[P[k]] - z[k]));
            for (size_t k = 0; k < P.size(); ++k)
                x[P[k]] += alpha * (z[k] - x[P[k]]);
            for (size_t k = 0; k < P.size(); ++k)
                if (x[P[k]] <= 1e-14) {
                    x[P[k]] = 0;
                    passive[P[k]] = false;
                }
        }
    }
    return x;
}

// How far activations above the current ones can produce the wanted landmark accelerations of
// the targets at time t_s (their accelerations there; the landmarks start at rest on them).
void diagnose(InverseController& controller, const ActuatorModel& actuators,
              const std::vector<LandmarkTarget>& targets, SimTK::State& state, double t_s,
              double h_s) {
    actuators.beginInterval(state, h_s);  // the stepped muscles take their forces from a step
    const InverseController::AccelerationModel m = controller.calcAccelerationModel(state, h_s);
    const int nl = static_cast<int>(targets.size());
    Eigen::VectorXd d(3 * nl), sqrtW(3 * nl);
    for (int l = 0; l < nl; ++l) {
        Eigen::Vector3d p, v, a;
        targets[l].target->calcTarget(t_s, p, v, a);
        d.segment<3>(3 * l) = a;
        sqrtW.segment<3>(3 * l).setConstant(std::sqrt(targets[l].weight));
    }
    // the wanted change of acceleration from the current one, weighted as the controller does
    const Eigen::VectorXd wanted = sqrtW.asDiagonal() * (d - m.b);
    const Eigen::MatrixXd A = sqrtW.asDiagonal() * m.A;
    const Eigen::VectorXd x = solveNonNegativeLeastSquares(A, wanted);
    const Eigen::VectorXd r = A * x - wanted;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
    std::cout << "diagnosis at t = " << t_s << " s: |wanted| " << wanted.norm()
              << " m/s^2 (weighted), non-negative fit leaves " << r.norm() << " ("
              << 100 * r.norm() / wanted.norm() << " %)\n  singular values of the map:";
    for (int i = 0; i < svd.singularValues().size(); ++i)
        std::cout << " " << svd.singularValues()[i];
    std::cout << "\n  activation increments of the fit:";
    for (int j = 0; j < x.size(); ++j)
        if (x[j] > 1e-6)
            std::cout << " " << actuators.getActuatorName(j) << " " << x[j];
    std::cout << "\n  per landmark: wanted / residual (m/s^2, weighted, ground x y z)\n";
    for (int l = 0; l < nl; ++l)
        std::cout << "    " << targets[l].landmark.name << " "
                  << wanted.segment<3>(3 * l).transpose() << " / "
                  << r.segment<3>(3 * l).transpose() << "\n";
    std::cout << "  each actuator at +1 activation: landmark accelerations (m/s^2)\n";
    for (int j = 0; j < A.cols(); ++j) {
        std::cout << "    " << actuators.getActuatorName(j);
        for (int l = 0; l < nl; ++l)
            std::cout << " " << targets[l].landmark.name << " "
                      << m.A.block<3, 1>(3 * l, j).transpose();
        std::cout << "\n";
    }
}

// A forward run of the surface muscles and the line stand-ins (if any) at one constant
// excitation from the state's time to end_s, recording `recorded`.
IntegratorMethod integratorMethod(const Arguments& args) {
    return args.integrator == "cpodes" ? IntegratorMethod::CPodesBdf
                                       : IntegratorMethod::RungeKuttaMerson;
}

ControlRunResult runAtConstantExcitation(const FullShoulderModel& model,
                                         const LineMuscleActuatorModel* lines, SimTK::State& state,
                                         double excitation, double end_s,
                                         const std::vector<Landmark>& recorded,
                                         const Arguments& args) {
    std::unique_ptr<ShellMuscleActuatorModel> shells;
    std::vector<const ActuatorModel*> parts;
    if (model.getMuscles().getNumMuscles() > 0) {
        shells = std::make_unique<ShellMuscleActuatorModel>(model.getMuscles(),
                                                            ShellMuscleActuatorModel::Options());
        parts.push_back(shells.get());
    }
    if (lines)
        parts.push_back(lines);
    CompositeActuatorModel actuators(parts);
    std::vector<std::string> names;
    for (int i = 0; i < actuators.getNumActuators(); ++i)
        names.push_back(actuators.getActuatorName(i));
    ExcitationTable table(names, Eigen::VectorXd::Zero(1),
                          Eigen::MatrixXd::Constant(static_cast<int>(names.size()), 1, excitation));
    ForwardController forward(model.getSystem(), actuators, table, recorded, args.rate_Hz,
                              args.accuracy);
    forward.setIntegrator(integratorMethod(args));
    return forward.run(state, end_s);
}

int run(const Arguments& args) {
    auto t0 = std::chrono::steady_clock::now();
    FullShoulderOptions options;
    options.surfaceMuscles = args.muscles && !args.lineMuscles;
    options.condensedCoupling = !args.explicitCoupling;
    if (args.stepIterations > 0)
        options.step.maxIterations = args.stepIterations;
    if (args.stepTolerance > 0)
        options.step.residualTolerance = args.stepTolerance;
    options.step.linearizeAtInertialPrediction = args.stepLinearization == "prediction";
    if (args.physiological) {
        options.physiologicalStrength = true;
        options.sigmaMax_Pa = args.sigmaMax_Pa > 0 ? args.sigmaMax_Pa : kPhysiologicalSigmaMax_Pa;
    }
    // the line stand-ins are as strong as the sheets' fibre stress says
    const double lineStrengthScale =
        args.lineStrengthScale * (args.physiological && args.sigmaMax_Pa > 0
                                      ? args.sigmaMax_Pa / kPhysiologicalSigmaMax_Pa
                                      : 1.0);
    options.skeleton.handLoad_kg = args.handLoad_kg;
    options.skeleton.clavicleMinInertia_kgm2 = args.clavicleMinInertia_kgm2;
    PassiveStabilizerParameters& passive = options.skeleton.passive;
    const double ghCapsuleDamping_Nmsprad = passive.glenohumeral.damping_Nmsprad;
    passive = passive.withDampingScaledBy(args.dampingScale);
    if (args.ghCapsuleDampingScale >= 0)
        passive.glenohumeral.damping_Nmsprad =
            args.ghCapsuleDampingScale * ghCapsuleDamping_Nmsprad;
    passive.sternoclavicular.stiffness_Nmprad *= args.girdleCapsuleScale * args.scCapsuleScale;
    // a stiffer spring keeps its damping ratio
    passive.glenohumeralTranslation.stiffness_Npm *= args.ghStiffnessScale;
    passive.glenohumeralTranslation.damping_Nspm *= std::sqrt(args.ghStiffnessScale);
    passive.acromioclavicular.stiffness_Nmprad *= args.girdleCapsuleScale;
    passive.glenohumeral.stiffness_Nmprad *= args.ghCapsuleScale;
    passive.sternoclavicular.neutralZone_rad = args.girdleNeutralZone_deg * M_PI / 180;
    passive.acromioclavicular.neutralZone_rad = args.girdleNeutralZone_deg * M_PI / 180;
    passive.glenohumeral.neutralZone_rad = args.ghNeutralZone_deg * M_PI / 180;
    if (args.ghBall)
        options.skeleton.glenohumeralJoint = GlenohumeralJointType::Ball;
    std::vector<std::string> omittedStandIns = args.surfaceGirdle;
    if (omittedStandIns == std::vector<std::string>{"all"}) {
        omittedStandIns.clear();
        for (const auto& r : getDefaultGirdleSheetsReplacing())
            omittedStandIns.push_back(r.first);
    }
    if (!omittedStandIns.empty() || !args.extraMuscles.empty()) {
        options.muscleNames = getDefaultCuffAndDeltoidMuscleNames();
        options.muscleNames.insert(options.muscleNames.end(), args.extraMuscles.begin(),
                                   args.extraMuscles.end());
        try {
            const std::vector<std::string> sheets = getDefaultGirdleSheetsFor(omittedStandIns);
            options.muscleNames.insert(options.muscleNames.end(), sheets.begin(), sheets.end());
        } catch (const Error& e) {
            throw Error(std::string("--surface-girdle: ") + e.what());
        }
    }
    auto model = FullShoulderModel::makeDefault(options);
    // line-muscle stand-ins of the scapulothoracic muscles
    std::unique_ptr<LineMuscleActuatorModel> lines;
    if (args.girdleLines || args.lineMuscles)
        lines = std::make_unique<LineMuscleActuatorModel>(model->getMatterSubsystem(),
                                                          model->updSkeleton().updForceSubsystem());
    if (args.lineMuscles) {
        const ShoulderModelDescription& description = model->getDescription();
        const std::vector<MuscleSegmentDefinition> definitions =
            MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), description);
        for (const GeneratedMuscle& g :
             loadDefaultMuscles(description, withDefaultMuscleNames({}, options.muscleNames))) {
            LineMuscle m;
            m.name = g.name;
            m.originBody = model->getBodyIndex(g.originBone);
            m.p_AO_m = toVec3(description.getBone(g.originBone).X_TB.inverse() *
                              Eigen::Vector3d(g.originCurve_G.rowwise().mean()));
            m.insertionBody = model->getBodyIndex(g.insertionBone);
            m.p_BI_m = toVec3(description.getBone(g.insertionBone).X_TB.inverse() *
                              Eigen::Vector3d(g.insertionCurve_G.rowwise().mean()));
            for (const MuscleSegmentDefinition& d : definitions)
                if (d.name == g.name)
                    m.maxForce_N = d.pcsa_m2 * (args.sigmaMax_Pa > 0 ? args.sigmaMax_Pa
                                                                     : kPhysiologicalSigmaMax_Pa);
            lines->addMuscle(m);
        }
    }
    if (args.girdleLines)
        addDefaultGirdleStandIns(*model, *lines, args.girdleLinesPerMuscle, lineStrengthScale,
                                 omittedStandIns);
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
    if (args.settlePassive_s > 0) {
        t0 = std::chrono::steady_clock::now();
        const ControlRunResult r =
            runAtConstantExcitation(*model, lines.get(), state, 0, args.settlePassive_s, {}, args);
        if (!r.completed)
            throw Error("the passive settling run stopped: " + r.stopReason);
        std::cout << "settled passively for " << args.settlePassive_s << " s in " << seconds(t0)
                  << " s of wall time\n";
        report("settled");
    } else if (args.settle) {
        t0 = std::chrono::steady_clock::now();
        StaticEquilibriumSolver::Options so;
        so.settleTime_s = args.settleTime_s;
        so.tolerance = args.settleTolerance;
        const StaticEquilibriumSolver::Result r = model->settle(state, so);
        std::cout << "settled in " << seconds(t0) << " s, " << r.iterations
                  << " iterations, residual " << r.initialResidualNorm << " -> " << r.residualNorm
                  << "\n";
        report("settled");
    }
    if (args.lockGirdle) {
        for (const char* bone : {"clavicle", "scapula"})
            model->getMatterSubsystem().getMobilizedBody(model->getBodyIndex(bone)).lock(state);
        model->getSystem().realize(state, SimTK::Stage::Acceleration);
        report("girdle locked");
    }
    // targets: EM, EL rotated about the scapular-plane normal through the GH centre (ground, at
    // the settled state); scapula landmarks held where they are (weight scapulaWeight)
    const SimTK::SimbodyMatterSubsystem& matter = model->getMatterSubsystem();
    const SimTK::MobilizedBody& humerus = matter.getMobilizedBody(model->getBodyIndex("humerus"));
    const SimTK::MobilizedBody& scapula = matter.getMobilizedBody(model->getBodyIndex("scapula"));
    const FullShoulderScapularPlane plane = calcFullShoulderScapularPlane(*model, state);
    const Eigen::Vector3d c = plane.centre_G_m;
    const Eigen::Vector3d axis = plane.axis_G;
    MinimumJerkAngle angle;
    angle.amplitude_rad = args.angle_deg * M_PI / 180;
    angle.duration_s = args.duration_s;
    // the motion starts after the settling run, if any
    const double start_s = state.getTime();
    angle.start_s = start_s + args.hold_s;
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
    if (!args.trial.empty()) {
        std::string path = args.trial;
        if (!std::filesystem::exists(path) && path.find('/') == std::string::npos &&
            std::filesystem::path(path).extension() != ".trc")
            path = SHELLMUSCLE_SHARED_DATA_DIR "/thoracoscapular-seth2019/markers/" + path + ".trc";
        FullShoulderTrialOptions to;
        to.start_s = args.trialStart_s;
        to.end_s = args.trialEnd_s;
        to.cutoff_Hz = args.trialCutoff_Hz;
        to.modelStart_s = angle.start_s;
        to.scapulaWeight = args.scapulaWeight;
        to.placement = args.trialMarkers ? TrialPlacement::Markers : TrialPlacement::SubjectMotion;
        const FullShoulderTrial trial = makeFullShoulderTrial(*model, state, path, to);
        std::cout << "trial " << path << ": " << trial.duration_s << " s from " << args.trialStart_s
                  << " s, elevation " << trial.startElevation_deg << " -> at most "
                  << trial.maxElevation_deg << " deg, scapula turns by up to "
                  << trial.maxScapulaRotation_deg << " deg, thorax registration residual at most "
                  << 1e3 * trial.worstThoraxResidual_m << " mm"
                  << (trial.mirrored ? ", mirrored" : "") << "; girdle fit: scapula targets within "
                  << 1e3 * trial.worstScapulaFit_m
                  << " mm of the subject's motion, contact distances change by at most "
                  << 1e3 * trial.worstContactDistanceChange_m << " mm"
                  << "\n";
        targets = trial.targets;
    } else if (args.clavicleRhythm) {
        // The clavicle turns about SC, the scapula rides on it (AC and the coracoclavicular
        // ligaments as at rest), the humerus keeps its centre on the scapula and turns by the
        // whole elevation about the plane's normal. Shares of the humerothoracic elevation from
        // the bone-pin means of Ludewig et al. 2009 (J Bone Joint Surg Am 91:378) in the
        // scapular plane between 30 and 120 deg: SC retraction 11.7, elevation 5.4 and posterior
        // axial rotation 22.4 deg over those 90 deg.
        const double kRetraction = 11.7 / 90, kElevation = 5.4 / 90, kPosteriorRotation = 22.4 / 90;
        const Eigen::Vector3d sc = model->findLandmarkLocationInGround(state, "clavicle", "SC");
        const Eigen::Vector3d acC = model->findLandmarkLocationInGround(state, "clavicle", "AC");
        const Eigen::Vector3d z_c = (acC - sc).normalized();
        const Eigen::Vector3d x_c =
            (Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(z_c) * z_c).normalized();
        const Eigen::Vector3d y_T = Eigen::Vector3d::UnitY();
        // signs: retraction moves AC backwards, elevation moves it up, posterior rotation turns
        // the clavicle's front upwards
        const double sRetraction = y_T.cross(acC - sc).x() > 0 ? -1 : 1;
        const double sElevation = x_c.cross(acC - sc).y() > 0 ? 1 : -1;
        const double sRotation = z_c.cross(x_c).y() > 0 ? 1 : -1;
        auto clavicleRotation = [=](double th) {
            return Eigen::Matrix3d(Eigen::AngleAxisd(sRetraction * kRetraction * th, y_T) *
                                   Eigen::AngleAxisd(sElevation * kElevation * th, x_c) *
                                   Eigen::AngleAxisd(sRotation * kPosteriorRotation * th, z_c));
        };
        auto makeGirdleTarget = [&](Eigen::Vector3d onScapula, Eigen::Vector3d fromCentre) {
            const auto position = [=](double t) {
                double th, thd, thdd;
                angle.calc(t, th, thd, thdd);
                return Eigen::Vector3d(sc + clavicleRotation(th) * (onScapula - sc) +
                                       Eigen::AngleAxisd(th, axis) * fromCentre);
            };
            return std::make_shared<FunctionTargetTrajectory>(
                [=](double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) {
                    const double h = 1e-4;
                    p = position(t);
                    const Eigen::Vector3d pp = position(t + h), pm = position(t - h);
                    v = (pp - pm) / (2 * h);
                    a = (pp - 2 * p + pm) / (h * h);
                });
        };
        for (const char* name : {"EM", "EL"}) {
            const Eigen::Vector3d p = model->findLandmarkLocationInGround(state, "humerus", name);
            targets.push_back({Landmark{name, humerus.getMobilizedBodyIndex(),
                                        model->getLandmarkStation("humerus", name)},
                               makeGirdleTarget(c, p - c), 1.0});
        }
        if (args.scapulaWeight > 0)
            for (const char* name : {"AA", "TS", "AI"}) {
                const Eigen::Vector3d p =
                    model->findLandmarkLocationInGround(state, "scapula", name);
                targets.push_back({Landmark{name, scapula.getMobilizedBodyIndex(),
                                            model->getLandmarkStation("scapula", name)},
                                   makeGirdleTarget(p, Eigen::Vector3d::Zero()),
                                   args.scapulaWeight});
            }
    } else if (args.scapulaGlide) {
        FullShoulderElevationOptions eo;
        eo.angle_rad = angle.amplitude_rad;
        eo.duration_s = angle.duration_s;
        eo.start_s = angle.start_s;
        eo.scapulaShare = rs;
        eo.scapulaWeight = args.scapulaWeight;
        const FullShoulderElevation elevation = makeFullShoulderElevation(*model, state, eo);
        const ScapulaGlide& glide = *elevation.glide;
        std::cout << "scapula glide over " << rs * args.angle_deg
                  << " deg of upward rotation: tilt " << glide.getFinalTilt_rad() * 180 / M_PI
                  << " deg, rotation " << glide.getFinalRotation_rad() * 180 / M_PI
                  << " deg at the end; contact distances change by at most "
                  << 1e3 * glide.getWorstDistanceChange_m() << " mm (in the scapular plane alone "
                  << 1e3 * glide.getWorstPlaneDistanceChange_m() << " mm); polynomial fit within "
                  << glide.getWorstFitError_rad() * 180 / M_PI << " deg\n";
        targets = elevation.targets;
    } else {
        for (const char* name : {"EM", "EL"}) {
            const Eigen::Vector3d p = model->findLandmarkLocationInGround(state, "humerus", name);
            targets.push_back({Landmark{name, humerus.getMobilizedBodyIndex(),
                                        model->getLandmarkStation("humerus", name)},
                               makeTarget(ac, {{c - ac, rs}, {p - c, 1.0}}), 1.0});
        }
        if (args.scapulaWeight > 0)
            for (const char* name : {"AA", "TS", "AI"}) {
                const Eigen::Vector3d p =
                    model->findLandmarkLocationInGround(state, "scapula", name);
                targets.push_back({Landmark{name, scapula.getMobilizedBodyIndex(),
                                            model->getLandmarkStation("scapula", name)},
                                   makeTarget(ac, {{p - ac, rs}}), args.scapulaWeight});
            }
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
        t0 = std::chrono::steady_clock::now();
        const ControlRunResult r = runAtConstantExcitation(
            *model, lines.get(), state, args.excitation, args.end_s, recorded, args);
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
    std::unique_ptr<ShellMuscleActuatorModel> shells;
    std::vector<const ActuatorModel*> parts;
    if (model->getMuscles().getNumMuscles() > 0) {
        shells = std::make_unique<ShellMuscleActuatorModel>(model->getMuscles(), ao);
        parts.push_back(shells.get());
    }
    if (lines)
        parts.push_back(lines.get());
    CompositeActuatorModel actuators(parts);
    InverseController::Options co;
    co.integratorAccuracy = args.accuracy;
    co.integrator = integratorMethod(args);
    co.rate_Hz = args.rate_Hz;
    co.smoothness = args.smoothness;
    co.naturalFrequency_radps = args.pdFrequency_radps;
    co.regularization = args.regularization;
    co.lookAhead_s = args.lookAhead_s;
    co.prediction = args.instantaneous ? InverseController::Prediction::Instantaneous
                                       : InverseController::Prediction::ImplicitStep;
    co.warn = [](const std::string& m) { std::cerr << "  " << m << "\n"; };
    co.maxWarnings = 5;
    co.bodyNames = model->getBodyNames();
    const auto runStart = std::chrono::steady_clock::now();
    const FullShoulderOutputs outputs(*model);
    co.extraColumnNames = outputs.getColumnNames();
    co.observeStep = [&](const SimTK::State& st, TrackingStep& step) {
        if (args.ghBall) {
            SimTK::State realized = st;
            model->getSystem().realize(realized, SimTK::Stage::Acceleration);
            step.extraValues = outputs.calc(realized);
        } else {
            step.extraValues = outputs.calc(st);
        }
        // the Ball's joint force is a reaction (Acceleration stage): only then a realized copy
        GlenohumeralForce gh;
        if (args.ghBall) {
            SimTK::State realized = st;
            model->getSystem().realize(realized, SimTK::Stage::Acceleration);
            gh = model->calcGlenohumeralForce(realized);
        } else {
            gh = model->calcGlenohumeralForce(st);
        }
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
    if (args.diagnose) {
        double at_s = angle.start_s + 0.21 * angle.duration_s;
        if (args.diagnoseAfter_s > 0) {
            at_s = angle.start_s + args.diagnoseAfter_s;
            controller.initializeActivations(state);
            const ControlRunResult r = controller.run(state, at_s);
            std::cout << "tracked to " << at_s << " s: " << r.saturatedSteps
                      << " saturated steps\n";
        }
        diagnose(controller, actuators, targets, state, at_s, 1 / args.rate_Hz);
        return 0;
    }
    t0 = std::chrono::steady_clock::now();
    controller.initializeActivations(state);
    std::cout << "initial activations in " << seconds(t0) << " s\n";
    const ControlRunResult r = controller.run(state, start_s + args.end_s);
    std::cout << "run: completed " << r.completed << " " << r.stopReason << "; steps " << r.steps
              << ", saturated " << r.saturatedSteps << ", wall " << r.wallTime_s << " s (Ipopt "
              << r.solveWallTime_s << ", integrator " << r.integratorWallTime_s << ", interval "
              << r.intervalWallTime_s << "), integrator steps " << r.integratorSteps << " (at most "
              << r.maxIntegratorStepsPerInterval << " in one interval)\n";
    if (model->getMuscles().getNumMuscles() > 0) {
        // the muscles' work since the model was built (settling included), over all muscles
        const ShellMuscleStepStatistics m = model->getMuscles().getStepStatistics();
        std::cout << "muscle steps " << m.steps << ": " << m.assemblies << " assemblies, "
                  << m.factorizations << " factorisations, " << m.substeps
                  << " taken again in sub-steps; prepare " << m.prepareWall_s << " s, finish "
                  << m.finishWall_s << " s (assembly " << m.assemblyWall_s << ", factorisation "
                  << m.factorizationWall_s << ", solves " << m.solveWall_s << ")\n";
    }
    for (size_t l = 0; l < targets.size(); ++l)
        std::cout << "  " << targets[l].landmark.name << " RMSE " << 1e3 * r.log.calcRmsError_m(l)
                  << " mm\n";
    report("end");
    if (!args.csv.empty()) {
        // a run stopped early is written under its own name, never as a complete one
        const std::string path =
            r.completed
                ? args.csv
                : std::filesystem::path(args.csv).replace_extension("").string() + "_partial.csv";
        r.log.writeCsv(path);
        std::cout << "wrote " << path << "\n";
    }
    return r.completed ? 0 : 2;
}
}  // namespace

int main(int argc, char** argv) {
    return examples::runProgram<Arguments>(argc, argv, "shoulder", "full shoulder prototype",
                                           addFlags, run);
}
