#include "codec/stream_header.hpp"

#include <algorithm>
#include <cstring>

namespace cobra {

namespace {

// Start frame and sample rate are sent only when they differ (bit for bit) from these (format 8).
constexpr float kDefaultStartFrame = 0.0f, kDefaultSampleRate = 1.0f;
constexpr uint8_t kHasStartFrame = 1, kHasSampleRate = 2;

bool differs(float value, float fallback) { return std::memcmp(&value, &fallback, sizeof value) != 0; }

}  // namespace

std::vector<uint8_t> write_stream_header(const StreamHeader& h) {
  ByteWriter out;
  out.put_varint(h.frames);
  out.put_varint(h.vertices);
  out.put_varint(h.triangles);
  const bool start = differs(h.start_frame, kDefaultStartFrame), rate = differs(h.sample_rate, kDefaultSampleRate);
  out.put_u8(uint8_t((start ? kHasStartFrame : 0) | (rate ? kHasSampleRate : 0)));
  if (start) out.put_f32(h.start_frame);
  if (rate) out.put_f32(h.sample_rate);
  // Segments tile the frames in order: their lengths say it all, and the last one's is what the others leave.
  out.put_varint(h.segments.size());
  for (size_t i = 0; i + 1 < h.segments.size(); ++i) out.put_varint(h.segments[i].frames);
  return out.take();
}

StreamHeader read_stream_header(ByteReader& in, const DecodeLimits& limits, DecodedExtent extent) {
  auto limited = [&](uint64_t max, const char* name) {
    uint64_t v = in.get_varint();
    if (v > max)
      throw Error(ErrorCode::kLimit, std::string("stream declares ") + std::to_string(v) + " " + name +
                                         ", above the decoder's limit of " + std::to_string(max));
    return uint32_t(v);
  };
  StreamHeader h;
  h.frames = limited(limits.max_frames, "frames");
  h.vertices = limited(limits.max_vertices, "vertices");
  h.triangles = limited(limits.max_triangles, "triangles");
  if (h.frames == 0 || h.vertices == 0) in.fail("zero frames or vertices");
  const uint64_t values = uint64_t(h.frames) * h.vertices * 3;
  if (extent == DecodedExtent::kAllFrames && values > limits.max_output_values)
    throw Error(ErrorCode::kLimit, "decoded positions (" + std::to_string(values) +
                                       " floats) exceed the decoder's limit of " +
                                       std::to_string(limits.max_output_values));
  const uint8_t flags = in.get_u8();
  if (flags & ~(kHasStartFrame | kHasSampleRate)) in.fail("unknown header flags " + std::to_string(flags));
  h.start_frame = flags & kHasStartFrame ? in.get_f32() : kDefaultStartFrame;
  h.sample_rate = flags & kHasSampleRate ? in.get_f32() : kDefaultSampleRate;
  const uint64_t count = in.get_count(h.frames, "segment count");
  if (count == 0) in.fail("no segments");
  uint64_t next = 0;
  for (uint64_t i = 0; i < count; ++i) {
    SegmentRange s;
    s.first_frame = uint32_t(next);
    s.frames = i + 1 < count ? uint32_t(in.get_count(h.frames, "segment length"))
                             : uint32_t(h.frames - std::min<uint64_t>(next, h.frames));
    if (s.frames == 0 || next + s.frames > h.frames) in.fail("segments do not tile the frames");
    next += s.frames;
    h.segments.push_back(s);
  }
  if (next != h.frames) in.fail("segments do not cover all frames");
  in.expect_end();
  return h;
}

}  // namespace cobra
