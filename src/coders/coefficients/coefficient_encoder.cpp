#include <cstdlib>

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/residual_context.hpp"
#include "coders/entropy/symbol_coder.hpp"
#include "common/parallel.hpp"

namespace cobra {

void encode_coefficients(const TraversalPlan& plan, const std::vector<int32_t>& quantised, uint32_t bases,
                         ByteWriter& out, int threads) {
  const size_t steps = plan.order.size();
  // Residuals per basis index in traversal order (independent: side by side).
  std::vector<int32_t> residuals(steps * bases);
  parallel_for(bases, threads, [&](int64_t i) {
    const int32_t* row = quantised.data() + size_t(i) * steps;
    int32_t* r = residuals.data() + size_t(i) * steps;
    for (size_t s = 0; s < steps; ++s) r[s] = int32_t(int64_t(row[plan.order[s]]) - predict_step(plan, s, row, 1));
  });
  // Each residual's context, basis index by index in traversal order as the decoder reads, from the magnitudes of
  // this index and the previous one by input vertex (two V arrays, as the decoder holds); then the streams, sized
  // exactly before they are filled.
  std::vector<uint8_t> contexts(steps * bases);
  size_t counts[kResidualContexts] = {};
  std::vector<uint32_t> magnitudes(steps), previous(steps);
  for (uint32_t i = 0; i < bases; ++i) {
    const int32_t* r = residuals.data() + size_t(i) * steps;
    for (size_t s = 0; s < steps; ++s) magnitudes[plan.order[s]] = uint32_t(std::llabs(int64_t(r[s])));
    uint8_t* c = contexts.data() + size_t(i) * steps;
    for (size_t s = 0; s < steps; ++s) {
      c[s] = uint8_t(residual_context(plan, s, magnitudes.data(), i ? previous.data() : nullptr));
      ++counts[c[s]];
    }
    std::swap(magnitudes, previous);
  }
  std::vector<int32_t> by_context[kResidualContexts];
  for (int c = 0; c < kResidualContexts; ++c) by_context[c].reserve(counts[c]);
  for (size_t k = 0; k < residuals.size(); ++k) by_context[contexts[k]].push_back(residuals[k]);
  residuals = std::vector<int32_t>();
  contexts = std::vector<uint8_t>();
  std::vector<ByteWriter> streams(kResidualContexts);
  parallel_for(kResidualContexts, threads, [&](int64_t c) { encode_residuals(by_context[c], streams[size_t(c)]); });
  for (const ByteWriter& w : streams) out.put_bytes(w.bytes());
}

}  // namespace cobra
