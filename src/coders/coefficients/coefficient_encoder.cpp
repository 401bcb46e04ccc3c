#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/entropy/symbol_coder.hpp"

namespace cobra {

void encode_coefficients(const TraversalPlan& plan, const std::vector<int32_t>& quantised, uint32_t bases,
                         ByteWriter& out) {
  std::vector<int32_t> residuals(plan.order.size());
  for (uint32_t i = 0; i < bases; ++i) {
    const int32_t* column = quantised.data() + i;
    for (size_t s = 0; s < plan.order.size(); ++s)
      residuals[s] = int32_t(int64_t(column[size_t(plan.order[s]) * bases]) - predict_step(plan, s, column, bases));
    encode_residuals(residuals, out);
  }
}

}  // namespace cobra
