#include "coders/connectivity/vertex_map.hpp"

#include <algorithm>
#include <string>

#include "coders/entropy/adaptive_integer.hpp"

namespace cobra {
namespace {

constexpr int64_t kCandidateOffsets[] = {1, -1, 2, -2};

// Neighbours of each point, each list in a fixed order (triangle order, then corner order).
std::vector<std::vector<uint32_t>> point_neighbours(uint32_t points, const std::vector<Triangle>& triangles) {
  std::vector<std::vector<uint32_t>> adjacency(points);
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      adjacency[t[k]].push_back(t[(k + 1) % 3]);
      adjacency[t[k]].push_back(t[(k + 2) % 3]);
    }
  return adjacency;
}

// Which vertices are used, with ranks among the used and the unused ones in O(log V) (a Fenwick tree of counts).
class UsedVertices {
 public:
  explicit UsedVertices(uint32_t vertices) : used_(vertices, 0), tree_(size_t(vertices) + 1, 0) {
    while ((top_bit_ << 1) <= vertices) top_bit_ <<= 1;
  }
  uint32_t vertices() const { return uint32_t(used_.size()); }
  uint32_t used_count() const { return used_count_; }
  bool is_used(uint32_t v) const { return used_[v] != 0; }
  void mark(uint32_t v) {
    if (used_[v]) return;
    used_[v] = 1;
    ++used_count_;
    for (size_t i = size_t(v) + 1; i < tree_.size(); i += i & (0 - i)) ++tree_[i];
  }
  // Used vertices below x (x <= V).
  uint32_t used_below(uint32_t x) const {
    uint32_t sum = 0;
    for (size_t i = x; i > 0; i -= i & (0 - i)) sum += tree_[i];
    return sum;
  }
  uint32_t unused_below(uint32_t x) const { return x - used_below(x); }
  // The vertex with exactly `rank` used (or unused) vertices below it among the used (unused) ones; rank must be
  // below their count.
  uint32_t nth(uint32_t rank, bool among_used) const {
    size_t position = 0;  // largest prefix whose count is <= rank
    for (size_t bit = top_bit_; bit > 0; bit >>= 1) {
      const size_t next = position + bit;
      if (next >= tree_.size()) continue;
      const uint32_t count = among_used ? tree_[next] : uint32_t(bit) - tree_[next];
      if (count <= rank) {
        position = next;
        rank -= count;
      }
    }
    return uint32_t(position);
  }

 private:
  std::vector<uint8_t> used_;
  std::vector<uint32_t> tree_;
  size_t top_bit_ = 1;
  uint32_t used_count_ = 0;
};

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
  const std::vector<std::vector<uint32_t>> adjacency = point_neighbours(points, point_triangles);
  UsedVertices used(vertices);
  MapContexts k;
  std::vector<uint32_t> candidates;
  for (uint32_t p = 0; p < points; ++p) {
    candidates.clear();
    uint32_t latest = UINT32_MAX;  // the latest mapped neighbour
    for (uint32_t n : adjacency[p]) {
      if (n >= p) continue;  // not mapped yet
      latest = latest == UINT32_MAX ? n : std::max(latest, n);
      for (int64_t d : kCandidateOffsets) {
        const int64_t x = int64_t(map[n]) + d;
        if (x < 0 || x >= int64_t(vertices) || used.is_used(uint32_t(x))) continue;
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
      const bool can_copy = used.used_count() > 0, can_be_new = used.used_count() < vertices;
      const bool is_copy = vertex < vertices && used.is_used(vertex);  // an encoder's
      const bool copy = can_copy && (!can_be_new || coder.code(k.split_copy, is_copy));
      // Ranks of vertex and reference among the used (copy) or the unused vertices; the vertex's is the reference's
      // plus the coded difference.
      auto rank = [&](uint32_t x) { return copy ? used.used_below(x) : used.unused_below(x); };
      const uint32_t population = copy ? used.used_count() : vertices - used.used_count();
      const int64_t reference_rank = rank(reference);
      IntegerContexts& contexts = copy ? k.copy_rank : latest != UINT32_MAX ? k.unused_rank : k.seed_rank;
      const int64_t difference = vertex < vertices ? int64_t(rank(vertex)) - reference_rank : 0;
      const int64_t r = reference_rank + code_signed(coder, contexts, difference);
      if (r < 0 || r >= int64_t(population)) fail("vertex map rank out of range");
      decoded = used.nth(uint32_t(r), copy);
    }
    map[p] = decoded;
    used.mark(decoded);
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
  out.put_blob(coder.finish());
}

std::vector<uint32_t> decode_vertex_map(ByteReader& in, uint32_t points, const std::vector<Triangle>& point_triangles,
                                        uint32_t vertices) {
  ByteReader blob = in.get_blob("vertex map");
  RangeDecoder coder(blob.cursor(), blob.remaining());
  std::vector<uint32_t> map(points, 0);
  code_vertex_map(coder, map, point_triangles, vertices, [&](const std::string& message) { in.fail(message); });
  if (coder.overran()) in.fail("vertex map is cut short");
  return map;
}

}  // namespace cobra
