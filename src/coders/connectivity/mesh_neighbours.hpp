// The vertices around each vertex of a triangle list, and which of those edges lie on a boundary: what side data
// coded over the mesh (the vertex map, the twin map) predicts from. Encoder and decoder build it from the same
// triangles, so its order is part of the stream: each vertex's neighbours in order of first appearance (triangle
// order, then corner order), without repeats. Degenerate triangles are left out.
#pragma once
#include <cstdint>
#include <vector>

#include "cobra/animation.hpp"

namespace cobra {

struct MeshNeighbours {
  std::vector<uint32_t> begin;     // vertex v's neighbours are vertex[begin[v] .. begin[v + 1])
  std::vector<uint32_t> vertex;
  std::vector<uint8_t> on_boundary;  // per entry: the edge is used by other than two triangles

  uint32_t count(uint32_t v) const { return begin[v + 1] - begin[v]; }
  const uint32_t* of(uint32_t v) const { return vertex.data() + begin[v]; }
  const uint8_t* boundary_of(uint32_t v) const { return on_boundary.data() + begin[v]; }
};

// Cost O(T + V) time, 5 bytes per half-edge plus 8 per vertex.
MeshNeighbours mesh_neighbours(uint32_t vertices, const std::vector<Triangle>& triangles);

}  // namespace cobra
