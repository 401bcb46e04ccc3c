// PC2 (3ds Max, little-endian) and MDD (LightWave/Blender, big-endian) point caches: positions only.
#pragma once
#include <string>
#include <vector>

#include "cobra/animation.hpp"
#include "cobra/io.hpp"

namespace cobra {

// A point cache's layout, read from its first bytes (`available` of them, 16 suffice) and checked against the file's
// size: positions are frames x vertices x 3 float32 from positions_offset on.
struct PointCacheHeader {
  uint32_t frames = 0, vertices = 0;
  float start_frame = 0, sample_rate = 1;
  uint64_t positions_offset = 0;
  bool big_endian = false;  // MDD
};
constexpr size_t kPointCacheHeaderProbe = 32;
PointCacheHeader read_pc2_header(const uint8_t* data, size_t available, uint64_t file_size, const std::string& name);
PointCacheHeader read_mdd_header(const uint8_t* data, size_t available, uint64_t file_size, const std::string& name);
// `values` floats from the file's bytes in its byte order.
void decode_positions(const PointCacheHeader& header, const uint8_t* bytes, size_t values, float* out);

// Fill frames, vertices, positions, start_frame, sample_rate from a file's bytes. Throw kBadInput naming `name`.
// Every length is checked against the bytes present before anything is allocated.
void parse_pc2(const uint8_t* data, size_t size, const std::string& name, Animation& animation);
void parse_mdd(const uint8_t* data, size_t size, const std::string& name, Animation& animation);
// Writing, for format kPc2 or kMdd: the header (with MDD's frame times), then positions appended in the file's byte
// order; point_cache_bytes is both for a whole animation.
std::vector<uint8_t> point_cache_header_bytes(AnimationFormat format, uint32_t frames, uint32_t vertices,
                                              float start_frame, float sample_rate);
void append_position_bytes(AnimationFormat format, const float* values, size_t count, std::vector<uint8_t>& out);
std::vector<uint8_t> point_cache_bytes(AnimationFormat format, const Animation& animation);

}  // namespace cobra
