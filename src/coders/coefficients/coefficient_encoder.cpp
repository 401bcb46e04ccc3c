#include <cmath>

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/coefficient_lane.hpp"
#include "coders/coefficients/neighbour_fit.hpp"
#include "common/parallel.hpp"

namespace cobra {

namespace {

// What a residual sequence will roughly cost: the predictor choice's criterion.
double residual_cost(const std::vector<int32_t>& residuals) {
  double bits = 0;
  for (int32_t r : residuals) bits += std::log2(1.0 + std::fabs(double(r)));
  return bits;
}

}  // namespace

void encode_coefficients(const TraversalPlan& plan, const std::vector<int32_t>& quantised, uint32_t bases,
                         ByteWriter& out, int threads) {
  const size_t steps = plan.order.size();
  // Per basis index, in order (the fitted weights of index i need indices 0..i-1): each predictor's residuals in
  // traversal order, the cheapest kept.
  const FitNeighbourhoods neighbourhoods = fit_neighbourhoods(plan);
  NeighbourFit fit(plan, neighbourhoods);
  std::vector<int32_t> residuals(steps * bases);
  std::vector<CoefficientPredictor> predictors(bases);
  std::vector<int32_t> candidate[3];
  for (std::vector<int32_t>& c : candidate) c.resize(steps);
  const int64_t pieces = int64_t((steps + 4095) / 4096);
  for (uint32_t i = 0; i < bases; ++i) {
    const int32_t* row = quantised.data() + size_t(i) * steps;
    const bool fitted = fit.fitted();
    parallel_for(pieces, threads, [&](int64_t piece) {
      const size_t end = std::min(steps, size_t(piece + 1) * 4096);
      for (size_t s = size_t(piece) * 4096; s < end; ++s) {
        const int64_t value = row[plan.order[s]];
        candidate[0][s] = fitted ? int32_t(value - clamp_prediction(fit.predict(s, row))) : 0;
        candidate[1][s] = int32_t(value - clamp_prediction(predict_step(plan, s, row, 1)));
        candidate[2][s] = int32_t(value);
      }
    });
    double best = INFINITY;
    for (int p = fitted ? 0 : 1; p < 3; ++p) {
      const double cost = residual_cost(candidate[p]);
      if (cost < best) {
        best = cost;
        predictors[i] = CoefficientPredictor(p);
      }
    }
    std::copy(candidate[int(predictors[i])].begin(), candidate[int(predictors[i])].end(),
              residuals.begin() + ptrdiff_t(size_t(i) * steps));
    if (i + 1 < bases) fit.add_index(row, threads);
  }

  const uint32_t lanes = coefficient_lanes(bases, uint32_t(steps));
  std::vector<std::vector<uint8_t>> lane_bytes(lanes);
  parallel_for(lanes, threads, [&](int64_t l) {
    RangeEncoder coder;
    CoefficientLane<RangeEncoder> lane(coder, plan);
    const uint32_t end = lane_first_index(uint32_t(l) + 1, lanes, bases);
    for (uint32_t i = lane_first_index(uint32_t(l), lanes, bases); i < end; ++i) {
      lane.code_predictor(predictors[i]);
      lane.code_residuals(residuals.data() + size_t(i) * steps);
    }
    lane_bytes[size_t(l)] = coder.finish();
  });
  out.put_varint(lanes);
  for (const std::vector<uint8_t>& b : lane_bytes) out.put_blob(b);
}

}  // namespace cobra
