// PCA coefficients: quantised with one step to integers (N_B x V), each basis index predicted vertex by vertex over
// the traversal plan in the integer domain by the predictor the encoder chose for it, and the residuals range coded
// with adaptive contexts (residual_model.hpp).
//
// Predictors (per basis index): weights fitted on the indices already coded (neighbour_fit.hpp; not for index 0),
// the plan's (parallelogram mean, else neighbour mean), or zero. Low indices are smooth over the mesh and fitted
// weights predict them best; high ones are nearly noise, where any prediction adds the neighbours' noise and zero is
// best. The encoder picks, per index, the one whose residuals are smallest (sum of log2(1 + |r|)).
//
// With twins the traversal and every prediction go over the mesh welded at them (plan_across_seams.hpp), across seams.
//
// Stream (after the caller's f64 step): the twin map (coefficient_twins.hpp: seam copies, coded once and copied),
// varint lane count L, then per lane a varint byte count and its range-coded bytes. Lane l holds basis indices
// [l N_B / L, (l + 1) N_B / L), each as its predictor (two decisions) and its V residuals in traversal order; every
// lane starts with fresh contexts and without a previous index, so lanes decode independently (side by side on
// several threads).
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "coders/coefficients/coefficient_twins.hpp"
#include "coders/coefficients/rate_distortion_rounding.hpp"
#include "coders/coefficients/traversal_plan.hpp"
#include "common/byte_stream.hpp"

namespace cobra {

constexpr int64_t kMaxCoefficientIndex = int64_t(1) << 30;
// Predictions are clamped within +-(2^30 - 1), so residuals of values within +-2^30 fit in int32.
inline int64_t clamp_prediction(int64_t p) {
  constexpr int64_t kLimit = kMaxCoefficientIndex - 1;
  return p > kLimit ? kLimit : p < -kLimit ? -kLimit : p;
}
// A lane per this many coefficients (at most kMaxLanes, at most one per basis index): long enough that fresh
// contexts cost little (0.07% of the coefficients against 2^18), short enough that a stream of chickenCrossing's
// size (N_B x V = 240k) decodes on two threads.
constexpr uint64_t kLaneCoefficients = uint64_t(1) << 17;
constexpr uint32_t kMaxLanes = 64;

enum class CoefficientPredictor : uint8_t { kFitted = 0, kPlan = 1, kZero = 2 };

inline uint32_t coefficient_lanes(uint32_t bases, uint32_t vertices) {
  const uint64_t by_size = (uint64_t(bases) * vertices + kLaneCoefficients - 1) / kLaneCoefficients;
  const uint64_t lanes = std::min<uint64_t>(std::min<uint64_t>(by_size, kMaxLanes), bases);
  return uint32_t(lanes > 0 ? lanes : 1);
}

// Rate-distortion rounding (rate_distortion_rounding.hpp): each value's x - round(x) in 2^-kFractionBits units,
// laid out like the values; none, or a model with lambda 0, codes the nearest integers.
struct RoundingRequest {
  const std::vector<int32_t>* fractions = nullptr;
  RoundingModel model;
};

// quantised: N_B x V, basis-major (quantised[i * V + v]): the traversal of one basis index reads and writes one
// contiguous row (V x 4 bytes, in L2), not one value per cache line. The nearest integers on the way in, the
// integers coded (what the decoder will return) on the way out.
// Work is shared over up to `threads` threads; the bytes do not depend on the count.
void encode_coefficients(const TraversalPlan& plan, std::vector<int32_t>& quantised, uint32_t bases, ByteWriter& out,
                         int threads = 1, const RoundingRequest& rounding = {});
std::vector<int32_t> decode_coefficients(ByteReader& in, const TraversalPlan& plan, uint32_t bases,
                                         uint32_t vertices, int threads = 1);

// The coded coefficients' bytes cut out of the stream (counts checked, nothing decoded): a caller with several
// (a segment's vertex clusters) finds each one's bytes first, then decodes them side by side.
struct CoefficientBytes {
  ByteReader where{nullptr, 0, "coefficients"};  // the stream they were read from, to name it in errors
  TwinBytes twins;
  std::vector<ByteReader> lanes;
};
CoefficientBytes read_coefficient_bytes(ByteReader& in, uint32_t bases, uint32_t vertices);
std::vector<int32_t> decode_coefficients(const CoefficientBytes& bytes, const TraversalPlan& plan, uint32_t bases,
                                         uint32_t vertices, int threads = 1);

}  // namespace cobra
