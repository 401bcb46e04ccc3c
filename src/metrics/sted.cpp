// STED: see include/cobra/metrics.hpp and docs/METRICS.md for the exact definition implemented here.
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "cobra/error.hpp"
#include "cobra/metrics.hpp"

namespace cobra {
namespace {

double distance(const float* a, const float* b) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) d2 += (double(a[k]) - double(b[k])) * (double(a[k]) - double(b[k]));
  return std::sqrt(d2);
}

}  // namespace

double sted_normalisation(const Animation& a) {
  double best = 0;
  for (uint32_t i = 0; i < a.vertices; ++i)
    for (uint32_t j = i + 1; j < a.vertices; ++j) best = std::max(best, distance(a.vertex(0, i), a.vertex(0, j)));
  return best;
}

namespace {

// Undirected edges of the triangles, each once, and per vertex the edges around it.
std::vector<std::vector<std::pair<uint32_t, uint32_t>>> edges_around(const Animation& a) {
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (const Triangle& t : a.triangles)
    for (int k = 0; k < 3; ++k) {
      uint32_t u = t[k], w = t[(k + 1) % 3];
      if (u != w) edges.insert({std::min(u, w), std::max(u, w)});
    }
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> around(a.vertices);
  for (const auto& e : edges) {
    around[e.first].push_back(e);
    around[e.second].push_back(e);
  }
  return around;
}

double standard_deviation(const std::vector<double>& x) {
  if (x.empty()) return 0;
  double mean = 0;
  for (double v : x) mean += v;
  mean /= double(x.size());
  double var = 0;
  for (double v : x) var += (v - mean) * (v - mean);
  return std::sqrt(var / double(x.size()));
}

}  // namespace

double rms_vertex_error(const Animation& a, const Animation& b) {
  if (a.positions.size() != b.positions.size() || a.positions.empty())
    throw Error(ErrorCode::kInvalidArgument, "animations differ in shape");
  double sum = 0;
  for (size_t i = 0; i < a.positions.size(); ++i) {
    double d = double(a.positions[i]) - double(b.positions[i]);
    sum += d * d;
  }
  return std::sqrt(sum / double(a.positions.size() / 3));
}

Sted sted(const Animation& a, const Animation& b, const StedParameters& p) {
  if (a.frames != b.frames || a.vertices != b.vertices || a.positions.size() != b.positions.size())
    throw Error(ErrorCode::kInvalidArgument, "animations differ in shape");
  const double scale = p.normalisation > 0 ? p.normalisation : sted_normalisation(a);
  const double unit = scale > 0 ? 1.0 / scale : 1.0;
  Sted s;

  // Spatial part.
  const auto around = edges_around(a);
  double spatial_sum = 0;
  size_t spatial_count = 0;
  std::vector<double> relative;
  for (uint32_t f = 0; f < a.frames; ++f)
    for (uint32_t v = 0; v < a.vertices; ++v) {
      relative.clear();
      for (const auto& [i, j] : around[v]) {
        double original = distance(a.vertex(f, i), a.vertex(f, j)) * unit;
        if (original <= 0) continue;
        relative.push_back((distance(b.vertex(f, i), b.vertex(f, j)) * unit - original) / original);
      }
      if (relative.empty()) continue;
      spatial_sum += standard_deviation(relative);
      ++spatial_count;
    }
  s.spatial = spatial_count ? spatial_sum / double(spatial_count) : 0;

  // Temporal part.
  if (a.frames >= 2) {
    const uint32_t steps = a.frames - 1;
    std::vector<double> l(steps), l2(steps), change(steps);
    double temporal_sum = 0;
    size_t temporal_count = 0;
    std::vector<double> window;
    for (uint32_t v = 0; v < a.vertices; ++v) {
      for (uint32_t f = 0; f < steps; ++f) {
        double d = distance(a.vertex(f + 1, v), a.vertex(f, v)) * unit;
        double d2 = distance(b.vertex(f + 1, v), b.vertex(f, v)) * unit;
        l[f] = std::sqrt(d * d + p.dt * p.dt);
        l2[f] = std::sqrt(d2 * d2 + p.dt * p.dt);
      }
      for (uint32_t f = 0; f < steps; ++f) {
        const uint32_t lo = f >= uint32_t(p.window) ? f - uint32_t(p.window) : 0;
        const uint32_t hi = std::min(steps - 1, f + uint32_t(p.window));
        double mean = 0;
        for (uint32_t g = lo; g <= hi; ++g) mean += l[g];
        mean /= double(hi - lo + 1);
        change[f] = (l2[f] - l[f]) / mean;
      }
      for (uint32_t f = 0; f < steps; ++f) {
        const uint32_t lo = f >= uint32_t(p.window) ? f - uint32_t(p.window) : 0;
        const uint32_t hi = std::min(steps - 1, f + uint32_t(p.window));
        window.assign(change.begin() + lo, change.begin() + hi + 1);
        temporal_sum += standard_deviation(window);
        ++temporal_count;
      }
    }
    s.temporal = temporal_count ? temporal_sum / double(temporal_count) : 0;
  }
  s.combined = std::sqrt(s.spatial * s.spatial + p.c * p.c * s.temporal * s.temporal);
  return s;
}

}  // namespace cobra
