// The shared animations for benchmarks: COBRA_DATA, else ../shared/data beside the source tree.
#pragma once
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace cobra::bench {

inline std::filesystem::path data_directory() {
  if (const char* env = std::getenv("COBRA_DATA")) return env;
  return std::filesystem::path(COBRA_SOURCE_DIR) / ".." / "shared" / "data";
}

// Names of the data sets (folders holding NAME.pc2 and NAME.obj); COBRA_BENCH_ONLY=a,b restricts them.
inline std::vector<std::string> data_set_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(data_directory(), ec)) {
    std::string name = entry.path().filename().string();
    if (std::filesystem::exists(entry.path() / (name + ".pc2"))) names.push_back(name);
  }
  if (const char* only = std::getenv("COBRA_BENCH_ONLY")) {
    std::string list = std::string(",") + only + ",";
    names.erase(std::remove_if(names.begin(), names.end(),
                               [&](const std::string& n) { return list.find("," + n + ",") == std::string::npos; }),
                names.end());
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace cobra::bench
