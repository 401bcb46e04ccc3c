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

using Edge = std::pair<uint32_t, uint32_t>;

// Undirected edges of the triangles, each once (as indices into the returned list), and per vertex its neighbourhood
// N(v) of topological width 1: every edge incident to v or to a vertex of its 1-ring.
std::vector<Edge> unique_edges(const Animation& a) {
  std::set<Edge> edges;
  for (const Triangle& t : a.triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t u = t[size_t(k)], w = t[size_t((k + 1) % 3)];
      if (u != w) edges.insert({std::min(u, w), std::max(u, w)});
    }
  return std::vector<Edge>(edges.begin(), edges.end());
}

std::vector<std::vector<uint32_t>> neighbourhoods(const Animation& a, const std::vector<Edge>& edges) {
  std::vector<std::vector<uint32_t>> incident(a.vertices), ring(a.vertices);
  for (uint32_t e = 0; e < edges.size(); ++e) {
    incident[edges[e].first].push_back(e);
    incident[edges[e].second].push_back(e);
    ring[edges[e].first].push_back(edges[e].second);
    ring[edges[e].second].push_back(edges[e].first);
  }
  std::vector<std::vector<uint32_t>> around(a.vertices);
  for (uint32_t v = 0; v < a.vertices; ++v) {
    std::vector<uint32_t>& n = around[v];
    n = incident[v];
    for (uint32_t u : ring[v]) n.insert(n.end(), incident[u].begin(), incident[u].end());
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  return around;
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

  // Spatial part: per frame, each edge's relative length change; per vertex the standard deviation of it over N(v),
  // weighted by the original edge lengths; summed over frames and vertices, divided by V F.
  const std::vector<Edge> edges = unique_edges(a);
  const std::vector<std::vector<uint32_t>> around = neighbourhoods(a, edges);
  std::vector<double> length(edges.size()), deviation(edges.size());
  double spatial_sum = 0;
  for (uint32_t f = 0; f < a.frames; ++f) {
    for (size_t e = 0; e < edges.size(); ++e) {
      length[e] = distance(a.vertex(f, edges[e].first), a.vertex(f, edges[e].second)) * unit;
      const double decoded = distance(b.vertex(f, edges[e].first), b.vertex(f, edges[e].second)) * unit;
      deviation[e] = length[e] > 0 ? (length[e] - decoded) / length[e] : 0.0;
    }
    for (uint32_t v = 0; v < a.vertices; ++v) {
      double weight = 0, mean = 0;
      for (uint32_t e : around[v]) weight += length[e], mean += length[e] * deviation[e];
      if (weight <= 0) continue;
      mean /= weight;
      double variance = 0;
      for (uint32_t e : around[v]) variance += length[e] * (deviation[e] - mean) * (deviation[e] - mean);
      spatial_sum += std::sqrt(variance / weight);
    }
  }
  s.spatial = spatial_sum / (double(a.vertices) * a.frames);

  // Temporal part: the length of each vertex's temporal edge (its step, normalised, with dt as the time axis), its
  // change against the original's relative to the original's local mean over the frames (f - window, f + window].
  if (a.frames >= 2) {
    const uint32_t steps = a.frames - 1;  // temporal edges f = 1 .. F-1, stored at f - 1
    const int64_t w = p.window;
    std::vector<double> l(steps), l2(steps);
    double temporal_sum = 0;
    for (uint32_t v = 0; v < a.vertices; ++v) {
      for (uint32_t f = 0; f < steps; ++f) {
        const double d = distance(a.vertex(f + 1, v), a.vertex(f, v)) * unit;
        const double d2 = distance(b.vertex(f + 1, v), b.vertex(f, v)) * unit;
        l[f] = std::sqrt(d * d + p.dt * p.dt);
        l2[f] = std::sqrt(d2 * d2 + p.dt * p.dt);
      }
      for (int64_t f = 0; f < int64_t(steps); ++f) {
        const int64_t lo = std::max<int64_t>(0, f - w + 1), hi = std::min<int64_t>(int64_t(steps) - 1, f + w);
        double mean = 0;
        for (int64_t g = lo; g <= hi; ++g) mean += l[size_t(g)];
        mean /= double(hi - lo + 1);
        temporal_sum += std::fabs(l2[size_t(f)] - l[size_t(f)]) / mean;
      }
    }
    s.temporal = temporal_sum / (double(a.vertices) * steps);
  }
  s.combined = std::sqrt(s.spatial * s.spatial + p.c * p.c * s.temporal * s.temporal);
  return s;
}

}  // namespace cobra
