#include "io/obj_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "cobra/error.hpp"
#include "cobra/io.hpp"
#include "io/obj_file.hpp"

namespace fs = std::filesystem;

namespace cobra {
namespace {

// "frame2" < "frame10": digit runs compare by value.
bool natural_less(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(uint8_t(a[i])) && std::isdigit(uint8_t(b[j]))) {
      size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(uint8_t(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(uint8_t(b[j2]))) ++j2;
      std::string na = a.substr(i, i2 - i), nb = b.substr(j, j2 - j);
      na.erase(0, std::min(na.find_first_not_of('0'), na.size()));
      nb.erase(0, std::min(nb.find_first_not_of('0'), nb.size()));
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::string format_pattern(const std::string& pattern, long frame) {
  std::vector<char> buffer(pattern.size() + 32);
  std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), frame);
  return buffer.data();
}

}  // namespace

bool is_printf_pattern(const std::string& path) {
  static const std::regex conversion("%0?[0-9]*d");
  return std::regex_search(fs::path(path).filename().string(), conversion);
}

std::vector<std::string> obj_sequence_files(const std::string& path) {
  std::vector<std::string> files;
  if (is_printf_pattern(path)) {
    // Frames may start at 0 or 1; stop at the first gap after the first hit.
    long first = fs::exists(format_pattern(path, 0)) ? 0 : 1;
    for (long f = first; fs::exists(format_pattern(path, f)); ++f) files.push_back(format_pattern(path, f));
    if (files.empty()) throw Error(ErrorCode::kIo, path + ": no file matches the pattern (tried frames 0 and 1)");
    return files;
  }
  if (!fs::is_directory(path)) throw Error(ErrorCode::kIo, path + ": not a directory or a printf pattern");
  for (const auto& entry : fs::directory_iterator(path)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (entry.is_regular_file() && ext == ".obj") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end(), natural_less);
  if (files.empty()) throw Error(ErrorCode::kIo, path + ": no .obj files in the directory");
  return files;
}

Animation read_obj_sequence(const std::string& path) {
  std::vector<std::string> files = obj_sequence_files(path);
  Animation a;
  ObjMesh first = read_obj(files[0]);
  a.vertices = first.vertex_count();
  a.triangles = std::move(first.triangles);
  a.frames = uint32_t(files.size());
  a.positions.reserve(size_t(a.frames) * a.vertices * 3);
  a.positions.insert(a.positions.end(), first.positions.begin(), first.positions.end());
  for (size_t f = 1; f < files.size(); ++f) {
    ObjMesh frame = read_obj(files[f]);
    if (frame.vertex_count() != a.vertices)
      throw Error(ErrorCode::kBadInput, files[f] + ": frame " + std::to_string(f) + " has " +
                                            std::to_string(frame.vertex_count()) + " vertices, the first frame " +
                                            std::to_string(a.vertices));
    if (frame.triangles != a.triangles)
      throw Error(ErrorCode::kBadInput, files[f] + ": frame " + std::to_string(f) +
                                            " has triangles that differ from the first frame's (" + files[0] + ")");
    a.positions.insert(a.positions.end(), frame.positions.begin(), frame.positions.end());
  }
  return a;
}

void write_obj_sequence(const std::string& pattern, const Animation& a) {
  for (uint32_t f = 0; f < a.frames; ++f) write_file_atomically(format_pattern(pattern, f), obj_bytes(a, f));
}

}  // namespace cobra
