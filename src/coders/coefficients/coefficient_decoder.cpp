#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/coefficient_lane.hpp"
#include "coders/coefficients/neighbour_fit.hpp"
#include "common/parallel.hpp"

namespace cobra {

std::vector<int32_t> decode_coefficients(ByteReader& in, const TraversalPlan& plan, uint32_t bases,
                                         uint32_t vertices, int threads) {
  const size_t steps = plan.order.size();
  if (steps != vertices) in.fail("traversal and vertex counts differ");
  const uint32_t lanes = uint32_t(in.get_count(kMaxLanes, "coefficient lane count"));
  if (lanes != coefficient_lanes(bases, vertices))
    in.fail(std::to_string(lanes) + " coefficient lanes where " + std::to_string(coefficient_lanes(bases, vertices)) +
            " belong");
  std::vector<ByteReader> lane_in;
  for (uint32_t l = 0; l < lanes; ++l) lane_in.push_back(in.get_blob("coefficient lane " + std::to_string(l)));

  // The lanes' residuals (traversal order) and predictors, lane by lane side by side.
  std::vector<int32_t> residuals(steps * bases);
  std::vector<CoefficientPredictor> predictors(bases);
  parallel_for(lanes, threads, [&](int64_t l) {
    const ByteReader& bytes = lane_in[size_t(l)];
    RangeDecoder coder(bytes.cursor(), bytes.remaining());
    CoefficientLane<RangeDecoder> lane(coder, plan);
    const uint32_t end = lane_first_index(uint32_t(l) + 1, lanes, bases);
    for (uint32_t i = lane_first_index(uint32_t(l), lanes, bases); i < end; ++i) {
      predictors[i] = lane.code_predictor(CoefficientPredictor::kFitted);
      lane.code_residuals(residuals.data() + size_t(i) * steps);
    }
    if (coder.overran()) bytes.fail("range-coded lane ends early");
  });
  if (bases > 0 && predictors[0] == CoefficientPredictor::kFitted)
    in.fail("basis index 0 has no coded indices to fit weights on");

  // Values, index by index: each index's fitted weights need the indices before it.
  const FitNeighbourhoods neighbourhoods = fit_neighbourhoods(plan);
  NeighbourFit fit(plan, neighbourhoods);
  std::vector<int32_t> quantised(steps * bases);
  for (uint32_t i = 0; i < bases; ++i) {
    int32_t* row = quantised.data() + size_t(i) * vertices;
    const int32_t* r = residuals.data() + size_t(i) * steps;
    const CoefficientPredictor predictor = predictors[i];
    for (size_t s = 0; s < steps; ++s) {
      int64_t prediction = 0;
      if (predictor == CoefficientPredictor::kFitted) prediction = clamp_prediction(fit.predict(s, row));
      if (predictor == CoefficientPredictor::kPlan) prediction = clamp_prediction(predict_step(plan, s, row, 1));
      const int64_t value = prediction + r[s];
      if (value > kMaxCoefficientIndex || value < -kMaxCoefficientIndex) in.fail("coefficient out of range");
      row[plan.order[s]] = int32_t(value);
    }
    if (i + 1 < bases) fit.add_index(row, threads);
  }
  return quantised;
}

}  // namespace cobra
