#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/entropy/symbol_coder.hpp"

namespace cobra {

std::vector<int32_t> decode_coefficients(ByteReader& in, const TraversalPlan& plan, uint32_t bases,
                                         uint32_t vertices) {
  std::vector<int32_t> quantised(size_t(vertices) * bases, 0);
  for (uint32_t i = 0; i < bases; ++i) {
    std::vector<int32_t> residuals = decode_residuals(in, plan.order.size());
    if (residuals.size() != plan.order.size()) in.fail("coefficient stream " + std::to_string(i) + " is short");
    int32_t* column = quantised.data() + i;
    for (size_t s = 0; s < plan.order.size(); ++s) {
      int64_t value = predict_step(plan, s, column, bases) + residuals[s];
      if (value > kMaxCoefficientIndex || value < -kMaxCoefficientIndex) in.fail("coefficient out of range");
      column[size_t(plan.order[s]) * bases] = int32_t(value);
    }
  }
  return quantised;
}

}  // namespace cobra
