// Per-frame measures behind KG, the maximum error and the bounding box: whole-animation figures combine these in
// frame order, so the encoder (which measures one segment or window at a time) and the metrics (which see the whole
// animation) agree to the bit.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace cobra {

// Sum over the frame's vertices of the squared distance to the frame's centroid.
double frame_centroid_spread(const float* frame, uint32_t vertices);
// Sum over the frame's coordinates of the squared difference.
double frame_squared_error(const float* original, const float* decoded, uint32_t vertices);
// Largest distance between a vertex and its decoded position.
double frame_max_vertex_error(const float* original, const float* decoded, uint32_t vertices);

struct BoundingBox {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  void extend(const float* xyz, size_t points);
  double diagonal() const;  // 0 for an empty box
};

}  // namespace cobra
