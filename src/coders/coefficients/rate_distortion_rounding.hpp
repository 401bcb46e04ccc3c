// Coefficients rounded by rate and distortion instead of to the nearest integer: a value whose nearest integer
// leaves a residual m against the decoder's prediction is moved one step towards the prediction when the squared
// error that adds costs less than lambda times the bits it saves, J = D + lambda R. Done inside the traversal
// (coefficient_wavefront.hpp), against the very prediction the decoder will make, so the decoder needs nothing: it
// reads residuals as ever.
#pragma once
#include <cmath>
#include <cstdint>

namespace cobra {

// The unrounded value's offset from its nearest integer, x - round(x), is carried in 2^-kFractionBits units.
constexpr int kFractionBits = 16;
constexpr double kFractionUnit = 1.0 / (1 << kFractionBits);

struct RoundingModel {
  // Squared error (in squared steps) worth one bit; 0 rounds to the nearest.
  double lambda = 0;
  // Bits saved by a residual of magnitude 1 coded as 0; beyond 1, log2 of the magnitude twice (Elias gamma).
  double zero_saving = 3.0;
};
// The encoder's: of lambda 0.06, 0.12, 0.2 and 0.3 and savings 2 to 4.5 bits, 0.2 coded the twelve shared animations
// smallest at a KG target (docs/results/rounding_by_rate.md). Since the basis is fitted again to the rounded
// coefficients (basis_refit.hpp), which takes back part of what the rounding adds, 0.12 does at KG 0.3 of 0.09,
// 0.12, 0.15, 0.2, 0.25 and 0.3 (0.09 was 0.2% smaller at KG 0.1): the slope high-rate theory gives a uniform
// quantiser, 2 ln 2 / 12 squared steps a bit.
constexpr RoundingModel kRateDistortionRounding{0.12, 3.0};

// The integer to code for the value nearest + f (f = x - nearest, within [-1/2, 1/2]), given the prediction.
inline int64_t round_by_rate(int64_t nearest, double f, int64_t prediction, const RoundingModel& model) {
  const int64_t r = nearest - prediction;
  if (r == 0 || model.lambda <= 0) return nearest;
  const int direction = r > 0 ? -1 : 1;       // towards the prediction
  // (x - (nearest + direction))^2 - (x - nearest)^2
  const double added_error = 1.0 - 2.0 * direction * f;
  const uint64_t m = uint64_t(r > 0 ? r : -r);
  const double saved_bits = m == 1 ? model.zero_saving : 2.0 * std::log2(double(m) / double(m - 1));
  return added_error < model.lambda * saved_bits ? nearest + direction : nearest;
}

}  // namespace cobra
