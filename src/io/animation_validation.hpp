// The checks behind validate(), in pieces for inputs read window by window. Each throws kInvalidArgument naming the
// first problem.
#pragma once
#include <cstdint>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

// positions holds F * V * 3 values (unless F or V is 0, which validate_layout refuses).
void validate_position_count(const Animation& animation);
void validate_layout(uint32_t frames, uint32_t vertices, const std::vector<Triangle>& triangles);
// In order, not overlapping, within the frames, names unique.
void validate_clips(const std::vector<Clip>& clips, uint32_t frames);
// Per-vertex attributes of V values each (finite), corner indices 3 per triangle and in range, parts in order.
void validate_static_data(const Animation& mesh, uint32_t vertices);
// frames [first_frame, first_frame + frames) of an animation, frame-major xyz.
void validate_positions(const float* positions, uint32_t first_frame, uint32_t frames, uint32_t vertices);

}  // namespace cobra
