// Suite "scenarios": clinical scenarios (bodies/scenario) and studies (controllers/study) on the
// reduced default shoulder (girdle welded at rest, humerus on a ball), checked against the
// directions the dissertation (Pean 2021, chapters 4-5) and the literature report.
// Checks:
// - bookkeeping: a paralysed infraspinatus adds no active force (insertion force at activation 1
//   minus at the minimum, rest posture), a torn supraspinatus is not in the muscle subsystem
//   (applies no force on the humerus), the muscles regenerated for the reverse arthroplasty
//   penetrate the moved bones by <= 0.5 mm, each transferred pectoralis-major part's insertion
//   curve lies on the subscapularis footprint (<= 1 mm) and its regenerated sheet penetrates by
//   <= 0.5 mm;
// - rsa_moment_arm: the middle deltoid's abduction moment arm about the COR (straight line from
//   the centroid of its origin curve to that of its insertion curve, scapular plane, no wrapping)
//   at 30, 60 and 90 deg is longer with the reverse arthroplasty;
// - reduced_study: 90 deg anterior flexion in 3 s tracked by the InverseController for the
//   healthy shoulder, the cuff tears, the reverse arthroplasty with and without tears, and the
//   SSC tear: RSA raises the mean GH compression (over healthy, and with an intact cuff over a
//   massive tear), each tear (SSP, SSP+ISP, SSP+SSC, massive)
//   lowers the range of flexion reached (ScenarioStudy's rule: EM and EL within 5 mm), the
//   prosthesis restores part of it (SSP, massive), an SSC tear raises the mean SSP activation and
//   lowers the ISP's, and after either pectoralis-major transfer (clavicular, sternal part) both
//   means lie between the torn and the healthy shoulder's; the means are over the control steps
//   at which the compared cases track. About fifteen minutes on two cores; not a ctest (ctest
//   runs bookkeeping and rsa_moment_arm).
// - serratus_winging (needs the data): on the free girdle of the full shoulder, a paralysed
//   serratus anterior lets the scapula's medial border lift off the thorax during FLX01's raise:
//   the scapula's internal rotation rises more than the healthy shoulder's, both tracking the
//   humerus within 2 mm RMS.
// The study's cases are written to $TMPDIR/shellmuscle-verify-scenarios (regenerated muscles in
// the muscle cache).

#include "VerifyRegistry.h"

#include "support/SharedData.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/scenario/ScenarioModel.h>
#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>
#include <shellmuscle/controllers/activities/FullShoulderTrialRun.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/controllers/study/ScenarioStudy.h>
#include <shellmuscle/controllers/study/StudyStatistics.h>
#include <shellmuscle/generation/MuscleBoneSet.h>
#include <shellmuscle/generation/MuscleGenerationMetrics.h>
#include <shellmuscle/generation/Polyline.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace shellmuscle::verify {
namespace {

constexpr double kMaxActiveForceOfParalysed_N = 0.5;  // the muscles solve to 5e-4 relative
constexpr double kMaxRegeneratedPenetration_m = 0.5e-3;
constexpr double kMaxTransferFootprintDistance_m = 1e-3;

// A row that passes when computed > lower (a directional finding): relError = lower / computed.
Row exceeds(const std::string& check, double lower, double computed) {
    Row row;
    row.check = check;
    row.reference = lower;
    row.computed = computed;
    row.tolerance = 1;
    row.relError = computed != 0 ? lower / computed : INFINITY;
    row.passed = std::isfinite(computed) && computed > lower;
    row.status = row.passed ? "pass" : "FAIL";
    return row;
}

const ScenarioInputs& getInputs() {
    static const ScenarioInputs inputs = makeDefaultScenarioInputs();
    return inputs;
}

// The reduced shoulder's muscles and the pectoralis major's three parts: the transfers' set.
DefaultMuscleOptions makePectoralisSet() {
    DefaultMuscleOptions o;
    o.muscleNames = getDefaultCuffAndDeltoidMuscleNames();
    for (const char* n :
         {"pectoralis_major_clavicular", "pectoralis_major_sternal", "pectoralis_major_costal"})
        o.muscleNames.push_back(n);
    return o;
}

const ScenarioInputs& getPectoralisInputs() {
    static const ScenarioInputs inputs = makeDefaultScenarioInputs(makePectoralisSet());
    return inputs;
}

double calcActiveForce_N(ReducedShoulderModel& model, const std::string& muscle) {
    const SimTK::State state = model.initializeState();
    const ShellMuscleSubsystem& muscles = model.getMuscles();
    for (int m = 0; m < muscles.getNumMuscles(); ++m) {
        if (muscles.getMuscle(m).getName() != muscle)
            continue;
        SimTK::State low = state, high = state;
        muscles.setActivation(low, m, 0.01);
        muscles.setActivation(high, m, 1.0);
        model.getSystem().realize(low, SimTK::Stage::Dynamics);
        model.getSystem().realize(high, SimTK::Stage::Dynamics);
        return (toEigen(muscles.getInsertionLoad(high, m).force_G_N) -
                toEigen(muscles.getInsertionLoad(low, m).force_G_N))
            .norm();
    }
    throw Error("no muscle '" + muscle + "' in the model");
}

// The muscle's insertion force at the rest pose and activation 0.01 (N): its passive tension.
double calcPassiveForce_N(ReducedShoulderModel& model, const std::string& muscle) {
    SimTK::State state = model.initializeState();
    const ShellMuscleSubsystem& muscles = model.getMuscles();
    for (int m = 0; m < muscles.getNumMuscles(); ++m) {
        if (muscles.getMuscle(m).getName() != muscle)
            continue;
        muscles.setActivation(state, m, 0.01);
        model.getSystem().realize(state, SimTK::Stage::Dynamics);
        return toEigen(muscles.getInsertionLoad(state, m).force_G_N).norm();
    }
    throw Error("no muscle '" + muscle + "' in the model");
}

double calcMeanRestFibreLength_m(const ScenarioModel& m, const std::string& muscle) {
    for (const GeneratedMuscle& g : m.muscles)
        if (g.name == muscle && !g.restFibreLength_m.empty()) {
            double sum = 0;
            for (double l : g.restFibreLength_m)
                sum += l;
            return sum / g.restFibreLength_m.size();
        }
    throw Error("no rest fibre lengths of '" + muscle + "'");
}

std::unique_ptr<ReducedShoulderModel> makeModel(const ScenarioModel& m) {
    ReducedShoulderOptions o;
    o.activationScaleTextures = m.activationScaleTextures;
    o.optimalFibreStretch = m.optimalFibreStretch;
    return std::make_unique<ReducedShoulderModel>(m.description, m.muscles, m.definitions, o);
}

std::vector<Row> bookkeepingChecks(const Options&) {
    std::vector<Row> rows;
    const ScenarioInputs& in = getInputs();
    {
        const auto healthy = makeModel(applyScenario(Scenario::makePredefined("healthy"), in));
        const auto paralysed =
            makeModel(applyScenario(Scenario::makePredefined("paralysis_isp"), in));
        const double intact = calcActiveForce_N(*healthy, "infraspinatus");
        rows.push_back(
            exceeds("intact infraspinatus: active insertion force at rest (N) > 10", 10, intact));
        rows.push_back(bound("paralysed infraspinatus: active insertion force at rest (N)",
                             kMaxActiveForceOfParalysed_N,
                             calcActiveForce_N(*paralysed, "infraspinatus")));
    }
    {
        const ScenarioModel torn = applyScenario(Scenario::makePredefined("tear_ssp"), in);
        const auto model = makeModel(torn);
        int found = 0;
        for (int m = 0; m < model->getMuscles().getNumMuscles(); ++m)
            found += model->getMuscles().getMuscle(m).getName() == "supraspinatus";
        rows.push_back(
            match("torn supraspinatus: muscles named so on the humerus", 0, found, 0, 1));
        rows.push_back(match("torn supraspinatus: muscles kept",
                             static_cast<double>(in.muscles.size()) - 1,
                             model->getMuscles().getNumMuscles(), 0, 1));
    }
    {
        const ScenarioModel rsa = applyScenario(Scenario::makePredefined("rsa"), in);
        const MuscleBoneSet bones(makeMuscleGeneratorBones(rsa.description));
        for (const GeneratedMuscle& g : rsa.muscles)
            rows.push_back(
                bound("reverse arthroplasty: " + g.name + " regenerated, largest penetration (m)",
                      kMaxRegeneratedPenetration_m,
                      MuscleGenerationMetrics::calc(g, bones).maxPenetration_m));
        // the lowered humerus lengthens the deltoid, which keeps its healthy optimal length
        const ScenarioModel healthy = applyScenario(Scenario::makePredefined("healthy"), in);
        const auto healthyModel = makeModel(healthy);
        const auto rsaModel = makeModel(rsa);
        for (const char* part : {"deltoid_anterior", "deltoid_middle", "deltoid_posterior"}) {
            const double lengthening_m =
                calcMeanRestFibreLength_m(rsa, part) - calcMeanRestFibreLength_m(healthy, part);
            rows.push_back(exceeds(std::string("reverse arthroplasty: ") + part +
                                       " mean rest fibre lengthening (m) > 0",
                                   0, lengthening_m));
            const auto it = rsa.optimalFibreStretch.find(part);
            rows.push_back(match(
                std::string("reverse arthroplasty: ") + part +
                    " optimal fibre stretch = healthy / regenerated fibre length",
                calcMeanRestFibreLength_m(healthy, part) / calcMeanRestFibreLength_m(rsa, part),
                it == rsa.optimalFibreStretch.end() ? NAN : it->second, 1e-12));
            rows.push_back(exceeds(std::string("reverse arthroplasty: ") + part +
                                       " passive insertion force at rest (N) > healthy",
                                   calcPassiveForce_N(*healthyModel, part),
                                   calcPassiveForce_N(*rsaModel, part)));
        }
    }
    // the transfers: each moved part regenerated onto the subscapularis footprint
    const ScenarioInputs& withPectoralis = getPectoralisInputs();
    const GeneratedMuscle* ssc = nullptr;
    for (const GeneratedMuscle& g : withPectoralis.muscles)
        if (g.name == "subscapularis")
            ssc = &g;
    if (!ssc)
        throw Error("no subscapularis among the scenario muscles");
    for (const char* name : {"transfer_pmc", "transfer_pms"}) {
        const ScenarioModel moved = applyScenario(Scenario::makePredefined(name), withPectoralis);
        const MuscleBoneSet bones(makeMuscleGeneratorBones(moved.description));
        if (moved.transferredMuscles.empty())
            throw Error(std::string(name) + ": no muscle transferred");
        for (const std::string& muscle : moved.transferredMuscles)
            for (const GeneratedMuscle& g : moved.muscles)
                if (g.name == muscle) {
                    // the regenerated sheet's insertion edge (u = 1) against the footprint
                    const BSplineSurface& s = *g.restSurface;
                    const KnotVector& ku = s.getKnotsU();
                    const KnotVector& kv = s.getKnotsV();
                    double worst_m = 0;
                    for (int k = 0; k <= 20; ++k) {
                        const double v = kv.getDomainStart() +
                                         (kv.getDomainEnd() - kv.getDomainStart()) * k / 20;
                        worst_m = std::max(worst_m,
                                           Polyline::calcDistance(s.calcPoint(ku.getDomainEnd(), v),
                                                                  ssc->insertionCurve_G));
                    }
                    rows.push_back(bound(std::string(name) + ": " + muscle +
                                             " insertion edge, farthest point from the SSC "
                                             "footprint (m)",
                                         kMaxTransferFootprintDistance_m, worst_m));
                    rows.push_back(bound(
                        std::string(name) + ": " + muscle + " regenerated, largest penetration (m)",
                        kMaxRegeneratedPenetration_m,
                        MuscleGenerationMetrics::calc(g, bones).maxPenetration_m));
                }
    }
    return rows;
}

// The middle deltoid's moment arm about the abduction axis through the COR at `angle_rad`.
double calcDeltoidMomentArm_m(const ScenarioModel& m, double angle_rad) {
    ReducedShoulderOptions o;
    o.surfaceMuscles = false;
    ReducedShoulderModel model(m.description, m.muscles, m.definitions, o);
    const ScapularPlaneAbduction task = makeScapularPlaneAbduction(model, angle_rad, 1);
    const Eigen::Vector3d c = model.getGlenohumeralCentre_G_m();
    for (const GeneratedMuscle& g : m.muscles)
        if (g.name == "deltoid_middle") {
            const Eigen::Vector3d origin = g.originCurve_G.rowwise().mean();
            const Eigen::Vector3d insertion =
                c + Eigen::AngleAxisd(angle_rad, task.axis_G) *
                        (Eigen::Vector3d(g.insertionCurve_G.rowwise().mean()) - c);
            const Eigen::Vector3d u = (origin - insertion).normalized();
            return std::abs((insertion - c).cross(u).dot(task.axis_G));
        }
    throw Error("no deltoid_middle");
}

std::vector<Row> momentArmChecks(const Options&) {
    std::vector<Row> rows;
    const ScenarioModel healthy = applyScenario(Scenario::makePredefined("healthy"), getInputs());
    const ScenarioModel rsa = applyScenario(Scenario::makePredefined("rsa"), getInputs());
    for (double deg : {30.0, 60.0, 90.0}) {
        const double a = deg * M_PI / 180;
        rows.push_back(exceeds("middle deltoid abduction moment arm at " +
                                   std::to_string(static_cast<int>(deg)) +
                                   " deg (m): reverse arthroplasty > healthy",
                               calcDeltoidMomentArm_m(healthy, a), calcDeltoidMomentArm_m(rsa, a)));
    }
    return rows;
}

// The study's settings; `pectoralis`: the cases of the transfer rows, with the pectoralis major
// in every case (healthy, torn and transferred alike), in their own folder.
StudySettings makeStudySettings(bool pectoralis = false) {
    StudySettings s;
    s.out = (std::filesystem::temp_directory_path() /
             (pectoralis ? "shellmuscle-verify-scenarios-pm" : "shellmuscle-verify-scenarios"))
                .string();
    if (pectoralis)
        s.muscles = makePectoralisSet();
    s.activities = {"flexion"};
    s.angle_deg = 90;
    s.duration_s = 3;
    return s;
}

// The case's result, run once per process.
const StudyCaseResult& runCase(const std::string& scenario, bool pectoralis = false) {
    static std::map<std::pair<std::string, bool>, StudyCaseResult> results;
    const auto it = results.find({scenario, pectoralis});
    if (it != results.end())
        return it->second;
    const StudyCaseResult r =
        runStudyCase({scenario, "flexion", "default"}, makeStudySettings(pectoralis));
    std::cerr << "scenarios: " << scenario << (pectoralis ? " (with the pectoralis major)" : "")
              << " flexion: " << (r.completed ? "completed" : "INCOMPLETE " + r.stopReason)
              << ", range of motion " << r.rangeOfMotion_deg << " deg, " << r.wallTime_s << " s\n";
    return results[{scenario, pectoralis}] = r;
}

// Means of `column` in each case over the control steps at which every case tracks EM and EL.
std::vector<double> calcMeansWhileAllTrack(const std::vector<std::string>& cases,
                                           const std::string& column, bool pectoralis) {
    const StudySettings settings = makeStudySettings(pectoralis);
    const double tolerance_mm = 1e3 * settings.romTolerance_m;
    std::vector<std::vector<double>> x, em, el;
    size_t n = SIZE_MAX;
    for (const std::string& c : cases) {
        if (!runCase(c, pectoralis).completed)
            throw Error("case " + c + " did not complete: " + runCase(c, pectoralis).stopReason);
        x.push_back(readStudyCaseColumn({c, "flexion", "default"}, settings, column));
        em.push_back(readStudyCaseColumn({c, "flexion", "default"}, settings, "EM_error_mm"));
        el.push_back(readStudyCaseColumn({c, "flexion", "default"}, settings, "EL_error_mm"));
        n = std::min(n, x.back().size());
    }
    std::vector<std::vector<double>> kept(cases.size());
    for (size_t i = 0; i < n; ++i) {
        bool all = true;
        for (size_t c = 0; c < cases.size(); ++c)
            all = all && std::max(em[c][i], el[c][i]) <= tolerance_mm;
        if (all)
            for (size_t c = 0; c < cases.size(); ++c)
                kept[c].push_back(x[c][i]);
    }
    std::vector<double> means;
    for (const std::vector<double>& k : kept)
        means.push_back(calcMeanSdMax(k).mean);
    return means;
}

// Means of `column` in cases a and b over the control steps at which both track EM and EL within
// StudySettings::romTolerance_m: the same part of the motion in both.
std::pair<double, double> calcMeansWhileBothTrack(const std::string& a, const std::string& b,
                                                  const std::string& column) {
    const std::vector<double> m = calcMeansWhileAllTrack({a, b}, column, false);
    return {m[0], m[1]};
}

std::vector<Row> studyChecks(const Options&) {
    std::vector<Row> rows;
    {
        const auto [healthy, rsa] = calcMeansWhileBothTrack("healthy", "rsa", "gh_compression_N");
        rows.push_back(exceeds(
            "flexion, while both track: mean GH compression (N), reverse arthroplasty > healthy",
            healthy, rsa));
    }
    {
        // the dissertation's chapter 4 finding: with the prosthesis, an intact cuff loads the
        // joint more than a massive tear
        const auto [massive, intact] =
            calcMeansWhileBothTrack("rsa_tear_massive", "rsa", "gh_compression_N");
        rows.push_back(
            exceeds("flexion, while both track: mean GH compression (N), rsa > "
                    "rsa_tear_massive",
                    massive, intact));
    }
    const double healthyRom = runCase("healthy").rangeOfMotion_deg;
    for (const char* tear : {"tear_ssp", "tear_ssp_isp", "tear_ssp_ssc", "tear_massive"})
        rows.push_back(bound(std::string("flexion: range of motion (deg), ") + tear + " < healthy",
                             healthyRom, runCase(tear).rangeOfMotion_deg));
    for (const char* tear : {"tear_ssp", "tear_massive"})
        rows.push_back(
            exceeds(std::string("flexion: range of motion (deg), rsa_") + tear + " > " + tear,
                    runCase(tear).rangeOfMotion_deg,
                    runCase(std::string("rsa_") + tear).rangeOfMotion_deg));
    {
        const auto [healthy, torn] =
            calcMeansWhileBothTrack("healthy", "tear_ssc", "activation_supraspinatus");
        rows.push_back(exceeds("flexion, while both track: mean SSP activation, tear_ssc > healthy",
                               healthy, torn));
    }
    {
        const auto [healthy, torn] =
            calcMeansWhileBothTrack("healthy", "tear_ssc", "activation_infraspinatus");
        rows.push_back(bound("flexion, while both track: mean ISP activation, tear_ssc < healthy",
                             healthy, torn));
    }
    // after a pectoralis-major transfer the SSC tear's compensation moves back toward healthy:
    // each mean between the torn and the healthy shoulder's, over the steps all three track (the
    // three with the pectoralis major)
    for (const char* transfer : {"transfer_pmc", "transfer_pms"})
        for (const char* muscle : {"supraspinatus", "infraspinatus"}) {
            const std::vector<double> m = calcMeansWhileAllTrack(
                {"healthy", "tear_ssc", transfer}, std::string("activation_") + muscle, true);
            const double lo = std::min(m[0], m[1]), hi = std::max(m[0], m[1]);
            Row row;
            row.check = std::string("flexion, while all track: mean ") + muscle +
                        " activation, with the pectoralis major: " + transfer +
                        " between tear_ssc and healthy (" + std::to_string(m[1]) + ", " +
                        std::to_string(m[0]) + ")";
            row.reference = 0.5 * (lo + hi);
            row.computed = m[2];
            row.tolerance = 0.5 * (hi - lo);
            row.relError =
                row.tolerance > 0 ? std::abs(m[2] - row.reference) / row.tolerance : INFINITY;
            row.passed = m[2] > lo && m[2] < hi;
            row.status = row.passed ? "pass" : "FAIL";
            rows.push_back(row);
        }
    return rows;
}

// The free girdle (runFullShoulderTrial) through FLX01's raise to 99 deg (0.8-2.0 s of the
// trial), the humerus tracked and the scapula only loosely (its targets at weight 0.05, so that
// its own balance decides its pose): healthy, and with the serratus anterior paralysed (its
// upper and lower stand-ins left out). The winging angle is the scapula's ISB internal rotation
// (the first angle of the Y-X-Z sequence), its largest rise over the raise; the row passes only
// when both runs complete.
std::vector<Row> wingingChecks(const Options&) {
    std::vector<Row> rows;
    const std::filesystem::path trc =
        test::getSharedDataPath("thoracoscapular-seth2019/markers/FLX01.trc");
    if (!hasSharedData(trc, "scenarios serratus_winging", rows))
        return rows;
    struct Result {
        double winging_deg = -INFINITY, humerusRmse_m = 0;
        bool completed = false;
        std::string stop;
    };
    const auto run = [&](bool paralysed) {
        FullShoulderTrialRunOptions o;
        o.trcPath = trc.string();
        o.targets.start_s = 0.8;
        o.targets.end_s = 2.0;
        o.targets.scapulaWeight = 0.05;
        if (paralysed)
            o.omittedStandIns = {"serratus_anterior_upper", "serratus_anterior_lower"};
        const FullShoulderTrialRun r = runFullShoulderTrial(o);
        Result out;
        out.completed = r.result.completed;
        out.stop = r.result.stopReason;
        const TrackingLog& log = r.result.log;
        if (log.getSteps().empty())
            return out;
        out.humerusRmse_m = std::max(log.calcRmsError_m(0), log.calcRmsError_m(1));
        const std::vector<std::string>& names = log.getExtraColumnNames();
        const auto c =
            std::find(names.begin(), names.end(), "scapula_protraction_deg") - names.begin();
        const double start = log.getSteps().front().extraValues[c];
        for (const TrackingStep& step : log.getSteps())
            out.winging_deg = std::max(out.winging_deg, step.extraValues[c] - start);
        return out;
    };
    const Result healthy = run(false), paralysed = run(true);
    for (const auto& [what, r] : {std::pair<const char*, const Result&>{"healthy", healthy},
                                  {"serratus paralysed", paralysed}}) {
        Row row = bound(std::string("serratus_winging: ") + what +
                            ", FLX01 raise to 99 deg, humerus RMSE (m)" +
                            (r.completed ? "" : " (stopped: " + r.stop + ")"),
                        2e-3, r.humerusRmse_m);
        if (!r.completed) {
            row.passed = false;
            row.status = "FAIL";
        }
        rows.push_back(row);
    }
    rows.push_back(
        exceeds("serratus anterior paralysis: scapular winging angle up (the largest rise of the "
                "scapula's internal rotation over the raise, deg; reference = healthy)",
                healthy.winging_deg, paralysed.winging_deg));
    return rows;
}

SHELLMUSCLE_VERIFY_CHECK("scenarios", "bookkeeping", bookkeepingChecks);
SHELLMUSCLE_VERIFY_CHECK("scenarios", "rsa_moment_arm", momentArmChecks);
SHELLMUSCLE_VERIFY_CHECK("scenarios", "reduced_study", studyChecks);
SHELLMUSCLE_VERIFY_CHECK("scenarios", "serratus_winging", wingingChecks);

}  // namespace
}  // namespace shellmuscle::verify
