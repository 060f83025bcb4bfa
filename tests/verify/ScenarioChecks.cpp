// Suite "scenarios": clinical scenarios (bodies/scenario) and studies (controllers/study) on the
// reduced default shoulder (girdle welded at rest, humerus on a ball), checked against the
// directions the dissertation (Pean 2021, chapters 4-5) and the literature report.
// Checks:
// - bookkeeping: a paralysed infraspinatus adds no active force (insertion force at activation 1
//   minus at the minimum, rest posture), a torn supraspinatus is not in the muscle subsystem
//   (applies no force on the humerus), the muscles regenerated for the reverse arthroplasty
//   penetrate the moved bones by <= 0.5 mm;
// - rsa_moment_arm: the middle deltoid's abduction moment arm about the COR (straight line from
//   the centroid of its origin curve to that of its insertion curve, scapular plane, no wrapping)
//   at 30, 60 and 90 deg is longer with the reverse arthroplasty;
// - reduced_study: 90 deg anterior flexion in 3 s tracked by the InverseController for the
//   healthy shoulder, the cuff tears, the reverse arthroplasty with and without tears, and the
//   SSC tear: RSA raises the mean GH compression (over healthy, and with an intact cuff over a
//   massive tear), each tear (SSP, SSP+ISP, SSP+SSC, massive)
//   lowers the range of flexion reached (ScenarioStudy's rule: EM and EL within 5 mm), the
//   prosthesis restores part of it (SSP, massive), an SSC tear raises the mean SSP activation and
//   lowers the ISP's; the means are over the control steps at which both cases track. About ten
//   minutes on two cores; not a ctest (ctest runs bookkeeping and rsa_moment_arm).
// - pending: rows that need what the reduced default shoulder lacks (the pectoralis major for the
//   transfers, the free scapula and a serratus anterior for winging); they report "needs ..." and
//   do not pass.
// The study's cases are written to $TMPDIR/shellmuscle-verify-scenarios (regenerated muscles in
// the muscle cache).

#include "VerifyRegistry.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/scenario/ScenarioModel.h>
#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/controllers/study/ScenarioStudy.h>
#include <shellmuscle/controllers/study/StudyStatistics.h>
#include <shellmuscle/generation/MuscleBoneSet.h>
#include <shellmuscle/generation/MuscleGenerationMetrics.h>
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

// A row for a finding this model cannot check yet.
Row needs(const std::string& check, const std::string& what) {
    Row row;
    row.check = check;
    row.reference = NAN;
    row.computed = NAN;
    row.relError = NAN;
    row.passed = false;
    row.status = "needs " + what;
    return row;
}

const ScenarioInputs& getInputs() {
    static const ScenarioInputs inputs = makeDefaultScenarioInputs();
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
        rows.push_back(match("torn supraspinatus: muscles kept", 6,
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

StudySettings makeStudySettings() {
    StudySettings s;
    s.out = (std::filesystem::temp_directory_path() / "shellmuscle-verify-scenarios").string();
    s.activities = {"flexion"};
    s.angle_deg = 90;
    s.duration_s = 3;
    return s;
}

// The case's result, run once per process.
const StudyCaseResult& runCase(const std::string& scenario) {
    static std::map<std::string, StudyCaseResult> results;
    const auto it = results.find(scenario);
    if (it != results.end())
        return it->second;
    const StudyCaseResult r = runStudyCase({scenario, "flexion", "default"}, makeStudySettings());
    std::cerr << "scenarios: " << scenario
              << " flexion: " << (r.completed ? "completed" : "INCOMPLETE " + r.stopReason)
              << ", range of motion " << r.rangeOfMotion_deg << " deg, " << r.wallTime_s << " s\n";
    return results[scenario] = r;
}

// Means of `column` in cases a and b over the control steps at which both track EM and EL within
// StudySettings::romTolerance_m: the same part of the motion in both.
std::pair<double, double> calcMeansWhileBothTrack(const std::string& a, const std::string& b,
                                                  const std::string& column) {
    const StudySettings settings = makeStudySettings();
    auto read = [&](const std::string& scenario, const std::string& c) {
        if (!runCase(scenario).completed)
            throw Error("case " + scenario + " did not complete: " + runCase(scenario).stopReason);
        return readStudyCaseColumn({scenario, "flexion", "default"}, settings, c);
    };
    const std::vector<double> xa = read(a, column), xb = read(b, column);
    const std::vector<double> ea = read(a, "EM_error_mm"), la = read(a, "EL_error_mm");
    const std::vector<double> eb = read(b, "EM_error_mm"), lb = read(b, "EL_error_mm");
    const double tolerance_mm = 1e3 * settings.romTolerance_m;
    std::vector<double> va, vb;
    for (size_t i = 0; i < std::min(xa.size(), xb.size()); ++i)
        if (std::max(ea[i], la[i]) <= tolerance_mm && std::max(eb[i], lb[i]) <= tolerance_mm) {
            va.push_back(xa[i]);
            vb.push_back(xb[i]);
        }
    return {calcMeanSdMax(va).mean, calcMeanSdMax(vb).mean};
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
    return rows;
}

std::vector<Row> pendingChecks(const Options&) {
    const std::string pm =
        "a pectoralis major (the default model has none; the thoracoscapular model's three "
        "segments on the reduced shoulder)";
    return {needs("transferred pectoralis major: insertion on the SSC footprint (<= 1 mm)", pm),
            needs("SSC tear -> transfers: SSP activation between torn and healthy", pm),
            needs("SSC tear -> transfers: ISP activation between torn and healthy", pm),
            needs("serratus anterior paralysis: scapular winging angle up",
                  "the free scapula (FullShoulderModel) and a serratus anterior muscle")};
}

SHELLMUSCLE_VERIFY_CHECK("scenarios", "bookkeeping", bookkeepingChecks);
SHELLMUSCLE_VERIFY_CHECK("scenarios", "rsa_moment_arm", momentArmChecks);
SHELLMUSCLE_VERIFY_CHECK("scenarios", "reduced_study", studyChecks);
SHELLMUSCLE_VERIFY_CHECK("scenarios", "pending", pendingChecks);

}  // namespace
}  // namespace shellmuscle::verify
