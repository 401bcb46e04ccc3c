#include <cstdlib>

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/residual_context.hpp"
#include "coders/entropy/symbol_coder.hpp"
#include "common/parallel.hpp"

namespace cobra {

void encode_coefficients(const TraversalPlan& plan, const std::vector<int32_t>& quantised, uint32_t bases,
                         ByteWriter& out, int threads) {
  const size_t steps = plan.order.size();
  // Residuals and their magnitudes per basis index (independent: side by side), |residual| by input vertex.
  std::vector<uint32_t> magnitudes(steps * bases);
  std::vector<std::vector<int32_t>> residuals(bases, std::vector<int32_t>(steps));
  parallel_for(bases, threads, [&](int64_t i) {
    const int32_t* column = quantised.data() + i;
    uint32_t* m = magnitudes.data() + size_t(i) * steps;
    for (size_t s = 0; s < steps; ++s) {
      const int32_t r = int32_t(int64_t(column[size_t(plan.order[s]) * bases]) - predict_step(plan, s, column, bases));
      residuals[size_t(i)][s] = r;
      m[plan.order[s]] = uint32_t(std::llabs(int64_t(r)));
    }
  });
  // Then each residual into its context's stream, basis index by index in traversal order, as the decoder reads.
  std::vector<int32_t> by_context[kResidualContexts];
  for (uint32_t i = 0; i < bases; ++i) {
    const uint32_t* m = magnitudes.data() + size_t(i) * steps;
    const uint32_t* previous = i ? m - steps : nullptr;
    for (size_t s = 0; s < steps; ++s) by_context[residual_context(plan, s, m, previous)].push_back(residuals[i][s]);
  }
  std::vector<ByteWriter> streams(kResidualContexts);
  parallel_for(kResidualContexts, threads, [&](int64_t c) { encode_residuals(by_context[c], streams[size_t(c)]); });
  for (const ByteWriter& s : streams) out.put_bytes(s.bytes());
}

}  // namespace cobra
