#include <atomic>
#include <memory>
#include <thread>

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/coefficient_lane.hpp"
#include "coders/coefficients/neighbour_fit.hpp"
#include "common/parallel.hpp"

namespace cobra {
namespace {

// Blocks' progress through the indices, for the wavefront of reconstruct(): block b may code index i once block
// b - 1 has (its values are the only earlier ones block b reads). A failure stops every waiter.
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

}  // namespace

std::vector<int32_t> decode_coefficients(ByteReader& in, const TraversalPlan& plan, uint32_t bases,
                                         uint32_t vertices, int threads) {
  const size_t steps = plan.order.size(), stride = bases;
  if (steps != vertices) in.fail("traversal and vertex counts differ");
  const std::vector<uint32_t> copy_from = twin_copy_steps(plan, decode_twins(in, vertices));
  const uint32_t lanes = uint32_t(in.get_count(kMaxLanes, "coefficient lane count"));
  if (lanes != coefficient_lanes(bases, vertices))
    in.fail(std::to_string(lanes) + " coefficient lanes where " + std::to_string(coefficient_lanes(bases, vertices)) +
            " belong");
  std::vector<ByteReader> lane_in;
  for (uint32_t l = 0; l < lanes; ++l) lane_in.push_back(in.get_blob("coefficient lane " + std::to_string(l)));

  // The lanes' residuals ([index][step]), predictors and fit scales, lane by lane side by side.
  const FitNeighbourhoods neighbourhoods = fit_neighbourhoods(plan);
  std::vector<int32_t> residuals(steps * bases);
  std::vector<CoefficientPredictor> predictors(bases);
  std::vector<int> exponents(bases);
  parallel_for(lanes, threads, [&](int64_t l) {
    const ByteReader& bytes = lane_in[size_t(l)];
    RangeDecoder coder(bytes.cursor(), bytes.remaining());
    CoefficientLane<RangeDecoder> lane(coder, plan);
    const uint32_t end = lane_first_index(uint32_t(l) + 1, lanes, bases);
    for (uint32_t i = lane_first_index(uint32_t(l), lanes, bases); i < end; ++i) {
      lane.code_index_header(predictors[i], exponents[i]);
      lane.code_residuals(residuals.data() + size_t(i) * steps, copy_from.data());
    }
    if (coder.overran()) bytes.fail("range-coded lane ends early");
  });
  if (bases > 0 && predictors[0] == CoefficientPredictor::kFitted)
    in.fail("basis index 0 has no coded indices to fit weights on");

  // No fit needs the values of indices after the last fitted one, and the weights are solved at a refit index only
  // if a fitted index uses them before the next one.
  uint32_t last_fitted = 0, last_refit = 0;
  std::vector<uint8_t> solve_at(bases, 0);
  for (uint32_t i = 0; i < bases; ++i) {
    if (refits_at(i)) last_refit = i;
    if (predictors[i] == CoefficientPredictor::kFitted) {
      last_fitted = i;
      solve_at[last_refit] = 1;
    }
  }

  // Values, step-major (the sentinel step's zeros last), block by block through every index; on several threads a
  // wavefront: block b trails block b - 1 by an index. parallel_for hands blocks out in increasing order, so a block
  // only ever waits for one that a thread is already running.
  const TraversalPlan step_plan = plan_in_steps(plan);
  std::vector<int32_t> values((steps + 1) * stride, 0);
  const size_t blocks = neighbourhoods.blocks();
  Wavefront wavefront(blocks);
  parallel_for(int64_t(blocks), threads, [&](int64_t b) {
    BlockFit fit(neighbourhoods, size_t(b));
    for (uint32_t i = 0; i < bases; ++i) {
      if (i > 0 && i <= last_fitted) fit.add_index(values.data(), stride, i - 1, fit_scale(exponents[i - 1]));
      if (!wavefront.wait(size_t(b), i)) return;
      const CoefficientPredictor predictor = predictors[i];
      if (solve_at[i]) fit.solve();
      const int32_t* r = residuals.data() + size_t(i) * steps;
      for (size_t l = 0; l < fit.steps(); ++l) {
        const size_t s = fit.first_step() + l;
        if (copy_from[s] != kNoTwin) {
          values[s * stride + i] = values[size_t(copy_from[s]) * stride + i];
          continue;
        }
        int64_t prediction = 0;
        if (predictor == CoefficientPredictor::kFitted) prediction = fit.predict(l, values.data(), stride, i);
        if (predictor == CoefficientPredictor::kPlan) prediction = predict_step(step_plan, s, values.data() + i, stride);
        const int64_t value = clamp_prediction(prediction) + r[s];
        if (value > kMaxCoefficientIndex || value < -kMaxCoefficientIndex) {
          wavefront.fail();
          in.fail("coefficient out of range");
        }
        values[s * stride + i] = int32_t(value);
      }
      wavefront.passed(size_t(b), i);
    }
  });
  residuals = std::vector<int32_t>();

  std::vector<int32_t> quantised(steps * bases);
  from_step_major(plan, values.data(), stride, bases, quantised.data(), threads);
  return quantised;
}

}  // namespace cobra
