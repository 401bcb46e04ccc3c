#include "coders/coefficients/coefficient_twins.hpp"

#include <string>
#include <unordered_map>

#include "coders/entropy/adaptive_integer.hpp"

namespace cobra {
namespace {

struct TwinContexts {
  AdaptiveBit twin[2];
  IntegerContexts source;
};

// Codes the map both ways; a decoder writes twin_of (and `fail` throws).
template <class Coder, class Fail>
void code_twins(Coder& coder, std::vector<uint32_t>& twin_of, Fail fail) {
  TwinContexts k;
  int previous_was_twin = 0;
  int64_t expected_source = 0;
  for (size_t v = 0; v < twin_of.size(); ++v) {
    const bool twin = coder.code(k.twin[previous_was_twin], twin_of[v] != kNoTwin);
    previous_was_twin = twin;
    if (!twin) {
      twin_of[v] = kNoTwin;
      continue;
    }
    const int64_t source =
        expected_source + code_signed(coder, k.source, int64_t(twin_of[v]) - expected_source);
    if (source < 0 || source >= int64_t(v)) fail("twin vertex " + std::to_string(v) + " has no earlier source");
    twin_of[v] = uint32_t(source);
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

void encode_twins(const std::vector<uint32_t>& twin_of, ByteWriter& out) {
  uint64_t count = 0;
  for (uint32_t u : twin_of) count += u != kNoTwin;
  out.put_varint(count);
  if (count == 0) return;
  RangeEncoder coder;
  std::vector<uint32_t> map = twin_of;
  code_twins(coder, map, [](const std::string& message) { throw Error(ErrorCode::kInternal, message); });
  out.put_blob(coder.finish());
}

std::vector<uint32_t> decode_twins(ByteReader& in, uint32_t vertices) {
  std::vector<uint32_t> twin_of(vertices, kNoTwin);
  const uint64_t count = in.get_count(vertices, "twin vertex count");
  if (count == 0) return twin_of;
  ByteReader blob = in.get_blob("twin vertices");
  RangeDecoder coder(blob.cursor(), blob.remaining());
  code_twins(coder, twin_of, [&](const std::string& message) { in.fail(message); });
  if (coder.overran()) in.fail("twin vertices are cut short");
  uint64_t decoded = 0;
  for (uint32_t u : twin_of) decoded += u != kNoTwin;
  if (decoded != count) in.fail(std::to_string(decoded) + " twin vertices where " + std::to_string(count) + " belong");
  return twin_of;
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
