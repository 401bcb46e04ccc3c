// Clip tables for point caches: a text table (one clip a line: name, first frame, frame count, optional frame rate;
// '#' starts a comment) or a JSON array of {"name", "first", "count", "fps"}.
#include <nlohmann/json.hpp>
#include <sstream>

#include "cobra/error.hpp"
#include "cobra/io.hpp"

namespace cobra {
namespace {

[[noreturn]] void bad(const std::string& path, const std::string& problem) {
  throw Error(ErrorCode::kBadInput, path + ": " + problem);
}

std::vector<Clip> json_clips(const std::string& text, const std::string& path) {
  std::vector<Clip> clips;
  try {
    const nlohmann::json table = nlohmann::json::parse(text);
    if (!table.is_array()) bad(path, "a JSON clip table is an array of {name, first, count, fps}");
    for (const nlohmann::json& entry : table) {
      Clip c;
      c.name = entry.at("name").get<std::string>();
      c.first_frame = entry.at("first").get<uint32_t>();
      c.frames = entry.at("count").get<uint32_t>();
      c.frame_rate = entry.value("fps", 0.0f);
      clips.push_back(std::move(c));
    }
  } catch (const nlohmann::json::exception& e) {
    bad(path, std::string("not a clip table: ") + e.what());
  }
  return clips;
}

std::vector<Clip> text_clips(const std::string& text, const std::string& path) {
  std::vector<Clip> clips;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    Clip c;
    int64_t first = -1, count = -1;
    if (!(fields >> c.name)) continue;  // blank
    if (!(fields >> first >> count) || first < 0 || count <= 0 || first > UINT32_MAX || count > UINT32_MAX)
      bad(path, "line " + std::to_string(number) + ": expected 'name first count [fps]'");
    c.first_frame = uint32_t(first);
    c.frames = uint32_t(count);
    if (!(fields >> c.frame_rate)) c.frame_rate = 0;
    std::string extra;
    if (fields >> extra) bad(path, "line " + std::to_string(number) + ": unexpected '" + extra + "'");
    clips.push_back(std::move(c));
  }
  return clips;
}

}  // namespace

std::vector<Clip> read_clip_file(const std::string& path) {
  const std::vector<uint8_t> bytes = read_file_bytes(path);
  const std::string text(bytes.begin(), bytes.end());
  const size_t first = text.find_first_not_of(" \t\r\n");
  std::vector<Clip> clips = first != std::string::npos && text[first] == '[' ? json_clips(text, path)
                                                                             : text_clips(text, path);
  if (clips.empty()) bad(path, "no clips");
  return clips;
}

}  // namespace cobra
