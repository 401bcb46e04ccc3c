#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/entropy/symbol_coder.hpp"
#include "common/parallel.hpp"

namespace cobra {

void encode_coefficients(const TraversalPlan& plan, const std::vector<int32_t>& quantised, uint32_t bases,
                         ByteWriter& out, int threads) {
  // Streams are independent: code them side by side, then append in basis order.
  std::vector<ByteWriter> streams(bases);
  parallel_for(bases, threads, [&](int64_t i) {
    std::vector<int32_t> residuals(plan.order.size());
    const int32_t* column = quantised.data() + i;
    for (size_t s = 0; s < plan.order.size(); ++s)
      residuals[s] = int32_t(int64_t(column[size_t(plan.order[s]) * bases]) - predict_step(plan, s, column, bases));
    encode_residuals(residuals, streams[size_t(i)]);
  });
  for (const ByteWriter& s : streams) out.put_bytes(s.bytes());
}

}  // namespace cobra
