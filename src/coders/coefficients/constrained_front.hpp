// The front of a walk that codes the most constrained vertex next, shared by the traversal over Draco's points
// (traversal_plan.cpp) and the one over welded twin groups (plan_across_seams.cpp): of the vertices found beside the
// coded ones, the one completing the most triangles whose other corners are coded (each gives a parallelogram), then
// the one of lowest valence, then the one found last (which keeps the coded region compact). Encoder and decoder
// walk alike, so the order is part of the stream (docs/FORMAT.md). Cost O(log n) per find or completion.
#pragma once
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace cobra {

class ConstrainedFront {
 public:
  static constexpr uint32_t kNone = UINT32_MAX;

  // valence[v]: the neighbours (or triangles) around v; counts above 15 rank as 15.
  explicit ConstrainedFront(const std::vector<uint32_t>& valence)
      : visited_(valence.size(), 0), completed_(valence.size(), 0), found_(valence.size(), -1),
        position_(valence.size(), kNone) {
    valence_.reserve(valence.size());
    for (uint32_t n : valence) valence_.push_back(uint8_t(std::min<uint32_t>(15, n)));
  }

  bool visited(uint32_t v) const { return visited_[v] != 0; }
  void visit(uint32_t v) { visited_[v] = 1; }
  // v lies beside a vertex just coded: numbered when first found (the ties' order), and queued.
  void find(uint32_t v) {
    if (visited_[v] || found_[v] >= 0) return;
    found_[v] = found_count_++;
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
    while (!heap_.empty()) {
      const uint32_t v = heap_[0].vertex;
      remove_top();
      if (!visited_[v]) return v;
    }
    return kNone;
  }

 private:
  uint32_t priority(uint32_t v) const { return completed_[v] * 16 + (16 - valence_[v]); }

  // The front is a binary max-heap holding each found, unvisited vertex once, whose key only grows (a vertex's
  // completed count does), so it moves up in place. A key is the priority above the order in which its vertex was
  // found (both 32-bit: at most 2^32 vertices): one integer to compare, ranked as (priority, order) pairs, and the
  // order is unique. Against a heap of (priority, order, vertex) tuples with an entry per change, a walk takes about
  // half the time.
  static constexpr int kWhenBits = 32;
  struct Entry {
    uint64_t key;
    uint32_t vertex;
  };
  void queue(uint32_t v) {
    const uint64_t key = uint64_t(priority(v)) << kWhenBits | uint64_t(found_[v]);
    if (position_[v] == kNone) {
      position_[v] = uint32_t(heap_.size());
      heap_.push_back({key, v});
    }
    heap_[position_[v]].key = key;
    sift_up(position_[v]);
  }
  void place(size_t i, const Entry& e) {
    heap_[i] = e;
    position_[e.vertex] = uint32_t(i);
  }
  void sift_up(size_t i) {
    const Entry e = heap_[i];
    while (i > 0 && heap_[(i - 1) / 2].key < e.key) {
      place(i, heap_[(i - 1) / 2]);
      i = (i - 1) / 2;
    }
    place(i, e);
  }
  void remove_top() {
    position_[heap_[0].vertex] = kNone;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (heap_.empty()) return;
    size_t i = 0;
    for (;;) {
      size_t child = 2 * i + 1;
      if (child >= heap_.size()) break;
      if (child + 1 < heap_.size() && heap_[child].key < heap_[child + 1].key) ++child;
      if (heap_[child].key < last.key) break;
      place(i, heap_[child]);
      i = child;
    }
    place(i, last);
  }

  std::vector<uint8_t> valence_, visited_;
  std::vector<uint32_t> completed_;
  std::vector<int64_t> found_;      // the order in which each vertex was found, -1 before
  std::vector<uint32_t> position_;  // each vertex's place in the heap, kNone outside it
  int64_t found_count_ = 0;
  std::vector<Entry> heap_;
};

}  // namespace cobra
