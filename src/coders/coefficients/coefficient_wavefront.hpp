// The coefficient values rebuilt step by step in traversal order, each index from its predictor: what the decoder
// does with the residuals it read, and what the encoder does when it rounds each value against the prediction the
// decoder will make (rate_distortion_rounding.hpp). One template, so the two cannot predict differently.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/coefficient_twins.hpp"
#include "coders/coefficients/neighbour_fit.hpp"
#include "common/parallel.hpp"

namespace cobra {

// Blocks' progress through the indices: block b may take index i once block b - 1 has (its values are the only
// earlier ones block b reads). A failure stops every waiter.
class Wavefront {
 public:
  explicit Wavefront(size_t blocks) : done_(std::make_unique<std::atomic<uint32_t>[]>(blocks)) {
    for (size_t b = 0; b < blocks; ++b) done_[b].store(0, std::memory_order_relaxed);
  }
  // False if another block failed.
  bool wait(size_t block, uint32_t index) const {
    if (block == 0) return true;
    for (int spins = 0; done_[block - 1].load(std::memory_order_acquire) <= index; ++spins) {
      if (failed_.load(std::memory_order_relaxed)) return false;
      if (spins > 64) std::this_thread::yield();
    }
    return true;
  }
  void passed(size_t block, uint32_t index) { done_[block].store(index + 1, std::memory_order_release); }
  void fail() { failed_.store(true, std::memory_order_relaxed); }

 private:
  std::unique_ptr<std::atomic<uint32_t>[]> done_;
  std::atomic<bool> failed_{false};
};

// What the wavefront needs of the stream besides the plan: per index its predictor and fit scale exponent, and per
// step the step it copies (twins) or kNoTwin.
struct IndexPredictions {
  const std::vector<CoefficientPredictor>& predictors;
  const std::vector<int>& exponents;
  const std::vector<uint32_t>& copy_from;
};

// values: step-major (values[s * stride + i]), the sentinel step's zeros last. For every index i in order and every
// coded step s, values[s * stride + i] = settle(i, s, prediction), given the clamped prediction from the values
// settled before; twin steps copy their source. False (every block stopped) if a value fell outside
// +-kMaxCoefficientIndex: only a decoder's garbage does.
// No fit needs the values of indices after the last fitted one, and the weights are solved at a refit index only
// if a fitted index uses them before the next one. On several threads a wavefront: block b trails block b - 1 by an
// index; parallel_for hands blocks out in increasing order, so a block only waits for one a thread is running.
template <class Settle>
bool settle_values(const TraversalPlan& step_plan, const FitNeighbourhoods& neighbourhoods, const IndexPredictions& p,
                   int32_t* values, size_t stride, int threads, Settle&& settle) {
  const uint32_t bases = uint32_t(p.predictors.size());
  uint32_t last_fitted = 0, last_refit = 0;
  std::vector<uint8_t> solve_at(bases, 0);
  for (uint32_t i = 0; i < bases; ++i) {
    if (refits_at(i)) last_refit = i;
    if (p.predictors[i] == CoefficientPredictor::kFitted) {
      last_fitted = i;
      solve_at[last_refit] = 1;
    }
  }
  const size_t blocks = neighbourhoods.blocks();
  Wavefront wavefront(blocks);
  std::atomic<bool> failed{false};
  parallel_for(int64_t(blocks), threads, [&](int64_t b) {
    BlockFit fit(neighbourhoods, size_t(b));
    for (uint32_t i = 0; i < bases; ++i) {
      if (i > 0 && i <= last_fitted) fit.add_index(values, stride, i - 1, fit_scale(p.exponents[i - 1]));
      if (!wavefront.wait(size_t(b), i)) return;
      const CoefficientPredictor predictor = p.predictors[i];
      if (solve_at[i]) fit.solve();
      for (size_t l = 0; l < fit.steps(); ++l) {
        const size_t s = fit.first_step() + l;
        if (p.copy_from[s] != kNoTwin) {
          values[s * stride + i] = values[size_t(p.copy_from[s]) * stride + i];
          continue;
        }
        int64_t prediction = 0;
        if (predictor == CoefficientPredictor::kFitted) prediction = fit.predict(l, values, stride, i);
        if (predictor == CoefficientPredictor::kPlan) prediction = predict_step(step_plan, s, values + i, stride);
        const int64_t value = settle(i, s, clamp_prediction(prediction));
        if (value > kMaxCoefficientIndex || value < -kMaxCoefficientIndex) {
          wavefront.fail();
          failed = true;
          return;
        }
        values[s * stride + i] = int32_t(value);
      }
      wavefront.passed(size_t(b), i);
    }
  });
  return !failed.load();
}

}  // namespace cobra
