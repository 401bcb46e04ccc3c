// Temporary folders and the location of the shared data sets for tests.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

namespace cobra {

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() / ("cobra_test_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

// COBRA_DATA, else ../shared/data beside the source tree (COBRA_SOURCE_DIR is set by CMake).
inline std::filesystem::path data_directory() {
  if (const char* env = std::getenv("COBRA_DATA")) return env;
  return std::filesystem::path(COBRA_SOURCE_DIR) / ".." / "shared" / "data";
}

}  // namespace cobra
