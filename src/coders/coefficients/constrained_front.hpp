// The front of a walk that codes the most constrained vertex next, shared by the traversal over Draco's points
// (traversal_plan.cpp) and the one over welded twin groups (plan_across_seams.cpp): of the vertices found beside the
// coded ones, the one completing the most triangles whose other corners are coded (each gives a parallelogram), then
// the one of lowest valence, then the one found last (which keeps the coded region compact). Encoder and decoder
// walk alike, so the order is part of the stream (docs/FORMAT.md). Cost O(log n) per find or completion.
#pragma once
#include <algorithm>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace cobra {

class ConstrainedFront {
 public:
  static constexpr uint32_t kNone = UINT32_MAX;

  // valence[v]: the neighbours (or triangles) around v; counts above 15 rank as 15.
  explicit ConstrainedFront(const std::vector<uint32_t>& valence)
      : visited_(valence.size(), 0), completed_(valence.size(), 0), found_(valence.size(), -1) {
    valence_.reserve(valence.size());
    for (uint32_t n : valence) valence_.push_back(uint8_t(std::min<uint32_t>(15, n)));
  }

  bool visited(uint32_t v) const { return visited_[v] != 0; }
  void visit(uint32_t v) { visited_[v] = 1; }
  // v lies beside a vertex just coded: numbered when first found (the ties' order), and queued.
  void find(uint32_t v) {
    if (visited_[v] || found_[v] >= 0) return;
    found_[v] = int64_t(found_vertex_.size());
    found_vertex_.push_back(v);
    queue(v);
  }
  // A triangle (the vertex just coded, a, b): whichever of a and b is unvisited completes one more triangle when the
  // other is visited (queued again if found already; else find() queues it with the count).
  void complete(uint32_t a, uint32_t b) {
    for (auto [x, y] : {std::pair<uint32_t, uint32_t>{a, b}, {b, a}})
      if (visited_[x] && !visited_[y]) {
        ++completed_[y];
        if (found_[y] >= 0) queue(y);
      }
  }
  // The unvisited found vertex of highest priority, taken off the front, or kNone when there is none.
  uint32_t next() {
    while (!front_.empty()) {
      const uint64_t entry = front_.top();
      front_.pop();
      const uint32_t v = found_vertex_[entry & kWhenMask];
      if (!visited_[v] && (entry >> kWhenBits) == priority(v)) return v;  // else left behind by a later priority
    }
    return kNone;
  }

 private:
  uint32_t priority(uint32_t v) const { return completed_[v] * 16 + (16 - valence_[v]); }
  // An entry is the priority above the order in which its vertex was found, in one word: the heap compares integers
  // and ranks them as (priority, order, vertex) tuples did (the vertex never decided), in a fifth to a third less of
  // a walk's time.
  static constexpr int kWhenBits = 40;
  static constexpr uint64_t kWhenMask = (uint64_t(1) << kWhenBits) - 1;
  void queue(uint32_t v) { front_.push(uint64_t(priority(v)) << kWhenBits | uint64_t(found_[v])); }

  std::vector<uint8_t> valence_, visited_;
  std::vector<uint32_t> completed_;
  std::vector<int64_t> found_;         // the order in which each vertex was found, -1 before
  std::vector<uint32_t> found_vertex_;  // the vertices in the order found
  std::priority_queue<uint64_t> front_;
};

}  // namespace cobra
