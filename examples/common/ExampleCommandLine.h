#pragma once
// The command lines of the example programs and of shellmuscle-verify (CLI11): the validators
// they share, and one parse step so that --help prints every flag with its default and a bad
// flag or value ends the program with a message that names the flag.

#include <CLI/CLI.hpp>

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

// Options added after this print their default value in --help.
inline void showDefaults(CLI::App& app) {
    app.option_defaults()->always_capture_default();
    app.set_help_flag("-h,--help", "print the flags with their defaults and exit");
}

// Parses the command line. Returns -1 to go on, else the exit status: 0 after --help (printed
// to stdout), `errorStatus` after a bad flag or value (the message, naming the flag, on stderr).
inline int parseCommandLine(CLI::App& app, int argc, char** argv, int errorStatus = 1) {
    try {
        app.parse(argc, argv);
        return -1;
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : errorStatus;
    }
}

}  // namespace shellmuscle::examples
