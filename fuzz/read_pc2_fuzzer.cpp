#include "cobra/error.hpp"
#include "io/point_cache.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    cobra::Animation a;
    cobra::parse_pc2(data, size, "fuzz.pc2", a);
    if (a.positions.size() != size_t(a.frames) * a.vertices * 3) __builtin_trap();
  } catch (const cobra::Error&) {
  }
  return 0;
}
