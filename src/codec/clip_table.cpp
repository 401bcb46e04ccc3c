#include "codec/clip_table.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "cobra/error.hpp"

namespace cobra {

std::string clip_table_problem(const std::vector<Clip>& clips, uint32_t frames) {
  std::set<std::string> names;
  uint64_t next = 0;
  for (size_t i = 0; i < clips.size(); ++i) {
    const Clip& c = clips[i];
    const std::string which = "clip " + std::to_string(i) + " ('" + c.name + "')";
    if (c.frames == 0) return which + " has no frames";
    if (c.first_frame < next) return which + " starts at frame " + std::to_string(c.first_frame) +
                                     ", before the previous clip ends (clips are in order and do not overlap)";
    next = uint64_t(c.first_frame) + c.frames;
    if (next > frames) return which + " ends at frame " + std::to_string(next) + ", beyond the " +
                              std::to_string(frames) + " frames";
    if (!(c.frame_rate >= 0) || !std::isfinite(c.frame_rate)) return which + " has a frame rate that is not >= 0";
    if (!names.insert(c.name).second) return which + " has the name of an earlier clip";
  }
  return "";
}

std::vector<uint8_t> write_clip_table(const std::vector<Clip>& clips) {
  ByteWriter out;
  out.put_varint(clips.size());
  for (const Clip& c : clips) {
    out.put_blob(std::vector<uint8_t>(c.name.begin(), c.name.end()));
    out.put_varint(c.first_frame);
    out.put_varint(c.frames);
    out.put_f32(c.frame_rate);
  }
  return out.take();
}

std::vector<Clip> read_clip_table(ByteReader in, uint32_t frames) {
  std::vector<Clip> clips(size_t(in.get_count(frames, "clip count")));
  for (Clip& c : clips) {
    ByteReader name = in.get_blob("clip name");
    c.name.assign(reinterpret_cast<const char*>(name.cursor()), name.remaining());
    c.first_frame = uint32_t(in.get_count(frames, "clip start"));
    c.frames = uint32_t(in.get_count(frames, "clip length"));
    c.frame_rate = in.get_f32();
  }
  in.expect_end();
  if (const std::string problem = clip_table_problem(clips, frames); !problem.empty()) in.fail(problem);
  return clips;
}

const Clip& find_clip(const std::vector<Clip>& clips, const std::string& name) {
  for (const Clip& c : clips)
    if (c.name == name) return c;
  if (!name.empty() && name.find_first_not_of("0123456789") == std::string::npos && name.size() < 10) {
    const size_t index = std::stoul(name);
    if (index < clips.size()) return clips[index];
  }
  std::string known;
  for (size_t i = 0; i < clips.size(); ++i) known += (i ? ", '" : "'") + clips[i].name + "'";
  throw Error(ErrorCode::kInvalidArgument,
              "no clip '" + name + "'" + (clips.empty() ? " (the stream has no clip table)" : "; the clips are " + known));
}

std::vector<Clip> clips_in_range(const std::vector<Clip>& clips, uint32_t first_frame, uint32_t frames) {
  std::vector<Clip> inside;
  const uint64_t end = uint64_t(first_frame) + frames;
  for (const Clip& c : clips) {
    const uint64_t b = std::max<uint64_t>(c.first_frame, first_frame), e = std::min<uint64_t>(uint64_t(c.first_frame) + c.frames, end);
    if (b < e) inside.push_back({c.name, uint32_t(b - first_frame), uint32_t(e - b), c.frame_rate});
  }
  return inside;
}

}  // namespace cobra
