#include "io/obj_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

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

}  // namespace

// Substitutes the pattern's %d / %Nd / %0Nd conversion by hand: the pattern is user text, never a printf format.
std::string sequence_file_name(const std::string& pattern, uint32_t frame) {
  const size_t name_start = pattern.size() - fs::path(pattern).filename().string().size();
  for (size_t at = pattern.find('%', name_start); at != std::string::npos; at = pattern.find('%', at + 1)) {
    size_t i = at + 1;
    const bool zero_pad = i < pattern.size() && pattern[i] == '0';
    size_t width = 0;
    while (i < pattern.size() && std::isdigit(uint8_t(pattern[i]))) width = std::min<size_t>(width * 10 + size_t(pattern[i++] - '0'), 64);
    if (i >= pattern.size() || pattern[i] != 'd') continue;
    std::string number = std::to_string(frame);
    if (number.size() < width) number.insert(0, width - number.size(), zero_pad ? '0' : ' ');
    return pattern.substr(0, at) + number + pattern.substr(i + 1);
  }
  throw Error(ErrorCode::kInvalidArgument, pattern + ": no %d conversion in the file name");
}

// A "%d", "%4d" or "%04d" conversion in the file name.
bool is_printf_pattern(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  for (size_t at = name.find('%'); at != std::string::npos; at = name.find('%', at + 1)) {
    size_t i = at + 1;
    while (i < name.size() && std::isdigit(uint8_t(name[i]))) ++i;
    if (i < name.size() && name[i] == 'd') return true;
  }
  return false;
}

std::vector<std::string> obj_sequence_files(const std::string& path) {
  std::vector<std::string> files;
  if (is_printf_pattern(path)) {
    // Frames may start at 0 or 1; stop at the first gap after the first hit.
    uint32_t first = fs::exists(sequence_file_name(path, 0)) ? 0 : 1;
    for (uint32_t f = first; fs::exists(sequence_file_name(path, f)); ++f) files.push_back(sequence_file_name(path, f));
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
  a.attributes = obj_attributes(first);  // the first frame's texture coordinates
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

}  // namespace cobra
