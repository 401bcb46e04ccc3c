// Any byte string into the stream decoder: header-only inspection, opening, one frame and the whole animation.
// Built with FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION, so checksums do not stop the fuzzer at the container.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cobra/cobra.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cobra::DecodeLimits limits;
  limits.max_output_values = 1u << 22;  // keep single inputs within the fuzzer's memory budget
  try {
    cobra::inspect_stream(data, size, limits);
  } catch (const cobra::Error&) {
  }
  try {
    cobra::Decoder decoder(data, size, limits);
    std::vector<float> frame(size_t(decoder.vertices()) * 3);
    decoder.decode_frame(decoder.frames() - 1, frame.data());
    cobra::Animation all = decoder.decode_all();
    if (all.positions.size() != size_t(all.frames) * all.vertices * 3) __builtin_trap();
    for (const cobra::Triangle& t : all.triangles)
      for (uint32_t i : t)
        if (i >= all.vertices) __builtin_trap();
  } catch (const cobra::Error&) {
  }
  return 0;
}
