#include <algorithm>
#include <cmath>

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/coefficient_lane.hpp"
#include "coders/coefficients/coefficient_wavefront.hpp"
#include "coders/coefficients/neighbour_fit.hpp"
#include "coders/coefficients/plan_across_seams.hpp"
#include "common/parallel.hpp"

namespace cobra {
namespace {

// log2(1 + m) for the small magnitudes most residuals have, the very values std::log2 gives (every trial encode
// of the rate control weighs three candidates per coefficient: the calls were 3% of an encode).
class SmallLog2 {
 public:
  SmallLog2() {
    for (size_t m = 0; m < kSize; ++m) table_[m] = std::log2(1.0 + double(m));
  }
  double operator()(uint32_t magnitude) const {
    return magnitude < kSize ? table_[magnitude] : std::log2(1.0 + double(magnitude));
  }

 private:
  static constexpr size_t kSize = 4096;
  double table_[kSize];
};

// What a residual sequence will roughly cost: the predictor choice's criterion.
double residual_cost(const int32_t* residuals, size_t count) {
  static const SmallLog2 log2_of_one_plus;
  double bits = 0;
  for (size_t k = 0; k < count; ++k) {
    const int64_t r = residuals[k];
    bits += log2_of_one_plus(uint32_t(r < 0 ? -r : r));
  }
  return bits;
}

// Step-major values (neighbour_fit.hpp) with what a predictor choice needs besides: each index's fit scale, the
// steps it is weighed on (those of kChoiceBlocks blocks of kFitLanes spread over the traversal), and their residuals
// under the fitted weights ([index][choice step]; index 0 has none).
struct PredictedValues {
  std::vector<int32_t> values;
  size_t stride = 0;
  std::vector<int> exponents;
  std::vector<size_t> choice_steps;
  std::vector<int32_t> fitted;
  std::vector<int32_t> fractions;  // step-major like values, for rounding by rate (empty: to the nearest)
  RoundingModel rounding;
};

// Blocks enough to choose each index's predictor by: the choice is clear-cut but for indices where the candidates
// cost about the same, and weighing every step was a sixth of a trial encode.
constexpr size_t kChoiceBlocks = 64;

// The choice blocks' residuals under the weights fitted over `neighbourhoods` (index 0 has none), block by block side
// by side: what the per-index choice of predictor weighs (code_with_twins leaves the twins' steps out).
void weigh_fitted(const FitNeighbourhoods& neighbourhoods, uint32_t bases, PredictedValues& p, int threads) {
  const size_t steps = neighbourhoods.steps, stride = p.stride;
  const size_t spacing = std::max<size_t>(1, neighbourhoods.blocks() / kChoiceBlocks);
  p.choice_steps.clear();
  for (size_t s = 0; s < steps; ++s)
    if ((s / kFitLanes) % spacing == 0) p.choice_steps.push_back(s);
  const size_t choices = p.choice_steps.size(), choice_blocks = (choices + kFitLanes - 1) / kFitLanes;
  p.fitted.assign(choices * bases, 0);
  parallel_for(int64_t(choice_blocks), threads, [&](int64_t c) {
    BlockFit fit(neighbourhoods, size_t(c) * spacing);
    for (uint32_t i = 1; i < bases; ++i) {
      fit.add_index(p.values.data(), stride, i - 1, fit_scale(p.exponents[i - 1]));
      if (refits_at(i)) fit.solve();
      for (size_t l = 0; l < fit.steps(); ++l) {
        const size_t s = fit.first_step() + l;
        p.fitted[size_t(i) * choices + size_t(c) * kFitLanes + l] =
            int32_t(p.values[s * stride + i] - clamp_prediction(fit.predict(l, p.values.data(), stride, i)));
      }
    }
  });
}

// Per index the cheapest of the fitted, the plan's and no prediction, weighed on the nearest integers over the
// choice blocks' steps coded (not the twins); then the values settled against those predictors (rounded by rate
// with fractions); then the lanes, appended to `out` after the twin map. Returns the values coded, step-major.
std::vector<int32_t> code_with_twins(const TraversalPlan& plan, const TraversalPlan& step_plan,
                                     const FitNeighbourhoods& neighbourhoods, const PredictedValues& p,
                                     uint32_t bases, const std::vector<uint32_t>& twin_of,
                                     const std::vector<Triangle>& mesh, ByteWriter& out, int threads) {
  const size_t steps = plan.order.size(), stride = p.stride;
  const std::vector<uint32_t> copy_from = twin_copy_steps(plan, twin_of);
  const size_t choices = p.choice_steps.size();
  std::vector<CoefficientPredictor> predictors(bases);
  parallel_for(int64_t(bases), threads, [&](int64_t index) {
    const uint32_t i = uint32_t(index);
    std::vector<int32_t> plan_residuals, zero_residuals, fitted_residuals;
    for (size_t k = 0; k < choices; ++k) {
      const size_t s = p.choice_steps[k];
      if (copy_from[s] != kNoTwin) continue;  // not coded: nothing to weigh
      const int64_t value = p.values[s * stride + i];
      plan_residuals.push_back(
          int32_t(value - clamp_prediction(predict_step(step_plan, s, p.values.data() + i, stride))));
      zero_residuals.push_back(int32_t(value));
      fitted_residuals.push_back(p.fitted[size_t(i) * choices + k]);
    }
    const std::vector<int32_t>* candidates[3] = {&fitted_residuals, &plan_residuals, &zero_residuals};
    double best = INFINITY;
    for (int k = i > 0 ? 0 : 1; k < 3; ++k) {
      const double cost = residual_cost(candidates[k]->data(), candidates[k]->size());
      if (cost < best) {
        best = cost;
        predictors[i] = CoefficientPredictor(k);
      }
    }
  });

  std::vector<int32_t> values = p.values, residuals(steps * bases);
  settle_values(step_plan, neighbourhoods, {predictors, p.exponents, copy_from}, values.data(), stride, threads,
                [&](uint32_t i, size_t s, int64_t prediction) {
                  const size_t at = s * stride + i;
                  const double fraction = p.fractions.empty() ? 0.0 : p.fractions[at] * kFractionUnit;
                  const int64_t value = round_by_rate(values[at], fraction, prediction, p.rounding);
                  residuals[size_t(i) * steps + s] = int32_t(value - prediction);
                  return value;
                });

  encode_twins(twin_of, mesh, out);
  const uint32_t lanes = coefficient_lanes(bases, uint32_t(steps));
  std::vector<std::vector<uint8_t>> lane_bytes(lanes);
  parallel_for(lanes, threads, [&](int64_t l) {
    RangeEncoder coder;
    CoefficientLane<RangeEncoder> lane(coder, plan);
    const uint32_t end = lane_first_index(uint32_t(l) + 1, lanes, bases);
    for (uint32_t i = lane_first_index(uint32_t(l), lanes, bases); i < end; ++i) {
      int exponent = p.exponents[i];
      lane.code_index_header(predictors[i], exponent);
      lane.code_residuals(residuals.data() + size_t(i) * steps, copy_from.data());
    }
    lane_bytes[size_t(l)] = coder.finish();
  });
  for (const std::vector<uint8_t>& b : lane_bytes) out.put_blob(b);
  return values;
}

// The values laid out step-major in `plan`'s order (the sentinel step's zeros last), each index's fit scale, the
// fitted predictors weighed, then code_with_twins. *fractions: whether rounding by rate ran.
std::vector<int32_t> code_over(const TraversalPlan& plan, const std::vector<int32_t>& quantised, uint32_t bases,
                               const RoundingRequest& rounding, const std::vector<uint32_t>& twin_of,
                               const std::vector<Triangle>& mesh, ByteWriter& out, int threads, bool* fractions) {
  const size_t steps = plan.order.size(), stride = bases;
  PredictedValues p;
  p.stride = stride;
  p.values.assign((steps + 1) * stride, 0);
  to_step_major(plan, quantised.data(), bases, p.values.data(), stride, threads);
  if (rounding.fractions && rounding.model.lambda > 0) {
    p.fractions.assign((steps + 1) * stride, 0);
    to_step_major(plan, rounding.fractions->data(), bases, p.fractions.data(), stride, threads);
    p.rounding = rounding.model;
  }
  *fractions = !p.fractions.empty();
  p.exponents.resize(bases);
  for (uint32_t i = 0; i < bases; ++i) p.exponents[i] = fit_scale_exponent(p.values.data() + i, steps, stride);
  const FitNeighbourhoods neighbourhoods = fit_neighbourhoods(plan);
  weigh_fitted(neighbourhoods, bases, p, threads);
  return code_with_twins(plan, plan_in_steps(plan), neighbourhoods, p, bases, twin_of, mesh, out, threads);
}

}  // namespace

void encode_coefficients(const TraversalPlan& plan, std::vector<int32_t>& quantised, uint32_t bases, ByteWriter& out,
                         int threads, const RoundingRequest& rounding) {
  const size_t steps = plan.order.size();
  // With twins, whichever of the two codings is smaller: a twin saves its residuals but costs its place in the map,
  // which on a few scattered ones (horse_gallop's 17 chance matches) is the more. Under 1% of the vertices
  // (chickenCrossing has 11 of 3,030) the second coding (its own plan, layout, fits and lanes in every trial) is not
  // worth trying.
  const std::vector<uint32_t> no_twins(steps, kNoTwin);
  ByteWriter plain;
  bool fractions = false;
  std::vector<int32_t> coded = code_over(plan, quantised, bases, rounding, no_twins, plan.triangles, plain, threads,
                                         &fractions);
  const TraversalPlan* coded_plan = &plan;
  const std::vector<uint32_t> twin_of = find_twins(quantised, bases, uint32_t(steps));
  const size_t twins = size_t(std::count_if(twin_of.begin(), twin_of.end(), [](uint32_t u) { return u != kNoTwin; }));
  TraversalPlan welded;
  if (twins > 0 && twins * 100 >= steps) {
    // With twins the decoder walks and predicts over the mesh welded at them (plan_across_seams.hpp).
    welded = plan_across_seams(plan, twin_of);
    ByteWriter twinned;
    std::vector<int32_t> twinned_coded =
        code_over(welded, quantised, bases, rounding, twin_of, plan.triangles, twinned, threads, &fractions);
    if (twinned.size() < plain.size()) {
      plain = std::move(twinned);
      coded = std::move(twinned_coded);
      coded_plan = &welded;
    }
  }
  out.put_bytes(plain.take());
  if (fractions) from_step_major(*coded_plan, coded.data(), bases, bases, quantised.data(), threads);
}

}  // namespace cobra
