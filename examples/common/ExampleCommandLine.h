#pragma once
// The command lines of the example programs and of shellmuscle-verify (CLI11): the validators
// they share, and one parse step so that --help prints every flag with its default and a bad
// flag or value ends the program with a message that names the flag.

#include <shellmuscle/Error.h>

#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace shellmuscle::examples {

namespace detail {
inline std::string format(double x) {
    std::ostringstream out;
    out << x;
    return out.str();
}
}  // namespace detail

// A number in an interval, its ends included or not: every validator below refuses NaN and,
// with a finite upper end, infinity. The message names the accepted range; CLI11 puts the flag
// in front of it.
inline CLI::Validator interval(double lower, bool lowerIncluded, double upper, bool upperIncluded) {
    const std::string range = (lowerIncluded ? "[" : "(") + detail::format(lower) + ", " +
                              detail::format(upper) + (upperIncluded ? "]" : ")");
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double x = 0;
            if (!CLI::detail::lexical_cast(text, x))
                return "needs a number, got '" + text + "'";
            const bool aboveLower = lowerIncluded ? x >= lower : x > lower;
            const bool belowUpper = upperIncluded ? x <= upper : x < upper;
            return aboveLower && belowUpper ? std::string()
                                            : "needs a number in " + range + ", got " + text;
        },
        "in " + range);
}

// A number in [lower, upper].
inline CLI::Validator between(double lower, double upper) {
    return interval(lower, true, upper, true);
}

// A number in (lower, upper] (a duration, a stress).
inline CLI::Validator above(double lower, double upper) {
    return interval(lower, false, upper, true);
}

// A number in (lower, upper) (an integrator's relative accuracy).
inline CLI::Validator strictlyBetween(double lower, double upper) {
    return interval(lower, false, upper, false);
}

// An integer in [lower, upper] (element and grid counts, threads).
inline CLI::Validator integerBetween(long long lower, long long upper) {
    const std::string range = "[" + std::to_string(lower) + ", " + std::to_string(upper) + "]";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            long long n = 0;
            if (!CLI::detail::lexical_cast(text, n))
                return "needs an integer in " + range + ", got '" + text + "'";
            return n >= lower && n <= upper ? std::string()
                                            : "needs an integer in " + range + ", got " + text;
        },
        "in " + range);
}

// A value that is not a long flag: "--out --help" is a forgotten value, not a folder "--help".
// Every option with a value gets this check (parseCommandLine).
inline CLI::Validator notAFlag() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            return text.rfind("--", 0) == 0 ? "needs a value, got the flag '" + text + "'"
                                            : std::string();
        },
        "");
}

// The names of a comma-separated list ("a,b,c"), surrounding spaces removed. Throws
// CLI::ValidationError naming `flag` for an empty list or an empty name ("a,,b").
inline std::vector<std::string> splitNames(const std::string& flag, const std::string& list) {
    std::vector<std::string> names;
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) {
        const size_t begin = name.find_first_not_of(' '), end = name.find_last_not_of(' ');
        names.push_back(begin == std::string::npos ? "" : name.substr(begin, end - begin + 1));
    }
    if (!list.empty() && list.back() == ',')
        names.push_back("");
    if (names.empty())
        throw CLI::ValidationError(flag, "needs one or more names, got '" + list + "'");
    for (const std::string& name : names)
        if (name.empty())
            throw CLI::ValidationError(flag, "has an empty name in '" + list + "'");
    return names;
}

// Creates the output folder `path` of flag `flag` if needed and checks that a file can be
// written in it, so that a run fails before its work rather than when it writes.
// Throws shellmuscle::Error naming the flag and the folder.
inline void prepareOutputFolder(const std::string& flag, const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code error;
    fs::create_directories(path, error);
    if (error || !fs::is_directory(path))
        throw Error(flag + ": cannot create the output folder '" + path +
                    "': " + (error ? error.message() : "it is not a folder"));
    const fs::path probe = fs::path(path) / ".shellmuscle_write_test";
    bool writable = false;
    {
        std::ofstream out(probe);
        writable = static_cast<bool>(out << "test\n");
    }
    fs::remove(probe, error);
    if (!writable)
        throw Error(flag + ": cannot write in the output folder '" + path + "'");
}

// Parses the command line of program `name`, whose flags `addFlags(app)` adds to a CLI::App
// that prints every default in --help. Returns -1 to go on, else the exit status: 0 after --help
// (printed to stdout), `errorStatus` after a bad flag or value (the message, naming the flag, on
// stderr).
template <class AddFlags>
int parseCommandLine(int argc, char** argv, const std::string& name, const std::string& description,
                     AddFlags&& addFlags, int errorStatus = 1) {
    CLI::App app{description, name};
    app.option_defaults()->always_capture_default();
    app.set_help_flag("-h,--help", "print the flags with their defaults and exit");
    addFlags(app);
    // "--out --help" would otherwise make a folder named --help and run
    for (CLI::Option* option : app.get_options())
        if (option->get_items_expected_max() > 0)
            option->check(notAFlag());
    try {
        app.parse(argc, argv);
        return -1;
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : errorStatus;
    }
}

// Returns `run()`, or 1 after an exception of any type, whose message goes to stderr after the
// program's name: no error leaves a program as an uncaught exception.
template <class Run>
int runGuarded(const std::string& name, Run&& run) {
    try {
        return run();
    } catch (const std::exception& e) {
        const std::string message = e.what();
        std::cerr << (message.rfind(name + ":", 0) == 0 ? "" : name + ": ") << message << "\n";
    } catch (...) {
        std::cerr << name << ": stopped by an exception of unknown type\n";
    }
    return 1;
}

// The main of an example: parses the flags into a default `Settings` with
// `addFlags(app, settings)` (see parseCommandLine), then returns `run(settings)`, or 1 after an
// exception (see runGuarded).
template <class Settings, class AddFlags, class Run>
int runProgram(int argc, char** argv, const std::string& name, const std::string& description,
               AddFlags&& addFlags, Run&& run) {
    Settings settings;
    const int status = parseCommandLine(argc, argv, name, description,
                                        [&](CLI::App& app) { addFlags(app, settings); });
    if (status >= 0)
        return status;
    return runGuarded(name, [&] { return run(settings); });
}

}  // namespace shellmuscle::examples
