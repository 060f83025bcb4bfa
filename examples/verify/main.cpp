// shellmuscle-verify: runs the verification suites and prints one CSV row per check.
// Usage: shellmuscle-verify [--quick] [--convergence] [--list] [suite ...|all]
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
    out << "usage: shellmuscle-verify [--quick] [--convergence] [--list] [suite ...|all]\n"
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
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--quick") {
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
    if (list) {
        for (const auto& check : registry())
            if (all || wanted.count(check.suite))
                std::cout << check.suite << "," << check.name << "\n";
        return 0;
    }

    std::cout << "suite,check,reference,computed,rel_error,tolerance,status\n" << std::flush;
    int failed = 0, total = 0;
    for (const auto& check : registry()) {
        if (!all && !wanted.count(check.suite))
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
