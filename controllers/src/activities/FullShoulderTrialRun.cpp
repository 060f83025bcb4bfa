#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/bodies/skeleton/MuscleSceneVtpWriter.h>
#include <shellmuscle/bodies/skeleton/SurfaceMuscles.h>
#include <shellmuscle/controllers/activities/FullShoulderOutputs.h>
#include <shellmuscle/controllers/activities/FullShoulderTrialRun.h>
#include <shellmuscle/controllers/actuators/CompositeActuatorModel.h>
#include <shellmuscle/controllers/actuators/GirdleStandIns.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/forward/ForwardController.h>
#include <shellmuscle/controllers/loop/StateCheck.h>
#include <shellmuscle/controllers/motion/TrcFile.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

namespace shellmuscle {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

FullShoulderTrialRun runFullShoulderTrial(const FullShoulderTrialRunOptions& options) {
    const std::string where = "full-shoulder trial '" + options.trcPath + "': ";
    if (!(options.sigmaMax_Pa > 0) || !std::isfinite(options.sigmaMax_Pa))
        throw Error(where + "sigmaMax_Pa must be finite and > 0");
    if (!(options.handLoad_kg >= 0) || !std::isfinite(options.handLoad_kg))
        throw Error(where + "the hand load must be finite and >= 0 kg");
    if (!(options.dampingScale >= 0) || !std::isfinite(options.dampingScale))
        throw Error(where + "the damping scale must be finite and >= 0");
    if (!(options.settle_s >= 0) || !(options.hold_s >= 0) || !std::isfinite(options.settle_s) ||
        !std::isfinite(options.hold_s))
        throw Error(where + "the settling and hold times must be finite and >= 0 s");
    if (!(options.girdleNeutralZone_deg >= 0 && options.girdleNeutralZone_deg < 180))
        throw Error(where + "the girdle's neutral zone must be in [0, 180) deg");
    if (!(options.girdleCapsuleScale > 0) || !std::isfinite(options.girdleCapsuleScale))
        throw Error(where + "the girdle capsules' stiffness scale must be finite and > 0");
    if (!(options.sternoclavicularCapsuleScale > 0) ||
        !std::isfinite(options.sternoclavicularCapsuleScale))
        throw Error(where + "the SC capsule's stiffness scale must be finite and > 0");
    if (options.vtpFrames < 0)
        throw Error(where + "the number of .vtp frames must be >= 0");
    checkMuscleStepOptions(options.muscleStep, where);
    // the trial is read before the model is built: a bad file costs nothing
    MarkerTrajectories markers = readTrcFile(options.trcPath);

    FullShoulderTrialRun out;
    const auto buildStart = std::chrono::steady_clock::now();
    FullShoulderOptions mo;
    mo.physiologicalStrength = true;
    mo.sigmaMax_Pa = options.sigmaMax_Pa;
    mo.skeleton.handLoad_kg = options.handLoad_kg;
    mo.step = options.muscleStep;
    mo.skeleton.passive = mo.skeleton.passive.withDampingScaledBy(options.dampingScale);
    mo.skeleton.passive.sternoclavicular.stiffness_Nmprad *=
        options.girdleCapsuleScale * options.sternoclavicularCapsuleScale;
    mo.skeleton.passive.acromioclavicular.stiffness_Nmprad *= options.girdleCapsuleScale;
    mo.skeleton.passive.sternoclavicular.neutralZone_rad =
        options.girdleNeutralZone_deg * M_PI / 180;
    mo.skeleton.passive.acromioclavicular.neutralZone_rad =
        options.girdleNeutralZone_deg * M_PI / 180;
    if (!options.standInsAsSheets.empty()) {
        mo.muscleNames = getDefaultCuffAndDeltoidMuscleNames();
        const std::vector<std::string> sheets = getDefaultGirdleSheetsFor(options.standInsAsSheets);
        mo.muscleNames.insert(mo.muscleNames.end(), sheets.begin(), sheets.end());
    }
    std::unique_ptr<FullShoulderModel> model =
        options.makeModel ? options.makeModel(mo) : FullShoulderModel::makeDefault(mo);
    if (!model)
        throw Error(where + "the model builder returned no model");
    out.notes = model->getNotes();
    LineMuscleActuatorModel lines(model->getMatterSubsystem(),
                                  model->updSkeleton().updForceSubsystem());
    const double lineScale = options.sigmaMax_Pa / kPhysiologicalSigmaMax_Pa;
    if (options.addGirdleLines)
        options.addGirdleLines(*model, lines, lineScale);
    else {
        std::vector<std::string> omitted = options.standInsAsSheets;
        omitted.insert(omitted.end(), options.omittedStandIns.begin(),
                       options.omittedStandIns.end());
        addDefaultGirdleStandIns(*model, lines, 1, lineScale, omitted);
    }
    SimTK::State state = model->initializeState();
    out.buildWall_s = secondsSince(buildStart);

    const auto settleStart = std::chrono::steady_clock::now();
    if (options.settle_s > 0) {
        const ShellMuscleActuatorModel shells(model->getMuscles(),
                                              ShellMuscleActuatorModel::Options());
        const CompositeActuatorModel actuators({&shells, &lines});
        std::vector<std::string> names;
        for (int i = 0; i < actuators.getNumActuators(); ++i)
            names.push_back(actuators.getActuatorName(i));
        const ExcitationTable table(names, Eigen::VectorXd::Zero(1),
                                    Eigen::MatrixXd::Zero(static_cast<int>(names.size()), 1));
        ForwardController settle(model->getSystem(), actuators, table, {}, 100,
                                 options.integratorAccuracy);
        settle.setBodyNames(model->getBodyNames());
        settle.setMaxBodyAngularSpeed(kDefaultMaxBodyAngularSpeed_radps);
        settle.setIntegrator(options.integrator);
        const ControlRunResult r = settle.run(state, options.settle_s);
        if (!r.completed)
            throw Error(where + "the passive settling stopped: " + r.stopReason);
    }
    model->getSystem().realize(state, SimTK::Stage::Velocity);
    out.settleWall_s = secondsSince(settleStart);

    FullShoulderTrialOptions to = options.targets;
    to.modelStart_s = state.getTime() + options.hold_s;
    out.trial = makeFullShoulderTrial(*model, state, std::move(markers), options.trcPath, to);

    ShellMuscleActuatorModel::Options shellOptions;
    shellOptions.activationStep = 2e-3;
    const ShellMuscleActuatorModel shells(model->getMuscles(), shellOptions);
    const CompositeActuatorModel actuators({&shells, &lines});
    const FullShoulderOutputs outputs(*model);
    InverseController::Options co;
    co.integratorAccuracy = options.integratorAccuracy;
    co.integrator = options.integrator;
    co.prediction = InverseController::Prediction::ImplicitStep;
    co.warn = options.warn ? options.warn : [](const std::string&) {};
    co.bodyNames = model->getBodyNames();
    co.extraColumnNames = outputs.getColumnNames();
    co.observeStep = [&outputs](const SimTK::State& s, TrackingStep& step) {
        step.extraValues = outputs.calc(s);
    };
    InverseController controller(model->getSystem(), actuators, out.trial.targets, co);
    controller.initializeActivations(state);
    const double end_s = to.modelStart_s + out.trial.duration_s;

    std::unique_ptr<MuscleSceneVtpWriter> vtp;
    if (!options.outDirectory.empty() && options.vtpFrames > 0) {
        vtp = std::make_unique<MuscleSceneVtpWriter>(model->getMuscles(), options.outDirectory,
                                                     "run", 21, 9);
        for (const char* bone : {"thorax", "clavicle", "scapula", "humerus", "forearm"})
            vtp->addBone(bone, model->getBodyIndex(bone),
                         model->getDescription().getBone(bone).mesh);
        model->getSystem().realize(state, SimTK::Stage::Dynamics);
        vtp->writeFrame(state);
    }
    const int pieces = vtp ? options.vtpFrames : 1;
    const double start_s = state.getTime();
    for (int p = 1; p <= pieces; ++p) {
        const ControlRunResult r = controller.run(state, start_s + (end_s - start_s) * p / pieces);
        if (p == 1)
            out.result = r;
        else
            appendControlRun(out.result, r);
        if (!r.completed)
            break;
        if (vtp) {
            model->getSystem().realize(state, SimTK::Stage::Dynamics);
            vtp->writeFrame(state);
        }
    }
    if (!options.outDirectory.empty()) {
        std::filesystem::create_directories(options.outDirectory);
        // a run stopped early is written under its own name, never as a complete one
        const std::string name = out.result.completed ? "run" : "run_partial";
        out.result.log.writeCsv(options.outDirectory + "/" + name + ".csv");
        out.result.log.writeSto(options.outDirectory + "/" + name + ".sto", name);
        out.files.push_back(name + ".csv");
        out.files.push_back(name + ".sto");
        if (vtp)
            out.files.push_back("run.pvd");
    }
    return out;
}

}  // namespace shellmuscle
