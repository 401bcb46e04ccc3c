// An animated triangle mesh: F frames of V float32 positions over one triangle list.
#pragma once
#include "cobra/export.hpp"
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cobra {

using Triangle = std::array<uint32_t, 3>;

// A named run of frames (a character's walk, run, idle...). Clips are in frame order and do not overlap; frames
// between them belong to no clip. Each comes out as one glTF animation and can be decoded on its own.
struct Clip {
  std::string name;
  uint32_t first_frame = 0;
  uint32_t frames = 0;
  float frame_rate = 0;  // frames per second; 0 when unknown (PC2 caches do not say)
};

struct Animation {
  uint32_t frames = 0;
  uint32_t vertices = 0;
  // Frame-major: positions[(f * vertices + v) * 3 + axis], as in PC2 and MDD.
  std::vector<float> positions;
  std::vector<Triangle> triangles;
  // Timing metadata carried through from point caches (PC2 start frame and sample rate).
  float start_frame = 0.0f;
  float sample_rate = 1.0f;
  // Empty: the frames are one unnamed clip of unknown frame rate.
  std::vector<Clip> clips;

  const float* vertex(uint32_t frame, uint32_t v) const { return &positions[(size_t(frame) * vertices + v) * 3]; }
  float* vertex(uint32_t frame, uint32_t v) { return &positions[(size_t(frame) * vertices + v) * 3]; }
};

// The triangles sorted, each rotated to start at its smallest index (orientation kept): equal for two triangle lists
// that hold the same triangles in any order, as a decoder gives them back.
COBRA_EXPORT std::vector<Triangle> canonical_triangles(std::vector<Triangle> triangles);

// Throws cobra::Error (kInvalidArgument) naming the first problem: sizes, indices out of range, non-finite values,
// clips out of order, overlapping or beyond the frames.
COBRA_EXPORT void validate(const Animation& animation);

// The clip called `name`, or else the one whose index `name` spells ("0", "1", ...); throws kInvalidArgument listing
// the clips there are.
COBRA_EXPORT const Clip& find_clip(const std::vector<Clip>& clips, const std::string& name);

}  // namespace cobra
