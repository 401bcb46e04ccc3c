#include "codec/stream_header.hpp"

namespace cobra {

std::vector<uint8_t> write_stream_header(const StreamHeader& h) {
  ByteWriter out;
  out.put_varint(h.frames);
  out.put_varint(h.vertices);
  out.put_varint(h.triangles);
  out.put_f32(h.start_frame);
  out.put_f32(h.sample_rate);
  out.put_varint(h.segments.size());
  for (const SegmentRange& s : h.segments) {
    out.put_varint(s.first_frame);
    out.put_varint(s.frames);
  }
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
  h.start_frame = in.get_f32();
  h.sample_rate = in.get_f32();
  uint64_t count = in.get_count(h.frames, "segment count");
  if (count == 0) in.fail("no segments");
  uint64_t next = 0;
  for (uint64_t i = 0; i < count; ++i) {
    SegmentRange s;
    s.first_frame = uint32_t(in.get_count(h.frames, "segment start"));
    s.frames = uint32_t(in.get_count(h.frames, "segment length"));
    if (s.first_frame != next || s.frames == 0) in.fail("segments do not tile the frames");
    next += s.frames;
    h.segments.push_back(s);
  }
  if (next != h.frames) in.fail("segments do not cover all frames");
  in.expect_end();
  return h;
}

}  // namespace cobra
