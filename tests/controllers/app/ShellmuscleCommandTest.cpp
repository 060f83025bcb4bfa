// The shellmuscle command as a user runs it: --help of every subcommand, exit status 1 with a
// message naming the bad flag or file, and `run abduction` end to end on a short duration, which
// writes every file it lists; its PNGs decode and are not blank, its summary.json parses and its
// RMSE per landmark is the RMS of the CSV's error column.

#include <shellmuscle/app/ShoulderRun.h>

#include <support/SharedData.h>
#include <support/TempDir.h>

#include <gtest/gtest.h>
#include <png.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#ifndef SHELLMUSCLE_COMMAND
#error "SHELLMUSCLE_COMMAND must be defined (the path of build/bin/shellmuscle)"
#endif

using namespace shellmuscle;
namespace fs = std::filesystem;

namespace {

struct CommandResult {
    int status = -1;  ///< exit status
    std::string out, err;
};

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// runs the command with `arguments` (shell words), stdout and stderr to files
CommandResult runCommand(const std::string& arguments) {
    static test::TempDir logs;
    static int count = 0;
    const std::string out = logs.file("out" + std::to_string(count) + ".txt");
    const std::string err = logs.file("err" + std::to_string(count++) + ".txt");
    const std::string command =
        std::string(SHELLMUSCLE_COMMAND) + " " + arguments + " >" + out + " 2>" + err;
    const int raw = std::system(command.c_str());
    CommandResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = readText(out);
    r.err = readText(err);
    return r;
}

// a decoded PNG as 8-bit RGBA
struct Image {
    png_uint_32 width = 0, height = 0;
    std::vector<png_byte> rgba;
};

Image readPng(const std::string& path) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    Image out;
    if (!png_image_begin_read_from_file(&image, path.c_str()))
        return out;
    image.format = PNG_FORMAT_RGBA;
    out.rgba.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
        png_image_free(&image);
        out.rgba.clear();
        return out;
    }
    out.width = image.width;
    out.height = image.height;
    return out;
}

}  // namespace

TEST(ShellmuscleCommand, EverySubcommandHasHelpWithExamples) {
    for (const char* sub : {"", "run", "scenario", "info", "generate", "verify"}) {
        const CommandResult r = runCommand(std::string(sub) + " --help");
        EXPECT_EQ(r.status, 0) << sub << ": " << r.err;
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
        EXPECT_NE(r.out.find("Example"), std::string::npos) << sub << ": no examples";
    }
    const CommandResult run = runCommand("run --help");
    for (const char* flag : {"--model", "--hand-load-kg", "--duration", "--threads", "--out"})
        EXPECT_NE(run.out.find(flag), std::string::npos) << flag;
    for (const char* activity : {"comb_hair", "drink", "reach_across", "back_pocket"})
        EXPECT_NE(run.out.find(activity), std::string::npos) << activity;
    const CommandResult top = runCommand("--help");
    EXPECT_NE(top.out.find("Exit status"), std::string::npos);
}

TEST(ShellmuscleCommand, BadInputExitsOneNamingTheFlagOrFile) {
    struct Case {
        std::string arguments, named;
    };
    const test::TempDir dir;
    const std::vector<Case> cases = {
        {"", "subcommand"},
        {"jump", "jump"},
        {"run juggling --out " + dir.file("a"), "juggling"},
        {"run abduction --amplitude 4 --out " + dir.file("a"), "--amplitude"},
        {"run abduction --hand-load-kg -1 --out " + dir.file("a"), "--hand-load-kg"},
        {"run abduction --threads 0 --out " + dir.file("a"), "--threads"},
        {"run abduction --control-rate 5 --out " + dir.file("a"), "--control-rate"},
        {"run abduction --no-such-flag", "--no-such-flag"},
        {"run " + dir.file("missing.trc"), "missing.trc"},
        {"run " + dir.file("missing.mot"), "missing.mot"},
        {"run abduction --model " + dir.file("missing.osim"), "missing.osim"},
        {"run abduction --model " + dir.file("a.txt"), "a.txt"},
        {"info " + dir.file("missing.osim"), "missing.osim"},
        {"generate --model " + dir.file("other.osim"), "other.osim"},
    };
    for (const Case& c : cases) {
        const CommandResult r = runCommand(c.arguments);
        EXPECT_EQ(r.status, 1) << c.arguments << "\n" << r.out << r.err;
        EXPECT_NE((r.out + r.err).find(c.named), std::string::npos)
            << c.arguments << ": the message must name " << c.named << "\n"
            << r.err;
    }
    // a .mot needs the model whose coordinates it holds
    std::ofstream(dir.file("trial.mot")) << "Coordinates\nendheader\ntime\tq\n0\t0\n";
    const CommandResult mot = runCommand("run " + dir.file("trial.mot"));
    EXPECT_EQ(mot.status, 1);
    EXPECT_NE(mot.err.find("--motion-model"), std::string::npos) << mot.err;
}

// 1 s of the abduction at 0.3 of its amplitude (27 deg): about 15 s with the model's build.
TEST(ShellmuscleCommand, RunAbductionWritesEveryFile) {
    const test::TempDir dir;
    const fs::path out = dir.getPath() / "results";
    const CommandResult r = runCommand(
        "run abduction --duration 1 --amplitude 0.3 --vtp-frames 2 "
        "--pictures 2 --out " +
        out.string());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    // not a terminal: the progress is printed as lines, the last one at the end
    EXPECT_NE(r.err.find("1.00 / 1.00 s simulated"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("saturated 0"), std::string::npos) << r.err;

    const nlohmann::json summary = nlohmann::json::parse(readText(out / "summary.json"));
    EXPECT_TRUE(summary.at("completed").get<bool>());
    EXPECT_EQ(summary.at("steps").get<int>(), 100);
    EXPECT_EQ(summary.at("saturated_steps").get<int>(), 0);
    EXPECT_GT(summary.at("real_time_factor").get<double>(), 0);
    EXPECT_GT(summary.at("gh_force_peak_N").get<double>(),
              summary.at("gh_force_mean_N").get<double>());
    EXPECT_EQ(summary.at("peak_activation").size(), 7u);
    std::set<std::string> files;
    for (const auto& f : summary.at("files"))
        files.insert(f.get<std::string>());
    for (const char* f : {"run.csv", "run.sto", "run.pvd", "summary.json"})
        EXPECT_TRUE(files.count(f)) << f;
    for (const char* plot :
         {"landmark_error", "activations", "gh_force", "gh_angle", "joint_angles"}) {
        EXPECT_TRUE(files.count(std::string("plots/") + plot + ".png")) << plot;
        EXPECT_TRUE(files.count(std::string("plots/") + plot + ".svg")) << plot;
    }
    int pictures = 0;
    for (const std::string& f : files) {
        EXPECT_TRUE(fs::exists(out / f)) << f;
        EXPECT_GT(fs::file_size(out / f), 100u) << f;
        if (f.rfind("pictures/", 0) == 0)
            ++pictures;
        if (f.size() > 4 && f.substr(f.size() - 4) == ".svg") {
            EXPECT_NE(readText(out / f).find("<svg"), std::string::npos) << f;
        }
        if (f.size() > 4 && f.substr(f.size() - 4) == ".png") {
            const Image image = readPng((out / f).string());
            ASSERT_FALSE(image.rgba.empty()) << f << " does not decode";
            EXPECT_GE(image.width, 400u) << f;
            // not blank: many colours, and a good share of pixels differ from the corner's
            std::set<uint32_t> colours;
            size_t differing = 0;
            const png_byte* corner = image.rgba.data();
            for (size_t p = 0; p < image.rgba.size(); p += 4) {
                const png_byte* px = image.rgba.data() + p;
                colours.insert(uint32_t(px[0]) << 16 | uint32_t(px[1]) << 8 | px[2]);
                if (std::abs(px[0] - corner[0]) + std::abs(px[1] - corner[1]) +
                        std::abs(px[2] - corner[2]) >
                    30)
                    ++differing;
            }
            EXPECT_GT(colours.size(), 20u) << f;
            EXPECT_GT(double(differing) / (image.width * image.height), 0.01) << f;
        }
    }
    EXPECT_EQ(pictures, 4) << "two frames, two views";

    // the .pvd lists .vtp frames that exist: bones and muscles at t = 0 and two more times
    const std::string pvd = readText(out / "run.pvd");
    const std::regex dataset("file=\"([^\"]+)\"");
    int frames = 0;
    for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataset);
         it != std::sregex_iterator(); ++it, ++frames)
        EXPECT_TRUE(fs::exists(out / (*it)[1].str())) << (*it)[1].str();
    EXPECT_EQ(frames, 3 * (5 + 7)) << "three times, five bones and seven muscles";

    // the summary's RMSE is the CSV's
    for (const char* landmark : {"EM", "EL"}) {
        const double csv_mm = 1e3 * app::calcCsvRmsError_m((out / "run.csv").string(), landmark);
        const double json_mm = summary.at("rmse_mm").at(landmark).get<double>();
        EXPECT_NEAR(json_mm, csv_mm, 1e-6 * csv_mm + 1e-12) << landmark;
        EXPECT_LT(json_mm, 0.5) << landmark;
    }
    // the per-step columns of the full-shoulder runs
    const std::string csv = readText(out / "run.csv");
    const std::string header = csv.substr(0, csv.find('\n'));
    for (const char* c : {"gh_force_N", "gh_compression_N", "gh_shear_superior_N",
                          "gh_shear_anterior_N", "gh_angle_deg", "gh_outside_rim",
                          "activation_supraspinatus", "activation_deltoid_middle"})
        EXPECT_NE(header.find(c), std::string::npos) << c;
    const std::string sto = readText(out / "run.sto");
    EXPECT_NE(sto.find("endheader"), std::string::npos);
    EXPECT_NE(sto.find("gh_force_N"), std::string::npos);
}

// A run that stops before its end (here the numerical guard on a target that turns NaN after
// 0.2 s) exits with 2, names the culprit and the time, and writes its record as far as it went
// under a _partial name.
TEST(ShellmuscleCommand, RunStoppedMidWayExitsTwoWithPartialFiles) {
    const test::TempDir dir;
    const fs::path out = dir.getPath() / "results";
    const CommandResult r = runCommand(
        "run abduction --duration 1 --amplitude 0.3 --nan-target-after 0.2 --vtp-frames 1 "
        "--pictures 0 --no-plots --out " +
        out.string());
    ASSERT_EQ(r.status, 2) << r.out << r.err;
    const std::string culprit = "landmark 'EM' is not finite at t = 0.21 s";
    EXPECT_NE(r.err.find("INCOMPLETE"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(culprit), std::string::npos) << r.err;

    const nlohmann::json summary = nlohmann::json::parse(readText(out / "summary.json"));
    EXPECT_FALSE(summary.at("completed").get<bool>());
    EXPECT_NE(summary.at("stop_reason").get<std::string>().find(culprit), std::string::npos);
    EXPECT_EQ(summary.at("steps").get<int>(), 21);
    std::set<std::string> files;
    for (const auto& f : summary.at("files"))
        files.insert(f.get<std::string>());
    for (const char* f : {"run_partial.csv", "run_partial.sto", "summary.json"}) {
        EXPECT_TRUE(files.count(f)) << f;
        EXPECT_TRUE(fs::exists(out / f)) << f;
    }
    EXPECT_FALSE(fs::exists(out / "run.csv"));
    EXPECT_FALSE(fs::exists(out / "run.sto"));

    // the steps from 0 to 0.2 s, every value finite
    std::ifstream csv(out / "run_partial.csv");
    std::string line;
    std::getline(csv, line);
    int rows = 0;
    double lastTime = NAN;
    while (std::getline(csv, line)) {
        std::stringstream fields(line);
        std::string field;
        for (int c = 0; std::getline(fields, field, ','); ++c) {
            if (field.empty())
                continue;
            const double v = std::strtod(field.c_str(), nullptr);
            EXPECT_TRUE(std::isfinite(v) && field.find("nan") == std::string::npos)
                << "row " << rows << " column " << c << ": " << field;
            if (c == 0)
                lastTime = v;
        }
        ++rows;
    }
    EXPECT_EQ(rows, 21);
    EXPECT_NEAR(lastTime, 0.2, 1e-9);
}

namespace {

// `scenario ... --duration 1 --amplitude 0.3` (27 deg of abduction in 1 s, tracked on the intact
// shoulder) into `out`, then its comparison summary.json
nlohmann::json runScenario(const std::string& scenario, const fs::path& out,
                           const std::string& flags = "--no-plots --pictures 0 --vtp-frames 0") {
    const CommandResult r =
        runCommand("scenario " + scenario + " --activity abduction --duration 1 --amplitude 0.3 " +
                   flags + " --quiet --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    if (r.status != 0 || !fs::exists(out / "summary.json"))
        return {};
    return nlohmann::json::parse(readText(out / "summary.json"));
}

// the comparison's figures are those of the two runs' own summaries
void expectComparisonOfTheRuns(const nlohmann::json& c, const fs::path& out) {
    const std::string folder = c.at("with_scenario").at("folder").get<std::string>();
    const nlohmann::json intact = nlohmann::json::parse(readText(out / "intact" / "summary.json"));
    const nlohmann::json changed = nlohmann::json::parse(readText(out / folder / "summary.json"));
    EXPECT_TRUE(intact.at("completed").get<bool>());
    EXPECT_TRUE(changed.at("completed").get<bool>());
    EXPECT_EQ(intact.at("scenario").get<std::string>(), "healthy");
    EXPECT_EQ(changed.at("scenario").get<std::string>(), c.at("scenario").get<std::string>());
    for (const char* f : {"gh_force_peak_N", "gh_force_mean_N"})
        EXPECT_NEAR(c.at("difference").at(f).get<double>(),
                    changed.at(f).get<double>() - intact.at(f).get<double>(), 1e-9)
            << f;
    for (const auto& [muscle, a] : c.at("difference").at("activation").items()) {
        EXPECT_NEAR(a.at("intact_peak").get<double>(),
                    intact.at("peak_activation").at(muscle).get<double>(), 1e-12)
            << muscle;
        if (changed.at("peak_activation").contains(muscle))
            EXPECT_NEAR(a.at("scenario_peak").get<double>(),
                        changed.at("peak_activation").at(muscle).get<double>(), 1e-12)
                << muscle;
        else
            EXPECT_TRUE(a.at("scenario_peak").is_null()) << muscle << " was removed";
    }
    // the intact shoulder tracks the 27 deg: its range of motion is the targets' top
    EXPECT_GT(c.at("intact").at("range_of_motion_deg").get<double>(), 25);
    for (const auto& f : c.at("files"))
        EXPECT_TRUE(fs::exists(out / f.get<std::string>())) << f;
}

bool notesMention(const nlohmann::json& run, const std::string& text) {
    for (const auto& n : run.at("notes"))
        if (n.get<std::string>().find(text) != std::string::npos)
            return true;
    return false;
}

}  // namespace

// A supraspinatus tear: the muscle is removed, the comparison has both runs, the differences of
// their summaries and the comparison plots.
TEST(ShellmuscleCommand, ScenarioTearAgainstTheIntactShoulder) {
    const test::TempDir dir;
    const fs::path out = dir.getPath() / "tear";
    const nlohmann::json c =
        runScenario("tear --muscle supraspinatus", out, "--pictures 0 --vtp-frames 0");
    ASSERT_FALSE(c.is_null());
    EXPECT_EQ(c.at("scenario").get<std::string>(), "tear_supraspinatus");
    EXPECT_TRUE(c.at("completed").get<bool>());
    expectComparisonOfTheRuns(c, out);
    const nlohmann::json& muscles = c.at("with_scenario").at("muscles");
    EXPECT_EQ(muscles.size(), 6u);
    for (const auto& m : muscles)
        EXPECT_NE(m.get<std::string>(), "supraspinatus");
    EXPECT_TRUE(notesMention(c.at("with_scenario"), "removed (torn): supraspinatus"));
    // the other abductors make up for the torn one
    EXPECT_GT(c.at("difference")
                  .at("activation")
                  .at("deltoid_middle")
                  .at("peak_difference")
                  .get<double>(),
              0);
    for (const char* plot : {"compare_gh_force", "compare_activations", "compare_elevation"})
        for (const char* ext : {".png", ".svg"}) {
            const fs::path p = out / "plots" / (std::string(plot) + ext);
            EXPECT_TRUE(fs::exists(p)) << p;
            if (fs::exists(p))
                EXPECT_GT(fs::file_size(p), 1000u) << p;
        }
}

// A paralysed infraspinatus keeps its place in the model but develops no active force.
TEST(ShellmuscleCommand, ScenarioParalysisAgainstTheIntactShoulder) {
    const test::TempDir dir;
    const fs::path out = dir.getPath() / "paralysis";
    const nlohmann::json c = runScenario("paralysis --muscle infraspinatus", out);
    ASSERT_FALSE(c.is_null());
    EXPECT_EQ(c.at("scenario").get<std::string>(), "paralysis_infraspinatus");
    expectComparisonOfTheRuns(c, out);
    EXPECT_EQ(c.at("with_scenario").at("muscles").size(), 7u);
    EXPECT_TRUE(notesMention(c.at("with_scenario"), "paralysed: infraspinatus"));
}

// The reverse arthroplasty moves the joint and regenerates the muscles on the humerus (cached:
// minutes the first time).
TEST(ShellmuscleCommand, ScenarioRsaAgainstTheIntactShoulder) {
    const test::TempDir dir;
    const fs::path out = dir.getPath() / "rsa";
    const nlohmann::json c = runScenario("rsa", out);
    ASSERT_FALSE(c.is_null());
    EXPECT_EQ(c.at("scenario").get<std::string>(), "rsa");
    expectComparisonOfTheRuns(c, out);
    EXPECT_TRUE(notesMention(c.at("with_scenario"), "reverse arthroplasty"));
    EXPECT_TRUE(notesMention(c.at("with_scenario"), "regenerated:"));
}

// A transfer needs a pectoralis major, which the default model lacks; unknown scenarios and
// muscles are refused before any run. Each exits 1 naming what is wrong.
TEST(ShellmuscleCommand, ScenarioBadInputExitsOneNamingIt) {
    const test::TempDir dir;
    struct Case {
        std::string arguments, named;
    };
    const std::vector<Case> cases = {
        {"scenario amputation", "amputation"},
        {"scenario paralysis --muscle nosuchmuscle", "nosuchmuscle"},
        {"scenario tear --muscle biceps", "biceps"},
        {"scenario tear_ssp --muscle infraspinatus", "takes no --muscle"},
        {"scenario transfer", "no PMC muscle"},
        {"scenario paralysis --activation-scale 2", "--activation-scale"},
        {"scenario tear --activity juggling", "juggling"},
        {"scenario", "scenario"},
    };
    for (const Case& c : cases) {
        const CommandResult r = runCommand(c.arguments + " --out " + dir.file("out"));
        EXPECT_EQ(r.status, 1) << c.arguments << "\n" << r.out << r.err;
        EXPECT_NE((r.out + r.err).find(c.named), std::string::npos)
            << c.arguments << ": the message must name " << c.named << "\n"
            << r.err;
    }
    EXPECT_FALSE(fs::exists(dir.file("out") + "/intact")) << "nothing is run for bad input";
}

// `run --model file.osim`: the reduced shoulder of the imported thoracoscapular subject model
// (Seth et al. 2019) with its eleven rotator cuff and deltoid paths as surface muscles tracks
// the short abduction as the default model does.
TEST(ShellmuscleCommand, RunOnImportedOsimModel) {
    const fs::path osim =
        test::getSharedDataPath("thoracoscapular-seth2019/TSM_subject_noWeight.osim");
    SHELLMUSCLE_REQUIRE_SHARED_DATA(osim);
    const test::TempDir dir;
    const fs::path out = dir.getPath() / "osim";
    const CommandResult r =
        runCommand("run abduction --duration 1 --amplitude 0.3 --model " + osim.string() +
                   " --vtp-frames 1 --pictures 1 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const nlohmann::json summary = nlohmann::json::parse(readText(out / "summary.json"));
    EXPECT_EQ(summary.at("model").get<std::string>(), osim.string());
    EXPECT_TRUE(summary.at("completed").get<bool>());
    EXPECT_EQ(summary.at("saturated_steps").get<int>(), 0);
    const nlohmann::json& peak = summary.at("peak_activation");
    EXPECT_EQ(peak.size(), 11u);
    for (const char* m : {"Supraspinatus_A", "Infraspinatus_S", "Subscapularis_M",
                          "DeltoideusScapula_M", "TeresMinor"})
        EXPECT_TRUE(peak.contains(m)) << m;
    for (const char* landmark : {"EM", "EL"})
        EXPECT_LT(summary.at("rmse_mm").at(landmark).get<double>(), 0.5) << landmark;
    for (const auto& f : summary.at("files"))
        EXPECT_TRUE(fs::exists(out / f.get<std::string>())) << f;
}

// `run --free-girdle`: the full shoulder (free clavicle and scapula) tracks the first second of
// SHRUG01 from its markers registered on the thorax, and writes the run's files and summary.
TEST(ShellmuscleCommand, RunTrialOnTheFreeGirdle) {
    const fs::path trc = test::getSharedDataPath("thoracoscapular-seth2019/markers/SHRUG01.trc");
    SHELLMUSCLE_REQUIRE_SHARED_DATA(trc);
    const test::TempDir dir;
    const fs::path out = dir.getPath() / "free";
    const CommandResult r = runCommand(
        "run " + trc.string() + " --free-girdle --duration 1 --vtp-frames 1 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const nlohmann::json summary = nlohmann::json::parse(readText(out / "summary.json"));
    EXPECT_EQ(summary.at("model").get<std::string>(), "default (free girdle)");
    EXPECT_TRUE(summary.at("completed").get<bool>());
    EXPECT_EQ(summary.at("failed_steps").get<int>(), 0);
    for (const char* landmark : {"EM", "EL"})
        EXPECT_LT(summary.at("rmse_mm").at(landmark).get<double>(), 2.0) << landmark;
    for (const char* landmark : {"AA", "TS", "AI"})
        EXPECT_LT(summary.at("rmse_mm").at(landmark).get<double>(), 4.0) << landmark;
    // the girdle's stand-ins are actuators of the run too
    EXPECT_TRUE(summary.at("peak_activation").contains("levator_scapulae"));
    const std::string csv = readText(out / "run.csv");
    for (const char* column : {"gh_compression_N", "gh_outside_rim", "scapula_lateral_rotation_deg",
                               "activation_supraspinatus"})
        EXPECT_NE(csv.find(column), std::string::npos) << column;
    for (const auto& f : summary.at("files"))
        EXPECT_TRUE(fs::exists(out / f.get<std::string>())) << f;
    // the command runs the default model only
    const CommandResult imported = runCommand(
        "run " + trc.string() + " --free-girdle --model " +
        test::getSharedDataPath("thoracoscapular-seth2019/TSM_subject_noWeight.osim").string());
    EXPECT_EQ(imported.status, 1) << imported.out << imported.err;
    EXPECT_NE(imported.err.find("--free-girdle"), std::string::npos) << imported.err;
}
