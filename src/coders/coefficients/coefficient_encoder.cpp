#include <algorithm>
#include <cmath>

#include "coders/coefficients/coefficient_coder.hpp"
#include "coders/coefficients/coefficient_lane.hpp"
#include "coders/coefficients/neighbour_fit.hpp"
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


// The residuals each predictor leaves, per index ([index][step]; fitted: index 0 has none), from step-major values.
struct CandidateResiduals {
  std::vector<int32_t> fitted, plan, zero;
};

// Per index the cheapest of the fitted, the plan's and no prediction, weighed over the steps coded (not the twins),
// then the lanes; appended to `out` after the twin map.
void code_with_twins(const TraversalPlan& plan, const CandidateResiduals& candidates, const std::vector<int>& exponents,
                     uint32_t bases, const std::vector<uint32_t>& twin_of, ByteWriter& out, int threads) {
  const size_t steps = plan.order.size();
  const std::vector<uint32_t> copy_from = twin_copy_steps(plan, twin_of);
  std::vector<int32_t> residuals(steps * bases);
  std::vector<CoefficientPredictor> predictors(bases);
  parallel_for(int64_t(bases), threads, [&](int64_t index) {
    const uint32_t i = uint32_t(index);
    const size_t row = size_t(i) * steps;
    const int32_t* rows[3] = {candidates.fitted.data() + row, candidates.plan.data() + row,
                              candidates.zero.data() + row};
    double best = INFINITY;
    std::vector<int32_t> coded(steps);
    for (int p = i > 0 ? 0 : 1; p < 3; ++p) {
      for (size_t s = 0; s < steps; ++s) coded[s] = copy_from[s] == kNoTwin ? rows[p][s] : 0;
      const double cost = residual_cost(coded.data(), steps);
      if (cost < best) {
        best = cost;
        predictors[i] = CoefficientPredictor(p);
      }
    }
    std::copy(rows[int(predictors[i])], rows[int(predictors[i])] + steps, residuals.begin() + ptrdiff_t(row));
  });

  encode_twins(twin_of, out);
  const uint32_t lanes = coefficient_lanes(bases, uint32_t(steps));
  std::vector<std::vector<uint8_t>> lane_bytes(lanes);
  parallel_for(lanes, threads, [&](int64_t l) {
    RangeEncoder coder;
    CoefficientLane<RangeEncoder> lane(coder, plan);
    const uint32_t end = lane_first_index(uint32_t(l) + 1, lanes, bases);
    for (uint32_t i = lane_first_index(uint32_t(l), lanes, bases); i < end; ++i) {
      int exponent = exponents[i];
      lane.code_index_header(predictors[i], exponent);
      lane.code_residuals(residuals.data() + size_t(i) * steps, copy_from.data());
    }
    lane_bytes[size_t(l)] = coder.finish();
  });
  out.put_varint(lanes);
  for (const std::vector<uint8_t>& b : lane_bytes) out.put_blob(b);
}

}  // namespace

void encode_coefficients(const TraversalPlan& plan, const std::vector<int32_t>& quantised, uint32_t bases,
                         ByteWriter& out, int threads) {
  const size_t steps = plan.order.size(), stride = bases;
  // Step-major values (neighbour_fit.hpp), the sentinel step's zeros last, and each index's fit scale.
  std::vector<int32_t> values((steps + 1) * stride, 0);
  parallel_for(int64_t(bases), threads, [&](int64_t i) {
    const int32_t* row = quantised.data() + size_t(i) * steps;
    for (size_t s = 0; s < steps; ++s) values[s * stride + size_t(i)] = row[plan.order[s]];
  });
  std::vector<int> exponents(bases);
  for (uint32_t i = 0; i < bases; ++i) exponents[i] = fit_scale_exponent(values.data() + i, steps, stride);

  // Every index's residuals under the fitted weights (index 0 has none), block by block side by side. Twins copy
  // values equal to their source's, so the values and every prediction are the same with or without them.
  CandidateResiduals candidates;
  candidates.fitted.assign(steps * bases, 0);
  const FitNeighbourhoods neighbourhoods = fit_neighbourhoods(plan);
  parallel_for(int64_t(neighbourhoods.blocks()), threads, [&](int64_t b) {
    BlockFit fit(neighbourhoods, size_t(b));
    for (uint32_t i = 1; i < bases; ++i) {
      fit.add_index(values.data(), stride, i - 1, fit_scale(exponents[i - 1]));
      fit.solve();
      for (size_t l = 0; l < fit.steps(); ++l) {
        const size_t s = fit.first_step() + l;
        candidates.fitted[size_t(i) * steps + s] =
            int32_t(values[s * stride + i] - clamp_prediction(fit.predict(l, values.data(), stride, i)));
      }
    }
  });
  const TraversalPlan step_plan = plan_in_steps(plan);
  candidates.plan.resize(steps * bases);
  candidates.zero.resize(steps * bases);
  parallel_for(int64_t(bases), threads, [&](int64_t index) {
    const uint32_t i = uint32_t(index);
    for (size_t s = 0; s < steps; ++s) {
      const int64_t value = values[s * stride + i];
      candidates.plan[size_t(i) * steps + s] =
          int32_t(value - clamp_prediction(predict_step(step_plan, s, values.data() + i, stride)));
      candidates.zero[size_t(i) * steps + s] = int32_t(value);
    }
  });

  // With twins, whichever of the two codings is smaller: a twin saves its residuals but costs its place in the map,
  // which on a few scattered ones (horse_gallop's 17 chance matches) is the more. Under 1% of the vertices
  // (chickenCrossing has 11 of 3,030) the second coding, a whole lane coding more per trial, is not worth trying.
  const std::vector<uint32_t> no_twins(steps, kNoTwin);
  ByteWriter plain;
  code_with_twins(plan, candidates, exponents, bases, no_twins, plain, threads);
  const std::vector<uint32_t> twin_of = find_twins(quantised, bases, uint32_t(steps));
  const size_t twins = size_t(std::count_if(twin_of.begin(), twin_of.end(), [](uint32_t u) { return u != kNoTwin; }));
  if (twins * 100 >= steps && twins > 0) {
    ByteWriter twinned;
    code_with_twins(plan, candidates, exponents, bases, twin_of, twinned, threads);
    if (twinned.size() < plain.size()) {
      out.put_bytes(twinned.take());
      return;
    }
  }
  out.put_bytes(plain.take());
}

}  // namespace cobra
