// scenario_study: healthy and clinical scenarios (tears, reverse arthroplasty, transfers,
// paralysis) through the same activities on the reduced default shoulder with the same
// controller settings, as parallel local processes or a Slurm / GNU parallel job list, merged into
// comparison tables. See README.md.

#include <shellmuscle/bodies/scenario/Scenario.h>
#include <shellmuscle/controllers/study/ScenarioStudy.h>

#include "ExampleCommandLine.h"

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using namespace shellmuscle;

struct Arguments {
    StudySettings study;
    std::vector<std::string> activities;
    int jobs = 2;
    bool merge = false;
    bool writeJobs = false;
    bool list = false;
    std::string caseScenario, caseActivity, caseModel = "default";
};

std::vector<std::string> splitList(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream names(list);
    for (std::string name; std::getline(names, name, ',');)
        if (!name.empty())
            out.push_back(name);
    return out;
}

// The flags of README.md, with their defaults from Arguments.
void addFlags(CLI::App& app, Arguments& a) {
    StudySettings& s = a.study;
    s.scenarios = {"healthy", "tear_ssc", "transfer_pmc", "transfer_pms", "rsa", "rsa_tear_ssp"};
    s.trialDirectory = SHELLMUSCLE_SHARED_DATA_DIR "/thoracoscapular-seth2019/markers";
    s.out = "scenario_study_output";
    app.add_option("scenarios", s.scenarios, "scenarios to compare (--list shows them)")
        ->default_str("healthy tear_ssc transfer_pmc transfer_pms rsa rsa_tear_ssp");
    app.add_option_function<std::string>(
           "--trial,--activity",
           [&a](const std::string& list) {
               for (const std::string& n : splitList(list))
                   a.activities.push_back(n);
           },
           "activities: flexion, abduction, a trial name (FLX01) or a .trc file (comma-separated)")
        ->type_name("NAME,...")
        ->default_str("flexion");
    app.add_option("--model", s.model, "model (default: the embedded one)");
    app.add_option("--out", s.out, "output folder");
    app.add_option("--reference", s.reference, "reference case of the comparisons");
    app.add_option("--angle", s.angle_deg, "synthetic activities: elevation angle (deg)");
    app.add_option("--duration", s.duration_s, "synthetic activities: duration (s)")
        ->check(examples::above(0, 3600));
    app.add_option("--end", s.end_s, "simulated time (s)")->default_str("the activity's duration");
    app.add_option("--trial-start", s.trialStart_s, "start of a trial's window (s)");
    app.add_option("--trial-end", s.trialEnd_s, "end of a trial's window (s)")
        ->default_str("the trial's end");
    app.add_option("--trial-dir", s.trialDirectory, "folder of the named trials");
    app.add_flag("--trial-markers",
                 "trials: the registered markers as targets instead of the "
                 "model's EM and EL rotated as the subject's humerus")
        ->each([&s](const std::string&) { s.trialModelLandmarks = false; });
    app.add_option("--accuracy", s.integratorAccuracy, "RK-Merson accuracy of the controller")
        ->check(examples::strictlyBetween(0, 1));
    app.add_option("--sigma-max", s.sigmaMax_Pa, "maximum isometric stress of every muscle (Pa)");
    app.add_option("--muscles", s.muscles.muscleNames,
                   "default model: the muscles of every case (comma-separated; default the "
                   "rotator cuff and deltoid; the transfers need the pectoralis major's parts)")
        ->delimiter(',')
        ->type_name("NAMES");
    app.add_option("--threads", s.threads, "threads per case for the muscles' per-step work")
        ->check(examples::integerBetween(1, 256));
    app.add_option("--rom-tolerance", s.romTolerance_m,
                   "range of motion: highest elevation with EM and EL this close to their "
                   "targets (m)")
        ->check(examples::above(0, 1));
    app.add_flag("--allow-missing", s.allowMissingMuscles,
                 "a muscle a scenario needs and the model lacks is a note, not an error");
    app.add_option("--jobs", a.jobs, "cases run at the same time (local processes)")
        ->check(examples::integerBetween(1, 1024));
    app.add_flag("--write-jobs", a.writeJobs,
                 "only write jobs.txt, study.sbatch, run_parallel.sh and merge.sh");
    app.add_flag("--merge", a.merge, "only merge the cases in --out into tables/");
    app.add_flag("--list", a.list, "list the predefined scenarios and exit");
    app.add_option("--case", a.caseScenario, "run this one scenario in this process (a job)");
    app.add_option("--case-activity", a.caseActivity, "the activity of --case")
        ->default_str("the first activity");
    app.add_option("--case-model", a.caseModel, "the model of --case");
}

std::string format(double x) {
    std::ostringstream out;
    out.precision(17);
    out << x;
    return out.str();
}

// The flags every job of the study shares (so that a job runs exactly as the study asked).
std::string makeSharedFlags(const Arguments& a) {
    const StudySettings& s = a.study;
    auto q = [](const std::string& text) { return "'" + text + "'"; };
    std::string activities, flags;
    for (const std::string& n : s.activities)
        activities += (activities.empty() ? "" : ",") + n;
    for (const std::string& n : s.scenarios)
        flags += q(n) + " ";
    flags += "--trial " + q(activities) + " --out " + q(std::filesystem::absolute(s.out)) +
             " --reference " + q(s.reference) + " --angle " + format(s.angle_deg) + " --duration " +
             format(s.duration_s) + " --end " + format(s.end_s) + " --trial-start " +
             format(s.trialStart_s) + " --trial-end " + format(s.trialEnd_s) + " --trial-dir " +
             q(s.trialDirectory) + " --accuracy " + format(s.integratorAccuracy) + " --sigma-max " +
             format(s.sigmaMax_Pa) + " --threads " + std::to_string(s.threads) + " --model " +
             q(s.model) + " --rom-tolerance " + format(s.romTolerance_m);
    if (!s.muscles.muscleNames.empty()) {
        std::string names;
        for (const std::string& n : s.muscles.muscleNames)
            names += (names.empty() ? "" : ",") + n;
        flags += " --muscles " + q(names);
    }
    if (s.allowMissingMuscles)
        flags += " --allow-missing";
    if (!s.trialModelLandmarks)
        flags += " --trial-markers";
    return flags;
}

std::string findExecutable(const char* argv0) {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::absolute(argv0).string() : self.string();
}

std::string g_executable;

// The program once its flags are parsed.
int run(Arguments& a) {
    if (a.list) {
        for (const std::string& n : Scenario::getPredefinedNames())
            std::cout << n << "  " << Scenario::makePredefined(n).describe();
        return 0;
    }
    a.study.activities = a.activities.empty() ? std::vector<std::string>{"flexion"} : a.activities;
    if (!a.caseScenario.empty()) {
        // one job: --activity/--trial given on a job line names its case's activity
        StudyCase c{a.caseScenario,
                    a.caseActivity.empty() ? a.study.activities.front() : a.caseActivity,
                    a.caseModel};
        const StudyCaseResult r = runStudyCase(c, a.study);
        std::cout << c.getId() << ": " << (r.completed ? "completed" : "INCOMPLETE") << ", "
                  << r.steps << " steps, " << r.saturatedSteps << " saturated, range of motion "
                  << r.rangeOfMotion_deg << " of " << r.targetMaxElevation_deg << " deg, wall "
                  << r.wallTime_s << " s" << (r.stopReason.empty() ? "" : ": " + r.stopReason)
                  << "\n";
        for (const std::string& n : r.notes)
            std::cout << "  note: " << n << "\n";
        return r.completed ? 0 : 2;
    }
    if (a.merge) {
        std::cout << "merged " << mergeStudy(a.study) << " cases into " << a.study.out
                  << "/tables\n";
        return 0;
    }
    const std::string flags = makeSharedFlags(a);
    if (a.writeJobs) {
        std::cout << "wrote "
                  << writeStudyJobs(makeStudyCases(a.study), a.study,
                                    "'" + g_executable + "' " + flags)
                  << " and study.sbatch, run_parallel.sh, merge.sh\n";
        return 0;
    }
    const int status = runScenarioStudy(a.study, g_executable, flags, a.jobs);
    std::cout << "study in " << a.study.out << ": tables in " << a.study.out << "/tables"
              << (status ? " (some cases did not complete: see cases/*/summary.csv)" : "") << "\n";
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    g_executable = findExecutable(argv[0]);
    return examples::runProgram<Arguments>(
        argc, argv, "scenario_study",
        "Healthy and clinical scenarios through the same activities on the reduced default "
        "shoulder, merged into comparison tables (see README.md).",
        addFlags, [](Arguments& a) { return run(a); });
}
