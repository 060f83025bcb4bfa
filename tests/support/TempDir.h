#pragma once
// Test helper: a fresh temporary folder, removed with everything in it when the object goes.
// Core only (no Simbody), so that every test can use it.

#include <filesystem>
#include <random>
#include <string>
#include <system_error>

namespace shellmuscle::test {

class TempDir {
public:
    TempDir() {
        std::random_device rd;
        m_path = std::filesystem::temp_directory_path() /
                 ("shellmuscle_test_" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(m_path);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(m_path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    /// Path of `name` inside the folder.
    std::string file(const std::string& name) const { return (m_path / name).string(); }
    const std::filesystem::path& getPath() const { return m_path; }

private:
    std::filesystem::path m_path;
};

}  // namespace shellmuscle::test
