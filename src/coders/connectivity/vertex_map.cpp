#include "coders/connectivity/vertex_map.hpp"

#include <algorithm>
#include <string>

#include "coders/connectivity/mesh_neighbours.hpp"
#include "coders/entropy/adaptive_integer.hpp"
#include "common/ranked_set.hpp"

namespace cobra {
namespace {

constexpr int64_t kCandidateOffsets[] = {1, -1, 2, -2};

struct MapContexts {
  AdaptiveBit candidate_hit[3], split_copy;
  IntegerContexts candidate[3], unused_rank, seed_rank, copy_rank;
};

// Maps the points in order, both ways: an encoder reads map[p] and codes it, a decoder (whose `fail` throws) writes
// it.
template <class Coder, class Fail>
void code_vertex_map(Coder& coder, std::vector<uint32_t>& map, const std::vector<Triangle>& point_triangles,
                     uint32_t vertices, Fail fail) {
  const uint32_t points = uint32_t(map.size());
  const MeshNeighbours adjacency = mesh_neighbours(points, point_triangles);
  RankedSet used(vertices);  // the vertices mapped so far
  MapContexts k;
  std::vector<uint32_t> candidates;
  for (uint32_t p = 0; p < points; ++p) {
    candidates.clear();
    uint32_t latest = UINT32_MAX;  // the latest mapped neighbour
    for (uint32_t j = 0; j < adjacency.count(p); ++j) {
      const uint32_t n = adjacency.of(p)[j];
      if (n >= p) continue;  // not mapped yet
      latest = latest == UINT32_MAX ? n : std::max(latest, n);
      for (int64_t d : kCandidateOffsets) {
        const int64_t x = int64_t(map[n]) + d;
        if (x < 0 || x >= int64_t(vertices) || used.contains(uint32_t(x))) continue;
        if (std::find(candidates.begin(), candidates.end(), uint32_t(x)) == candidates.end())
          candidates.push_back(uint32_t(x));
      }
    }
    const uint32_t vertex = map[p];  // an encoder's; a decoder's is overwritten below
    const auto hit = std::find(candidates.begin(), candidates.end(), vertex);
    uint32_t decoded;
    const size_t size_class = candidates.size() <= 2 ? 0 : candidates.size() <= 6 ? 1 : 2;
    if (!candidates.empty() && coder.code(k.candidate_hit[size_class], hit != candidates.end())) {
      const uint32_t choice = code_unsigned(coder, k.candidate[size_class], uint32_t(hit - candidates.begin()));
      if (choice >= candidates.size()) fail("vertex map candidate out of range");
      decoded = candidates[choice];
    } else {
      // Without a mapped neighbour (a new component), one past the previous point's vertex: Draco starts a component
      // where the last one ended, and exporters often number components one after the other.
      const uint32_t reference = latest != UINT32_MAX ? map[latest] : p > 0 ? std::min(map[p - 1] + 1, vertices) : 0;
      const bool can_copy = used.size() > 0, can_be_new = used.size() < vertices;
      const bool is_copy = vertex < vertices && used.contains(vertex);  // an encoder's
      const bool copy = can_copy && (!can_be_new || coder.code(k.split_copy, is_copy));
      // Ranks of vertex and reference among the used (copy) or the unused vertices; the vertex's is the reference's
      // plus the coded difference.
      auto rank = [&](uint32_t x) { return copy ? used.members_below(x) : used.non_members_below(x); };
      const uint32_t population = copy ? used.size() : vertices - used.size();
      const int64_t reference_rank = rank(reference);
      IntegerContexts& contexts = copy ? k.copy_rank : latest != UINT32_MAX ? k.unused_rank : k.seed_rank;
      const int64_t difference = vertex < vertices ? int64_t(rank(vertex)) - reference_rank : 0;
      const int64_t r = reference_rank + code_signed(coder, contexts, difference);
      if (r < 0 || r >= int64_t(population)) fail("vertex map rank out of range");
      decoded = used.nth(uint32_t(r), copy);
    }
    map[p] = decoded;
    used.insert(decoded);
  }
}

}  // namespace

void encode_vertex_map(const std::vector<uint32_t>& point_vertex, const std::vector<Triangle>& point_triangles,
                       uint32_t vertices, ByteWriter& out) {
  RangeEncoder coder;
  std::vector<uint32_t> map = point_vertex;
  code_vertex_map(coder, map, point_triangles, vertices, [](const std::string& message) {
    throw Error(ErrorCode::kInternal, "vertex map: " + message);
  });
  out.put_bytes(coder.finish());
}

std::vector<uint32_t> decode_vertex_map(ByteReader& in, uint32_t points, const std::vector<Triangle>& point_triangles,
                                        uint32_t vertices) {
  ByteReader blob = in.get_rest("vertex map");
  RangeDecoder coder(blob.cursor(), blob.remaining());
  std::vector<uint32_t> map(points, 0);
  code_vertex_map(coder, map, point_triangles, vertices, [&](const std::string& message) { in.fail(message); });
  if (coder.overran()) in.fail("vertex map is cut short");
  return map;
}

}  // namespace cobra
