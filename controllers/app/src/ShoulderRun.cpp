#include <shellmuscle/Error.h>
#include <shellmuscle/app/MotMarkers.h>
#include <shellmuscle/app/RunPlots.h>
#include <shellmuscle/app/ShoulderPicture.h>
#include <shellmuscle/app/ShoulderRun.h>
#include <shellmuscle/bodies/forces/GlenohumeralForce.h>
#include <shellmuscle/bodies/opensim/ImportedSurfaceMuscles.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>
#include <shellmuscle/bodies/scenario/ScenarioModel.h>
#include <shellmuscle/bodies/skeleton/MuscleSceneVtpWriter.h>
#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>
#include <shellmuscle/controllers/activities/ActivityTargets.h>
#include <shellmuscle/controllers/activities/FullShoulderOutputs.h>
#include <shellmuscle/controllers/activities/FullShoulderTrialRun.h>
#include <shellmuscle/controllers/activities/IsbJointAngles.h>
#include <shellmuscle/controllers/actuators/ShellMuscleActuatorModel.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/controllers/motion/TrcFile.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace shellmuscle::app {

namespace {

const char* const kBones[] = {"thorax", "clavicle", "scapula", "humerus", "forearm"};

std::string lowerExtension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e;
}

void validate(const RunOptions& o) {
    if (!(o.handLoad_kg >= 0))
        throw Error("--hand-load-kg must be >= 0 kg (got " + std::to_string(o.handLoad_kg) + ")");
    if (!(o.duration_s >= 0))
        throw Error("--duration must be >= 0 s (got " + std::to_string(o.duration_s) + ")");
    if (!(o.amplitude > 0 && o.amplitude <= 1.5))
        throw Error("--amplitude must be in (0, 1.5] (got " + std::to_string(o.amplitude) + ")");
    if (o.threads < 1)
        throw Error("--threads must be >= 1 (got " + std::to_string(o.threads) + ")");
    if (!(o.controlRate_Hz >= 10 && o.controlRate_Hz <= 1000))
        throw Error("--control-rate must be in [10, 1000] Hz (got " +
                    std::to_string(o.controlRate_Hz) + ")");
    if (o.vtpFrames < 0 || o.pictures < 0)
        throw Error("--vtp-frames and --pictures must be >= 0");
    if (std::isnan(o.nanTargetAfter_s) || std::isinf(o.nanTargetAfter_s))
        throw Error("--nan-target-after must be a finite time (s)");
    if (o.model != "default") {
        if (!std::filesystem::exists(o.model))
            throw Error("--model " + o.model +
                        ": no such file (use 'default' or an OpenSim .osim file)");
        if (lowerExtension(o.model) != ".osim")
            throw Error("--model " + o.model + ": expected 'default' or an .osim file");
        if (!o.scenario.isHealthy())
            throw Error("--model " + o.model +
                        ": scenarios run on the default model (its muscle roles and cache)");
    }
}

// A target that turns NaN after a given time, to see the control loop's numerical guard stop a
// run (RunOptions::nanTargetAfter_s).
class NanAfterTarget : public TargetTrajectory {
public:
    NanAfterTarget(std::shared_ptr<const TargetTrajectory> target, double after_s)
        : m_target(std::move(target)), m_after_s(after_s) {}
    void calcTarget(double time_s, Eigen::Vector3d& p_G_m, Eigen::Vector3d& v_G_mps,
                    Eigen::Vector3d& a_G_mps2) const override {
        m_target->calcTarget(time_s, p_G_m, v_G_mps, a_G_mps2);
        if (time_s > m_after_s)
            p_G_m.setConstant(std::nan(""));
    }

private:
    std::shared_ptr<const TargetTrajectory> m_target;
    double m_after_s;
};

// The per-step values of makeRunColumnNames at a state (realized to Dynamics).
class StepColumns {
public:
    explicit StepColumns(const ReducedShoulderModel& model)
        : m_model(model), m_left(isLeftShoulder(model)) {
        const ShoulderModelDescription& d = model.getDescription();
        m_glenoid = d.glenoid;
        const Eigen::Isometry3d X_GSc = d.getBone(bone::kScapula).X_TB;
        m_p_ScSocket = X_GSc.inverse() * model.getGlenohumeralCentre_G_m();
    }

    Eigen::VectorXd calc(const SimTK::State& state) const {
        const SimTK::MultibodySystem& system = m_model.getSystem();
        const SimTK::SimbodyMatterSubsystem& matter = m_model.getMatterSubsystem();
        const ShellMuscleSubsystem& muscles = m_model.getMuscles();
        system.realize(state, SimTK::Stage::Acceleration);
        SimTK::Vector_<SimTK::SpatialVec> reactions;
        matter.calcMobilizerReactionForces(state, reactions);
        // the ball's reaction: the force of the scapula on the humerus at the head centre
        const SimTK::MobilizedBodyIndex humerus = m_model.getHumerusIndex();
        const SimTK::MobilizedBodyIndex scapula = m_model.getBodyIndex(bone::kScapula);
        const SimTK::Transform& X_GSc = matter.getMobilizedBody(scapula).getBodyTransform(state);
        const SimTK::Transform& X_GH = matter.getMobilizedBody(humerus).getBodyTransform(state);
        const SimTK::Vec3 p_GHead = X_GH * toVec3(m_model.getDescription().humeralHead.p_HCentre_m);
        const GlenohumeralForce gh =
            calcGlenohumeralForceInGlenoid(toEigen(~X_GSc.R() * reactions[humerus][1]),
                                           toEigen(~X_GSc * p_GHead), m_p_ScSocket, m_glenoid);
        Eigen::Matrix3d R_TH = toEigen(X_GH.R());
        Eigen::Matrix3d R_TSc = toEigen(X_GSc.R());
        if (m_left) {
            R_TH = mirrorToRightShoulder(R_TH);
            R_TSc = mirrorToRightShoulder(R_TSc);
        }
        const HumerothoracicAngles ht = calcHumerothoracicAngles(R_TH);
        const ScapulothoracicAngles st = calcScapulothoracicAngles(R_TSc);
        std::vector<double> v;
        appendShoulderJointValues(gh, ht, st, v);
        for (int m = 0; m < muscles.getNumMuscles(); ++m)
            v.push_back(muscles.getInsertionLoad(state, m).force_G_N.norm());
        return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    }

private:
    const ReducedShoulderModel& m_model;
    bool m_left;
    GlenoidDescription m_glenoid;
    Eigen::Vector3d m_p_ScSocket;
};

ShoulderScene captureScene(const ReducedShoulderModel& model, const MuscleSceneVtpWriter& writer,
                           const SimTK::State& state) {
    ShoulderScene scene;
    scene.time_s = state.getTime();
    const SimTK::SimbodyMatterSubsystem& matter = model.getMatterSubsystem();
    for (const char* b : kBones) {
        TriangleMesh mesh = model.getDescription().getBone(b).mesh;
        const SimTK::Transform& X =
            matter.getMobilizedBody(model.getBodyIndex(b)).getBodyTransform(state);
        const Eigen::Matrix3d R = toEigen(X.R());
        const Eigen::Vector3d p = toEigen(X.p());
        mesh.vertices_m = (R * mesh.vertices_m).colwise() + p;
        scene.bones.push_back(std::move(mesh));
    }
    const ShellMuscleSubsystem& muscles = model.getMuscles();
    for (int m = 0; m < muscles.getNumMuscles(); ++m) {
        std::vector<std::pair<std::string, Eigen::VectorXd>> fields;
        scene.muscles.push_back(writer.calcMuscleMesh(state, m, fields));
        Eigen::VectorXd value = Eigen::VectorXd::Zero(scene.muscles.back().getNumVertices());
        for (const auto& f : fields)
            if (f.first == "activation")
                value = f.second;
        scene.muscleValues.push_back(value);
        scene.muscleNames.push_back(muscles.getMuscle(m).getName());
    }
    return scene;
}

// the OpenSim model whose coordinates a .mot input holds
std::string findMotionModel(const RunOptions& o) {
    std::string osim = o.motionModel;
    if (osim.empty() && lowerExtension(o.model) == ".osim")
        osim = o.model;
    if (osim.empty())
        throw Error(o.input +
                    ": a .mot holds an OpenSim model's coordinates; name that model with "
                    "--motion-model FILE.osim");
    if (!std::filesystem::exists(osim))
        throw Error("--motion-model " + osim + ": no such file");
    return osim;
}

// what the run follows: targets, duration, the initial humerus rotation, notes
struct RunTargets {
    std::vector<LandmarkTarget> targets;
    double duration_s = 0;
    Eigen::Matrix3d R_initial = Eigen::Matrix3d::Identity();
    std::vector<std::string> notes;
};

RunTargets makeTargets(const RunOptions& o, const ReducedShoulderModel& model) {
    RunTargets out;
    const std::string ext = lowerExtension(o.input);
    if (ext == ".trc" || ext == ".mot") {
        if (!std::filesystem::exists(o.input))
            throw Error(o.input + ": no such file");
        MarkerAbductionOptions mo;
        mo.start_s = o.trialStart_s;
        mo.end_s = o.duration_s > 0 ? o.trialStart_s + o.duration_s : 1e300;
        // the reduced model's thorax is ground: the humerus is followed relative to the
        // subject's thorax of each frame
        mo.thoraxPerFrame = true;
        MarkerAbduction trial;
        if (ext == ".trc") {
            trial = makeMarkerAbduction(model, o.input, mo);
        } else {
            const OpenSimModel opensim = readOpenSimModel(findMotionModel(o));
            const MarkerTrajectories markers =
                calcMotMarkerTrajectories(opensim, readMotFile(o.input), &out.notes);
            // a rigid humerus of the model's own geometry follows the subject's orientation
            mo.modelLandmarks = true;
            trial = makeMarkerAbduction(model, markers, o.input, mo);
        }
        std::ostringstream note;
        note << o.input << ": thorax registration RMS " << 1e3 * trial.registration.rmsResidual_m
             << " mm, scale " << trial.scale << ", elevation " << trial.startElevation_deg
             << " -> max " << trial.maxElevation_deg << " deg; the girdle is welded, so the "
             << "humerus landmarks are taken about the subject's GH centre";
        out.notes.push_back(note.str());
        out.targets = trial.targets;
        out.duration_s = trial.duration_s;
        out.R_initial = trial.R_initial;
        return out;
    }
    const ShoulderActivityDefinition& d = findBuiltInActivity(o.input);
    const ShoulderActivity activity(d, o.duration_s > 0 ? o.duration_s : d.defaultDuration_s,
                                    o.amplitude);
    out.targets = makeActivityTargets(model, activity, &out.notes);
    out.duration_s = activity.getDuration_s();
    return out;
}

void writeSummary(const RunSummary& s, const std::string& path) {
    nlohmann::json j;
    j["input"] = s.input;
    j["model"] = s.model;
    j["scenario"] = s.scenario;
    j["completed"] = s.completed;
    j["stop_reason"] = s.stopReason;
    j["steps"] = s.steps;
    j["saturated_steps"] = s.saturatedSteps;
    j["failed_steps"] = s.failedSteps;
    for (size_t l = 0; l < s.landmarks.size(); ++l) {
        j["rmse_mm"][s.landmarks[l]] = s.rmse_mm[l];
        j["max_error_mm"][s.landmarks[l]] = s.maxError_mm[l];
    }
    for (size_t m = 0; m < s.muscles.size(); ++m)
        j["peak_activation"][s.muscles[m]] = s.peakActivation[m];
    j["gh_force_peak_N"] = s.peakGhForce_N;
    j["gh_force_mean_N"] = s.meanGhForce_N;
    j["simulated_s"] = s.simulated_s;
    j["wall_s"] = s.wall_s;
    j["build_wall_s"] = s.buildWall_s;
    j["real_time_factor"] = s.realTimeFactor;
    j["integrator_steps"] = s.integratorSteps;
    j["max_integrator_steps_per_interval"] = s.maxIntegratorStepsPerInterval;
    j["notes"] = s.notes;
    j["files"] = s.files;
    std::ofstream out(path);
    out << j.dump(2) << "\n";
    if (!out)
        throw Error(path + ": cannot write the summary");
}

// The reduced shoulder of an imported OpenSim model with its cuff and deltoid paths generated as
// surface muscles (cached like the verification's thoracoscapular muscles); the muscles touch
// the closed offset surfaces they were generated on, as the open meshes give no signed distance.
std::unique_ptr<ReducedShoulderModel> makeImportedModel(const std::string& osim,
                                                        ReducedShoulderOptions options,
                                                        std::vector<std::string>& notes) {
    OpenSimShoulderImportOptions importOptions;
    // the generation's rest pose: the arm at 0 degrees of elevation (TSM's default is 18)
    importOptions.coordinateOverrides["shoulder_elv"] = 0.0;
    const ImportedSurfaceMuscles imported =
        loadImportedSurfaceMuscles(osim, importOptions, getThoracoscapularCuffAndDeltoidPaths(),
                                   DefaultMuscleOptions{}, "thoracoscapular");
    for (const ImportedSurfaceMuscles::Failure& f : imported.failures)
        notes.push_back(osim + ": path " + f.path + " not used (" + f.stage + ": " + f.message +
                        ")");
    if (imported.muscles.empty())
        throw Error("--model " + osim +
                    ": none of the rotator cuff and deltoid paths of the thoracoscapular models "
                    "could be made into surface muscles (see 'shellmuscle info " +
                    osim + "')");
    for (const auto& [bone, surface] : imported.getMuscleContactSurfaces())
        options.contactSurfaces[bone] = surface;
    return std::make_unique<ReducedShoulderModel>(imported.model, imported.muscles,
                                                  imported.getDefinitions(), options);
}

// The summary's figures of a controlled run that ended at simulated_s.
void summarizeRun(const ControlRunResult& r, double simulated_s, RunSummary& summary) {
    const TrackingLog& log = r.log;
    summary.completed = r.completed;
    summary.stopReason = r.stopReason;
    summary.steps = static_cast<int>(log.getSteps().size());
    summary.saturatedSteps = r.saturatedSteps;
    summary.failedSteps = r.solverFailedSteps;
    summary.simulated_s = simulated_s;
    summary.wall_s = r.wallTime_s;
    summary.realTimeFactor = r.wallTime_s > 0 ? summary.simulated_s / r.wallTime_s : 0;
    summary.integratorSteps = r.integratorSteps;
    summary.maxIntegratorStepsPerInterval = r.maxIntegratorStepsPerInterval;
    summary.landmarks = log.getLandmarkNames();
    for (size_t l = 0; l < summary.landmarks.size(); ++l) {
        summary.rmse_mm.push_back(1e3 * log.calcRmsError_m(static_cast<int>(l)));
        double maxError = 0;
        for (size_t k = 0; k < log.getSteps().size(); ++k) {
            const double e = log.calcError_m(k, static_cast<int>(l));
            if (std::isfinite(e))
                maxError = std::max(maxError, e);
        }
        summary.maxError_mm.push_back(1e3 * maxError);
    }
    summary.peakActivation.assign(summary.muscles.size(), 0.0);
    double ghSum = 0;
    for (const TrackingStep& s : log.getSteps()) {
        for (Eigen::Index m = 0; m < s.activations.size(); ++m)
            summary.peakActivation[m] = std::max(summary.peakActivation[m], s.activations[m]);
        if (s.extraValues.size() > 0) {
            summary.peakGhForce_N = std::max(summary.peakGhForce_N, s.extraValues[0]);
            ghSum += s.extraValues[0];
        }
    }
    summary.meanGhForce_N = log.getSteps().empty() ? 0 : ghSum / log.getSteps().size();
}

// one line per kind of change, then the scenario's own notes
std::vector<std::string> describeScenarioChanges(const ScenarioModel& m) {
    std::vector<std::string> out;
    auto list = [&out, &m](const char* what, const std::vector<std::string>& names) {
        if (names.empty())
            return;
        std::string line = "scenario " + m.scenarioName + ": " + what + ":";
        for (const std::string& n : names)
            line += " " + n;
        out.push_back(line);
    };
    list("paralysed", m.paralysedMuscles);
    list("removed (torn)", m.removedMuscles);
    list("transferred", m.transferredMuscles);
    list("regenerated", m.regeneratedMuscles);
    if (m.reverseArthroplasty) {
        std::ostringstream line;
        line << "scenario " << m.scenarioName << ": reverse arthroplasty, centre of rotation moved "
             << 1e3 * m.centreShift_T_m.norm() << " mm, humerus " << 1e3 * m.humerusShift_T_m.norm()
             << " mm";
        out.push_back(line.str());
    }
    out.insert(out.end(), m.notes.begin(), m.notes.end());
    return out;
}

}  // namespace

std::vector<std::string> makeRunColumnNames(const std::vector<std::string>& muscles) {
    std::vector<std::string> c = getShoulderJointColumnNames();
    for (const std::string& m : muscles)
        c.push_back("force_" + m + "_N");
    return c;
}

namespace {

// A trial on the default full shoulder (RunOptions::freeGirdle).
RunOutcome runFreeGirdle(const RunOptions& o, const RunCallbacks& callbacks) {
    if (lowerExtension(o.input) != ".trc")
        throw Error("--free-girdle tracks a .trc trial (got '" + o.input + "')");
    if (o.model != "default")
        throw Error(
            "--free-girdle runs on the default model: an imported model's girdle does "
            "not settle yet (docs/results.md, 'Trials on the full shoulder')");
    if (!o.scenario.isHealthy())
        throw Error("--free-girdle: scenarios run on the reduced shoulder");
    if (!o.muscles.empty())
        throw Error("--free-girdle: the muscles are the cuff, deltoid and girdle stand-ins");
    FullShoulderTrialRunOptions ro;
    ro.trcPath = o.input;
    ro.handLoad_kg = o.handLoad_kg;
    ro.targets.start_s = o.trialStart_s;
    if (o.duration_s > 0)
        ro.targets.end_s = o.trialStart_s + o.duration_s;
    ro.outDirectory = o.out;
    ro.vtpFrames = o.out.empty() ? 0 : o.vtpFrames;
    ro.warn = [&callbacks](const std::string& m) {
        if (callbacks.message)
            callbacks.message(m);
    };
    // the model's time: the passive settling, the hold, then the trial's window
    if (callbacks.start)
        callbacks.start(o.duration_s > 0 ? ro.settle_s + ro.hold_s + o.duration_s : 0);
    const FullShoulderTrialRun run = runFullShoulderTrial(ro);
    RunOutcome outcome;
    outcome.control = run.result;
    const ControlRunResult& r = outcome.control;
    RunSummary& summary = outcome.summary;
    summary.input = o.input;
    summary.model = o.model + " (free girdle)";
    summary.scenario = o.scenario.getName();
    summary.notes = run.notes;
    if (o.handLoad_kg > 0)
        summary.notes.push_back("hand load " + std::to_string(o.handLoad_kg) + " kg");
    summary.muscles = r.log.getActuatorNames();
    const double end_s = r.log.getSteps().empty() ? 0 : r.log.getSteps().back().time_s;
    summarizeRun(r, end_s, summary);
    summary.buildWall_s = run.buildWall_s + run.settleWall_s;
    if (callbacks.finish)
        callbacks.finish(end_s, r.saturatedSteps, r.completed);
    if (!o.out.empty()) {
        summary.files = run.files;
        for (const char* ext : {".csv", ".sto"})
            std::filesystem::remove(o.out + (r.completed ? "/run_partial" : "/run") + ext);
        if (o.plots)
            for (const std::string& p : writeRunPlots(r.log, o.out + "/plots"))
                summary.files.push_back("plots/" + p);
        summary.files.push_back("summary.json");
        writeSummary(summary, o.out + "/summary.json");
    }
    return outcome;
}

}  // namespace

RunOutcome runShoulder(const RunOptions& o, const RunCallbacks& callbacks) {
    validate(o);
    auto say = [&callbacks](const std::string& m) {
        if (callbacks.message)
            callbacks.message(m);
    };
    const auto build0 = std::chrono::steady_clock::now();
    // the input is checked before the (long) model build
    const std::string ext = lowerExtension(o.input);
    if (ext != ".trc" && ext != ".mot")
        findBuiltInActivity(o.input);
    else if (!std::filesystem::exists(o.input))
        throw Error(o.input + ": no such file");
    // a malformed or absurd file is an error naming its line now, not after the build
    if (ext == ".trc")
        readTrcFile(o.input);
    if (o.freeGirdle)
        return runFreeGirdle(o, callbacks);
    if (ext == ".mot") {
        readMotFile(o.input);
        readOpenSimModel(findMotionModel(o));
    }

    ReducedShoulderOptions modelOptions;
    modelOptions.muscleNames = o.muscles;
    modelOptions.numThreads = o.threads;
    if (o.physiologicalStrength) {
        modelOptions.physiologicalStrength = true;
        modelOptions.sigmaMax_Pa = kPhysiologicalSigmaMax_Pa;
    }
    std::vector<std::string> scenarioNotes;
    std::unique_ptr<ReducedShoulderModel> model;
    if (o.model != "default") {
        model = makeImportedModel(o.model, modelOptions, scenarioNotes);
    } else if (o.scenario.isHealthy()) {
        model = ReducedShoulderModel::makeDefault(modelOptions);
    } else {
        // --muscles picks the default muscles the scenario starts from (e.g. the pectoralis
        // major's parts for a transfer); the scenario's model then holds exactly its muscles
        DefaultMuscleOptions selected;
        selected.muscleNames = o.muscles;
        const ScenarioModel changed =
            applyScenario(o.scenario, makeDefaultScenarioInputs(selected));
        modelOptions.muscleNames.clear();
        modelOptions.activationScaleTextures = changed.activationScaleTextures;
        modelOptions.optimalFibreStretch = changed.optimalFibreStretch;
        model = std::make_unique<ReducedShoulderModel>(changed.description, changed.muscles,
                                                       changed.definitions, modelOptions);
        scenarioNotes = describeScenarioChanges(changed);
    }
    if (o.handLoad_kg > 0) {
        const ShoulderModelDescription& d = model->getDescription();
        const SimTK::MobilizedBody& forearm =
            model->getMatterSubsystem().getMobilizedBody(model->getBodyIndex(bone::kForearm));
        Eigen::Vector3d g = model->getGravity_G_mps2();
        if (g.norm() == 0)
            g = d.getBone(bone::kThorax).X_TB.linear() * d.gravity_T_mps2;
        SimTK::Force::ConstantForce(model->updForceSubsystem(), forearm,
                                    toVec3(d.elbow.p_ForearmHand_m), toVec3(o.handLoad_kg * g));
    }
    SimTK::State state = model->initializeState();
    const ShellMuscleSubsystem& muscles = model->getMuscles();
    RunTargets targets = makeTargets(o, *model);
    if (o.nanTargetAfter_s >= 0)
        for (LandmarkTarget& t : targets.targets)
            t.target = std::make_shared<NanAfterTarget>(t.target, o.nanTargetAfter_s);
    if (!targets.R_initial.isIdentity(0)) {
        setHumerusRotation(*model, state, targets.R_initial);
        model->getSystem().realize(state, SimTK::Stage::Position);
    }

    RunOutcome outcome;
    RunSummary& summary = outcome.summary;
    summary.input = o.input;
    summary.model = o.model;
    summary.scenario = o.scenario.getName();
    summary.notes = scenarioNotes;
    summary.notes.insert(summary.notes.end(), model->getNotes().begin(), model->getNotes().end());
    summary.notes.insert(summary.notes.end(), targets.notes.begin(), targets.notes.end());
    if (o.handLoad_kg > 0)
        summary.notes.push_back("hand load " + std::to_string(o.handLoad_kg) + " kg");
    for (const std::string& n : summary.notes)
        say("note: " + n);
    for (int m = 0; m < muscles.getNumMuscles(); ++m)
        summary.muscles.push_back(muscles.getMuscle(m).getName());

    const bool writing = !o.out.empty();
    if (writing)
        std::filesystem::create_directories(o.out);
    std::unique_ptr<MuscleSceneVtpWriter> vtp;
    if (writing) {
        vtp = std::make_unique<MuscleSceneVtpWriter>(muscles, o.out, "run", 21, 9);
        for (const char* b : kBones)
            vtp->addBone(b, model->getBodyIndex(b), model->getDescription().getBone(b).mesh);
    }
    std::vector<ShoulderScene> scenes;
    const double T = targets.duration_s;
    auto frameTime = [T](int i, int n) { return n > 0 ? T * i / n : 1e300; };
    int nextFrame = 0, nextPicture = 0;
    const int pictureIntervals = std::max(1, o.pictures - 1);
    auto record = [&](const SimTK::State& s) {
        if (!writing)
            return;
        const double t = s.getTime() + 1e-9;
        if (nextFrame <= o.vtpFrames && t >= frameTime(nextFrame, o.vtpFrames)) {
            vtp->writeFrame(s);
            ++nextFrame;
        }
        if (nextPicture < o.pictures && t >= frameTime(nextPicture, pictureIntervals)) {
            scenes.push_back(captureScene(*model, *vtp, s));
            ++nextPicture;
        }
    };

    ShellMuscleActuatorModel::Options actuatorOptions;
    actuatorOptions.activationStep = 2e-3;  // the muscles solve to 5e-4 relative
    ShellMuscleActuatorModel actuators(muscles, actuatorOptions);
    const StepColumns columns(*model);
    int saturated = 0;
    InverseController::Options options;
    options.warn = [&say](const std::string& m) { say(m); };
    options.maxWarnings = 5;
    options.rate_Hz = o.controlRate_Hz;
    options.extraColumnNames = makeRunColumnNames(summary.muscles);
    options.bodyNames = model->getBodyNames();
    options.observeStep = [&](const SimTK::State& s, TrackingStep& step) {
        step.extraValues = columns.calc(s);
        if (step.status == StepStatus::Saturated)
            ++saturated;
        record(s);
        if (callbacks.progress)
            callbacks.progress(s.getTime(), saturated);
    };
    InverseController controller(model->getSystem(), actuators, targets.targets, options);
    controller.initializeActivations(state);
    summary.buildWall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - build0).count();
    if (callbacks.start)
        callbacks.start(T);
    outcome.control = controller.run(state, T);
    const ControlRunResult& r = outcome.control;
    if (callbacks.finish)
        callbacks.finish(state.getTime(), r.saturatedSteps, r.completed);
    // the end state: the last frame and picture
    model->getSystem().realize(state, SimTK::Stage::Dynamics);
    if (writing) {
        if (nextFrame <= o.vtpFrames)
            vtp->writeFrame(state);
        if (nextPicture < o.pictures)
            scenes.push_back(captureScene(*model, *vtp, state));
    }

    const TrackingLog& log = r.log;
    summarizeRun(r, state.getTime(), summary);

    if (writing) {
        // a run that stopped early is kept apart from a complete one by its name
        const std::string name = r.completed ? "run" : "run_partial";
        log.writeCsv(o.out + "/" + name + ".csv");
        log.writeSto(o.out + "/" + name + ".sto", name);
        summary.files = {name + ".csv", name + ".sto", "run.pvd"};
        // the folder describes one run: the other kind's record of an earlier run goes
        for (const char* ext : {".csv", ".sto"})
            std::filesystem::remove(o.out + (r.completed ? "/run_partial" : "/run") + ext);
        if (o.plots) {
            const std::vector<std::string> plots = writeRunPlots(log, o.out + "/plots");
            for (const std::string& p : plots)
                summary.files.push_back("plots/" + p);
        }
        if (!scenes.empty()) {
            std::filesystem::create_directories(o.out + "/pictures");
            for (size_t i = 0; i < scenes.size(); ++i)
                for (const PictureView& v : makeShoulderViews(isLeftShoulder(*model))) {
                    std::ostringstream name;
                    name << "pictures/shoulder_" << i << "_" << v.name << ".png";
                    writeShoulderPicture(scenes[i], v, o.out + "/" + name.str());
                    summary.files.push_back(name.str());
                }
        }
        summary.files.push_back("summary.json");
        writeSummary(summary, o.out + "/summary.json");
    }
    return outcome;
}

double calcCsvRmsError_m(const std::string& csvPath, const std::string& landmark) {
    std::ifstream in(csvPath);
    if (!in)
        throw Error(csvPath + ": cannot open");
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    {
        std::stringstream header(line);
        for (std::string n; std::getline(header, n, ',');)
            names.push_back(n);
    }
    const auto it = std::find(names.begin(), names.end(), landmark + "_error");
    if (it == names.end())
        throw Error(csvPath + ": no column " + landmark + "_error");
    const size_t column = static_cast<size_t>(it - names.begin());
    double sum = 0;
    int count = 0;
    while (std::getline(in, line)) {
        std::stringstream row(line);
        std::string field;
        for (size_t i = 0; i <= column && std::getline(row, field, ','); ++i) {
        }
        if (!field.empty()) {
            const double e = std::stod(field);
            sum += e * e;
            ++count;
        }
    }
    return count ? std::sqrt(sum / count) : std::nan("");
}

}  // namespace shellmuscle::app
