// How a coefficient residual becomes binary decisions, and the contexts they are coded in. One template serves
// encoder and decoder (code_residual with a RangeEncoder or a RangeDecoder), so the two cannot drift apart.
//
// Residuals are large where the motion is hard to predict, and that is spatially coherent: each residual's class
// (kActivityClasses) comes from how large the residuals already coded around it were, those of its prediction's
// reference vertices in this basis index and its own in the previous index. Within a class:
//   zero?  -> sign (raw bit) -> magnitude above 1? -> magnitude - 1 as Elias-gamma: its bit length in unary, each
//   position a context, the bit below the leading one a context per length, the rest raw bits.
// On the literature sets this costs 1-3% less than zero-order entropy per static context stream, and nothing for
// tables: on a clip of a few thousand coefficients the tables were 10-15% of the coefficients.
#pragma once
#include <array>
#include <cstdint>
#include <cstdlib>

#include "coders/coefficients/traversal_plan.hpp"
#include "coders/entropy/range_coder.hpp"

namespace cobra {

constexpr int kActivityClasses = 12;
constexpr int kLengthContexts = 20;  // bit lengths from 20 on share the last context

// Activity in half units: 1.5 x the mean |residual| of the reference vertices plus 0.5 x the previous index's at
// this vertex, doubled. The weights coded chickenCrossing and pjump smallest among those tried (1:1 costs 0.5-2%
// more). magnitudes: |residual| per input vertex for this index (known for every vertex before step s); previous:
// the same for the previous index, or null. Cost O(refs).
inline int activity_class(const TraversalPlan& plan, size_t s, const uint32_t* magnitudes, const uint32_t* previous) {
  static constexpr uint32_t kBounds[kActivityClasses - 1] = {1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48};
  const uint32_t* r = plan.refs.data() + plan.ref_begin[s];
  const uint32_t n = plan.ref_begin[s + 1] - plan.ref_begin[s];
  uint64_t sum = 0;
  for (uint32_t i = 0; i < n; ++i) sum += magnitudes[r[i]];
  const uint64_t before = previous ? previous[plan.order[s]] : 0;
  // activity = floor((3 sum + floor(n / 2)) / n) + before >= bound  <=>  3 sum + floor(n / 2) + n before >= n bound
  // (all integers): no division on the way.
  const uint64_t scaled = n ? 3 * sum + n / 2 + uint64_t(n) * before : before;
  const uint64_t unit = n ? n : 1;
  int c = 0;  // counted without branches: the class changes from step to step unpredictably
  for (int k = 0; k < kActivityClasses - 1; ++k) c += int(scaled >= unit * kBounds[k]);
  return c;
}

// The adaptive contexts of one class of residuals.
struct ResidualContexts {
  AdaptiveBit nonzero, above_one;
  std::array<AdaptiveBit, kLengthContexts> length, below_leading;
};

// Largest residual magnitude (a prediction and a value both within +-2^30).
constexpr uint32_t kMaxResidualMagnitude = 1u << 31;

// Codes `residual` (ignored by a decoder) in contexts `k`; returns it (the decoded one for a decoder). A decoder fed
// garbage gets some value of magnitude at most kMaxResidualMagnitude.
template <class Coder>
int64_t code_residual(Coder& coder, ResidualContexts& k, int64_t residual) {
  const uint32_t magnitude = uint32_t(residual < 0 ? -residual : residual);
  if (!coder.code(k.nonzero, magnitude != 0)) return 0;
  const bool negative = coder.bypass(residual < 0, 1);
  int64_t decoded = 1;
  if (coder.code(k.above_one, magnitude > 1)) {
    // magnitude - 1 >= 1: its bit length - 1 in unary, then the bits below the leading one.
    const uint32_t rest = magnitude - 1;
    const int length = rest ? 31 - __builtin_clz(rest) : 0;
    int n = 0;
    while (n < 30 && coder.code(k.length[size_t(n < kLengthContexts ? n : kLengthContexts - 1)], n < length)) ++n;
    uint32_t value = 1u << n;
    if (n > 0) {
      const int next = coder.code(k.below_leading[size_t(n < kLengthContexts ? n : kLengthContexts - 1)],
                                  (rest >> (n - 1)) & 1);
      value |= uint32_t(next) << (n - 1);
      if (n > 1) value |= coder.bypass(rest & ((1u << (n - 1)) - 1), n - 1);
    }
    decoded = int64_t(value) + 1;
  }
  return negative ? -decoded : decoded;
}

}  // namespace cobra
