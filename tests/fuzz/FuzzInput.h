#pragma once
// Shared by the libFuzzer targets of this folder: the readers take a path, so each input is
// written to a file of the process's own, then read. A reader may end in shellmuscle::Error (a
// clear error is the expected outcome for malformed data); anything else escapes, and libFuzzer
// reports it as a crash, as it does memory errors, undefined behaviour, leaks and hangs.

#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace shellmuscle::fuzz {

// A folder of this process (under $TMPDIR, else /tmp), made on first use.
inline const std::filesystem::path& getScratchFolder() {
    static const std::filesystem::path folder = [] {
        const char* tmp = std::getenv("TMPDIR");
        std::filesystem::path p = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
                                  ("shellmuscle_fuzz_" + std::to_string(::getpid()));
        std::filesystem::create_directories(p);
        return p;
    }();
    return folder;
}

// Writes the input to `<scratch folder>/input<extension>` and returns that path.
inline std::string writeInput(const uint8_t* data, size_t size, const std::string& extension) {
    const std::string path = (getScratchFolder() / ("input" + extension)).string();
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

inline std::string asText(const uint8_t* data, size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace shellmuscle::fuzz
