// Per-frame sums behind KG: whole-animation figures add these in frame order, so the encoder (which measures one
// segment or window at a time) and the metrics (which see the whole animation) agree to the bit.
#pragma once
#include <cstdint>

namespace cobra {

// Sum over the frame's vertices of the squared distance to the frame's centroid.
double frame_centroid_spread(const float* frame, uint32_t vertices);
// Sum over the frame's coordinates of the squared difference.
double frame_squared_error(const float* original, const float* decoded, uint32_t vertices);

}  // namespace cobra
