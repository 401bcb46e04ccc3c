#include "analysis/vertex_clustering.hpp"

#include <algorithm>
#include <limits>

namespace cobra {
namespace {

constexpr uint32_t kSampledFrames = 8;
constexpr int kIterations = 24;

}  // namespace

std::vector<uint8_t> cluster_vertices(const float* frames, uint32_t frame_count, uint32_t vertices, uint32_t count,
                                      uint32_t* clusters_made) {
  count = std::max<uint32_t>(1, std::min(count, vertices));
  // Features: the positions at up to kSampledFrames frames evenly spread over the run.
  const uint32_t sampled = std::min(kSampledFrames, frame_count);
  const size_t dims = 3 * size_t(sampled);
  std::vector<double> feature(size_t(vertices) * dims);
  for (uint32_t s = 0; s < sampled; ++s) {
    const uint32_t f = sampled > 1 ? uint32_t(uint64_t(s) * (frame_count - 1) / (sampled - 1)) : 0;
    const float* frame = frames + size_t(f) * vertices * 3;
    for (uint32_t v = 0; v < vertices; ++v)
      for (int k = 0; k < 3; ++k) feature[size_t(v) * dims + 3 * s + size_t(k)] = frame[size_t(v) * 3 + size_t(k)];
  }
  auto distance = [&](const double* a, const double* b) {
    double d = 0;
    for (size_t k = 0; k < dims; ++k) d += (a[k] - b[k]) * (a[k] - b[k]);
    return d;
  };
  // Seeds: the vertex farthest from the mean, then each time the vertex farthest from every seed so far.
  std::vector<double> centre(size_t(count) * dims, 0.0), mean(dims, 0.0);
  for (uint32_t v = 0; v < vertices; ++v)
    for (size_t k = 0; k < dims; ++k) mean[k] += feature[size_t(v) * dims + k] / vertices;
  std::vector<double> nearest(vertices, std::numeric_limits<double>::infinity());
  auto farthest_from = [&](auto&& how_far) {
    uint32_t far = 0;
    double farthest = -1;
    for (uint32_t v = 0; v < vertices; ++v)
      if (const double d = how_far(v); d > farthest) farthest = d, far = v;
    return far;
  };
  for (uint32_t c = 0; c < count; ++c) {
    const uint32_t seed = c == 0 ? farthest_from([&](uint32_t v) {
      return distance(feature.data() + size_t(v) * dims, mean.data());
    })
                                 : farthest_from([&](uint32_t v) { return nearest[v]; });
    double* at = centre.data() + size_t(c) * dims;
    std::copy_n(feature.data() + size_t(seed) * dims, dims, at);
    for (uint32_t v = 0; v < vertices; ++v)
      nearest[v] = std::min(nearest[v], distance(feature.data() + size_t(v) * dims, at));
  }
  std::vector<uint32_t> label(vertices, 0);
  std::vector<double> sum(size_t(count) * dims);
  std::vector<uint32_t> members(count);
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    bool moved = false;
    for (uint32_t v = 0; v < vertices; ++v) {
      uint32_t best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (uint32_t c = 0; c < count; ++c) {
        const double d = distance(feature.data() + size_t(v) * dims, centre.data() + size_t(c) * dims);
        if (d < best_d) best_d = d, best = c;
      }
      moved |= iteration == 0 || best != label[v];
      label[v] = best;
    }
    if (!moved) break;
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(members.begin(), members.end(), 0u);
    for (uint32_t v = 0; v < vertices; ++v) {
      ++members[label[v]];
      for (size_t k = 0; k < dims; ++k) sum[size_t(label[v]) * dims + k] += feature[size_t(v) * dims + k];
    }
    for (uint32_t c = 0; c < count; ++c)
      if (members[c])
        for (size_t k = 0; k < dims; ++k) centre[size_t(c) * dims + k] = sum[size_t(c) * dims + k] / members[c];
  }
  // Renumbered by first vertex, empty clusters dropped.
  std::vector<uint32_t> renumber(count, UINT32_MAX);
  uint32_t made = 0;
  std::vector<uint8_t> out(vertices);
  for (uint32_t v = 0; v < vertices; ++v) {
    if (renumber[label[v]] == UINT32_MAX) renumber[label[v]] = made++;
    out[v] = uint8_t(renumber[label[v]]);
  }
  *clusters_made = made;
  return out;
}

}  // namespace cobra
