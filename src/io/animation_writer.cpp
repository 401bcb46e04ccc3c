// AnimationWriter: point caches through a TemporaryFile, OBJ sequences one atomic file per frame.
#include <optional>

#include "cobra/error.hpp"
#include "cobra/io.hpp"
#include "io/obj_file.hpp"
#include "io/point_cache.hpp"
#include "io/temporary_file.hpp"

namespace cobra {

struct AnimationWriter::State {
  std::string path, mesh_path;
  AnimationFormat format;
  uint32_t frames, vertices, written = 0;
  std::vector<Triangle> triangles;
  VertexAttributes attributes;
  std::optional<TemporaryFile> cache;  // point caches only
  std::vector<uint8_t> buffer;
  std::vector<float> first_frame;  // for the mesh OBJ, written on commit
};

AnimationWriter::AnimationWriter(const std::string& path, uint32_t frames, uint32_t vertices,
                                 std::vector<Triangle> triangles, float start_frame, float sample_rate,
                                 const std::string& mesh_path, const VertexAttributes& attributes)
    : state_(std::make_unique<State>()) {
  State& st = *state_;
  st.path = path;
  st.mesh_path = mesh_path;
  st.format = format_from_path(path);
  st.frames = frames;
  st.vertices = vertices;
  st.triangles = std::move(triangles);
  st.attributes = attributes;
  if (st.format != AnimationFormat::kObjSequence) {
    st.cache.emplace(path);
    st.cache->append(point_cache_header_bytes(st.format, frames, vertices, start_frame, sample_rate));
  }
}

AnimationWriter::~AnimationWriter() = default;

void AnimationWriter::write(const float* positions, uint32_t count) {
  State& st = *state_;
  if (uint64_t(st.written) + count > st.frames)
    throw Error(ErrorCode::kInvalidArgument, st.path + ": more than the " + std::to_string(st.frames) +
                                                 " frames declared");
  const size_t frame_values = size_t(st.vertices) * 3;
  if (st.written == 0 && count > 0 && !st.mesh_path.empty()) st.first_frame.assign(positions, positions + frame_values);
  if (st.format == AnimationFormat::kObjSequence) {
    for (uint32_t f = 0; f < count; ++f)
      write_file_atomically(sequence_file_name(st.path, st.written + f),
                            obj_bytes(positions + f * frame_values, st.vertices, st.triangles, &st.attributes));
  } else {
    st.buffer.clear();
    append_position_bytes(st.format, positions, count * frame_values, st.buffer);
    st.cache->append(st.buffer);
  }
  st.written += count;
}

void AnimationWriter::commit() {
  State& st = *state_;
  if (st.written != st.frames)
    throw Error(ErrorCode::kInvalidArgument, st.path + ": " + std::to_string(st.written) + " of the " +
                                                 std::to_string(st.frames) + " frames declared were written");
  if (st.cache) st.cache->commit();
  if (!st.mesh_path.empty() && st.format != AnimationFormat::kObjSequence)
    write_file_atomically(st.mesh_path, obj_bytes(st.first_frame.data(), st.vertices, st.triangles, &st.attributes));
}

void write_animation(const std::string& path, const Animation& a, const std::string& mesh_path) {
  AnimationWriter writer(path, a.frames, a.vertices, a.triangles, a.start_frame, a.sample_rate, mesh_path,
                         a.attributes);
  writer.write(a.positions.data(), a.frames);
  writer.commit();
}

}  // namespace cobra
