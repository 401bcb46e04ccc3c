// Vertices whose quantised coefficients equal an earlier vertex's in every basis index: the copies exporters make
// along UV and normal seams (the same position and skinning, split for another attribute), 12-52% of the vertices of
// the shared glTF and game characters. Each is sent once as a twin of the earlier vertex, and the coefficient coder
// copies its values from whichever of the two it reaches first, instead of coding residuals for it. An all-zero
// column is left alone: it costs next to nothing to code.
//
// Stream: varint count T of twin vertices; if T > 0, varint length and a range-coded blob: per vertex v in input
// order a decision "twin" (contexts: whether v - 1 was one, whether a neighbour of v below it is in a twin group,
// whether v is on a boundary). A twin's source is a vertex below it that is no twin. Seams are boundaries, and the
// copies along them are neighbours of one another's sources, so the source is first sought among candidates the mesh
// suggests (TwinGroups in the .cpp): a hit and its place in the list; else the source's side of the boundary split
// and its rank there among the sources so far, as a difference from (the previous twin's source + 1)'s rank.
#pragma once
#include <cstdint>
#include <vector>

#include "coders/coefficients/traversal_plan.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

constexpr uint32_t kNoTwin = UINT32_MAX;

// Per vertex the smallest earlier vertex with the same column of quantised (N_B x V, basis-major), or kNoTwin.
// Cost O(N_B V) expected (hashing).
std::vector<uint32_t> find_twins(const std::vector<int32_t>& quantised, uint32_t bases, uint32_t vertices);

// triangles: the mesh over the input vertices, none degenerate (TraversalPlan::triangles); its neighbours are built
// only when there are twins. Each twin's source must be an earlier vertex that is no twin (what find_twins gives;
// refused otherwise).
void encode_twins(const std::vector<uint32_t>& twin_of, const std::vector<Triangle>& triangles, ByteWriter& out);
std::vector<uint32_t> decode_twins(ByteReader& in, const std::vector<Triangle>& triangles, uint32_t vertices);

// The map's bytes cut out of the stream (the count checked against `vertices`), to be decoded later, e.g. on
// another thread: decode_twins(in, ...) is decode_twins(read_twin_bytes(in, vertices), ...).
struct TwinBytes {
  uint64_t count = 0;
  ByteReader blob{nullptr, 0, "twin vertices"};  // empty when count is 0
};
TwinBytes read_twin_bytes(ByteReader& in, uint32_t vertices);
std::vector<uint32_t> decode_twins(const TwinBytes& bytes, const std::vector<Triangle>& triangles, uint32_t vertices);

// Per traversal step the earlier step whose values it copies (the first-coded vertex of its twin group), or kNoTwin.
std::vector<uint32_t> twin_copy_steps(const TraversalPlan& plan, const std::vector<uint32_t>& twin_of);

}  // namespace cobra
