#pragma once
// The third-party data beside the checkout (../shared/data) that some tests and verification rows
// read, never copied into the repository. Without it such a test skips, except in CI (environment
// variable CI=true), where a missing data folder fails the test: a CI run must not pass by
// skipping what it is there to check.
//
// Needs the compile definition SHELLMUSCLE_SHARED_DATA_DIR (tests/CMakeLists.txt,
// tests/verify/CMakeLists.txt); the environment variable of the same name overrides it at run
// time.

#include <cstdlib>
#include <filesystem>
#include <string>

#ifndef SHELLMUSCLE_SHARED_DATA_DIR
#error "SHELLMUSCLE_SHARED_DATA_DIR must be defined (the compiled-in ../shared/data)"
#endif

namespace shellmuscle::test {

/// The shared data folder: $SHELLMUSCLE_SHARED_DATA_DIR when set and not empty, else the path
/// compiled in (the checkout's ../shared/data).
inline std::filesystem::path getSharedDataDir() {
    const char* override = std::getenv("SHELLMUSCLE_SHARED_DATA_DIR");
    if (override != nullptr && *override != '\0')
        return std::filesystem::path(override);
    return std::filesystem::path(SHELLMUSCLE_SHARED_DATA_DIR);
}

/// A file or folder of the shared data, `relative` to getSharedDataDir().
inline std::filesystem::path getSharedDataPath(const std::string& relative) {
    return getSharedDataDir() / relative;
}

/// True when the environment variable CI is "true", as CI sets it.
inline bool isContinuousIntegration() {
    const char* ci = std::getenv("CI");
    return ci != nullptr && std::string(ci) == "true";
}

/// What is missing, for a skip note or a failure: the path, and in CI why that is an error.
inline std::string describeMissingSharedData(const std::filesystem::path& path) {
    std::string message = "shared data " + path.string() + " absent";
    if (isContinuousIntegration())
        message +=
            " (CI=true: the shared data must be present; set SHELLMUSCLE_SHARED_DATA_DIR "
            "if it is elsewhere)";
    return message;
}

}  // namespace shellmuscle::test

/// In a GoogleTest body or SetUp(): returns from it unless `required` (a file or folder of the
/// shared data) exists, with GTEST_SKIP outside CI and FAIL in CI.
#define SHELLMUSCLE_REQUIRE_SHARED_DATA(required)                               \
    do {                                                                        \
        const std::filesystem::path shellmuscleRequiredData_ = (required);      \
        if (!std::filesystem::exists(shellmuscleRequiredData_)) {               \
            if (::shellmuscle::test::isContinuousIntegration())                 \
                FAIL() << ::shellmuscle::test::describeMissingSharedData(       \
                    shellmuscleRequiredData_);                                  \
            else                                                                \
                GTEST_SKIP() << ::shellmuscle::test::describeMissingSharedData( \
                                    shellmuscleRequiredData_)                   \
                             << ": skipping";                                   \
        }                                                                       \
    } while (false)
