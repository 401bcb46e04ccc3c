// The HEAD section: counts, timing metadata and the temporal segments, written and read by one pair of functions.
#pragma once
#include <cstdint>
#include <vector>

#include "cobra/decoder.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

struct SegmentRange {
  uint32_t first_frame = 0;
  uint32_t frames = 0;
};

struct StreamHeader {
  uint32_t frames = 0, vertices = 0, triangles = 0;
  float start_frame = 0, sample_rate = 1;
  std::vector<SegmentRange> segments;  // tile [0, frames) in order
};

// What limits.max_output_values caps: every decoded position (a Decoder holds them all) or one segment's model (a
// StreamingDecoder holds one; checked when the segment is decoded).
enum class DecodedExtent { kAllFrames, kOneSegment };

std::vector<uint8_t> write_stream_header(const StreamHeader& header);
// Checks every count against limits before anything is sized by it.
StreamHeader read_stream_header(ByteReader& in, const DecodeLimits& limits, DecodedExtent extent);

}  // namespace cobra
