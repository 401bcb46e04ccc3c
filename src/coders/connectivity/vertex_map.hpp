// The point -> input vertex map of an edgebreaker-decoded mesh. Each point is predicted from its already-mapped
// neighbours: the symbol is the position of its vertex in a candidate list (unused vertices at offsets +-1, +-2 of the
// neighbours' vertices), or 0 with an explicit delta from (largest vertex so far + 1). Encoder and decoder share
// build_candidates, so they cannot disagree.
#pragma once
#include <cstdint>
#include <vector>

#include "cobra/animation.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

void encode_vertex_map(const std::vector<uint32_t>& point_vertex, const std::vector<Triangle>& point_triangles,
                       uint32_t vertices, ByteWriter& out);
std::vector<uint32_t> decode_vertex_map(ByteReader& in, uint32_t points, const std::vector<Triangle>& point_triangles,
                                        uint32_t vertices);

}  // namespace cobra
