#include "coders/coefficients/coefficient_twins.hpp"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "coders/entropy/adaptive_integer.hpp"
#include "coders/connectivity/mesh_neighbours.hpp"
#include "common/ranked_set.hpp"

namespace cobra {
namespace {

// Bounds on the decoder's work per twin on any stream; real seams stay well inside them (a handful of each).
constexpr uint32_t kMaxGroupedNeighbours = 8;   // v's coded neighbours in a twin group looked at
constexpr uint32_t kMaxPartners = 3;            // other members of each such group
constexpr uint32_t kMaxPartnerNeighbours = 16;  // neighbours of each partner
constexpr size_t kMaxCandidates = 64;

struct TwinContexts {
  AdaptiveBit twin[2][2][2];  // [v - 1 was a twin][a coded neighbour of v is in a group][v is on a boundary]
  AdaptiveBit candidate_hit[3];
  IntegerContexts candidate[3];
  AdaptiveBit source_on_boundary[2];  // [v is on a boundary]
  IntegerContexts rank[2];            // [the source is on a boundary]
};

struct Candidate {
  uint32_t source;
  uint32_t score;
};

// The twin groups decided so far and the candidate sources they suggest for the next vertex.
class TwinGroups {
 public:
  TwinGroups(const MeshNeighbours& mesh, uint32_t vertices)
      : mesh_(mesh),
        root_(vertices),
        next_member_(vertices, kNoTwin),
        last_member_(vertices),
        grouped_(vertices, 0),
        slot_(vertices, UINT32_MAX) {}

  bool on_boundary(uint32_t v) const {
    const uint8_t* b = mesh_.boundary_of(v);
    return std::any_of(b, b + mesh_.count(v), [](uint8_t x) { return x != 0; });
  }
  bool near_group(uint32_t v) const {
    const uint32_t* n = mesh_.of(v);
    return std::any_of(n, n + mesh_.count(v), [&](uint32_t w) { return w < v && grouped_[w]; });
  }

  void add_source(uint32_t v) {
    root_[v] = v;
    last_member_[v] = v;
  }
  void add_twin(uint32_t v, uint32_t source) {
    root_[v] = source;
    next_member_[last_member_[source]] = v;
    last_member_[source] = v;
    grouped_[v] = grouped_[source] = 1;
  }

  // Sources suggested for v across seams: a coded neighbour w of v in a group has partners x (the same point on the
  // seam's other side), and v's own twin is then likely a neighbour of one of them; an edge x-y on a boundary counts
  // twice, as seams are boundaries. Best score first, ties in the order found.
  const std::vector<Candidate>& candidates(uint32_t v) {
    candidates_.clear();
    const uint32_t* n = mesh_.of(v);
    uint32_t looked = 0;
    for (uint32_t j = 0; j < mesh_.count(v) && looked < kMaxGroupedNeighbours; ++j) {
      const uint32_t w = n[j];
      if (w >= v || !grouped_[w]) continue;
      ++looked;
      const uint32_t group = root_[w];
      uint32_t partners = 0;
      for (uint32_t x = group; x != kNoTwin && partners < kMaxPartners; x = next_member_[x]) {
        if (x == w) continue;
        ++partners;
        const uint32_t* y = mesh_.of(x);
        const uint8_t* boundary = mesh_.boundary_of(x);
        const uint32_t count = std::min(mesh_.count(x), kMaxPartnerNeighbours);
        for (uint32_t i = 0; i < count; ++i) {
          if (y[i] >= v || root_[y[i]] == group) continue;
          const uint32_t source = root_[y[i]];
          if (slot_[source] == UINT32_MAX) {
            if (candidates_.size() == kMaxCandidates) continue;
            slot_[source] = uint32_t(candidates_.size());
            candidates_.push_back({source, 0});
          }
          candidates_[slot_[source]].score += boundary[i] ? 2 : 1;
        }
      }
    }
    for (const Candidate& c : candidates_) slot_[c.source] = UINT32_MAX;
    std::stable_sort(candidates_.begin(), candidates_.end(),
                     [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    return candidates_;
  }

 private:
  const MeshNeighbours& mesh_;
  std::vector<uint32_t> root_;  // per decided vertex: its group's source (itself if no twin)
  std::vector<uint32_t> next_member_, last_member_;
  std::vector<uint8_t> grouped_;  // in a group of two or more so far
  std::vector<uint32_t> slot_;    // per source: its place in candidates_ while they are gathered
  std::vector<Candidate> candidates_;
};

// Codes the map both ways; a decoder writes twin_of (and `fail` throws).
template <class Coder, class Fail>
void code_twins(Coder& coder, std::vector<uint32_t>& twin_of, const MeshNeighbours& mesh, Fail fail) {
  const uint32_t vertices = uint32_t(twin_of.size());
  TwinContexts k;
  TwinGroups groups(mesh, vertices);
  RankedSet sources[2] = {RankedSet(vertices), RankedSet(vertices)};  // vertices that are no twin, [on a boundary]
  int previous_was_twin = 0;
  uint32_t expected_source = 0;
  for (uint32_t v = 0; v < vertices; ++v) {
    const bool boundary = groups.on_boundary(v);
    const bool twin = coder.code(k.twin[previous_was_twin][groups.near_group(v)][boundary], twin_of[v] != kNoTwin);
    previous_was_twin = twin;
    if (!twin) {
      twin_of[v] = kNoTwin;
      groups.add_source(v);
      sources[boundary].insert(v);
      continue;
    }
    const std::vector<Candidate>& candidates = groups.candidates(v);
    const size_t size_class = candidates.size() <= 2 ? 0 : candidates.size() <= 6 ? 1 : 2;
    const auto hit = std::find_if(candidates.begin(), candidates.end(),
                                  [&](const Candidate& c) { return c.source == twin_of[v]; });  // an encoder's
    uint32_t source;
    if (!candidates.empty() && coder.code(k.candidate_hit[size_class], hit != candidates.end())) {
      const uint32_t choice = code_unsigned(coder, k.candidate[size_class], uint32_t(hit - candidates.begin()));
      if (choice >= candidates.size()) fail("twin vertex " + std::to_string(v) + ": candidate out of range");
      source = candidates[choice].source;
    } else {
      // The source's rank among the sources so far on its side of the boundary split, from the expected one's.
      const bool source_boundary =
          coder.code(k.source_on_boundary[boundary], twin_of[v] < v && sources[1].contains(twin_of[v]));
      const RankedSet& among = sources[source_boundary];
      const int64_t expected_rank = among.members_below(expected_source);
      const int64_t own_rank = twin_of[v] < v ? among.members_below(twin_of[v]) : 0;  // an encoder's
      const int64_t r = expected_rank + code_signed(coder, k.rank[source_boundary], own_rank - expected_rank);
      if (r < 0 || r >= int64_t(among.size())) fail("twin vertex " + std::to_string(v) + " has no earlier source");
      source = among.nth(uint32_t(r), true);
    }
    twin_of[v] = source;
    groups.add_twin(v, source);
    expected_source = source + 1;
  }
}

}  // namespace

std::vector<uint32_t> find_twins(const std::vector<int32_t>& quantised, uint32_t bases, uint32_t vertices) {
  std::vector<uint32_t> twin_of(vertices, kNoTwin);
  if (bases == 0) return twin_of;
  auto column_equal = [&](uint32_t a, uint32_t b) {
    for (uint32_t i = 0; i < bases; ++i)
      if (quantised[size_t(i) * vertices + a] != quantised[size_t(i) * vertices + b]) return false;
    return true;
  };
  // Hash of each column (FNV-1a over its values), accumulated index by index along contiguous rows.
  std::vector<uint64_t> hash(vertices, 1469598103934665603ull);
  std::vector<uint8_t> nonzero(vertices, 0);
  for (uint32_t i = 0; i < bases; ++i) {
    const int32_t* row = quantised.data() + size_t(i) * vertices;
    for (uint32_t v = 0; v < vertices; ++v) {
      hash[v] = (hash[v] ^ uint32_t(row[v])) * 1099511628211ull;
      nonzero[v] |= row[v] != 0;
    }
  }
  std::unordered_multimap<uint64_t, uint32_t> first_of;  // the first vertex of each distinct column
  first_of.reserve(vertices);
  for (uint32_t v = 0; v < vertices; ++v) {
    if (!nonzero[v]) continue;
    bool found = false;
    for (auto [it, end] = first_of.equal_range(hash[v]); it != end && !found; ++it)
      if (column_equal(it->second, v)) {
        twin_of[v] = it->second;
        found = true;
      }
    if (!found) first_of.emplace(hash[v], v);
  }
  return twin_of;
}

void encode_twins(const std::vector<uint32_t>& twin_of, const std::vector<Triangle>& triangles, ByteWriter& out) {
  uint64_t count = 0;
  for (uint32_t u : twin_of) count += u != kNoTwin;
  out.put_varint(count);
  if (count == 0) return;
  RangeEncoder coder;
  std::vector<uint32_t> map = twin_of;
  const MeshNeighbours mesh = mesh_neighbours(uint32_t(twin_of.size()), triangles);
  code_twins(coder, map, mesh, [](const std::string& message) { throw Error(ErrorCode::kInternal, message); });
  if (map != twin_of)
    throw Error(ErrorCode::kInternal, "twin map: a twin's source must be an earlier vertex that is no twin");
  out.put_blob(coder.finish());
}

TwinBytes read_twin_bytes(ByteReader& in, uint32_t vertices) {
  TwinBytes bytes;
  bytes.count = in.get_count(vertices, "twin vertex count");
  if (bytes.count > 0) bytes.blob = in.get_blob("twin vertices");
  return bytes;
}

std::vector<uint32_t> decode_twins(const TwinBytes& bytes, const std::vector<Triangle>& triangles, uint32_t vertices) {
  std::vector<uint32_t> twin_of(vertices, kNoTwin);
  if (bytes.count == 0) return twin_of;
  const ByteReader& blob = bytes.blob;
  RangeDecoder coder(blob.cursor(), blob.remaining());
  const MeshNeighbours mesh = mesh_neighbours(vertices, triangles);
  code_twins(coder, twin_of, mesh, [&](const std::string& message) { blob.fail(message); });
  if (coder.overran()) blob.fail("twin vertices are cut short");
  uint64_t decoded = 0;
  for (uint32_t u : twin_of) decoded += u != kNoTwin;
  if (decoded != bytes.count)
    blob.fail(std::to_string(decoded) + " twin vertices where " + std::to_string(bytes.count) + " belong");
  return twin_of;
}

std::vector<uint32_t> decode_twins(ByteReader& in, const std::vector<Triangle>& triangles, uint32_t vertices) {
  return decode_twins(read_twin_bytes(in, vertices), triangles, vertices);
}

std::vector<uint32_t> twin_copy_steps(const TraversalPlan& plan, const std::vector<uint32_t>& twin_of) {
  const size_t steps = plan.order.size();
  // Each group's root: follow sources down (each is earlier, so this ends) to a vertex that is no twin.
  std::vector<uint32_t> root(twin_of.size());
  for (size_t v = 0; v < twin_of.size(); ++v) root[v] = twin_of[v] == kNoTwin ? uint32_t(v) : root[twin_of[v]];
  std::vector<uint32_t> first_step(twin_of.size(), kNoTwin), copy_from(steps, kNoTwin);
  for (size_t s = 0; s < steps; ++s) {
    uint32_t& first = first_step[root[plan.order[s]]];
    if (first == kNoTwin)
      first = uint32_t(s);
    else
      copy_from[s] = first;
  }
  return copy_from;
}

}  // namespace cobra
