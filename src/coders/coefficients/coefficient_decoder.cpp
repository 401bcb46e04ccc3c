#include <cstdlib>

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/residual_context.hpp"
#include "coders/entropy/symbol_coder.hpp"

namespace cobra {

std::vector<int32_t> decode_coefficients(ByteReader& in, const TraversalPlan& plan, uint32_t bases,
                                         uint32_t vertices) {
  const size_t steps = plan.order.size();
  const uint64_t values = uint64_t(steps) * bases;
  std::vector<int32_t> by_context[kResidualContexts];
  uint64_t total = 0;
  for (std::vector<int32_t>& c : by_context) {
    c = decode_residuals(in, values - total);
    total += c.size();
  }
  if (total != values) in.fail("coefficient streams hold " + std::to_string(total) + " of " + std::to_string(values));
  size_t next[kResidualContexts] = {};
  std::vector<int32_t> quantised(size_t(vertices) * bases, 0);
  std::vector<uint32_t> magnitudes(steps), previous(steps);
  for (uint32_t i = 0; i < bases; ++i) {
    int32_t* row = quantised.data() + size_t(i) * vertices;
    for (size_t s = 0; s < steps; ++s) {
      const int context = residual_context(plan, s, magnitudes.data(), i ? previous.data() : nullptr);
      if (next[context] == by_context[context].size()) in.fail("coefficient context stream runs out");
      const int32_t residual = by_context[context][next[context]++];
      int64_t value = predict_step(plan, s, row, 1) + residual;
      if (value > kMaxCoefficientIndex || value < -kMaxCoefficientIndex) in.fail("coefficient out of range");
      row[plan.order[s]] = int32_t(value);
      magnitudes[plan.order[s]] = uint32_t(std::llabs(int64_t(residual)));
    }
    std::swap(magnitudes, previous);
  }
  return quantised;
}

}  // namespace cobra
