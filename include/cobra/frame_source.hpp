// Frames on demand: the encoder reads an animation window by window, so inputs larger than memory can be encoded
// (open_point_cache in io.hpp streams a PC2 or MDD file; an Animation in memory is read in place).
#pragma once
#include "cobra/export.hpp"
#include <cstdint>
#include <memory>

namespace cobra {

class COBRA_EXPORT FrameSource {
 public:
  virtual ~FrameSource();
  virtual uint32_t frames() const = 0;
  virtual uint32_t vertices() const = 0;
  virtual float start_frame() const { return 0.0f; }
  virtual float sample_rate() const { return 1.0f; }
  // Frames [first, first + count) into out: count x V x 3 floats, frame-major xyz. Throws cobra::Error naming the
  // source on failure.
  virtual void read(uint32_t first, uint32_t count, float* out) = 0;
  // Every frame, when they already sit in memory (read in place, no copy); null otherwise.
  virtual const float* resident() const { return nullptr; }
};

struct Animation;
// The frames of an animation in memory, read in place (it must outlive the source).
COBRA_EXPORT std::unique_ptr<FrameSource> animation_frames(const Animation& animation);

}  // namespace cobra
