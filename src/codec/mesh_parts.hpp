// The parts table (optional section `part`): runs of vertices that came from one source primitive, with its
// material and which attributes it has, so that outputs can split the mesh again. The materials themselves travel
// as glTF JSON in the optional section `matl`.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cobra/animation.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

// What is wrong with a parts table for `vertices` vertices ("" when nothing): parts out of order, overlapping,
// empty, or beyond the vertices.
std::string mesh_parts_problem(const std::vector<MeshPart>& parts, uint32_t vertices);

std::vector<uint8_t> write_mesh_parts(const std::vector<MeshPart>& parts);
std::vector<MeshPart> read_mesh_parts(ByteReader in, uint32_t vertices);

}  // namespace cobra
