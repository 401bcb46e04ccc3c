#include "coders/connectivity/mesh_neighbours.hpp"

#include "coders/connectivity/connectivity.hpp"

namespace cobra {

MeshNeighbours mesh_neighbours(uint32_t vertices, const std::vector<Triangle>& triangles) {
  // Every corner's two neighbours, repeats included (an edge appears once per triangle on it), then compacted.
  std::vector<uint32_t> raw_begin(size_t(vertices) + 1, 0);
  for (const Triangle& t : triangles)
    if (!is_degenerate(t))
      for (uint32_t v : t) raw_begin[v + 1] += 2;
  for (uint32_t v = 0; v < vertices; ++v) raw_begin[v + 1] += raw_begin[v];
  std::vector<uint32_t> raw(raw_begin[vertices]);
  std::vector<uint32_t> fill(raw_begin.begin(), raw_begin.end() - 1);
  for (const Triangle& t : triangles) {
    if (is_degenerate(t)) continue;
    for (int k = 0; k < 3; ++k) {
      raw[fill[t[k]]++] = t[(k + 1) % 3];
      raw[fill[t[k]]++] = t[(k + 2) % 3];
    }
  }
  MeshNeighbours n;
  n.begin.assign(size_t(vertices) + 1, 0);
  n.vertex.reserve(raw.size() / 2);
  std::vector<uint32_t> uses;  // per kept entry: triangles on that edge
  uses.reserve(raw.size() / 2);
  std::vector<uint32_t> slot(vertices, UINT32_MAX);  // entry of w in the current vertex's list
  for (uint32_t v = 0; v < vertices; ++v) {
    const uint32_t first = uint32_t(n.vertex.size());
    for (uint32_t i = raw_begin[v]; i < raw_begin[v + 1]; ++i) {
      const uint32_t w = raw[i];
      if (slot[w] != UINT32_MAX && slot[w] >= first) {
        ++uses[slot[w]];
        continue;
      }
      slot[w] = uint32_t(n.vertex.size());
      n.vertex.push_back(w);
      uses.push_back(1);
    }
    n.begin[v + 1] = uint32_t(n.vertex.size());
  }
  n.on_boundary.resize(uses.size());
  for (size_t i = 0; i < uses.size(); ++i) n.on_boundary[i] = uses[i] != 2;
  return n;
}

}  // namespace cobra
