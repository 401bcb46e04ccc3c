// Fuzzer-made small animations through encode and decode: the decoded animation must have every vertex and triangle
// and meet the requested KG error, and the decoder must reproduce the encoder's own error figure exactly.
#include <algorithm>
#include <cmath>

#include "cobra/cobra.hpp"

namespace {

// Layout: F-1 (1 byte, 0..15; its high bits: vertex clusters - 1, 0..3), V-1 (1 byte, 0..63), T (1 byte, 0..127), then 3*T index bytes, then int8 positions
// (as many as there are, repeated to fill F*V*3) scaled by 1/16.
cobra::Animation animation_from_bytes(const uint8_t* data, size_t size) {
  cobra::Animation a;
  if (size < 4) return a;
  a.frames = 1u + (data[0] & 15u);
  a.vertices = 1u + (data[1] & 63u);
  size_t triangles = data[2] & 127u;
  size_t at = 3;
  for (size_t t = 0; t < triangles && at + 3 <= size; ++t, at += 3)
    a.triangles.push_back({data[at] % a.vertices, data[at + 1] % a.vertices, data[at + 2] % a.vertices});
  if (at >= size) return cobra::Animation();
  a.positions.resize(size_t(a.frames) * a.vertices * 3);
  for (size_t i = 0; i < a.positions.size(); ++i)
    a.positions[i] = float(int8_t(data[at + i % (size - at)])) / 16.0f + 0.01f * float(i / 3 % a.vertices);
  return a;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cobra::Animation a = animation_from_bytes(data, size);
  if (a.frames == 0) return 0;
  cobra::EncodeOptions options;
  options.target_kg = 0.5;
  options.clusters = 1u + (data[0] >> 4) % 4u;  // clusters of any size, however the triangles cross them
  cobra::EncodeReport report;
  std::vector<uint8_t> stream = cobra::encode(a, options, &report);
  cobra::Animation b = cobra::decode(stream);
  if (b.frames != a.frames || b.vertices != a.vertices || b.triangles.size() != a.triangles.size()) __builtin_trap();
  if (cobra::canonical_triangles(a.triangles) != cobra::canonical_triangles(b.triangles)) __builtin_trap();
  const double kg = cobra::kg_error(a, b);
  if (!(kg == report.kg_error || (std::isnan(kg) && std::isnan(report.kg_error)))) __builtin_trap();
  if (std::isfinite(kg) && kg > options.target_kg) __builtin_trap();
  return 0;
}
