#include "io/point_cache.hpp"

#include <cstring>

#include "cobra/error.hpp"
#include "common/byte_stream.hpp"

namespace cobra {
namespace {

constexpr char kPc2Signature[12] = {'P', 'O', 'I', 'N', 'T', 'C', 'A', 'C', 'H', 'E', '2', '\0'};
constexpr size_t kPc2HeaderBytes = 32;

[[noreturn]] void bad(const std::string& path, const std::string& problem) {
  throw Error(ErrorCode::kBadInput, path + ": " + problem);
}

uint32_t load_be32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }
void store_be32(uint32_t v, std::vector<uint8_t>& out) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(uint8_t(v >> s));
}
float be_float(const uint8_t* p) {
  uint32_t bits = load_be32(p);
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

}  // namespace

PointCacheHeader read_pc2_header(const uint8_t* data, size_t available, uint64_t file_size, const std::string& path) {
  if (available < kPc2HeaderBytes || std::memcmp(data, kPc2Signature, 12) != 0)
    bad(path, "not a PC2 file (no POINTCACHE2 signature)");
  ByteReader in(data + 12, kPc2HeaderBytes - 12, path);
  uint32_t version = in.get_u32();
  int32_t points = int32_t(in.get_u32());
  float start = in.get_f32(), rate = in.get_f32();
  int32_t samples = int32_t(in.get_u32());
  if (version != 1) bad(path, "PC2 version " + std::to_string(version) + " (only 1 exists)");
  if (points <= 0 || samples <= 0) bad(path, "PC2 header declares " + std::to_string(points) + " points and " +
                                                 std::to_string(samples) + " samples");
  const uint64_t values = uint64_t(points) * uint64_t(samples) * 3;
  if (values * 4 != file_size - kPc2HeaderBytes)
    bad(path, "PC2 header declares " + std::to_string(samples) + " frames of " + std::to_string(points) +
                  " points (" + std::to_string(values * 4) + " bytes) but the file holds " +
                  std::to_string(file_size - kPc2HeaderBytes) + " bytes of positions");
  return {uint32_t(samples), uint32_t(points), start, rate, kPc2HeaderBytes, false};
}

PointCacheHeader read_mdd_header(const uint8_t* data, size_t available, uint64_t file_size, const std::string& path) {
  if (available < 8 || file_size < 8) bad(path, "too short for an MDD header");
  int32_t frames = int32_t(load_be32(data)), points = int32_t(load_be32(data + 4));
  if (frames <= 0 || points <= 0)
    bad(path, "MDD header declares " + std::to_string(frames) + " frames and " + std::to_string(points) + " points");
  const uint64_t values = uint64_t(frames) * uint64_t(points) * 3;
  const uint64_t expected = 8 + uint64_t(frames) * 4 + values * 4;
  if (file_size != expected)
    bad(path, "MDD header declares " + std::to_string(frames) + " frames of " + std::to_string(points) +
                  " points (" + std::to_string(expected) + " bytes) but the file has " + std::to_string(file_size));
  // MDD stores a time per frame; keep the frame rate the first two imply.
  float rate = 1.0f;
  if (frames > 1 && available >= 16) {
    const float t0 = be_float(data + 8), t1 = be_float(data + 12);
    if (t1 > t0) rate = 1.0f / (t1 - t0);
  }
  return {uint32_t(frames), uint32_t(points), 0.0f, rate, 8 + uint64_t(frames) * 4, true};
}

void decode_positions(const PointCacheHeader& h, const uint8_t* bytes, size_t values, float* out) {
  if (!h.big_endian) {
    std::memcpy(out, bytes, values * 4);  // little-endian host assumed (x86, ARM)
    return;
  }
  for (size_t i = 0; i < values; ++i) out[i] = be_float(bytes + 4 * i);
}

namespace {

void parse_point_cache(const PointCacheHeader& h, const uint8_t* data, Animation& animation) {
  animation.frames = h.frames;
  animation.vertices = h.vertices;
  animation.start_frame = h.start_frame;
  animation.sample_rate = h.sample_rate;
  animation.positions.resize(size_t(h.frames) * h.vertices * 3);
  decode_positions(h, data + h.positions_offset, animation.positions.size(), animation.positions.data());
}

}  // namespace

void parse_pc2(const uint8_t* data, size_t size, const std::string& path, Animation& animation) {
  parse_point_cache(read_pc2_header(data, size, size, path), data, animation);
}

void parse_mdd(const uint8_t* data, size_t size, const std::string& path, Animation& animation) {
  parse_point_cache(read_mdd_header(data, size, size, path), data, animation);
}

std::vector<uint8_t> point_cache_header_bytes(AnimationFormat format, uint32_t frames, uint32_t vertices,
                                              float start_frame, float sample_rate) {
  std::vector<uint8_t> out;
  if (format == AnimationFormat::kPc2) {
    ByteWriter w;
    w.put_bytes(reinterpret_cast<const uint8_t*>(kPc2Signature), 12);
    w.put_u32(1);
    w.put_u32(vertices);
    w.put_f32(start_frame);
    w.put_f32(sample_rate);
    w.put_u32(frames);
    return w.take();
  }
  out.reserve(8 + size_t(frames) * 4);
  store_be32(frames, out);
  store_be32(vertices, out);
  const float rate = sample_rate > 0 ? sample_rate : 1.0f;
  for (uint32_t f = 0; f < frames; ++f) {
    const float t = float(f) / rate;
    uint32_t bits;
    std::memcpy(&bits, &t, 4);
    store_be32(bits, out);
  }
  return out;
}

void append_position_bytes(AnimationFormat format, const float* values, size_t count, std::vector<uint8_t>& out) {
  const size_t start = out.size();
  out.resize(start + count * 4);
  if (format == AnimationFormat::kPc2) {
    if (count > 0) std::memcpy(out.data() + start, values, count * 4);  // little-endian host assumed (x86, ARM)
    return;
  }
  for (size_t i = 0; i < count; ++i) {
    uint32_t bits;
    std::memcpy(&bits, values + i, 4);
    for (int k = 0; k < 4; ++k) out[start + 4 * i + size_t(k)] = uint8_t(bits >> (24 - 8 * k));
  }
}

std::vector<uint8_t> point_cache_bytes(AnimationFormat format, const Animation& a) {
  std::vector<uint8_t> out = point_cache_header_bytes(format, a.frames, a.vertices, a.start_frame, a.sample_rate);
  append_position_bytes(format, a.positions.data(), a.positions.size(), out);
  return out;
}

}  // namespace cobra
