// glTF bytes (binary or JSON) through tinygltf and the baking: refused with cobra::Error, or baked into a valid
// animation; never a crash.
#include <string>
#include <vector>

#include "cobra/cobra.hpp"
#include "io/gltf/gltf_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const std::vector<uint8_t> bytes(data, data + size);
    cobra::GltfReadOptions options;
    options.frame_rate = 4;  // few frames: the time goes into the parsing
    options.max_values = uint64_t(1) << 24;
    const cobra::Animation a = cobra::gltf::bake(cobra::gltf::load_document(bytes, "/nonexistent/fuzz.gltf"), options);
    cobra::validate(a);
  } catch (const cobra::Error&) {
  }
  return 0;
}
