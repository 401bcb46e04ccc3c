#include "coders/coefficients/coefficient_coder.hpp"

#include <algorithm>

#include "coders/coefficients/coefficient_lane.hpp"
#include "coders/coefficients/coefficient_wavefront.hpp"
#include "coders/coefficients/plan_across_seams.hpp"
#include "common/parallel.hpp"

namespace cobra {

CoefficientBytes read_coefficient_bytes(ByteReader& in, uint32_t bases, uint32_t vertices) {
  CoefficientBytes bytes;
  bytes.where = in;
  bytes.twins = read_twin_bytes(in, vertices);
  const uint32_t lanes = coefficient_lanes(bases, vertices);  // (implied since format 8)
  for (uint32_t l = 0; l < lanes; ++l) bytes.lanes.push_back(in.get_blob("coefficient lane " + std::to_string(l)));
  return bytes;
}

std::vector<int32_t> decode_coefficients(ByteReader& in, const TraversalPlan& plan, uint32_t bases,
                                         uint32_t vertices, int threads) {
  return decode_coefficients(read_coefficient_bytes(in, bases, vertices), plan, bases, vertices, threads);
}

std::vector<int32_t> decode_coefficients(const CoefficientBytes& bytes, const TraversalPlan& mesh_plan,
                                         uint32_t bases, uint32_t vertices, int threads) {
  const size_t steps = mesh_plan.order.size(), stride = bases;
  const ByteReader& in = bytes.where;
  if (steps != vertices) in.fail("traversal and vertex counts differ");
  const std::vector<uint32_t> twin_of = decode_twins(bytes.twins, mesh_plan.triangles, vertices);
  // With twins, the walk and the predictions cross the seams they weld.
  const bool twinned = std::any_of(twin_of.begin(), twin_of.end(), [](uint32_t u) { return u != kNoTwin; });
  const TraversalPlan welded = twinned ? plan_across_seams(mesh_plan, twin_of) : TraversalPlan();
  const TraversalPlan& plan = twinned ? welded : mesh_plan;
  const std::vector<uint32_t> copy_from = twin_copy_steps(plan, twin_of);
  const uint32_t lanes = uint32_t(bytes.lanes.size());
  const std::vector<ByteReader>& lane_in = bytes.lanes;

  // The lanes' residuals ([index][step]), predictors and fit scales, lane by lane side by side.
  const FitNeighbourhoods neighbourhoods = fit_neighbourhoods(plan);
  std::vector<int32_t> residuals(steps * bases);
  std::vector<CoefficientPredictor> predictors(bases);
  std::vector<int> exponents(bases);
  parallel_for(lanes, threads, [&](int64_t l) {
    const ByteReader& lane_bytes = lane_in[size_t(l)];
    RangeDecoder coder(lane_bytes.cursor(), lane_bytes.remaining());
    CoefficientLane<RangeDecoder> lane(coder, plan);
    const uint32_t end = lane_first_index(uint32_t(l) + 1, lanes, bases);
    for (uint32_t i = lane_first_index(uint32_t(l), lanes, bases); i < end; ++i) {
      lane.code_index_header(predictors[i], exponents[i]);
      lane.code_residuals(residuals.data() + size_t(i) * steps, copy_from.data());
    }
    if (coder.overran()) lane_bytes.fail("range-coded lane ends early");
  });
  if (bases > 0 && predictors[0] == CoefficientPredictor::kFitted)
    in.fail("basis index 0 has no coded indices to fit weights on");

  // The values, each its prediction plus the residual read.
  const TraversalPlan step_plan = plan_in_steps(plan);
  std::vector<int32_t> values((steps + 1) * stride, 0);
  const bool in_range = settle_values(
      step_plan, neighbourhoods, {predictors, exponents, copy_from}, values.data(), stride, threads,
      [&](uint32_t i, size_t s, int64_t prediction) { return prediction + residuals[size_t(i) * steps + s]; });
  if (!in_range) in.fail("coefficient out of range");
  residuals = std::vector<int32_t>();

  std::vector<int32_t> quantised(steps * bases);
  from_step_major(plan, values.data(), stride, bases, quantised.data(), threads);
  return quantised;
}

}  // namespace cobra
