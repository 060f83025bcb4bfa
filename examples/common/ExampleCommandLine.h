#pragma once
// The command lines of the example programs and of shellmuscle-verify (CLI11): the validators
// they share, and one parse step so that --help prints every flag with its default and a bad
// flag or value ends the program with a message that names the flag.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <sstream>
#include <string>

namespace shellmuscle::examples {

namespace detail {
inline std::string format(double x) {
    std::ostringstream out;
    out << x;
    return out.str();
}
}  // namespace detail

// A number greater than `lower` (a duration, an accuracy).
inline CLI::Validator greaterThan(double lower) {
    return CLI::Validator(
        [lower](std::string& text) -> std::string {
            double x = 0;
            if (!CLI::detail::lexical_cast(text, x))
                return "needs a number, got '" + text + "'";
            return x > lower ? std::string()
                             : "needs a number > " + detail::format(lower) + ", got " + text;
        },
        "> " + detail::format(lower));
}

// A number of at least `lower`.
inline CLI::Validator noLessThan(double lower) {
    return CLI::Validator(
        [lower](std::string& text) -> std::string {
            double x = 0;
            if (!CLI::detail::lexical_cast(text, x))
                return "needs a number, got '" + text + "'";
            return x >= lower ? std::string()
                              : "needs a number >= " + detail::format(lower) + ", got " + text;
        },
        ">= " + detail::format(lower));
}

// A number in [lower, upper].
inline CLI::Validator between(double lower, double upper) {
    return CLI::Validator(
        [lower, upper](std::string& text) -> std::string {
            double x = 0;
            if (!CLI::detail::lexical_cast(text, x))
                return "needs a number, got '" + text + "'";
            return x >= lower && x <= upper ? std::string()
                                            : "needs a number in [" + detail::format(lower) + ", " +
                                                  detail::format(upper) + "], got " + text;
        },
        "in [" + detail::format(lower) + ", " + detail::format(upper) + "]");
}

// An integer of at least `lower` (element and grid counts).
inline CLI::Validator atLeast(int lower) {
    return CLI::Validator(
        [lower](std::string& text) -> std::string {
            long long n = 0;
            if (!CLI::detail::lexical_cast(text, n))
                return "needs an integer, got '" + text + "'";
            return n >= lower ? std::string()
                              : "needs an integer >= " + std::to_string(lower) + ", got " + text;
        },
        ">= " + std::to_string(lower));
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
    try {
        app.parse(argc, argv);
        return -1;
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : errorStatus;
    }
}

// The main of an example: parses the flags into a default `Settings` with
// `addFlags(app, settings)` (see parseCommandLine), then returns `run(settings)`, or 1 after an
// exception, whose message goes to stderr after the program's name.
template <class Settings, class AddFlags, class Run>
int runProgram(int argc, char** argv, const std::string& name, const std::string& description,
               AddFlags&& addFlags, Run&& run) {
    Settings settings;
    const int status = parseCommandLine(argc, argv, name, description,
                                        [&](CLI::App& app) { addFlags(app, settings); });
    if (status >= 0)
        return status;
    try {
        return run(settings);
    } catch (const std::exception& e) {
        const std::string message = e.what();
        std::cerr << (message.rfind(name + ":", 0) == 0 ? "" : name + ": ") << message << "\n";
        return 1;
    }
}

}  // namespace shellmuscle::examples
