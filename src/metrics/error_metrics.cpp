#include <algorithm>
#include <cmath>

#include "cobra/error.hpp"
#include "cobra/metrics.hpp"

namespace cobra {
namespace {

void require_same_shape(const Animation& a, const Animation& b) {
  if (a.frames != b.frames || a.vertices != b.vertices || a.positions.size() != b.positions.size())
    throw Error(ErrorCode::kInvalidArgument, "animations differ in shape: " + std::to_string(a.frames) + "x" +
                                                 std::to_string(a.vertices) + " against " + std::to_string(b.frames) +
                                                 "x" + std::to_string(b.vertices));
}

}  // namespace

double centroid_spread(const Animation& a) {
  double spread = 0;
  for (uint32_t f = 0; f < a.frames; ++f) {
    double centroid[3] = {0, 0, 0};
    for (uint32_t v = 0; v < a.vertices; ++v)
      for (int k = 0; k < 3; ++k) centroid[k] += a.vertex(f, v)[k];
    for (double& c : centroid) c /= a.vertices;
    for (uint32_t v = 0; v < a.vertices; ++v)
      for (int k = 0; k < 3; ++k) spread += (a.vertex(f, v)[k] - centroid[k]) * (a.vertex(f, v)[k] - centroid[k]);
  }
  return spread;
}

double kg_error(const Animation& a, const Animation& b) {
  require_same_shape(a, b);
  double diff = 0;
  for (size_t i = 0; i < a.positions.size(); ++i) {
    double d = double(a.positions[i]) - double(b.positions[i]);
    diff += d * d;
  }
  const double spread = centroid_spread(a);
  if (spread == 0) return diff == 0 ? 0.0 : INFINITY;
  return 100.0 * std::sqrt(diff / spread);
}

double max_vertex_error(const Animation& a, const Animation& b) {
  require_same_shape(a, b);
  double worst = 0;
  for (size_t i = 0; i < a.positions.size(); i += 3) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      double d = double(a.positions[i + k]) - double(b.positions[i + k]);
      d2 += d * d;
    }
    worst = std::max(worst, d2);
  }
  return std::sqrt(worst);
}

double bounding_box_diagonal(const Animation& a) {
  if (a.positions.empty()) return 0;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < a.positions.size(); i += 3)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], double(a.positions[i + k]));
      hi[k] = std::max(hi[k], double(a.positions[i + k]));
    }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

}  // namespace cobra
