#include <algorithm>
#include <cmath>

#include "cobra/error.hpp"
#include "cobra/metrics.hpp"
#include "metrics/frame_sums.hpp"

namespace cobra {
namespace {

void require_same_shape(const Animation& a, const Animation& b) {
  if (a.frames != b.frames || a.vertices != b.vertices || a.positions.size() != b.positions.size())
    throw Error(ErrorCode::kInvalidArgument, "animations differ in shape: " + std::to_string(a.frames) + "x" +
                                                 std::to_string(a.vertices) + " against " + std::to_string(b.frames) +
                                                 "x" + std::to_string(b.vertices));
}

}  // namespace

double frame_centroid_spread(const float* frame, uint32_t vertices) {
  double centroid[3] = {0, 0, 0};
  for (uint32_t v = 0; v < vertices; ++v)
    for (int k = 0; k < 3; ++k) centroid[k] += frame[v * 3 + k];
  for (double& c : centroid) c /= vertices;
  double spread = 0;
  for (uint32_t v = 0; v < vertices; ++v)
    for (int k = 0; k < 3; ++k) spread += (frame[v * 3 + k] - centroid[k]) * (frame[v * 3 + k] - centroid[k]);
  return spread;
}

double frame_squared_error(const float* original, const float* decoded, uint32_t vertices) {
  double sum = 0;
  for (size_t i = 0; i < size_t(vertices) * 3; ++i) {
    const double d = double(original[i]) - double(decoded[i]);
    sum += d * d;
  }
  return sum;
}

double frame_max_vertex_error(const float* original, const float* decoded, uint32_t vertices) {
  double worst = 0;
  for (size_t i = 0; i < size_t(vertices) * 3; i += 3) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = double(original[i + k]) - double(decoded[i + k]);
      d2 += d * d;
    }
    worst = std::max(worst, d2);
  }
  return std::sqrt(worst);
}

void BoundingBox::extend(const float* xyz, size_t points) {
  for (size_t i = 0; i < points * 3; i += 3)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], double(xyz[i + k]));
      hi[k] = std::max(hi[k], double(xyz[i + k]));
    }
}

double BoundingBox::diagonal() const {
  if (!(lo[0] <= hi[0])) return 0;
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

double centroid_spread(const Animation& a) {
  double spread = 0;
  if (a.vertices == 0) return 0;
  for (uint32_t f = 0; f < a.frames; ++f) spread += frame_centroid_spread(a.vertex(f, 0), a.vertices);
  return spread;
}

double kg_error(const Animation& a, const Animation& b) {
  require_same_shape(a, b);
  double diff = 0;
  if (a.vertices == 0) return 0;
  for (uint32_t f = 0; f < a.frames; ++f) diff += frame_squared_error(a.vertex(f, 0), b.vertex(f, 0), a.vertices);
  const double spread = centroid_spread(a);
  if (spread == 0) return diff == 0 ? 0.0 : INFINITY;
  return 100.0 * std::sqrt(diff / spread);
}

double max_vertex_error(const Animation& a, const Animation& b) {
  require_same_shape(a, b);
  return frame_max_vertex_error(a.positions.data(), b.positions.data(), uint32_t(a.positions.size() / 3));
}

double bounding_box_diagonal(const Animation& a) {
  BoundingBox box;
  box.extend(a.positions.data(), a.positions.size() / 3);
  return box.diagonal();
}

}  // namespace cobra
