// Pieces shared by the connectivity encoder and decoder.
#pragma once
#include <vector>

#include "coders/connectivity/connectivity.hpp"
#include "coders/entropy/symbol_coder.hpp"

namespace cobra {

// What every edgebreaker blob of draco_encode_triangles starts with, which CONN leaves out (format 8): "DRACO",
// bitstream 2.2, a mesh, edgebreaker, no flags.
constexpr uint8_t kDracoMeshPrefix[] = {'D', 'R', 'A', 'C', 'O', 2, 2, 1, 1, 0, 0};

// Triangle corner indices as deltas from the previous corner: coherent index buffers give small symbols.
inline std::vector<int32_t> triangle_index_deltas(const std::vector<Triangle>& triangles) {
  std::vector<int32_t> deltas;
  deltas.reserve(triangles.size() * 3);
  int64_t previous = 0;
  for (const Triangle& t : triangles)
    for (uint32_t i : t) {
      deltas.push_back(int32_t(int64_t(i) - previous));
      previous = i;
    }
  return deltas;
}

inline std::vector<Triangle> triangles_from_deltas(const std::vector<int32_t>& deltas, uint32_t vertices,
                                                   ByteReader& context) {
  std::vector<Triangle> triangles(deltas.size() / 3);
  int64_t previous = 0;
  for (size_t c = 0; c < deltas.size(); ++c) {
    int64_t i = previous + deltas[c];
    if (i < 0 || i >= int64_t(vertices)) context.fail("triangle index out of range");
    triangles[c / 3][c % 3] = uint32_t(i);
    previous = i;
  }
  return triangles;
}

// Fills triangles (point triangles mapped to input vertices, then the degenerate ones) and unreferenced.
inline void finish_connectivity(Connectivity& c, const std::vector<Triangle>& degenerate) {
  std::vector<uint8_t> covered(c.vertices, 0);
  for (uint32_t v : c.point_vertex) covered[v] = 1;
  for (uint32_t v = 0; v < c.vertices; ++v)
    if (!covered[v]) c.unreferenced.push_back(v);
  c.triangles.reserve(c.point_triangles.size() + degenerate.size());
  for (const Triangle& t : c.point_triangles)
    c.triangles.push_back({c.point_vertex[t[0]], c.point_vertex[t[1]], c.point_vertex[t[2]]});
  c.triangles.insert(c.triangles.end(), degenerate.begin(), degenerate.end());
}

}  // namespace cobra
