// Suite "trials": the six Seth et al. 2019 trials with joint angles (ABD01, ABD21, FLX01, FLX21,
// SHRUG01, SHRUG21; the 2x trials with a 2 kg hand load) tracked by the default full shoulder
// (free clavicle and scapula, seven surface muscles and the girdle's line stand-ins, sigma_max
// 1 MPa) under inverse control, each whole trial from its markers registered on the thorax
// frame by frame (runFullShoulderTrial, FullShoulderTrial's SubjectMotion placement).
// Checks, one per trial:
// - the run completes without failed steps;
// - RMSE of the humerus landmarks (EM, EL) <= 2 mm and of the scapula's (AA, TS, AI) <= 4 mm
//   over the whole trial (the check's name gives the saturated steps and the elevation reached
//   before an epicondyle first strays 5 mm);
// - the scapula's ISB angles (protraction, lateral rotation, tilt) change as the subject's do:
//   against the ISB angles of the registered aa, ts and ai (the markers the trial's IK fits) and
//   against those of the trial's IK solution (ik/<trial>.mot through the subject model's forward
//   kinematics, its scapula markers in its ISB thorax frame): RMSE of the changes from the first
//   frame <= 5 deg;
// - ABD01 and FLX01: scapular upward rotation at 30, 60, 90 and 120 deg of humerothoracic
//   elevation of the raise within 10 deg of the bone-pin means of Ludewig et al. 2009 (frontal
//   and sagittal plane; ../shared/data/spartacus-shoulder-kinematics), a tolerance of our choice
//   of the order of the spread between subjects;
// - ABD01: glenohumeral compression positive throughout the raise, higher at 90 deg than at
//   30 deg, and the joint force at 90 deg within 0.6-1.1 body weights (75 kg;
//   ../shared/REFERENCES.md), both at the default muscle steps and in a second run with converged
//   ones (FullShoulderTrialRunOptions::muscleStep).
// - SHRUG01_tsm, ABD01_tsm: the same rows on the imported subject model (TSM_subject_noWeight:
//   its cuff and deltoid paths generated as surface muscles, its eleven scapulothoracic paths as
//   lines at the file's forces).
// About a minute per trial on one core; not a ctest (its rows do not all pass yet).

#include "VerifyRegistry.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/IsbFrames.h>
#ifdef SHELLMUSCLE_VERIFY_HAS_APP
#include <shellmuscle/app/MotMarkers.h>
#endif
#include <shellmuscle/bodies/model/ThoraxEllipsoidStandIn.h>
#include <shellmuscle/bodies/opensim/ImportedSurfaceMuscles.h>
#include <shellmuscle/bodies/opensim/OpenSimModelReader.h>
#include <shellmuscle/controllers/activities/FullShoulderTrialRun.h>
#include <shellmuscle/controllers/activities/IsbJointAngles.h>
#include <shellmuscle/controllers/actuators/GirdleStandIns.h>

#include "support/SharedData.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace shellmuscle::verify {
namespace {

constexpr double kHumerusRmse_m = 2e-3;
constexpr double kScapulaRmse_m = 4e-3;
constexpr double kScapulaAngleRmse_deg = 5;
constexpr double kRhythmTolerance_deg = 10;
constexpr double kBodyWeight_N = 75 * 9.81;

Row passIf(const std::string& check, double reference, double computed, bool passed) {
    Row row;
    row.check = check;
    row.reference = reference;
    row.computed = computed;
    row.tolerance = 0;
    row.relError = reference != 0 ? std::abs(computed - reference) / std::abs(reference) : 0;
    row.passed = passed;
    row.status = passed ? "pass" : "FAIL";
    return row;
}

// The (elevation, angle) pairs of a Spartacus per-study CSV.
std::vector<std::pair<double, double>> readCurve(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in)
        throw Error("cannot read " + path.string());
    std::vector<std::pair<double, double>> curve;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        // a byte-order mark before the first number
        while (!line.empty() && !(std::isdigit(static_cast<unsigned char>(line[0])) ||
                                  line[0] == '-' || line[0] == '.'))
            line.erase(0, 1);
        if (line.empty())
            continue;
        std::istringstream fields(line);
        double x = 0, y = 0;
        char comma = 0;
        if (!(fields >> x >> comma >> y) || comma != ',')
            throw Error(path.string() + ":" + std::to_string(lineNumber) +
                        ": expected 'elevation,angle', got '" + line + "'");
        curve.emplace_back(x, y);
    }
    if (curve.size() < 2)
        throw Error(path.string() + ": fewer than two points");
    return curve;
}

double interpolate(const std::vector<std::pair<double, double>>& curve, double x) {
    for (size_t i = 1; i < curve.size(); ++i)
        if (x <= curve[i].first) {
            const double a = (x - curve[i - 1].first) / (curve[i].first - curve[i - 1].first);
            return (1 - a) * curve[i - 1].second + a * curve[i].second;
        }
    return NAN;
}

struct Column {
    const TrackingLog& log;
    Eigen::Index index;
    double at(size_t k) const { return log.getSteps()[k].extraValues[index]; }
};

Column column(const TrackingLog& log, const std::string& name) {
    const std::vector<std::string>& names = log.getExtraColumnNames();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
        throw Error("trials: the run's log has no column " + name);
    return Column{log, it - names.begin()};
}

// The step of the largest value of `x` in a log of n steps (the top of a raise).
size_t findLargest(const Column& x, size_t n) {
    size_t top = 0;
    for (size_t k = 0; k < n; ++k)
        if (x.at(k) > x.at(top))
            top = k;
    return top;
}

// The value of `y` where `x` first reaches `level` in steps [0, last] (linear between steps);
// NaN if it never does.
double atFirstCrossing(const Column& x, const Column& y, size_t last, double level) {
    for (size_t k = 1; k <= last; ++k)
        if (x.at(k - 1) < level && x.at(k) >= level) {
            const double a = (level - x.at(k - 1)) / (x.at(k) - x.at(k - 1));
            return (1 - a) * y.at(k - 1) + a * y.at(k);
        }
    return NAN;
}

// The scapulothoracic paths of the thoracoscapular models, the girdle's line muscles of the
// imported full shoulder.
const std::vector<std::string> kThoracoscapularGirdlePaths = {
    "TrapeziusScapula_S", "TrapeziusScapula_M", "TrapeziusScapula_I", "TrapeziusClavicle_S",
    "SerratusAnterior_S", "SerratusAnterior_M", "SerratusAnterior_I", "Rhomboideus_S",
    "Rhomboideus_I",      "LevatorScapulae",    "PectoralisMinor"};

// The full shoulder of an imported thoracoscapular model: its rotator cuff and deltoid paths
// generated as surface muscles (the cache of the generation suite), touching the closed offset
// surfaces they were generated on, the scapula on an ellipsoid fitted to the thorax mesh.
std::unique_ptr<FullShoulderModel> makeImportedFullShoulder(const std::string& osim,
                                                            FullShoulderOptions options) {
    OpenSimShoulderImportOptions importOptions;
    // the generation's rest pose: the arm at 0 degrees of elevation (the file's default is 18)
    importOptions.coordinateOverrides["shoulder_elv"] = 0.0;
    const ImportedSurfaceMuscles imported =
        loadImportedSurfaceMuscles(osim, importOptions, getThoracoscapularCuffAndDeltoidPaths(),
                                   DefaultMuscleOptions{}, "thoracoscapular");
    for (const ImportedSurfaceMuscles::Failure& f : imported.failures)
        std::cerr << "trials: " << osim << ": path " << f.path << " not used (" << f.stage << ": "
                  << f.message << ")\n";
    options.muscleContactSurfaces = imported.getMuscleContactSurfaces();
    const ThoraxEllipsoidStandIn standIn =
        ThoraxEllipsoidStandIn::calcFromDescription(imported.model);
    return std::make_unique<FullShoulderModel>(
        imported.model, ShoulderModel::ContactSurfaceMap{{bone::kThorax, standIn.surface}},
        imported.muscles, imported.getDefinitions(), options);
}

std::vector<Row> checkTrial(const std::string& name, double handLoad_kg, const char* rhythmPlane,
                            const std::string& osim = "",
                            TrialPlacement placement = TrialPlacement::SubjectMotion) {
    std::vector<Row> rows;
    const std::filesystem::path trc =
        test::getSharedDataPath("thoracoscapular-seth2019/markers/" + name + ".trc");
    if (!hasSharedData(trc, "trials " + name, rows))
        return rows;
    FullShoulderTrialRunOptions options;
    options.trcPath = trc.string();
    options.handLoad_kg = handLoad_kg;
    options.targets.placement = placement;
    std::string label = name;
    if (!osim.empty()) {
        const std::filesystem::path model = test::getSharedDataPath(osim);
        if (!hasSharedData(model, "trials " + name + " on " + osim, rows))
            return rows;
        label = name + " on " + model.filename().string() +
                (placement == TrialPlacement::Markers ? " (markers)" : "");
        // the subject model's own strengths (sigma_max only sets the sheets' thickness)
        options.makeModel = [model](const FullShoulderOptions& o) {
            return makeImportedFullShoulder(model.string(), o);
        };
        options.addGirdleLines = [](const FullShoulderModel& m, LineMuscleActuatorModel& lines,
                                    double) {
            addDescriptionPathLines(m, lines, kThoracoscapularGirdlePaths, 1.0);
        };
    }
    const FullShoulderTrialRun run = runFullShoulderTrial(options);
    const ControlRunResult& r = run.result;
    const TrackingLog& log = r.log;
    const size_t n = log.getSteps().size();
    if (n == 0) {
        rows.push_back(
            passIf(label + ": the run takes a step (" + r.stopReason + ")", 1, 0, false));
        return rows;
    }
    rows.push_back(passIf(
        name + ": the run completes" + (r.completed ? std::string() : " (" + r.stopReason + ")"), 1,
        r.completed ? 1 : 0, r.completed));
    rows.push_back(
        passIf(name + ": failed steps", 0, r.solverFailedSteps, r.solverFailedSteps == 0));

    const Column elevation = column(log, "humerus_elevation_deg");
    double reached_deg = 0;
    for (size_t k = 0; k < n; ++k) {
        if (std::max(log.calcError_m(k, 0), log.calcError_m(k, 1)) > 5e-3)
            break;
        reached_deg = std::max(reached_deg, elevation.at(k));
    }
    std::ostringstream note;
    note.precision(3);
    // over the logged control steps: a run that stopped logged the step it could not finish
    note << " [" << r.saturatedSteps << " of " << n << " steps saturated; within 5 mm up to "
         << reached_deg << " deg of elevation, the trial's " << run.trial.maxElevation_deg << "]";
    const double humerus = std::max(log.calcRmsError_m(0), log.calcRmsError_m(1));
    double scapula = 0;
    for (int l = 2; l < 5; ++l)
        scapula = std::max(scapula, log.calcRmsError_m(l));
    rows.push_back(bound(label + ": humerus RMSE, the worse of EM and EL (m)" + note.str(),
                         kHumerusRmse_m, humerus));
    rows.push_back(
        bound(label + ": scapula RMSE, the worst of AA, TS and AI (m)", kScapulaRmse_m, scapula));

    // the scapula's ISB angles in ground (the model's thorax frame at rest; the subject's
    // markers are registered onto it and mirrored to the model's side), the model's against the
    // subject's, as changes from the start
    const MarkerTrajectories& subject = run.trial.subject;
    const Eigen::VectorXd& subjectTimes = subject.getTimes_s();
    const auto subjectAngles = [&](double t) {
        // the subject's frame nearest to t
        const Eigen::Index k = std::min<Eigen::Index>(
            subjectTimes.size() - 1,
            std::lower_bound(subjectTimes.data(), subjectTimes.data() + subjectTimes.size(), t) -
                subjectTimes.data());
        const Eigen::Matrix3d R = IsbFrames::calcScapulaFrame(subject.getPositions_m(3).col(k),
                                                              subject.getPositions_m(4).col(k),
                                                              subject.getPositions_m(5).col(k))
                                      .linear();
        return calcScapulothoracicAngles(R);
    };
    const auto modelAngles = [&](size_t k) {
        const Eigen::VectorXd& p = log.getSteps()[k].landmarks_G_m;
        return calcScapulothoracicAngles(
            IsbFrames::calcScapulaFrame(p.segment<3>(6), p.segment<3>(9), p.segment<3>(12))
                .linear());
    };
    const ScapulothoracicAngles s0 = subjectAngles(log.getSteps()[0].time_s), m0 = modelAngles(0);
    double sum[3] = {0, 0, 0};
    for (size_t k = 0; k < n; ++k) {
        const ScapulothoracicAngles s = subjectAngles(log.getSteps()[k].time_s), m = modelAngles(k);
        const double d[3] = {
            (m.protraction_rad - m0.protraction_rad) - (s.protraction_rad - s0.protraction_rad),
            (m.lateralRotation_rad - m0.lateralRotation_rad) -
                (s.lateralRotation_rad - s0.lateralRotation_rad),
            (m.tilt_rad - m0.tilt_rad) - (s.tilt_rad - s0.tilt_rad)};
        for (int j = 0; j < 3; ++j)
            sum[j] += d[j] * d[j] / n;
    }
    const char* angleNames[3] = {"protraction", "lateral rotation", "tilt"};
    for (int j = 0; j < 3; ++j)
        rows.push_back(bound(label + ": scapula " + angleNames[j] +
                                 " change, RMSE against the subject's markers (deg)",
                             kScapulaAngleRmse_deg, std::sqrt(sum[j]) * 180 / M_PI));

#ifdef SHELLMUSCLE_VERIFY_HAS_APP
    // the same against the trial's IK solution: the subject model's markers at the IK's
    // coordinates (its own forward kinematics), the scapula's ISB angles in its ISB thorax frame
    const std::filesystem::path mot =
        test::getSharedDataPath("thoracoscapular-seth2019/ik/" + name + ".mot");
    const std::filesystem::path ikModel = test::getSharedDataPath(
        handLoad_kg > 0 ? "thoracoscapular-seth2019/TSM_subject_2kgWeight.osim"
                        : "thoracoscapular-seth2019/TSM_subject_noWeight.osim");
    if (hasSharedData(mot, "trials " + label + " IK", rows) &&
        hasSharedData(ikModel, "trials " + label + " IK model", rows)) {
        const MarkerTrajectories ik = app::calcMotMarkerTrajectories(
            readOpenSimModel(ikModel.string()), readMotFile(mot.string()));
        const auto marker = [&](const char* m, Eigen::Index k) -> Eigen::Vector3d {
            return ik.getPositions_m(ik.getMarkerIndex(m)).col(k);
        };
        const Eigen::VectorXd& ikTimes = ik.getTimes_s();
        // the IK's row at a model time (the trial's window starts at the subject's first time)
        const double offset_s = options.targets.start_s - subjectTimes[0];
        const auto ikAngles = [&](double t) {
            const double trialTime = t + offset_s;
            const Eigen::Index k = std::min<Eigen::Index>(
                ikTimes.size() - 1,
                std::lower_bound(ikTimes.data(), ikTimes.data() + ikTimes.size(),
                                 trialTime - 1e-9) -
                    ikTimes.data());
            const Eigen::Matrix3d R_T = IsbFrames::calcThoraxFrame(marker("ij", k), marker("px", k),
                                                                   marker("c7", k), marker("t8", k))
                                            .linear();
            const Eigen::Matrix3d R_S =
                IsbFrames::calcScapulaFrame(marker("aa", k), marker("ts", k), marker("ai", k))
                    .linear();
            return calcScapulothoracicAngles(R_T.transpose() * R_S);
        };
        const ScapulothoracicAngles i0 = ikAngles(log.getSteps()[0].time_s);
        double ikSum[3] = {0, 0, 0};
        for (size_t k = 0; k < n; ++k) {
            const ScapulothoracicAngles i = ikAngles(log.getSteps()[k].time_s), m = modelAngles(k);
            const double d[3] = {
                (m.protraction_rad - m0.protraction_rad) - (i.protraction_rad - i0.protraction_rad),
                (m.lateralRotation_rad - m0.lateralRotation_rad) -
                    (i.lateralRotation_rad - i0.lateralRotation_rad),
                (m.tilt_rad - m0.tilt_rad) - (i.tilt_rad - i0.tilt_rad)};
            for (int j = 0; j < 3; ++j)
                ikSum[j] += d[j] * d[j] / n;
        }
        for (int j = 0; j < 3; ++j)
            rows.push_back(bound(
                label + ": scapula " + angleNames[j] + " change, RMSE against the trial's IK (deg)",
                kScapulaAngleRmse_deg, std::sqrt(ikSum[j]) * 180 / M_PI));
    }
#endif

    // the raise: up to the largest elevation
    const size_t top = findLargest(elevation, n);
    if (rhythmPlane) {
        const std::filesystem::path curvePath =
            test::getSharedDataPath(std::string("spartacus-shoulder-kinematics/Ludewig_2009/"
                                                "ST_medRotation_elevation") +
                                    rhythmPlane + ".csv");
        if (hasSharedData(curvePath, "trials " + label + " rhythm", rows)) {
            const auto curve = readCurve(curvePath);
            const Column upward = column(log, "scapula_lateral_rotation_deg");
            for (double at_deg : {30.0, 60.0, 90.0, 120.0}) {
                // Ludewig's medial rotation is the ISB lateral rotation's sign (upward negative)
                const double reference = interpolate(curve, at_deg);
                const double computed = atFirstCrossing(elevation, upward, top, at_deg);
                Row row = match(label + ": scapular upward rotation at " +
                                    std::to_string(static_cast<int>(at_deg)) +
                                    " deg of elevation against Ludewig et al. 2009 (" +
                                    rhythmPlane + ", deg)",
                                reference, computed, kRhythmTolerance_deg, 1.0);
                if (!std::isfinite(computed)) {
                    row.passed = false;
                    row.status = "FAIL";
                }
                rows.push_back(row);
            }
        }
    }
    if (name == "ABD01") {
        const Column compression = column(log, "gh_compression_N");
        const Column force = column(log, "gh_force_N");
        double least = INFINITY;
        for (size_t k = 0; k <= top; ++k)
            least = std::min(least, compression.at(k));
        rows.push_back(
            passIf(name + ": least GH compression during the raise > 0 (N)", 0, least, least > 0));
        const double at30 = atFirstCrossing(elevation, compression, top, 30);
        const double at90 = atFirstCrossing(elevation, compression, top, 90);
        rows.push_back(passIf(label + ": GH compression at 90 deg above that at 30 deg (N)", at30,
                              at90, at90 > at30));
        const double f90 = atFirstCrossing(elevation, force, top, 90) / kBodyWeight_N;
        // the same run with converged muscle steps: a force that only one of the two puts in
        // the band is a property of the step's tolerance, not of the shoulder
        FullShoulderTrialRunOptions converged = options;
        converged.muscleStep.maxIterations = 40;
        converged.muscleStep.residualTolerance = 1e-3;
        const FullShoulderTrialRun rerun = runFullShoulderTrial(converged);
        const TrackingLog& log2 = rerun.result.log;
        double f90Converged = NAN;
        if (!log2.getSteps().empty()) {
            const Column elevation2 = column(log2, "humerus_elevation_deg");
            f90Converged = atFirstCrossing(elevation2, column(log2, "gh_force_N"),
                                           findLargest(elevation2, log2.getSteps().size()), 90) /
                           kBodyWeight_N;
        }
        std::ostringstream both;
        both << label << ": GH force at 90 deg in 0.6-1.1 body weights (BW), with the default "
             << "and with converged muscle steps (converged: " << f90Converged << " BW)";
        Row row = match(both.str(), 0.85, f90, 0.25, 1.0);
        const auto inBand = [](double f) { return f >= 0.6 && f <= 1.1; };
        row.passed = inBand(f90) && inBand(f90Converged);
        row.status = row.passed ? "pass" : "FAIL";
        rows.push_back(row);
    }
    return rows;
}

SHELLMUSCLE_VERIFY_CHECK("trials", "ABD01",
                         [](const Options&) { return checkTrial("ABD01", 0, "Frontal"); });
SHELLMUSCLE_VERIFY_CHECK("trials", "ABD21",
                         [](const Options&) { return checkTrial("ABD21", 2, nullptr); });
SHELLMUSCLE_VERIFY_CHECK("trials", "FLX01",
                         [](const Options&) { return checkTrial("FLX01", 0, "Sagittal"); });
SHELLMUSCLE_VERIFY_CHECK("trials", "FLX21",
                         [](const Options&) { return checkTrial("FLX21", 2, nullptr); });
SHELLMUSCLE_VERIFY_CHECK("trials", "SHRUG01",
                         [](const Options&) { return checkTrial("SHRUG01", 0, nullptr); });
SHELLMUSCLE_VERIFY_CHECK("trials", "SHRUG21",
                         [](const Options&) { return checkTrial("SHRUG21", 2, nullptr); });
// the subject's own model (imported), the subject's motion from the model's settled pose
SHELLMUSCLE_VERIFY_CHECK("trials", "SHRUG01_tsm", [](const Options&) {
    return checkTrial("SHRUG01", 0, nullptr, "thoracoscapular-seth2019/TSM_subject_noWeight.osim");
});
SHELLMUSCLE_VERIFY_CHECK("trials", "ABD01_tsm", [](const Options&) {
    return checkTrial("ABD01", 0, "Frontal", "thoracoscapular-seth2019/TSM_subject_noWeight.osim");
});

}  // namespace
}  // namespace shellmuscle::verify
