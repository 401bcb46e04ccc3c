// An animated triangle mesh: F frames of V float32 positions over one triangle list.
#pragma once
#include "cobra/export.hpp"
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cobra {

using Triangle = std::array<uint32_t, 3>;

struct Animation {
  uint32_t frames = 0;
  uint32_t vertices = 0;
  // Frame-major: positions[(f * vertices + v) * 3 + axis], as in PC2 and MDD.
  std::vector<float> positions;
  std::vector<Triangle> triangles;
  // Timing metadata carried through from point caches (PC2 start frame and sample rate).
  float start_frame = 0.0f;
  float sample_rate = 1.0f;

  const float* vertex(uint32_t frame, uint32_t v) const { return &positions[(size_t(frame) * vertices + v) * 3]; }
  float* vertex(uint32_t frame, uint32_t v) { return &positions[(size_t(frame) * vertices + v) * 3]; }
};

// The triangles sorted, each rotated to start at its smallest index (orientation kept): equal for two triangle lists
// that hold the same triangles in any order, as a decoder gives them back.
COBRA_EXPORT std::vector<Triangle> canonical_triangles(std::vector<Triangle> triangles);

// Throws cobra::Error (kInvalidArgument) naming the first problem: sizes, indices out of range, non-finite values.
COBRA_EXPORT void validate(const Animation& animation);

}  // namespace cobra
