// The point -> input vertex map of an edgebreaker-decoded mesh, points in order. A point whose vertex lies at +-1 or
// +-2 from an already-mapped neighbour's is coded as its position in that candidate list (contexts by the list's
// size). Otherwise it is coded by rank: a vertex not used yet as its place among the unused vertices, counted from a
// reference vertex (the latest mapped neighbour's; for the first point of a component, one past the previous point's); a
// split copy of a vertex already used the same way among the used ones. Inputs whose order follows the mesh only
// loosely (exporters' first-use orders, simulation grids) make a small rank where the candidates miss: against an
// escape from one past the largest used vertex in Draco's symbol coder, the twelve shared animations' connectivity is
// 33% smaller (66.2 -> 44.3 KB). All of it range coded with adaptive contexts (no tables). Encoder and decoder share
// one template, so they cannot disagree.
#pragma once
#include <cstdint>
#include <vector>

#include "cobra/animation.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

// Cost O(P log V + triangles) time, O(P + V + triangles) memory. The map's bytes end CONN: they are written and read
// without a length, up to the end of `in`.
void encode_vertex_map(const std::vector<uint32_t>& point_vertex, const std::vector<Triangle>& point_triangles,
                       uint32_t vertices, ByteWriter& out);
std::vector<uint32_t> decode_vertex_map(ByteReader& in, uint32_t points, const std::vector<Triangle>& point_triangles,
                                        uint32_t vertices);

}  // namespace cobra
