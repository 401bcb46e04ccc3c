// Context modelling of coefficient residuals: residuals are large where the motion is hard to predict, and that is
// spatially coherent, so each residual is coded in one of kResidualContexts streams chosen by how large the
// residuals already coded around it were: those of its prediction's reference vertices for the same basis index,
// and its own for the previous index. Encoder and decoder compute it from the same decoded values. Cost O(refs).
#pragma once
#include <cstdint>
#include <cstdlib>

#include "coders/coefficients/traversal_plan.hpp"

namespace cobra {

constexpr int kResidualContexts = 6;

// magnitudes: |residual| per input vertex for this basis index (known for every vertex before step s);
// previous: the same for the previous basis index (null for the first).
inline int residual_context(const TraversalPlan& plan, size_t s, const uint32_t* magnitudes, const uint32_t* previous) {
  const uint32_t* r = plan.refs.data() + plan.ref_begin[s];
  const size_t n = plan.ref_begin[s + 1] - plan.ref_begin[s];
  uint64_t sum = 0;
  for (size_t i = 0; i < n; ++i) sum += magnitudes[r[i]];
  // 1.5 x the mean over the reference vertices + 0.5 x the previous index's: the weights that coded
  // chickenCrossing and pjump smallest among those tried (1:1 costs 0.5-2% more).
  uint64_t activity = n ? (3 * sum + n) / (2 * n) : 0;
  if (previous) activity += previous[plan.order[s]] / 2;
  int context = 0;
  while (context + 1 < kResidualContexts && activity >= (uint64_t(1) << context)) ++context;  // 0, 1, 2-3, 4-7, ...
  return context;
}

}  // namespace cobra
