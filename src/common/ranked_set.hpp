// A set of integers in [0, N) that answers ranks: how many members lie below x, and the member (or non-member) of a
// given rank. Side data coded as "the k-th unused vertex" (the vertex map, the twin map) needs both directions.
// A Fenwick tree of counts: insert, rank and select in O(log N); 5 bytes per element.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cobra {

class RankedSet {
 public:
  explicit RankedSet(uint32_t universe) : member_(universe, 0), tree_(size_t(universe) + 1, 0) {
    while ((top_bit_ << 1) <= universe) top_bit_ <<= 1;
  }
  uint32_t universe() const { return uint32_t(member_.size()); }
  uint32_t size() const { return size_; }
  bool contains(uint32_t x) const { return member_[x] != 0; }
  void insert(uint32_t x) {
    if (member_[x]) return;
    member_[x] = 1;
    ++size_;
    for (size_t i = size_t(x) + 1; i < tree_.size(); i += i & (0 - i)) ++tree_[i];
  }
  // Members below x (x <= N).
  uint32_t members_below(uint32_t x) const {
    uint32_t sum = 0;
    for (size_t i = x; i > 0; i -= i & (0 - i)) sum += tree_[i];
    return sum;
  }
  uint32_t non_members_below(uint32_t x) const { return x - members_below(x); }
  // The member (among_members) or non-member with exactly `rank` of its kind below it; rank must be below their
  // count.
  uint32_t nth(uint32_t rank, bool among_members) const {
    size_t position = 0;  // largest prefix whose count is <= rank
    for (size_t bit = top_bit_; bit > 0; bit >>= 1) {
      const size_t next = position + bit;
      if (next >= tree_.size()) continue;
      const uint32_t count = among_members ? tree_[next] : uint32_t(bit) - tree_[next];
      if (count <= rank) {
        position = next;
        rank -= count;
      }
    }
    return uint32_t(position);
  }

 private:
  std::vector<uint8_t> member_;
  std::vector<uint32_t> tree_;
  size_t top_bit_ = 1;
  uint32_t size_ = 0;
};

}  // namespace cobra
