// Any byte string into both stream decoders: header-only inspection, the Decoder (one frame, the whole animation)
// and the StreamingDecoder, which must decode whatever the Decoder decodes to the same floats.
// Built with FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION, so checksums do not stop the fuzzer at the container.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "cobra/cobra.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cobra::DecodeLimits limits;
  limits.max_output_values = 1u << 22;  // keep single inputs within the fuzzer's memory budget
  try {
    cobra::inspect_stream(data, size, limits);
  } catch (const cobra::Error&) {
  }
  cobra::Animation all;
  bool decoded = false;
  try {
    cobra::Decoder decoder(data, size, limits);
    std::vector<float> frame(size_t(decoder.vertices()) * 3);
    decoder.decode_frame(decoder.frames() - 1, frame.data());
    all = decoder.decode_all();
    if (all.positions.size() != size_t(all.frames) * all.vertices * 3) __builtin_trap();
    for (const cobra::Triangle& t : all.triangles)
      for (uint32_t i : t)
        if (i >= all.vertices) __builtin_trap();
    decoded = true;
  } catch (const cobra::Error&) {
  }
  try {
    cobra::StreamingDecoder streaming(cobra::stream_in_memory(data, size), limits);
    const size_t frame_values = size_t(streaming.vertices()) * 3;
    if (frame_values > limits.max_output_values) return 0;  // the caller's frame buffer: too big for the fuzzer
    std::vector<float> frame(frame_values);
    // Backwards, so segments are loaded, dropped and loaded again; every frame if they fit the budget.
    const bool every_frame = uint64_t(streaming.frames()) * frame_values <= limits.max_output_values;
    for (uint32_t f = streaming.frames(); f-- > 0;) {
      if (!every_frame && f != 0 && f != streaming.frames() / 2 && f != streaming.frames() - 1) continue;
      streaming.decode_frame(f, frame.data());
      if (decoded && std::memcmp(frame.data(), all.vertex(f, 0), frame.size() * sizeof(float)) != 0)
        __builtin_trap();
    }
  } catch (const cobra::Error& e) {
    // What the Decoder decodes, the StreamingDecoder decodes too, unless one segment's model alone passes the
    // limit that the Decoder applies to the output.
    if (decoded && e.code() != cobra::ErrorCode::kLimit) __builtin_trap();
  }
  return 0;
}
