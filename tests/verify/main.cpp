// shellmuscle-verify: runs the verification suites and prints one CSV row per check.
// Usage: shellmuscle-verify [--quick] [--convergence] [--list] [--check NAME] [suite ...|all]
// (--check NAME: only the checks of that name in the chosen suites, see --list; --help)
// Exit status: 0 if every row passed, 1 if any failed, 2 on bad usage.

#include "VerifyRegistry.h"

#include "ExampleCommandLine.h"

#include <exception>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using shellmuscle::verify::Options;
using shellmuscle::verify::registry;
using shellmuscle::verify::Row;

namespace {

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (char c : text)
        quoted += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    bool list = false;
    std::vector<std::string> checkNames, suiteNames;
    std::set<std::string> known;
    for (const auto& check : registry())
        known.insert(check.suite);
    std::string suitesText;
    for (const auto& suite : known)
        suitesText += " " + suite;
    auto addFlags = [&](CLI::App& app) {
        app.add_flag("--quick", options.quick, "coarser meshes (smoke runs)");
        app.add_flag("--convergence", options.convergence,
                     "also print mesh-convergence tables to stderr");
        app.add_flag("--list", list,
                     "list the chosen checks (suite,check) instead of running them");
        app.add_option("--check", checkNames,
                       "only the checks of that name in the chosen suites (repeatable, see --list)")
            ->type_name("NAME")
            ->default_str("every check")
            ->allow_extra_args(false);
        std::vector<std::string> allowed(known.begin(), known.end());
        allowed.push_back("all");
        app.add_option("suites", suiteNames, "the suites to run")
            ->type_name("SUITE")
            ->default_str("all")
            ->check(CLI::IsMember(allowed));
    };
    const int status = shellmuscle::examples::parseCommandLine(
        argc, argv, "shellmuscle-verify",
        "Runs the verification suites and prints one CSV row per check. Exit status: 0 "
        "if every row passed, 1 if any failed, 2 on bad usage. Suites:" +
            suitesText,
        addFlags, 2);
    if (status >= 0)
        return status;
    const std::set<std::string> wanted(suiteNames.begin(), suiteNames.end());
    const std::set<std::string> checks(checkNames.begin(), checkNames.end());  // empty = all
    const bool all = wanted.empty() || wanted.count("all");
    auto chosen = [&](const shellmuscle::verify::Check& check) {
        return (all || wanted.count(check.suite)) && (checks.empty() || checks.count(check.name));
    };
    for (const auto& name : checks) {
        bool found = false;
        for (const auto& check : registry())
            found = found || ((all || wanted.count(check.suite)) && check.name == name);
        if (!found) {
            std::cerr << "shellmuscle-verify: no check '" << name
                      << "' in the chosen suites (see --list)\n";
            return 2;
        }
    }
    if (list) {
        for (const auto& check : registry())
            if (chosen(check))
                std::cout << check.suite << "," << check.name << "\n";
        return 0;
    }

    std::cout << "suite,check,reference,computed,rel_error,tolerance,status\n" << std::flush;
    int failed = 0, total = 0;
    for (const auto& check : registry()) {
        if (!chosen(check))
            continue;
        std::vector<Row> rows;
        try {
            rows = check.run(options);
        } catch (const std::exception& e) {
            Row row;
            row.check = check.name;
            row.status = std::string("ERROR: ") + e.what();
            rows.push_back(row);
        }
        for (auto& row : rows) {
            row.suite = check.suite;
            ++total;
            if (!row.passed)
                ++failed;
            std::ostringstream line;
            line << std::setprecision(6) << row.suite << "," << csvField(row.check) << ","
                 << row.reference << "," << row.computed << "," << row.relError << ","
                 << row.tolerance << "," << csvField(row.status);
            std::cout << line.str() << "\n" << std::flush;
        }
    }
    std::cerr << "shellmuscle-verify: " << (total - failed) << " passed, " << failed << " failed\n";
    return failed == 0 ? 0 : 1;
}
