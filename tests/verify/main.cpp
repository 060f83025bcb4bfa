// shellmuscle-verify: runs the verification suites and prints one CSV row per check.
// Usage: shellmuscle-verify [--quick] [--convergence] [--list] [--check NAME] [suite ...|all]
// (--check NAME: only the checks of that name in the chosen suites, see --list)
// Exit status: 0 if every row passed, 1 if any failed, 2 on bad usage.

#include "VerifyRegistry.h"

#include <exception>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>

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

void printUsage(std::ostream& out) {
    std::set<std::string> suites;
    for (const auto& check : registry())
        suites.insert(check.suite);
    out << "usage: shellmuscle-verify [--quick] [--convergence] [--list] [--check NAME] "
           "[suite ...|all]\n"
        << "suites:";
    for (const auto& s : suites)
        out << " " << s;
    out << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    std::set<std::string> wanted;
    bool list = false;
    std::set<std::string> checks;  // empty = every check of the suites
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--check") {
            if (i + 1 >= argc) {
                std::cerr << "shellmuscle-verify: --check needs a check name\n";
                return 2;
            }
            checks.insert(argv[++i]);
        } else if (arg == "--quick") {
            options.quick = true;
        } else if (arg == "--convergence") {
            options.convergence = true;
        } else if (arg == "--list") {
            list = true;
        } else if (arg == "--help" || arg == "-h") {
            printUsage(std::cout);
            return 0;
        } else if (!arg.empty() && arg[0] == '-') {
            std::cerr << "shellmuscle-verify: unknown option " << arg << "\n";
            printUsage(std::cerr);
            return 2;
        } else {
            wanted.insert(arg);
        }
    }
    std::set<std::string> known;
    for (const auto& check : registry())
        known.insert(check.suite);
    for (const auto& suite : wanted) {
        if (suite != "all" && !known.count(suite)) {
            std::cerr << "shellmuscle-verify: unknown suite '" << suite << "'\n";
            printUsage(std::cerr);
            return 2;
        }
    }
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
