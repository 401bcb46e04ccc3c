// The contexts coefficient residuals are coded in.
//
// Residuals are large where the motion is hard to predict, and that is spatially coherent: each residual's class
// (kActivityClasses) comes from how large the residuals already coded around it were, those of its prediction's
// reference vertices in this basis index and its own in the previous index. Within a class a residual is a signed
// integer (entropy/adaptive_integer.hpp), its sign in a context chosen by the neighbours' signs.
// On the literature sets this costs 1-3% less than zero-order entropy per static context stream, and nothing for
// tables: on a clip of a few thousand coefficients the tables were 10-15% of the coefficients.
#pragma once
#include <cstdint>
#include <cstdlib>

#include "coders/coefficients/traversal_plan.hpp"
#include "coders/entropy/adaptive_integer.hpp"

namespace cobra {

constexpr int kActivityClasses = 12;
constexpr uint32_t kActivityBounds[kActivityClasses - 1] = {1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48};

// A residual's two contexts, from its neighbourhood (one pass over the reference vertices):
// - activity class: activity in half units, 1.5 x the mean |residual| of the reference vertices plus 0.5 x the
//   previous index's at this vertex, doubled, counted against the bounds below. The weights coded chickenCrossing and
//   pjump smallest among those tried (1:1 costs 0.5-2% more);
// - sign class: where the motion is mispredicted the residuals share a sign, so the sign is coded in one of three
//   contexts by the sign of the sum of the reference vertices' residual signs (negative, none, positive): 0.35% off
//   the twelve shared animations' coefficients, 1.0% off horse_gallop's.
// residuals: this index's per input vertex (known for every vertex before step s); previous: the previous index's,
// or null. Cost O(refs).
constexpr int kSignClasses = 3;
struct ResidualClasses {
  int activity, sign;
};
inline ResidualClasses residual_classes(const TraversalPlan& plan, size_t s, const int32_t* residuals,
                                        const int32_t* previous) {
  const uint32_t* r = plan.refs.data() + plan.ref_begin[s];
  const uint32_t n = plan.ref_begin[s + 1] - plan.ref_begin[s];
  auto magnitude = [](int32_t value) { return uint64_t(value < 0 ? -int64_t(value) : value); };
  uint64_t sum = 0;
  int signs = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const int32_t value = residuals[r[i]];
    sum += magnitude(value);
    signs += (value > 0) - (value < 0);
  }
  const uint64_t before = previous ? magnitude(previous[plan.order[s]]) : 0;
  // activity = floor((3 sum + floor(n / 2)) / n) + before >= bound  <=>  3 sum + floor(n / 2) + n before >= n bound
  // (all integers): no division on the way.
  const uint64_t scaled = n ? 3 * sum + n / 2 + uint64_t(n) * before : before;
  const uint64_t unit = n ? n : 1;
  int c = 0;  // counted without branches: the class changes from step to step unpredictably
  for (int k = 0; k < kActivityClasses - 1; ++k) c += int(scaled >= unit * kActivityBounds[k]);
  return {c, (signs > 0) - (signs < 0) + 1};
}

}  // namespace cobra
